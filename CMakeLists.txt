cmake_minimum_required(VERSION 3.25)
project(volshadow VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(BUILD_SHARED_LIBS "Build the installable volshadow library as a shared library" OFF)
if(BUILD_SHARED_LIBS)
  # Static parts (the shader objects, the engine's internal library) end up in a .so.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
option(VOLSHADOW_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(VOLSHADOW_CLANG_TIDY "Run clang-tidy on every C++ file while building" OFF)
set(VOLSHADOW_SANITIZE "" CACHE STRING
  "Sanitizers for every target, as -fsanitize= takes them (e.g. address,undefined); empty: none")

find_package(Vulkan 1.3 REQUIRED COMPONENTS glslangValidator)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SPIRV-Tools REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(glm REQUIRED)
find_package(GTest REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(TinyGLTF REQUIRED)

# OpenImageIO's exported target names OpenCV's include folder, which Debian does not
# install unless libopencv-dev is present; configure fails on a missing folder.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
if(_oiio_includes)
  list(FILTER _oiio_includes EXCLUDE REGEX "opencv")
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${_oiio_includes}")
endif()

# Warning flags live in one interface target so every project target gets the same set.
add_library(volshadow_warnings INTERFACE)
# Vulkan structs are written `VkFoo info{VK_STRUCTURE_TYPE_FOO};` with the rest zeroed on
# purpose, which -Wmissing-field-initializers would flag on every line.
target_compile_options(volshadow_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)
if(VOLSHADOW_WERROR)
  target_compile_options(volshadow_warnings INTERFACE -Werror)
endif()
include(cmake/Sanitizers.cmake)
if(VOLSHADOW_CLANG_TIDY)
  find_program(CLANG_TIDY_EXE NAMES clang-tidy REQUIRED)
  set(VOLSHADOW_TIDY_COMMAND ${CLANG_TIDY_EXE} --quiet)
endif()

include(cmake/Shaders.cmake)

# Before any add_subdirectory: tests registered under tools/ must be seen by ctest.
enable_testing()

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(tools)
add_subdirectory(tests)
