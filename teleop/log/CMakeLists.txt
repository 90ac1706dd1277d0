# The training log (recorder output, case-base builder input). DDS-free.
add_library(tacit_training_log STATIC tacit/training/training_log.cpp)
target_include_directories(tacit_training_log PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_training_log PUBLIC tacit_common)
