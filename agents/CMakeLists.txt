# One process per robot: perception -> particle filter -> world model -> controller.
# The libraries know nothing of DDS; tacit-agent is the shell.
add_subdirectory(localization)
add_subdirectory(world_model)
add_subdirectory(perception)
add_subdirectory(cbr)
add_subdirectory(core)
add_executable(tacit-agent main.cpp)
target_link_libraries(tacit-agent PRIVATE tacit_agent_core tacit_perception tacit_dds CLI11::CLI11 spdlog::spdlog)
