# The upper layer (sec. III-E). For now it holds only the PLACEHOLDER analytical
# controller that closes the loop until the learnt CBR behaviours and the arbiter land.
add_library(tacit_arbiter STATIC tacit/arbiter/placeholder_controller.cpp)
target_include_directories(tacit_arbiter PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_arbiter PUBLIC tacit_world_model tacit_common)
