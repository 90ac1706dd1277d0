# Case-Based Reasoning for the learnt behaviours (sec. III-B..D): Table I inputs, the
# case-base file, building (filtering, clustering, review) and retrieval/reuse. DDS-free.
add_library(tacit_cbr STATIC
  tacit/cbr/behavior.cpp
  tacit/cbr/case_base.cpp
  tacit/cbr/builder.cpp
  tacit/cbr/review.cpp
  tacit/cbr/retrieval.cpp
  tacit/cbr/learnt_behavior.cpp)
target_include_directories(tacit_cbr PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_cbr PUBLIC tacit_common)
