# `cmake --install build --prefix P` installs the host-facing library: lib/libvolshadow.{a,so},
# its public headers under include/volshadow, and the CMake package lib/cmake/volshadow, so
# that a host writes find_package(volshadow 0.2 CONFIG REQUIRED) and links volshadow::volshadow.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(volshadow_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/volshadow")

install(TARGETS volshadow_lib EXPORT volshadowTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/engine/include/volshadow"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" FILES_MATCHING PATTERN "*.hpp")
install(FILES "${PROJECT_BINARY_DIR}/include/volshadow/version.hpp"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/volshadow")
install(EXPORT volshadowTargets NAMESPACE volshadow:: DESTINATION "${volshadow_cmake_dir}")

# The config needs to know whether the archive carries link-only dependencies.
if(BUILD_SHARED_LIBS)
  set(VOLSHADOW_SHARED ON)
else()
  set(VOLSHADOW_SHARED OFF)
endif()
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/volshadowConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/volshadowConfig.cmake" INSTALL_DESTINATION "${volshadow_cmake_dir}")
# 0.x: a minor version may break the API, so 0.2 accepts 0.2.* only.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/volshadowConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/volshadowConfig.cmake"
  "${PROJECT_BINARY_DIR}/volshadowConfigVersion.cmake" DESTINATION "${volshadow_cmake_dir}")
