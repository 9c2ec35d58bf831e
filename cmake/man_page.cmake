# Writes OUT, the man page of PROGRAM, with help2man (HELP2MAN): the page of `PROGRAM --help`
# and `--version`, the sections of INCLUDE, and a COMMANDS section holding each subcommand's
# own --help, so that the page says what the command line says.
execute_process(COMMAND ${PROGRAM} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} --help failed")
endif()
# the subcommands: the lines "  NAME  description" after "Subcommands:"
string(REGEX REPLACE "^.*\nSubcommands:\n" "" listed "${help}")
string(REGEX MATCHALL "(^|\n)  [a-z]+ " names "${listed}")
set(commands "[COMMANDS]\n")
foreach(name ${names})
  string(STRIP "${name}" name)
  execute_process(COMMAND ${PROGRAM} ${name} --help OUTPUT_VARIABLE text RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${PROGRAM} ${name} --help failed")
  endif()
  # roff: backslashes printed as such, no line read as a request
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  string(APPEND commands ".TP\n.B ${name}\n.nf\n${text}.fi\n")
endforeach()
file(READ ${INCLUDE} sections)
get_filename_component(folder ${OUT} DIRECTORY)
file(WRITE ${folder}/demcrete.h2m "${sections}\n${commands}")
execute_process(COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section=1
                        "--name=discrete element simulation of concrete under extreme confinement"
                        --include=${folder}/demcrete.h2m --output=${OUT} ${PROGRAM}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed on ${PROGRAM}")
endif()
