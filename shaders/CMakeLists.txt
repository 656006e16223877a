# Every GLSL file under shaders/ (but not shared headers, *.glsl.h) is an engine shader.
file(GLOB_RECURSE shader_sources CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*.vert.glsl"
  "${CMAKE_CURRENT_SOURCE_DIR}/*.frag.glsl"
  "${CMAKE_CURRENT_SOURCE_DIR}/*.comp.glsl")
volshadow_add_shader_library(volshadow_shaders OBJECT
  ROOT "${CMAKE_CURRENT_SOURCE_DIR}" REGISTRY engineShaders SOURCES ${shader_sources})
