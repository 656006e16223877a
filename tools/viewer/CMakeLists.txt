# The interactive viewer (`volshadow view`) and its headless twin (`volshadow render
# --script`): a host of the volshadow library on GLFW and Dear ImGui (Debian's libimgui-dev:
# a static library with its GLFW and Vulkan backends). tools/viewer/README.md.
find_package(glfw3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

file(GLOB viewer_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(volshadow_viewer STATIC ${viewer_sources})
target_include_directories(volshadow_viewer PUBLIC "${PROJECT_SOURCE_DIR}/tools")
target_link_libraries(volshadow_viewer
  PUBLIC volshadow_engine
  PRIVATE glfw PkgConfig::IMGUI volshadow_warnings)
