# Fuzz targets (docs/RELIABILITY.md): each file NAME_fuzz.cpp defines LLVMFuzzerTestOneInput.
# In every build, NAME_replay runs it once on each of seeds/NAME/ and regressions/NAME/ (the
# inputs that once crashed it): ctest fuzz.NAME. With DEMCRETE_FUZZ (the `fuzz` preset: clang,
# libFuzzer, ASan and UBSan on the whole library), NAME_fuzz is the libFuzzer binary, and the
# target `fuzzers` builds them all; tests/fuzz/fuzz.sh runs each for a while.
set(fuzz_targets config units sample_file target_curves checkpoint stl)
option(DEMCRETE_FUZZ "Build the libFuzzer binaries (clang; the fuzz preset)" OFF)
if(DEMCRETE_FUZZ)
  add_custom_target(fuzzers)
  # the library's sources the targets reach, instrumented (a shorter build than the whole)
  set(fuzz_sources
    setup/config_reader setup/units setup/material_config setup/run_config setup/pack_config
    setup/protocol_config setup/protocol_presets setup/impact_config setup/stage_table setup/sample_file
    setup/packing setup/overlap_relaxation setup/stl_file setup/mesh_solid
    record/atomic_file record/binary_sections record/durable_file record/vtk_polydata
    calibrate/target_curves
    core/simd_path core/ranks
    sim/simulation sim/simulation_state sim/motion_check sim/link_loop sim/lanes_avx2
    sim/lanes_avx512 sim/integrator sim/time_step sim/energy sim/domain sim/migration
    detect/cell_grid detect/contact_detection detect/incidence detect/body_detection
    detect/link_detection detect/spatial_order detect/mesh_topology laws/material_laws
    protocol/protocol protocol/analysis protocol/macro_state protocol/interior_strain protocol/snapshots
    protocol/runner protocol/runner_state protocol/stage_run protocol/impact
    protocol/run_checkpoint
    protocol/splitting setup/body_config setup/confinement_config setup/membrane_mesh
    sim/membrane_loop detect/membrane_detection boundary/membrane_pressure detect/body_mesh
    detect/mesh_contact detect/mesh_grid record/body_polydata record/mesh_polydata
    record/compacity_profile launch/installed_files)
  list(TRANSFORM fuzz_sources PREPEND ${CMAKE_SOURCE_DIR}/src/)
  list(TRANSFORM fuzz_sources APPEND .cpp)
  add_library(demcrete_fuzz_lib STATIC ${fuzz_sources})
  target_include_directories(demcrete_fuzz_lib PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(demcrete_fuzz_lib PUBLIC tomlplusplus::tomlplusplus fmt::fmt
                        nlohmann_json::nlohmann_json)
  if(DEMCRETE_OPENMP)
    target_link_libraries(demcrete_fuzz_lib PUBLIC OpenMP::OpenMP_CXX)
  endif()
endif()
foreach(name ${fuzz_targets})
  add_executable(${name}_replay replay_main.cpp ${name}_fuzz.cpp)
  target_link_libraries(${name}_replay PRIVATE demcrete_lib)
  target_compile_definitions(${name}_replay PRIVATE DEMCRETE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_test(NAME fuzz.${name} COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}
           ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)
  if(DEMCRETE_FUZZ)
    add_executable(${name}_fuzz ${name}_fuzz.cpp)
    target_link_libraries(${name}_fuzz PRIVATE demcrete_fuzz_lib)
    target_compile_definitions(${name}_fuzz PRIVATE DEMCRETE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzzers ${name}_fuzz)
  endif()
endforeach()
