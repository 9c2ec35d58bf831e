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
// radial_velocity (cylinder, sphere); a mesh: file = "part.stl" (ASCII or binary, relative
// to the config's folder), scale (the file's length unit in metres: 0.001 for millimetres;
// 1), closed (require a closed surface: false), its frame at `position`. Errors are
// ConfigErrors naming the key, the value and what is allowed.
#include <filesystem>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "model/body.hpp"
#include "model/sample.hpp"
#include "model/triangle_mesh.hpp"

namespace demcrete {

// the bodies of the [[body]] tables, and the triangles of the mesh bodies among them (a mesh
// body's `mesh` indexes `meshes`, read from `meshFiles` at `meshScales`)
struct BodyTables {
  std::vector<Body> bodies;
  std::vector<TriangleMesh> meshes;
  std::vector<std::string> meshFiles;  // as resolved against the config's folder
  std::vector<double> meshScales;
  std::vector<char> meshClosed;  // a closed surface required
};

// reads the array of [[body]] tables (absent: none); relative files from `configDir`
BodyTables readBodyTables(const toml::array* bodies, const std::filesystem::path& configDir);

// the tables that read back as these bodies (config.resolved.toml)
toml::array bodyTables(const BodyTables& tables);

// the specimen's bodies with `extra` merged in (same name: replaced, else appended), checked:
// no sphere centre lies beyond a body's surface at the start (a body that cuts through the
// specimen), one plane per goal and side, and at most one radial wall, around the loading
// axis, with no lateral plane driven beside it
std::vector<Body> runBodies(const Sample& sample, const std::vector<Body>& extra,
                            double lateralFriction, double platenFriction, int loadingAxis);

}  // namespace demcrete
