add_subdirectory(volshadow)
add_subdirectory(scenegen)
add_subdirectory(bench)
