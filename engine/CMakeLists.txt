# The engine as two libraries; each folder is a layer (docs/architecture.md) and files are picked
# up by folder, so adding a file does not mean editing a list.
#
# volshadow (volshadow::volshadow, installed): what a host engine links. Its public headers are
#   engine/include/volshadow; the engine's own include root stays private, so a host never sees
#   headers named image/... or scene/...; the SPIR-V of every engine shader is compiled in.
# volshadow_engine (build tree only): volshadow plus the parts that need the tools'
#   dependencies, for volshadow's own binaries and tests: the glTF loader and the command-line
#   overrides (tinygltf), image files (OpenImageIO), and volshadow's own renderer (render/).
set(app_only_regex "/(scene/gltf_|scene/overrides|image/image_io|render/)")
file(GLOB_RECURSE library_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
set(app_sources ${library_sources})
list(FILTER library_sources EXCLUDE REGEX "${app_only_regex}")
list(FILTER app_sources INCLUDE REGEX "${app_only_regex}")

# CMAKE_INSTALL_INCLUDEDIR must be set before the INSTALL_INTERFACE below reads it: unset, the
# installed target carried no include folder at all and a host found no volshadow/ header.
include(GNUInstallDirs)

configure_file(include/volshadow/version.hpp.in
  "${PROJECT_BINARY_DIR}/include/volshadow/version.hpp" @ONLY)

add_library(volshadow_lib ${library_sources} $<TARGET_OBJECTS:volshadow_shaders>)
add_library(volshadow::volshadow ALIAS volshadow_lib)
set_target_properties(volshadow_lib PROPERTIES
  EXPORT_NAME volshadow OUTPUT_NAME volshadow
  VERSION "${PROJECT_VERSION}" SOVERSION "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")
target_include_directories(volshadow_lib
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
         "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>"
         "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
# Header-only dependencies and the warning set stay in the build tree; fmt and SPIRV-Tools are
# compiled libraries, which a static volshadow carries as link-only dependencies that the
# package config finds (cmake/volshadowConfig.cmake.in).
target_link_libraries(volshadow_lib
  PUBLIC Vulkan::Vulkan
  PRIVATE fmt::fmt SPIRV-Tools-static
          $<BUILD_INTERFACE:glm::glm> $<BUILD_INTERFACE:Eigen3::Eigen>
          $<BUILD_INTERFACE:volshadow_warnings>)
target_compile_definitions(volshadow_lib PRIVATE GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)

add_library(volshadow_engine STATIC ${app_sources})
target_include_directories(volshadow_engine PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(volshadow_engine
  PUBLIC volshadow_lib fmt::fmt glm::glm
  PRIVATE volshadow_warnings OpenImageIO::OpenImageIO TinyGLTF::TinyGLTF Eigen3::Eigen)
target_compile_definitions(volshadow_engine PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)

if(VOLSHADOW_TIDY_COMMAND)
  set_target_properties(volshadow_lib volshadow_engine PROPERTIES
    CXX_CLANG_TIDY "${VOLSHADOW_TIDY_COMMAND}")
endif()

include(../cmake/Install.cmake)
