# Every value-parameterised test prints its parameter readably in the test list that ctest's
# names come from: a name generator and a PrintTo (or operator<<) for the parameter's type,
# not gtest's "N-byte object <...>" dump of its bytes.
#   cmake -DBINARIES=a;b;... -P readable_test_names.cmake
set(unreadable 0)
foreach(binary IN LISTS BINARIES)
  execute_process(COMMAND "${binary}" --gtest_list_tests
                  RESULT_VARIABLE rc OUTPUT_VARIABLE listing ERROR_VARIABLE errors)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "${binary} --gtest_list_tests failed (${rc}): ${errors}")
  endif()
  string(REGEX MATCHALL "[^\n]*-byte object <[^\n]*" dumps "${listing}")
  foreach(line IN LISTS dumps)
    message("${binary}: ${line}")
    math(EXPR unreadable "${unreadable} + 1")
  endforeach()
endforeach()
if(unreadable GREATER 0)
  message(FATAL_ERROR "${unreadable} parameterised tests print their parameter as bytes")
endif()
