# A diagnostic (not a test): defend object in-process, with the defender's belief errors.
add_executable(defend_probe defend_probe.cpp)
target_link_libraries(defend_probe PRIVATE tacit_agent_core tacit_sim tacit_eval_report
                                           tacit_demonstrator CLI11::CLI11)
