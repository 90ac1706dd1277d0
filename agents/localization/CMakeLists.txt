add_library(tacit_localization STATIC tacit/localization/particle_filter.cpp)
target_include_directories(tacit_localization PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_localization PUBLIC tacit_common Eigen3::Eigen)
