# Runs a test binary that must fail and passes only when it did, in both ways at once: the
# output matches PATTERN (the named failure, not a crash or a missing device) and the exit code
# is not zero (ctest's PASS_REGULAR_EXPRESSION alone ignores the exit code).
#   cmake -DCOMMAND=binary;args... -DPATTERN=regex -P expect_failure.cmake
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
if(rc STREQUAL "0")
  message(FATAL_ERROR "expect_failure: ${COMMAND} exited 0; it must fail")
endif()
if(NOT out MATCHES "${PATTERN}")
  message(FATAL_ERROR "expect_failure: the output of ${COMMAND} (exit ${rc}) lacks /${PATTERN}/")
endif()
message("expect_failure: exit ${rc} and the output names the failure, as expected")
