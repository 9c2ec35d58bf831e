find_package(GTest REQUIRED)
include(GoogleTest)

function(demcrete_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE demcrete_lib GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

demcrete_test(law_tests law
  laws/normal_branches_test.cpp
  laws/shear_and_moment_test.cpp
  laws/objectivity_test.cpp
)
demcrete_test(unit_tests unit
  unit/core/rotation_test.cpp
  unit/setup/config_test.cpp
)

add_test(NAME cli.law COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/law_cli.sh
         $<TARGET_FILE:demcrete> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.law PROPERTIES LABELS regression)
