add_library(tacit_world_model STATIC tacit/world_model/world_model.cpp)
target_include_directories(tacit_world_model PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_world_model PUBLIC tacit_common)
