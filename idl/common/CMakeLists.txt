# DDS-free basics shared by every library: geometry, the field model, units, config errors.
add_library(tacit_common STATIC tacit/field.cpp tacit/config.cpp)
target_include_directories(tacit_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_common PUBLIC Eigen3::Eigen yaml-cpp)
target_compile_definitions(tacit_common PUBLIC TACIT_DEPLOY_DIR="${TACIT_DEPLOY_DIR}")
set_target_properties(tacit_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
