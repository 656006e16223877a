# Test scenes.generator_output_is_current: runs the generator into OUT_DIR and requires its
# files to equal EXPECTED_DIR's (the committed scenes/) byte for byte, so that a scene edited
# by hand, or a generator change whose output was not committed, fails here.
#   cmake -DGENERATOR=... -DEXPECTED_DIR=... -DOUT_DIR=... -P check_output.cmake
set(regen "cmake --build build --target volshadow-scenegen && build/tools/scenegen/volshadow-scenegen scenes")

file(REMOVE_RECURSE "${OUT_DIR}")
execute_process(COMMAND "${GENERATOR}" "${OUT_DIR}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "volshadow-scenegen failed (${rc}):\n${out}${err}")
endif()

file(GLOB generated RELATIVE "${OUT_DIR}" "${OUT_DIR}/*.gltf")
file(GLOB expected RELATIVE "${EXPECTED_DIR}" "${EXPECTED_DIR}/*.gltf")
list(SORT generated)
list(SORT expected)
if(NOT generated STREQUAL expected)
  message(FATAL_ERROR "scenes/ holds [${expected}] but the generator writes [${generated}].\n"
    "Regenerate with: ${regen}")
endif()

set(stale "")
foreach(name IN LISTS generated)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files
    "${OUT_DIR}/${name}" "${EXPECTED_DIR}/${name}" RESULT_VARIABLE differs)
  if(NOT differs EQUAL 0)
    list(APPEND stale "${name}")
  endif()
endforeach()
if(stale)
  message(FATAL_ERROR "scenes/ is out of date with tools/scenegen: ${stale} differ from "
    "the generator's output (in ${OUT_DIR}).\nRegenerate with: ${regen}\n"
    "(and commit the result; never edit a scene by hand).")
endif()
list(LENGTH generated count)
message(STATUS "all ${count} scenes match the generator's output")
