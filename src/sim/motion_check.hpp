#pragma once
// The blow-up guard (docs/RELIABILITY.md): positions and forces finite, and no sphere moved
// more than blowUpSkinFraction of the detection's skin in the last step. Beyond half the
// skin in one step a gap can close between two detections unseen, and the forces that
// follow are wrong and grow: a time step too long for the stiffness, or a loading too fast.
// Run every motionCheckInterval steps by the lab tests' runner; it reads, never writes.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "model/simulation_settings.hpp"
#include "sim/simulation.hpp"

namespace demcrete {

// blowUpSkinFraction: model/simulation_settings.hpp (a config's skin is checked against it)
inline constexpr std::int64_t motionCheckInterval = 200;  // [steps]

// what went wrong, in one line: the step, the sphere (storage and sample index), what it did,
// and the likely cause; nullopt when all is well
std::optional<std::string> checkMotion(const Simulation& sim);

class BlowUpError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace demcrete
