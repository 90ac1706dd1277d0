add_library(tacit_sim STATIC tacit/sim/scenario.cpp tacit/sim/world.cpp)
target_include_directories(tacit_sim PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_sim PUBLIC tacit_common box2d::box2d)
