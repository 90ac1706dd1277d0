# The robots' stand-in: physics, sensing and referee as a DDS-free library; tacit-sim is
# the process shell that speaks the robots' topics.
add_subdirectory(physics)
add_subdirectory(camera)
add_subdirectory(stepper)
add_subdirectory(eval)
add_executable(tacit-sim main.cpp)
target_link_libraries(tacit-sim PRIVATE tacit_stepper tacit_dds CLI11::CLI11 spdlog::spdlog)
