add_subdirectory(volshadow)
