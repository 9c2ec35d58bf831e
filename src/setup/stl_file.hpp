#pragma once
// STL files: the triangle meshes of rigid bodies (model/triangle_mesh.hpp), ASCII or binary.
//
// A file is binary when it holds an 80-byte header and a little-endian triangle count N and
// is exactly 84 + 50 N bytes long, whatever its first word: binary files may begin with
// "solid" too. Otherwise it must be ASCII ("solid NAME", facets of "facet normal ..., outer
// loop, vertex x y z three times, endloop, endfacet", "endsolid"; keywords in any case, one
// solid or several). The stored facet normals are ignored: a triangle's normal follows its
// vertex order (right-hand rule), as the format itself defines it.
//
// Corners are welded into shared vertices when their coordinates are exactly equal (after
// scaling; -0 and +0 are the same). A mesh from a CAD exporter repeats each vertex bit for bit
// in every facet, so exact equality rebuilds its topology; a tolerance could merge distinct
// vertices of a fine mesh, or of a thin wall, which nothing afterwards could undo.
//
// Errors are ConfigError, one line naming the key, the file and what is wrong and allowed:
// a missing or unreadable file, content that is neither format, non-finite numbers, no
// triangles, a degenerate triangle (see degenerateAreaTolerance).
#include <string>

#include "model/triangle_mesh.hpp"

namespace demcrete {

// a triangle is degenerate when twice its area, |AB x AC|, is at most this fraction of the
// square of the mesh's bounding-box diagonal [-] (a triangle of the mesh's size with a side a
// millionth of it is still fine; two equal corners, or three on one line, are not)
constexpr double degenerateAreaTolerance = 1e-12;

enum class StlFormat { ascii, binary };

// The mesh of the STL file at `path`, its coordinates multiplied by `scale` (the file's
// length unit in metres: 1e-3 for millimetres; positive). `key` names the setting that gave
// the path, for the messages.
TriangleMesh readStl(const std::string& path, const std::string& key = "mesh", double scale = 1.0);

// Writes the mesh as STL (binary: single precision, the 80-byte header from `name`, cut or
// padded with zeros; ASCII: "solid NAME", shortest round-trip decimals). Throws
// std::runtime_error when the file cannot be written.
void writeStl(const std::string& path, const TriangleMesh& mesh, StlFormat format,
              const std::string& name = "demcrete");

// Throws ConfigError naming the key, the file and the first edge that is not shared by
// exactly two triangles running along it in opposite directions (detect/mesh_topology.hpp),
// for a body that needs a closed surface (an inside and an outside).
void requireClosed(const TriangleMesh& mesh, const std::string& key, const std::string& path);

}  // namespace demcrete
