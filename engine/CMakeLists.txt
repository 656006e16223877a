# One engine library. Each folder is a layer (see docs/architecture.md); files are picked up
# by folder so that adding a file does not mean editing this list.
file(GLOB_RECURSE engine_sources CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")

add_library(volshadow_engine STATIC ${engine_sources})
target_include_directories(volshadow_engine PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(volshadow_engine
  PUBLIC Vulkan::Vulkan fmt::fmt glm::glm
  PRIVATE volshadow_warnings volshadow_shaders OpenImageIO::OpenImageIO SPIRV-Tools-static
          TinyGLTF::TinyGLTF Eigen3::Eigen)
target_compile_definitions(volshadow_engine PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
if(VOLSHADOW_TIDY_COMMAND)
  set_target_properties(volshadow_engine PROPERTIES CXX_CLANG_TIDY "${VOLSHADOW_TIDY_COMMAND}")
endif()
