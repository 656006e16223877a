add_subdirectory(host_stand_in)
add_subdirectory(volshadow)
add_subdirectory(scenegen)
add_subdirectory(bench)
