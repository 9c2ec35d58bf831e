// Fuzz target: STL files (setup/stl_file.hpp), binary and ASCII. Only ConfigError may come
// out, and a mesh read is whole: at least one triangle, every vertex id in range, its
// topology built and its closedness told.
#include "detect/mesh_topology.hpp"
#include "fuzz_input.hpp"
#include "setup/config_reader.hpp"
#include "setup/stl_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = demcrete::fuzz::asFile(data, size);
  try {
    const demcrete::TriangleMesh mesh = demcrete::readStl(file, "mesh");
    if (mesh.triangle.empty()) __builtin_trap();
    for (const auto& t : mesh.triangle)
      for (demcrete::Index v : t)
        if (v >= mesh.vertex.size()) __builtin_trap();
    const demcrete::MeshTopology topology = demcrete::meshTopology(mesh);
    if (topology.triangleEdge.size() != mesh.triangle.size()) __builtin_trap();
    if (demcrete::isClosed(mesh, topology)) demcrete::requireClosed(mesh, "mesh", file);
  } catch (const demcrete::ConfigError&) {
  }
  return 0;
}
