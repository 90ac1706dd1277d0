add_subdirectory(physics)
add_subdirectory(stepper)
add_subdirectory(eval)
