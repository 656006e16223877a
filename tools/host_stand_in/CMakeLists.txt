# A stand-in for a host engine's raster passes (depth-only rendering in any convention), shared
# by the host-API tests and the host orbit benchmark. Not part of the installed library.
add_library(volshadow_host_stand_in STATIC host_raster.cpp)
target_include_directories(volshadow_host_stand_in PUBLIC "${PROJECT_SOURCE_DIR}/tools")
target_link_libraries(volshadow_host_stand_in PUBLIC volshadow_engine PRIVATE volshadow_warnings)
