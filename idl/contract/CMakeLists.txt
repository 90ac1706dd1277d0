# tacit_dds: the topic table, sample validation and thin Fast DDS helpers for the shells.
add_library(tacit_dds STATIC tacit/contract/dds.cpp tacit/contract/validate.cpp)
target_include_directories(tacit_dds PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_dds PUBLIC tacit_msgs tacit_common spdlog::spdlog Threads::Threads)
