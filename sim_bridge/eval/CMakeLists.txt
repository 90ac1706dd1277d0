# Evaluation over many seeded episodes (deploy/tacit eval): report numbers, DDS-free, and
# the tacit-eval participant.
add_library(tacit_eval_report STATIC tacit/eval/report.cpp tacit/eval/judges.cpp)
target_include_directories(tacit_eval_report PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_eval_report PUBLIC tacit_sim)
add_executable(tacit-eval main.cpp)
target_link_libraries(tacit-eval PRIVATE tacit_eval_report tacit_sim tacit_dds CLI11::CLI11
                                         spdlog::spdlog)
