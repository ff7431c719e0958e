# CTest driver: runs one command and checks its exit status, its output and
# the files it left, so one test case can say "exits nonzero, names the line,
# writes nothing".
#   cmake -DCMD="prog|arg|arg" [-DEXPECT=zero|nonzero] [-DREGEX=re]
#         [-DNO_FILES=dir] [-DCLEAN=dir] -P expect_run.cmake
# CMD uses '|' between arguments (';' does not survive add_test). REGEX must
# match stdout + stderr. NO_FILES: the folder must hold no file afterwards
# (no modal file, no temporary). CLEAN: the folder is emptied first.
if(NOT CMD)
  message(FATAL_ERROR "expect_run.cmake: CMD not given")
endif()
string(REPLACE "|" ";" cmd "${CMD}")
if(CLEAN)
  file(REMOVE_RECURSE "${CLEAN}")
  file(MAKE_DIRECTORY "${CLEAN}")
endif()
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("exit status: ${rc}\n--- stdout\n${out}--- stderr\n${err}---")
if(EXPECT STREQUAL "nonzero" AND rc EQUAL 0)
  message(FATAL_ERROR "expected a nonzero exit status, got 0")
elseif(NOT EXPECT STREQUAL "nonzero" AND NOT rc EQUAL 0)
  message(FATAL_ERROR "expected exit status 0, got ${rc}")
endif()
if(REGEX AND NOT "${out}${err}" MATCHES "${REGEX}")
  message(FATAL_ERROR "the output does not match '${REGEX}'")
endif()
if(NO_FILES)
  file(GLOB_RECURSE left LIST_DIRECTORIES false "${NO_FILES}/*")
  if(left)
    message(FATAL_ERROR "files left in ${NO_FILES}: ${left}")
  endif()
endif()
