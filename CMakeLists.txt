cmake_minimum_required(VERSION 3.25)
project(demcrete VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DEMCRETE_OPENMP "Build with OpenMP" ON)
# ccache, where installed, in front of the compiler: a build that compiled the same sources
# with the same flags before (any folder, under scripts/test.sh's CCACHE_BASEDIR) takes its
# objects from the cache; DEMCRETE_CCACHE=OFF: none
option(DEMCRETE_CCACHE "Compile through ccache where it is installed" ON)
if(DEMCRETE_CCACHE)
  find_program(DEMCRETE_CCACHE_PROGRAM ccache)
  if(DEMCRETE_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${DEMCRETE_CCACHE_PROGRAM}")
  endif()
endif()
option(DEMCRETE_TESTS "Build the tests" ON)
option(DEMCRETE_BENCH "Build the micro-benchmarks" ON)

find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
# NLopt's C++ build (Debian libnlopt-cxx-dev ships its config as nlopt_cxx/NLoptConfig.cmake)
find_package(NLopt REQUIRED CONFIG NAMES nlopt_cxx CONFIGS NLoptConfig.cmake)
if(DEMCRETE_OPENMP)
  find_package(OpenMP REQUIRED)
endif()

# bitwise reproducibility: no FMA contraction, never -ffast-math (docs/ARCHITECTURE.md)
# -fno-math-errno only drops errno setting of sqrt/exp: results are unchanged
# -Wno-psabi: without AVX, GCC and Clang note that 32-byte vectors (core/lanes.hpp) would
# pass between functions differently from AVX builds; ours are inlined and never cross a
# library boundary
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-math-errno -Wno-psabi)

# the build record (core/build_info.hpp): the version and compiler at configure time, the
# git commit at every build (rewritten only when it changed)
set(demcrete_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
configure_file(cmake/build_values.hpp.in ${demcrete_generated}/core/build_values.hpp @ONLY)
add_custom_target(demcrete_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DOUT=${demcrete_generated}/build_commit.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${demcrete_generated}/build_commit.cpp
  COMMENT "the git commit of the build record")

add_library(demcrete_lib
  ${demcrete_generated}/build_commit.cpp
  src/core/build_info.cpp
  src/core/simd_path.cpp
  src/detect/cell_grid.cpp
  src/detect/contact_detection.cpp
  src/detect/incidence.cpp
  src/detect/body_detection.cpp
  src/detect/mesh_topology.cpp
  src/detect/mesh_contact.cpp
  src/detect/mesh_grid.cpp
  src/detect/body_mesh.cpp
  src/sim/simulation.cpp
  src/sim/domain.cpp
  src/sim/migration.cpp
  src/sim/simulation_state.cpp
  src/sim/energy.cpp
  src/sim/motion_check.cpp
  src/sim/link_loop.cpp
  src/sim/lanes_avx2.cpp
  src/sim/lanes_avx512.cpp
  src/sim/integrator.cpp
  src/sim/time_step.cpp
  src/detect/link_detection.cpp
  src/detect/spatial_order.cpp
  src/laws/material_laws.cpp
  src/record/atomic_file.cpp
  src/record/binary_sections.cpp
  src/record/durable_file.cpp
  src/record/folder_lock.cpp
  src/record/pair_csv.cpp
  src/record/broken_link_csv.cpp
  src/record/compacity_profile.cpp
  src/record/sample_report.cpp
  src/setup/config_reader.cpp
  src/setup/law_config.cpp
  src/setup/material_config.cpp
  src/setup/overlap_relaxation.cpp
  src/setup/pack_config.cpp
  src/setup/packing.cpp
  src/setup/sample_file.cpp
  src/setup/stl_file.cpp
  src/setup/mesh_solid.cpp
  src/setup/membrane_mesh.cpp
  src/boundary/membrane_pressure.cpp
  src/detect/membrane_detection.cpp
  src/sim/membrane_loop.cpp
  src/setup/confinement_config.cpp
  src/setup/sample_measures.cpp
  src/setup/sample_making.cpp
  src/setup/units.cpp
  src/setup/body_config.cpp
  src/sim/pair_driver.cpp
  src/setup/protocol_config.cpp
  src/setup/run_config.cpp
  src/protocol/interior_strain.cpp
  src/protocol/macro_state.cpp
  src/protocol/protocol.cpp
  src/setup/protocol_presets.cpp
  src/setup/impact_config.cpp
  src/setup/stage_table.cpp
  src/protocol/runner.cpp
  src/protocol/runner_state.cpp
  src/protocol/quasistatic.cpp
  src/protocol/stage_run.cpp
  src/protocol/impact.cpp
  src/protocol/run_checkpoint.cpp
  src/protocol/stop_request.cpp
  src/protocol/analysis.cpp
  src/protocol/splitting.cpp
  src/protocol/crack_record.cpp
  src/protocol/run_outputs.cpp
  src/protocol/snapshots.cpp
  src/record/vtk_polydata.cpp
  src/record/mesh_polydata.cpp
  src/record/body_polydata.cpp
  src/calibrate/parameters.cpp
  src/calibrate/target_curves.cpp
  src/calibrate/calibration_config.cpp
  src/calibrate/calibration_stages.cpp
  src/calibrate/optimiser.cpp
  src/calibrate/evaluator.cpp
  src/calibrate/stage_search.cpp
  src/calibrate/calibration.cpp
  src/campaign/campaign.cpp
  src/launch/captured_command.cpp
  src/launch/child_runs.cpp
  src/launch/installed_files.cpp
  src/launch/launcher.cpp
  src/launch/python_scripts.cpp
  src/launch/slurm_jobs.cpp
  src/launch/slurm_tasks.cpp
  src/setup/launcher_config.cpp
  src/protocol/lab_test.cpp
  src/protocol/bench.cpp
)
target_include_directories(demcrete_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src
                           PRIVATE ${demcrete_generated})
add_dependencies(demcrete_lib demcrete_build_commit)
target_link_libraries(demcrete_lib PUBLIC tomlplusplus::tomlplusplus fmt::fmt nlohmann_json::nlohmann_json
                      NLopt::nlopt_cxx)
if(DEMCRETE_OPENMP)
  target_link_libraries(demcrete_lib PUBLIC OpenMP::OpenMP_CXX)
endif()

# one run on many ranks (core/ranks.hpp, docs/CLUSTER.md): MPI where it is installed (Debian's
# libopenmpi-dev). Only core/ranks.cpp sees MPI, so that its flags change no other object;
# DEMCRETE_MPI=OFF, or no MPI found: every run is one rank
option(DEMCRETE_MPI "Build with MPI where it is installed" ON)
add_library(demcrete_ranks STATIC src/core/ranks.cpp)
target_include_directories(demcrete_ranks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(demcrete_ranks PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(DEMCRETE_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    target_link_libraries(demcrete_ranks PRIVATE MPI::MPI_CXX)
    # (its C API only: not the deprecated C++ bindings' header)
    target_compile_definitions(demcrete_ranks PRIVATE DEMCRETE_MPI OMPI_SKIP_MPICXX
                               MPICH_SKIP_MPICXX)
  endif()
endif()
target_link_libraries(demcrete_lib PUBLIC demcrete_ranks)

add_executable(demcrete app/main.cpp app/law_command.cpp app/bench_command.cpp app/pack_command.cpp
  app/run_command.cpp app/folder_commands.cpp app/completion.cpp)
target_include_directories(demcrete PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demcrete PRIVATE demcrete_lib CLI11::CLI11)

# the Python module (python/, docs/PYTHON.md): off by default in Debug and sanitizer builds,
# whose module a plain interpreter cannot load (the ASan runtime must come first)
if(CMAKE_BUILD_TYPE STREQUAL "Debug" OR CMAKE_CXX_FLAGS MATCHES "sanitize")
  set(demcrete_python_default OFF)
else()
  set(demcrete_python_default ON)
endif()
option(DEMCRETE_PYTHON_MODULE "Build the Python module (python/)" ${demcrete_python_default})

# the build tree laid out as an installed prefix, so that the binary, the tests and the Python
# module find the scripts and the examples as they do when installed (launch/installed_files.hpp)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/share/demcrete ${CMAKE_CURRENT_BINARY_DIR}/bin)
foreach(folder scripts examples)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${folder}
       ${CMAKE_CURRENT_BINARY_DIR}/share/demcrete/${folder} SYMBOLIC)
endforeach()
file(CREATE_LINK ../demcrete ${CMAKE_CURRENT_BINARY_DIR}/bin/demcrete SYMBOLIC)

if(DEMCRETE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DEMCRETE_BENCH)
  add_subdirectory(bench)
endif()

if(DEMCRETE_PYTHON_MODULE)
  add_subdirectory(python)
endif()

# cmake --install and cpack -G DEB (docs/INSTALL.md)
include(cmake/packaging.cmake)
