# tacit-casebase: training logs -> one case-base per behaviour (sec. III-D), and review.
# The log -> samples mapping is a library so the tests can drive it directly.
add_library(tacit_casebase_builder STATIC tacit/casebase/log_samples.cpp)
target_include_directories(tacit_casebase_builder PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_casebase_builder PUBLIC tacit_cbr tacit_training_log)

add_executable(tacit-casebase main.cpp)
target_link_libraries(tacit-casebase PRIVATE tacit_casebase_builder CLI11::CLI11 spdlog::spdlog)
