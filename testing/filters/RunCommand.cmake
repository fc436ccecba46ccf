# Runs COMMAND and checks its exit code and the regular expressions its stdout and stderr
# must match. Usage: cmake -DCOMMAND=prog;args -DEXPECT_EXIT=0 [-DEXPECT_STDOUT=re]
#                          [-DEXPECT_STDERR=re] [-DEXPECT_FILE=path] [-DEXPECT_NO_FILE=path]
#                          -P RunCommand.cmake
if(EXPECT_FILE)
  file(REMOVE "${EXPECT_FILE}")
endif()
if(EXPECT_NO_FILE)
  file(REMOVE "${EXPECT_NO_FILE}")
endif()
execute_process(COMMAND ${COMMAND}
  RESULT_VARIABLE exit_code
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err
  OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_STRIP_TRAILING_WHITESPACE
  TIMEOUT 600)
message("exit: ${exit_code}\nstdout:\n${out}\nstderr:\n${err}")
if(NOT exit_code STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "expected exit code ${EXPECT_EXIT}, got '${exit_code}'")
endif()
if(EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match: ${EXPECT_STDOUT}")
endif()
if(EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match: ${EXPECT_STDERR}")
endif()
if(EXPECT_FILE AND NOT EXISTS "${EXPECT_FILE}")
  message(FATAL_ERROR "the command did not write ${EXPECT_FILE}")
endif()
if(EXPECT_NO_FILE AND EXISTS "${EXPECT_NO_FILE}")
  message(FATAL_ERROR "the command wrote ${EXPECT_NO_FILE}")
endif()
