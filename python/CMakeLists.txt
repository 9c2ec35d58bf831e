# The Python module (docs/PYTHON.md): `import demcrete` from the build tree,
#     PYTHONPATH=build/release/python /usr/bin/python3 script.py
# for Debian's interpreter with python3-numpy (the `python3` first on PATH may be another:
# DEMCRETE_PYTHON_EXECUTABLE names the one to build for).
set(DEMCRETE_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "the Python interpreter the module is built for (it needs numpy)")
set(Python3_EXECUTABLE ${DEMCRETE_PYTHON_EXECUTABLE})
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG REQUIRED)

# the module links the library into a shared object
set_target_properties(demcrete_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(package ${CMAKE_CURRENT_BINARY_DIR}/demcrete)
pybind11_add_module(demcrete_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/config_table.cpp
  src/arrays.cpp
  src/sample_binding.cpp
  src/command_binding.cpp
  src/py_simulation.cpp
  src/simulation_binding.cpp
)
set_target_properties(demcrete_python PROPERTIES OUTPUT_NAME _demcrete
                      LIBRARY_OUTPUT_DIRECTORY ${package})
target_link_libraries(demcrete_python PRIVATE demcrete_lib)
# the library's symbols stay inside the module
target_link_options(demcrete_python PRIVATE -Wl,--exclude-libs,ALL)
# child runs of campaigns and calibrations start the binary beside the module, found at run
# time (launch/installed_files.hpp: build/release/bin/demcrete here, PREFIX/bin/demcrete
# installed)
add_dependencies(demcrete_python demcrete)
configure_file(demcrete/__init__.py ${package}/__init__.py COPYONLY)

# installed where Debian's /usr/bin/python3 looks (its dist-packages), four folders below
# the prefix as installed_files.hpp expects
set(DEMCRETE_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "where the demcrete package is installed, relative to the prefix")
install(TARGETS demcrete_python LIBRARY DESTINATION ${DEMCRETE_PYTHON_INSTALL_DIR}/demcrete)
install(FILES demcrete/__init__.py DESTINATION ${DEMCRETE_PYTHON_INSTALL_DIR}/demcrete)

if(DEMCRETE_TESTS)
  # pytest, one ctest test per file; OMP_NUM_THREADS=1 as every test here
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(file ${python_tests})
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${DEMCRETE_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
    set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 900 ENVIRONMENT
      "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};OMP_NUM_THREADS=1;MPLBACKEND=Agg;DEMCRETE_SOURCE=${CMAKE_SOURCE_DIR};DEMCRETE_BINARY=$<TARGET_FILE:demcrete>")
  endforeach()
endif()
