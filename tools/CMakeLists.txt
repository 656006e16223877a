add_subdirectory(volshadow)
add_subdirectory(scenegen)
