# The upper layer (sec. III-E): the arbiter (conditions, parallel sets, sequences, overrides)
# over learnt behaviours bound to world-model objects, the analytical avoid collision, a
# learnt behaviour driving alone, and the PLACEHOLDER analytical controller.
add_library(tacit_arbiter STATIC
  tacit/arbiter/arbiter.cpp
  tacit/arbiter/avoid_collision.cpp
  tacit/arbiter/bindings.cpp
  tacit/arbiter/bound_behavior.cpp
  tacit/arbiter/conditions.cpp
  tacit/arbiter/controller.cpp
  tacit/arbiter/learnt_behavior_controller.cpp
  tacit/arbiter/placeholder_controller.cpp)
target_include_directories(tacit_arbiter PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_arbiter PUBLIC tacit_cbr tacit_world_model tacit_common)
