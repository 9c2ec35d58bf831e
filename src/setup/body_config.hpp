#pragma once
// The [[body]] tables of a run config (docs/CONFIG.md): rigid bodies beside the specimen's
// own (boundary/specimen_bodies.hpp), each replacing the specimen's body of its name or
// added to them. Keys: name (required), shape = "plane" | "cylinder" | "sphere", position
// = [x, y, z] (a point of the plane, the centre of the cylinder's axis, the sphere's centre),
// normal = [..] (a plane's, out of the specimen), axis = [..] (a cylinder's), radius
// (cylinder, sphere), length (cylinder; 0: unbounded), inside (cylinder: the spheres inside
// it, true), goal = "none" | "x" | "y" | "z" | "radial" (which goal of a loading path drives
// it: a plane normal to that axis, a cylinder wall around the loading axis; none: it moves
// as prescribed), friction, velocity = [..], angular_velocity = [..] (about its position),
// radial_velocity (cylinder, sphere). Errors are ConfigErrors naming the key, the value and
// what is allowed.
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "model/body.hpp"
#include "model/sample.hpp"

namespace demcrete {

// reads the array of [[body]] tables (absent: none)
std::vector<Body> readBodyTables(const toml::array* bodies);

// the tables that read back as these bodies (config.resolved.toml)
toml::array bodyTables(const std::vector<Body>& bodies);

// the specimen's bodies with `extra` merged in (same name: replaced, else appended), checked:
// no sphere centre lies beyond a body's surface at the start (a body that cuts through the
// specimen), and a plane driven along an axis is normal to it
std::vector<Body> runBodies(const Sample& sample, const std::vector<Body>& extra,
                            double lateralFriction, double platenFriction, int loadingAxis);

}  // namespace demcrete
