# What the probes share: the agent cores, the sim's lockstep tick (tacit_stepper) and
# defend object's judge.
add_library(tacit_probe_support INTERFACE)
target_include_directories(tacit_probe_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_probe_support INTERFACE tacit_agent_core tacit_stepper
                                                    tacit_eval_report CLI11::CLI11)
# A diagnostic (not a test): defend object in-process, with the defender's belief errors.
add_executable(defend_probe defend_probe.cpp)
target_link_libraries(defend_probe PRIVATE tacit_probe_support tacit_demonstrator)
# A diagnostic (not a test): corrective demonstration (DAgger) for defend object, in-process.
add_executable(dagger_probe dagger_probe.cpp)
target_link_libraries(dagger_probe PRIVATE tacit_probe_support tacit_demonstrator
                                           tacit_casebase_builder)
# A diagnostic (not a test): test 2 in-process, each robot's landmarks and objects from the
# sim's detections or its camera, with each robot's belief errors.
add_executable(test2_probe test2_probe.cpp)
target_link_libraries(test2_probe PRIVATE tacit_probe_support tacit_perception)
