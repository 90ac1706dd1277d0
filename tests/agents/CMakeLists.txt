add_subdirectory(localization)
add_subdirectory(cbr)
add_subdirectory(perception)
add_subdirectory(probe)
