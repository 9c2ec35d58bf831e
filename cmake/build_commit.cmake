# Writes OUT, a C++ file defining demcrete::buildCommit(): the git commit of SOURCE_DIR
# ("-dirty" after it when tracked files differ from it; "unknown" outside a git checkout).
# Run at every build; OUT is rewritten only when the commit changed, so that nothing is
# compiled again otherwise.
set(commit unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  # the source folder's own checkout only (not one it lies inside), 12 digits always
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} rev-parse --show-toplevel HEAD
                  OUTPUT_VARIABLE lines RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
  string(REPLACE "\n" ";" lines "${lines}")
  list(LENGTH lines count)
  set(head "")
  if(rc EQUAL 0 AND count EQUAL 2)
    list(GET lines 0 top)
    list(GET lines 1 full)
    file(REAL_PATH "${top}" top)
    file(REAL_PATH "${SOURCE_DIR}" source)
    if(top STREQUAL source)
      string(SUBSTRING "${full}" 0 12 head)
    endif()
  endif()
  if(NOT head STREQUAL "")
    set(commit ${head})
    # --no-optional-locks: a build never writes the checkout's index
    execute_process(COMMAND ${GIT_EXECUTABLE} --no-optional-locks -C ${SOURCE_DIR} status
                            --porcelain --untracked-files=no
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
