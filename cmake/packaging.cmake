# cmake --install and cpack -G DEB (docs/INSTALL.md). The layout is the one that
# launch/installed_files.hpp finds from the binary or the Python module:
#   bin/demcrete                                  the command
#   lib/python3/dist-packages/demcrete/           import demcrete (python/CMakeLists.txt)
#   share/demcrete/scripts, share/demcrete/examples
#   share/doc/demcrete/                           README, docs/, copyright, changelog
#   share/man/man1/demcrete.1.gz, share/bash-completion/completions/demcrete
install(TARGETS demcrete RUNTIME DESTINATION bin)
# symbols bound at start (lintian's hardening-no-bindnow): a link option, the code unchanged
target_link_options(demcrete PRIVATE -Wl,-z,now)
if(TARGET demcrete_python)
  target_link_options(demcrete_python PRIVATE -Wl,-z,now)
endif()
# the plots and reports that demcrete runs, the modules they import, and the ones a user
# runs by hand (plot_law, plot_sample, paper_findings with its campaign_data): every Python
# script, so that a new module an installed script imports is never left out
file(GLOB demcrete_scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*.py)
install(PROGRAMS ${demcrete_scripts} DESTINATION share/demcrete/scripts)
# cpack and cmake --install take the build as it is (a package test running cpack beside
# other tests must not relink what they run)
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
install(DIRECTORY examples/ DESTINATION share/demcrete/examples
        PATTERN __pycache__ EXCLUDE)
install(FILES README.md DESTINATION share/doc/demcrete)
install(DIRECTORY docs/ DESTINATION share/doc/demcrete/docs)
install(FILES cmake/debian/copyright DESTINATION share/doc/demcrete)

set(demcrete_share ${CMAKE_CURRENT_BINARY_DIR}/share-generated)
# Debian's changelog of a native package, compressed as policy asks (gzip -9n: no name or
# time stamp inside, so the same bits every build)
configure_file(cmake/debian/changelog.in ${demcrete_share}/changelog @ONLY)
add_custom_command(OUTPUT ${demcrete_share}/changelog.gz
  COMMAND gzip -9nf -k ${demcrete_share}/changelog
  DEPENDS ${demcrete_share}/changelog)
# the bash completion, written by the binary from its own parser (app/completion.cpp)
add_custom_command(OUTPUT ${demcrete_share}/completion/demcrete
  COMMAND ${CMAKE_COMMAND} -E make_directory ${demcrete_share}/completion
  COMMAND $<TARGET_FILE:demcrete> --bash-completion > ${demcrete_share}/completion/demcrete
  DEPENDS demcrete)
set(demcrete_generated_docs ${demcrete_share}/changelog.gz ${demcrete_share}/completion/demcrete)
# the man page, from the CLI's own help (help2man, with every command's --help:
# cmake/man_page.cmake)
find_program(DEMCRETE_HELP2MAN help2man)
if(DEMCRETE_HELP2MAN)
  add_custom_command(OUTPUT ${demcrete_share}/demcrete.1.gz
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:demcrete> -DHELP2MAN=${DEMCRETE_HELP2MAN}
            -DINCLUDE=${CMAKE_CURRENT_SOURCE_DIR}/cmake/debian/demcrete.h2m
            -DOUT=${demcrete_share}/demcrete.1 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/man_page.cmake
    COMMAND gzip -9nf -k ${demcrete_share}/demcrete.1
    DEPENDS demcrete cmake/man_page.cmake cmake/debian/demcrete.h2m)
  list(APPEND demcrete_generated_docs ${demcrete_share}/demcrete.1.gz)
  install(FILES ${demcrete_share}/demcrete.1.gz DESTINATION share/man/man1)
else()
  message(WARNING "help2man not found: no man page (bash scripts/install-deps.sh installs it)")
endif()
add_custom_target(demcrete_install_files ALL DEPENDS ${demcrete_generated_docs})
install(FILES ${demcrete_share}/changelog.gz DESTINATION share/doc/demcrete)
install(FILES ${demcrete_share}/completion/demcrete DESTINATION share/bash-completion/completions)

# the Debian package: cpack -G DEB in the build folder makes demcrete_VERSION_ARCH.deb
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME demcrete)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "demcrete developers <dev@demcrete.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "discrete element simulation of concrete under extreme confinement")
# (lines of at most 72 characters: lintian's extended-description-line-too-long)
set(CPACK_PACKAGE_DESCRIPTION
    "demcrete simulates concrete as spheres joined by cohesive links, with
frictional contacts, rolling moments and six servo-controlled plates. It
generates samples, runs lab tests (uniaxial compression and tension,
hydrostatic, triaxial) and any loading path written as stages, calibrates
the local parameters against lab targets, and writes curves, plots,
ParaView snapshots and HTML reports. Every run gives the same bits for any
thread count.
.
The package holds the demcrete command, the Python module (import
demcrete), the plotting and report scripts, the examples and the
documents.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES TRUE)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
# the shared libraries (libgomp, libfmt, libnlopt-cxx, libstdc++, ...) found by
# dpkg-shlibdeps; the interpreter the module is built for and what the plots import
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(demcrete_depends python3-numpy python3-matplotlib)
if(DEMCRETE_PYTHON_MODULE)
  # the extension is built for this interpreter's ABI (3.11 on Debian 12)
  execute_process(COMMAND ${DEMCRETE_PYTHON_EXECUTABLE} -c
                          "import sys; print('%d.%d' % sys.version_info[:2])"
                  OUTPUT_VARIABLE demcrete_python_version OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REPLACE "." ";" demcrete_python_parts ${demcrete_python_version})
  list(GET demcrete_python_parts 1 demcrete_python_minor)
  math(EXPR demcrete_python_next "${demcrete_python_minor} + 1")
  list(GET demcrete_python_parts 0 demcrete_python_major)
  list(PREPEND demcrete_depends "python3 (>= ${demcrete_python_version}~)"
       "python3 (<< ${demcrete_python_major}.${demcrete_python_next})")
else()
  list(PREPEND demcrete_depends python3)
endif()
list(JOIN demcrete_depends ", " CPACK_DEBIAN_PACKAGE_DEPENDS)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "bash-completion")
# removal takes the __pycache__ folders Python made beside the package's files
set(demcrete_python_dir ${CPACK_PACKAGING_INSTALL_PREFIX}/lib/python3/dist-packages)
if(DEFINED DEMCRETE_PYTHON_INSTALL_DIR)
  set(demcrete_python_dir ${CPACK_PACKAGING_INSTALL_PREFIX}/${DEMCRETE_PYTHON_INSTALL_DIR})
endif()
set(demcrete_share_dir ${CPACK_PACKAGING_INSTALL_PREFIX}/share/demcrete)
configure_file(cmake/debian/prerm.in ${demcrete_share}/debian/prerm @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                WORLD_READ WORLD_EXECUTE)
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${demcrete_share}/debian/prerm)
include(CPack)
