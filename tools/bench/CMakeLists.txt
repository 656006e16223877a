# volshadow-bench: min-max against ray marching at equal error (docs/results.md), and its sweep
# subcommand, error against time over every knob (docs/accuracy-vs-time.md). A program to
# run by hand, not a test: it takes minutes on lavapipe and its output is a measurement.
add_executable(volshadow-bench main.cpp bench.cpp report.cpp cli_support.cpp sweep_plan.cpp sweep.cpp
  sweep_report.cpp sweep_command.cpp)
target_compile_definitions(volshadow-bench PRIVATE
  VOLSHADOW_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_link_libraries(volshadow-bench PRIVATE volshadow_engine CLI11::CLI11 volshadow_warnings)
if(VOLSHADOW_TIDY_COMMAND)
  set_target_properties(volshadow-bench PROPERTIES CXX_CLANG_TIDY "${VOLSHADOW_TIDY_COMMAND}")
endif()

# volshadow-host-orbit: the host API's CPU cost per frame (docs/results.md, "Host API").
add_executable(volshadow-host-orbit host_orbit.cpp)
target_compile_definitions(volshadow-host-orbit PRIVATE
  VOLSHADOW_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_link_libraries(volshadow-host-orbit PRIVATE
  volshadow_host_stand_in CLI11::CLI11 volshadow_warnings)

# volshadow-walk-stats: the min-max walk's reads, runs and SIMD cost per pixel, from the CPU
# twin on a CPU-traced shadow map (docs/results.md, "Where the walk's time goes").
add_executable(volshadow-walk-stats walk_stats.cpp)
target_compile_definitions(volshadow-walk-stats PRIVATE
  VOLSHADOW_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_link_libraries(volshadow-walk-stats PRIVATE volshadow_engine CLI11::CLI11 volshadow_warnings)
