tacit_add_test(test_cbr
  SOURCES test_inputs.cpp test_builder.cpp test_case_base_file.cpp test_review.cpp
          test_retrieval.cpp ${CMAKE_SOURCE_DIR}/tests/common/allocation_counter.cpp
  LIBS tacit_cbr)
target_include_directories(test_cbr PRIVATE "${CMAKE_SOURCE_DIR}/tests/common")

# nanoflann (Debian libnanoflann-dev) is header-only and ships no CMake package; its header
# is in /usr/include, which the compiler already treats as a system directory.
tacit_add_benchmark(bench_cbr SOURCES bench_cbr.cpp LIBS tacit_cbr)
