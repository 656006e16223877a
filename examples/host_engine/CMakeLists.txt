# An example host engine: its own Vulkan instance and device, its own scene, depth pre-pass,
# shadow map and surface pass, and volshadow's volumetric passes added through both ways in.
# A separate project: it sees volshadow only as the installed package.
cmake_minimum_required(VERSION 3.25)
project(host_engine LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(volshadow 0.2 CONFIG REQUIRED)
find_package(Vulkan 1.3 REQUIRED COMPONENTS glslangValidator)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(OpenImageIO REQUIRED)
# Debian's OpenImageIO target names OpenCV's include folder, absent unless libopencv-dev is
# installed; CMake refuses a missing include folder.
get_target_property(oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
if(oiio_includes)
  list(FILTER oiio_includes EXCLUDE REGEX "opencv")
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${oiio_includes}")
endif()

# The engine's GLSL, compiled at build time into C arrays (glslangValidator --vn).
set(shader_dir "${CMAKE_CURRENT_BINARY_DIR}/shaders")
set(shader_headers "")
foreach(shader depth_only.vert surface.vert surface.frag)
  string(MAKE_C_IDENTIFIER "spv_${shader}" symbol)
  set(header "${shader_dir}/${shader}.h")
  string(REGEX MATCH "[^.]+$" stage "${shader}")
  add_custom_command(
    OUTPUT "${header}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${shader_dir}"
    COMMAND Vulkan::glslangValidator --target-env vulkan1.3 -S ${stage} --vn ${symbol}
            -o "${header}" "${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader}.glsl"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader}.glsl"
    COMMENT "glslang ${shader}"
    VERBATIM)
  list(APPEND shader_headers "${header}")
endforeach()

file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_executable(host_engine ${sources} ${shader_headers})
target_include_directories(host_engine PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src" "${shader_dir}")
target_link_libraries(host_engine PRIVATE
  volshadow::volshadow Vulkan::Vulkan glm::glm TinyGLTF::TinyGLTF OpenImageIO::OpenImageIO)
target_compile_definitions(host_engine PRIVATE GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
target_compile_options(host_engine PRIVATE -Wall -Wextra -Wpedantic -Wshadow
  -Wno-missing-field-initializers)
option(HOST_ENGINE_WERROR "Treat warnings as errors" OFF)
if(HOST_ENGINE_WERROR)
  target_compile_options(host_engine PRIVATE -Werror)
endif()
