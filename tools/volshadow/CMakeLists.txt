file(GLOB volshadow_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(volshadow ${volshadow_cli_sources})
target_link_libraries(volshadow PRIVATE volshadow_engine CLI11::CLI11 volshadow_warnings)
