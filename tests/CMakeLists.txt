# Tests mirror the source folders. Unit tests check behaviour only; speed is measured by
# the benchmarks (bench_*), which `deploy/tacit bench` runs and never ctest.
include(GoogleTest)
if(TACIT_FUZZ)  # a fuzzing build has the fuzz targets and their smoke tests only
  add_subdirectory(fuzz)
  return()
endif()

# tacit_add_test(<name> SOURCES ... LIBS ... [LABELS ...] [TIMEOUT s])
function(tacit_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE TACIT_TEST_BUILD_DIR="${CMAKE_BINARY_DIR}"
                                             TACIT_TEST_DEPLOY_DIR="${TACIT_DEPLOY_DIR}")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30
    PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS ${T_LABELS})
endfunction()

# tacit_add_benchmark(<name> SOURCES ... LIBS ...)
function(tacit_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench/bin")
endfunction()

add_subdirectory(common)
add_subdirectory(agents)
add_subdirectory(sim_bridge)
add_subdirectory(teleop)
add_subdirectory(arbiter)
add_subdirectory(idl)
add_subdirectory(integration)
