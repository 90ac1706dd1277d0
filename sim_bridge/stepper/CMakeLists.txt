# The field stepped one control tick at a time: an episode from a seed, every robot's sensing
# (detections or the rendered camera), the team's commands, physics (DDS-free; tacit-sim's
# core and the in-process probes').
add_library(tacit_stepper STATIC tacit/sim/stepper.cpp)
target_include_directories(tacit_stepper PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_stepper PUBLIC tacit_sim tacit_camera)
