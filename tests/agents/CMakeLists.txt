add_subdirectory(localization)
add_subdirectory(cbr)
