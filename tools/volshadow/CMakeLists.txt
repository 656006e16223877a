file(GLOB volshadow_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")

# The default scene is compiled in, so the binary needs no files beside it.
set(default_scene "${PROJECT_SOURCE_DIR}/scenes/colonnade.gltf")
set(default_scene_cpp "${CMAKE_CURRENT_BINARY_DIR}/default_scene_data.cpp")
add_custom_command(
  OUTPUT "${default_scene_cpp}"
  COMMAND ${CMAKE_COMMAND} -DINPUT=${default_scene} -DOUTPUT=${default_scene_cpp}
          -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake"
  DEPENDS "${default_scene}" "${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake"
  COMMENT "embedding the default scene"
  VERBATIM)

add_executable(volshadow ${volshadow_cli_sources} "${default_scene_cpp}")
target_include_directories(volshadow PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(volshadow PRIVATE volshadow_engine volshadow_viewer CLI11::CLI11
  volshadow_warnings)
