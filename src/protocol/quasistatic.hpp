#pragma once
// How quasi-static a lab test is (docs/QUASISTATIC.md): the transit time of a compression
// wave through the sample, which sizes the platens' speed ramp, and the inertial number of
// each stage, I = rate d sqrt(rho / p), which quasi-static loading keeps far under 1e-3.
#include <optional>
#include <vector>

#include "model/material.hpp"
#include "model/sample.hpp"
#include "protocol/runner.hpp"

namespace demcrete {

// length / sqrt(young / density): a compression wave's transit through `length` [m] at the
// speed of the local modulus (the sample's own wave is slower by about sqrt(E_macro / young))
double waveTransitTime(const Material& material, double length);

// the time over which strain-rate goals come up to speed (RunSettings::speedRamp):
// `transits` wave transits through the box along the loading axis (0, 1, 2 for x, y, z)
double speedRampOf(double transits, const Material& material, const Box& box, int loadingAxis);

// each stage's inertial number: its fastest direction's mean strain rate (the largest
// |strain increment| over the stage's time), the mean sphere diameter `diameter` [m], the
// spheres' density `density` [kg/m^3] (times the mean density-scaling factor) and |the mean
// p| over the stage's rows; none for a stage without time or stress
std::vector<std::optional<double>> stageInertialNumbers(const RunLog& log, double diameter,
                                                        double density);

}  // namespace demcrete
