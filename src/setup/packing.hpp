#pragma once
// Packing generation (SPEC section 6): a dense, isotropic, reproducible packing of spheres
// in a box, a cylinder or a disc (the shape itself is filled, with its own walls: nothing is
// cut). Radii are uniform in [R_min, R_max]; positions uniform in the shape; then the
// radii grow in stages to their final size while frictionless overlap relaxation (FIRE,
// setup/overlap_relaxation.hpp) pushes the spheres apart, until no two spheres overlap by
// more than `overlap_tolerance` R_min and no sphere crosses a wall. Random numbers come from
// our own xoshiro256** (core/random.hpp): the same settings give the same bits.
// docs/SAMPLE.md gives the method, the defaults and why.
#include <cstdint>

#include "core/vec3.hpp"
#include "model/sample.hpp"

namespace demcrete {

// the paper's specimen: 0.07 x 0.14 x 0.07 m, long (axial) axis y, about 10,000 spheres
constexpr Vec3 paperBox{0.07, 0.14, 0.07};  // [m]
constexpr std::int64_t paperParticleCount = 10000;
constexpr double defaultRadiusRatio = 2.0;  // R_max / R_min, SPEC section 6 [choice]
// solid volume / box volume; the densest that relaxes reliably in seconds (docs/SAMPLE.md)
constexpr double defaultCompacity = 0.615;
// no overlap-free random packing of these radii gets past it in a box (random close packing
// of the bulk is about 0.65); each sample jams below it (0.622 for the default), and a target
// between the two fails as jammed (docs/SAMPLE.md)
constexpr double maxCompacity = 0.64;
constexpr double defaultOverlapTolerance = 0.005;  // largest overlap / R_min at the end

// the experiments' cylinder (axis y, the axial axis) and splitting-test disc (axis z) [m]
constexpr double experimentDiameter = 0.07;
constexpr double experimentCylinderHeight = 0.14;
constexpr double experimentDiscThickness = 0.035;
constexpr int cylinderAxis = 1;  // y
constexpr int discAxis = 2;      // z: a diameter along y lies between the y platens

// how the radii grow (lengths relative to R_min); tuned in docs/SAMPLE.md
struct GrowthSchedule {
  double startCompacity = 0.3;   // compacity of the random start
  int stages = 8;                // equal compacity steps from the start to the target
  double stageTolerance = 0.02;  // largest overlap / R_min accepted before the last stage
  double skin = 0.5;             // Verlet-list skin / R_min
  double maxStep = 0.1;          // largest move per iteration / R_min
  std::int64_t maxIterationsPerStage = 200000;
  std::int64_t stallWindow = 10000;  // jammed when the largest overlap falls by less than
  double stallDecrease = 0.1;        // this fraction over this many iterations
};

// a zone of finer spheres, where the sample must resolve more than elsewhere (the path of a
// projectile): a cylinder through the whole box along an axis, or a box. Its radii are
// `radius_scale` times the rest's, drawn the same way, and it holds as many more spheres per
// volume as keeps the compacity the same (1 / radius_scale^3); the overlap relaxation then
// mixes the two at its border. Only in a box-shaped sample. docs/SAMPLE.md, "A refined zone".
struct RefinedZone {
  enum class Kind { none, cylinder, box };
  Kind kind = Kind::none;
  int axis = 1;             // cylinder: its axis (0, 1, 2)
  Vec3 centre;              // cylinder: a point of its axis [m]
  double radius = 0;        // cylinder: its radius [m]
  Box box;                  // box: its corners [m] (clipped to the sample's box where used)
  double radius_scale = 1;  // its spheres' radii / the rest's, in (0, 1]
  bool given() const { return kind != Kind::none; }
  bool contains(const Vec3& p) const;
  // its volume inside the sample's box [m^3]
  double volumeIn(const Box& sampleBox) const;
};

struct PackSettings {
  Vec3 box = paperBox;  // side lengths [m]; the box spans [0, box]
  // a cylinder or disc: its diameter and length (kind box: `box` above); its bounding box
  // spans [0, packingBox(settings).hi]
  SampleShape shape;
  std::int64_t n_particles = paperParticleCount;
  double radius_ratio = defaultRadiusRatio;  // R_max / R_min, when the radii follow compacity
  double compacity = defaultCompacity;       // when the radii are not given
  double r_min = 0, r_max = 0;               // explicit radius bounds [m]; 0: from compacity
  std::uint64_t seed = 1;
  // relative to R_min (with a refined zone, its R_min: radius_scale R_min)
  double overlap_tolerance = defaultOverlapTolerance;
  GrowthSchedule growth;
  RefinedZone refine;  // none by default
  bool explicitRadii() const { return r_min > 0; }
};

// what the generation did, for reports and docs
struct PackingLog {
  std::int64_t iterations = 0;  // FIRE iterations over all stages
  std::int64_t listBuilds = 0;  // Verlet-list builds
  double maxOverlap = 0;        // largest overlap at the end / R_min (the smallest spheres')
};

// the bounding box of the shape, from the origin
Box packingBox(const PackSettings& settings);

// how many of n spheres the refined zone holds (0 without one): its share of the count at
// the same compacity
std::int64_t refinedCount(const PackSettings& settings);

// throws std::invalid_argument on settings no packing satisfies, std::runtime_error when
// the relaxation does not converge
Sample generatePacking(const PackSettings& settings, PackingLog* log = nullptr);

// the expected solid volume of n radii uniform in [rMin, rMax] [m^3]
double expectedSolidVolume(std::int64_t n, double rMin, double rMax);

}  // namespace demcrete
