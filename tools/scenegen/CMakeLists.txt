# volshadow-scenegen: writes the shipped scenes (scenes/*.gltf). See scenes/README.md.
if(NOT TARGET TinyGLTF::TinyGLTF)
  find_package(TinyGLTF REQUIRED)
endif()

add_executable(volshadow-scenegen
  main.cpp mesh_builder.cpp gltf_writer.cpp textures.cpp scenes.cpp house.cpp)
target_link_libraries(volshadow-scenegen PRIVATE TinyGLTF::TinyGLTF glm::glm volshadow_warnings)
if(VOLSHADOW_TIDY_COMMAND)
  set_target_properties(volshadow-scenegen PROPERTIES CXX_CLANG_TIDY "${VOLSHADOW_TIDY_COMMAND}")
endif()

# The procedural house (house.hpp): a real-model workload, generated into the build tree (it is
# not shipped). The GPU tests and tools/bench/geometry_passes.py read it.
set(VOLSHADOW_HOUSE_SCENE "${PROJECT_BINARY_DIR}/generated/house.gltf")
add_custom_command(OUTPUT "${VOLSHADOW_HOUSE_SCENE}"
  COMMAND volshadow-scenegen --house "${PROJECT_BINARY_DIR}/generated"
  DEPENDS volshadow-scenegen
  COMMENT "volshadow-scenegen --house: generated/house.gltf"
  VERBATIM)
add_custom_target(volshadow_house_scene ALL DEPENDS "${VOLSHADOW_HOUSE_SCENE}")
set(VOLSHADOW_HOUSE_SCENE "${VOLSHADOW_HOUSE_SCENE}" PARENT_SCOPE)

# The scene tests. The top-level CMakeLists calls enable_testing() after add_subdirectory(tools),
# and CTest drops tests added in a directory that was processed before that call, silently.
# Deferring the add_test calls to the end of the top-level directory registers them there,
# which works whichever order the top level uses.
function(volshadow_add_scene_tests)
  set(scenegen_source "${PROJECT_SOURCE_DIR}/tools/scenegen")
  set(scenegen_binary "${PROJECT_BINARY_DIR}/tools/scenegen")

  # The committed scenes must be exactly what this generator writes.
  add_test(NAME scenes.generator_output_is_current
    COMMAND "${CMAKE_COMMAND}"
            "-DGENERATOR=$<TARGET_FILE:volshadow-scenegen>"
            "-DEXPECTED_DIR=${PROJECT_SOURCE_DIR}/scenes"
            "-DOUT_DIR=${scenegen_binary}/generated-scenes"
            -P "${scenegen_source}/check_output.cmake")
  set_tests_properties(scenes.generator_output_is_current PROPERTIES LABELS unit)

  # Every shipped scene must pass the Khronos glTF validator (tools/gltf-validator, installed
  # by tools/setup.sh). A missing node or validator fails the test: it must not pass unseen.
  file(GLOB shipped_scenes CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scenes/*.gltf")
  find_program(VOLSHADOW_NODE_EXECUTABLE node)
  if(VOLSHADOW_NODE_EXECUTABLE)
    add_test(NAME scenes.gltf_validator
      COMMAND "${VOLSHADOW_NODE_EXECUTABLE}"
              "${PROJECT_SOURCE_DIR}/tools/gltf-validator/validate.mjs" ${shipped_scenes})
  else()
    add_test(NAME scenes.gltf_validator
      COMMAND sh -c "echo 'scenes.gltf_validator: node was not found when CMake ran; run tools/setup.sh, then cmake again' >&2; exit 1")
  endif()
  set_tests_properties(scenes.gltf_validator PROPERTIES LABELS unit)
endfunction()
cmake_language(DEFER DIRECTORY "${PROJECT_SOURCE_DIR}" CALL volshadow_add_scene_tests)
