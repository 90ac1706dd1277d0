# Arbiter unit tests (sec. III-E): conditions, sequences, parallel blending, overrides,
# avoid collision, configuration errors. tests/common/allocation_counter.cpp replaces the
# global operator new for this executable, so a test can show that decide() allocates nothing.
tacit_add_test(test_arbiter
  SOURCES test_conditions.cpp test_arbiter.cpp test_config_errors.cpp
          ${CMAKE_SOURCE_DIR}/tests/common/allocation_counter.cpp
  LIBS tacit_arbiter)
target_include_directories(test_arbiter PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
                                                "${CMAKE_SOURCE_DIR}/tests/common")
