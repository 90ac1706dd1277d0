add_subdirectory(log)
add_subdirectory(input)
add_subdirectory(casebase)
add_subdirectory(viewer)
