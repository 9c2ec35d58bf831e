# Writes OUT, a C++ file defining demcrete::buildCommit(): the git commit of SOURCE_DIR
# ("-dirty" after it when tracked files differ from it; "unknown" outside a git checkout).
# Run at every build; OUT is rewritten only when the commit changed, so that nothing is
# compiled again otherwise.
set(commit unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} rev-parse --short=12 HEAD
                  OUTPUT_VARIABLE head RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
  if(rc EQUAL 0 AND NOT head STREQUAL "")
    set(commit ${head})
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} status --porcelain
                            --untracked-files=no
                    OUTPUT_VARIABLE changes RESULT_VARIABLE rc ERROR_QUIET)
    if(rc EQUAL 0 AND NOT changes STREQUAL "")
      string(APPEND commit "-dirty")
    endif()
  endif()
endif()
file(CONFIGURE OUTPUT ${OUT} CONTENT
"// generated at build time by cmake/build_commit.cmake
#include \"core/build_values.hpp\"
const char* demcrete::buildCommit() { return \"${commit}\"; }
")
