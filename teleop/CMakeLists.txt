# Training: input sources (joystick, keyboard), the training log and the case-base builder.
add_subdirectory(log)
add_subdirectory(input)
add_subdirectory(casebase)
add_subdirectory(demonstrator)
add_subdirectory(viewer)
add_executable(tacit-teleop main.cpp)
target_link_libraries(tacit-teleop PRIVATE tacit_demonstrator tacit_training_log tacit_teleop_input tacit_dds
                                           CLI11::CLI11 spdlog::spdlog)
