find_package(GTest REQUIRED)
include(GoogleTest)

function(demcrete_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE demcrete_lib GTest::gtest_main)
  # one OpenMP thread unless a test asks for more: the 2 cores are shared by ctest -j
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ENVIRONMENT OMP_NUM_THREADS=1
                       DISCOVERY_TIMEOUT 60)
endfunction()

demcrete_test(law_tests law
  laws/normal_branches_test.cpp
  laws/shear_and_moment_test.cpp
  laws/objectivity_test.cpp
  laws/law_energy_test.cpp
  laws/tensile_rate_test.cpp
)
demcrete_test(sim_tests unit
  sim/simulation_test.cpp
  sim/bodies_test.cpp
  sim/mesh_body_test.cpp
  sim/link_loop_test.cpp
  sim/integrator_test.cpp
  sim/granular_test.cpp
  sim/energy_test.cpp
  sim/free_body_test.cpp
  sim/apart_contact_test.cpp
  sim/domain_test.cpp
  sim/migration_test.cpp
  sim/pair_records_test.cpp
  unit/core/exact_sum_test.cpp
)
demcrete_test(sample_tests unit
  unit/detect/cell_grid_test.cpp
  unit/setup/pack_config_test.cpp
  unit/setup/packing_test.cpp
  unit/setup/shape_packing_test.cpp
  unit/setup/refined_zone_test.cpp
  unit/setup/compacity_profile_test.cpp
  unit/setup/sample_file_test.cpp
  unit/setup/sample_measures_test.cpp
)
demcrete_test(mesh_tests unit
  unit/detect/mesh_contact_test.cpp
  unit/detect/mesh_grid_test.cpp
  unit/setup/stl_file_test.cpp
  unit/setup/mesh_solid_test.cpp
  unit/record/mesh_polydata_test.cpp
  unit/record/streamed_files_test.cpp
)
demcrete_test(membrane_tests unit
  unit/setup/membrane_mesh_test.cpp
  unit/laws/membrane_law_test.cpp
  unit/boundary/membrane_pressure_test.cpp
  unit/boundary/membrane_relaxation_test.cpp
  unit/sim/membrane_platen_test.cpp
)
demcrete_test(unit_tests unit
  unit/core/rotation_test.cpp
  unit/model/projectile_test.cpp
  unit/boundary/axis_control_test.cpp
  unit/boundary/servo_test.cpp
  unit/setup/config_test.cpp
  unit/setup/run_config_test.cpp
  unit/setup/body_config_test.cpp
  unit/setup/granular_config_test.cpp
  unit/setup/path_config_test.cpp
  unit/setup/launcher_config_test.cpp
  unit/launch/slurm_jobs_test.cpp
  unit/launch/slurm_tasks_test.cpp
  unit/launch/child_runs_test.cpp
  unit/launch/installed_files_test.cpp
  unit/protocol/interior_strain_test.cpp
  unit/protocol/splitting_test.cpp
)
demcrete_test(calibrate_tests unit
  unit/calibrate/target_curves_test.cpp
  unit/calibrate/optimiser_test.cpp
  unit/calibrate/calibration_config_test.cpp
  unit/calibrate/calibration_stages_test.cpp
)

# every config in examples/ reads
demcrete_test(examples_tests unit unit/examples_test.cpp)
target_compile_definitions(examples_tests PRIVATE DEMCRETE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
demcrete_test(checkpoint_tests unit protocol/checkpoint_file_test.cpp
              protocol/checkpoint_values_test.cpp protocol/run_folder_test.cpp)
add_subdirectory(fuzz)

# the lab tests run thousands of steps: too slow under ASan, so optimized builds only
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  demcrete_test(protocol_tests protocol protocol/lab_tests_test.cpp protocol/paths_test.cpp
                protocol/energy_balance_test.cpp protocol/quasistatic_test.cpp protocol/cylinder_test.cpp
                protocol/checkpoint_test.cpp protocol/membrane_run_test.cpp protocol/impact_test.cpp
                protocol/impact_yaw_test.cpp protocol/stl_projectile_test.cpp)
endif()

# the command-line scripts: each gets the binary and the source folder
function(demcrete_cli_test name)
  add_test(NAME cli.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/${name}_cli.sh
           $<TARGET_FILE:demcrete> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES LABELS regression)
endfunction()
# the floors of docs/ARCHITECTURE.md: no include runs up a floor
add_test(NAME architecture.floors COMMAND /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/regression/floors_check.py ${CMAKE_SOURCE_DIR})
set_tests_properties(architecture.floors PROPERTIES LABELS unit)
# the paper's findings read off a synthetic campaign folder with hand-known answers
add_test(NAME scripts.paper_findings COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
         ${CMAKE_CURRENT_SOURCE_DIR}/regression/paper_findings_test.py)
set_tests_properties(scripts.paper_findings PROPERTIES LABELS unit)
# the Recht-Ipson fit and the ballistic limit, by hand, on Hanchak's shots and on a synthetic campaign
add_test(NAME scripts.ballistic COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
         ${CMAKE_CURRENT_SOURCE_DIR}/regression/ballistic_test.py)
set_tests_properties(scripts.ballistic PROPERTIES LABELS unit)
# the codes' DIF curves by hand, and the DIF of a synthetic campaign of uniaxial tests
add_test(NAME scripts.dif_study COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
         ${CMAKE_CURRENT_SOURCE_DIR}/regression/dif_study_test.py)
set_tests_properties(scripts.dif_study PROPERTIES LABELS unit)
foreach(name law pack bench run paths brazilian granular)
  demcrete_cli_test(${name})
endforeach()
# the golden curves (five lab tests), the campaigns and the checkpoints end to end (dozens
# of runs): minutes under ASan, so optimized builds only (the Debug build runs the
# checkpoint file's tests, the launcher's and the fuzz regression inputs instead)
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  foreach(name golden campaign checkpoint impact)
    demcrete_cli_test(${name})
  endforeach()
  # one run on 1-4 ranks under mpirun: thousands of steps on 4 ranks (and OpenMPI's own
  # allocations left at exit would be the Debug build's LeakSanitizer reports); alone, since
  # its ranks oversubscribe the cores already (beside the others it took 300 s, not 40)
  demcrete_cli_test(ranks)
  set_tests_properties(cli.ranks PROPERTIES RUN_SERIAL TRUE)
endif()

# the Debian package (cpack -G DEB) unpacked into a scratch root and run from there: the
# command, its plots, the quick campaign and the Python module (docs/INSTALL.md); the
# release build only (the package is made from it, with its Python module)
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug" AND DEMCRETE_PYTHON_MODULE)
  add_test(NAME cli.package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/package_cli.sh
           $<TARGET_FILE:demcrete> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(cli.package PROPERTIES LABELS regression TIMEOUT 900)
endif()

# the identifiability calibration runs about a hundred lab tests (a few minutes): once, in
# the optimized gcc build (the clang preset turns it off: the same code)
option(DEMCRETE_SLOW_TESTS "Run the identifiability calibration test" ON)
if(DEMCRETE_SLOW_TESTS AND NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  demcrete_cli_test(calibrate)
  set_tests_properties(cli.calibrate PROPERTIES LABELS "regression;slow" TIMEOUT 1500)
  # campaigns and targets through a one-node Slurm cluster the test starts (about two
  # minutes); exit status 77 where the daemons cannot run (not root, not installed)
  demcrete_cli_test(slurm)
  set_tests_properties(cli.slurm PROPERTIES LABELS "regression;slurm" TIMEOUT 600
                       SKIP_RETURN_CODE 77)
endif()
