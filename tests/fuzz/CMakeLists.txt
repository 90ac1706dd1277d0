# libFuzzer targets, one per file parser (built only with TACIT_FUZZ=ON and clang++, in a
# build dir of their own). Each target has a smoke test (label fuzz): a few seconds of
# fuzzing from the shipped files, run by deploy/tacit test; deploy/fuzz.sh runs them longer.
add_custom_target(tacit_fuzzers)
set(TACIT_FUZZ_SMOKE_SECONDS 4 CACHE STRING "seconds of fuzzing per target in the smoke tests")

# tacit_add_fuzzer(<name> SOURCES ... LIBS ...)
function(tacit_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz/bin")
  add_dependencies(tacit_fuzzers ${name})
  add_test(NAME fuzz_smoke_${name}
           COMMAND "${TACIT_DEPLOY_DIR}/fuzz.sh" --build-dir "${CMAKE_BINARY_DIR}" --no-build
                   --only ${name} --out "${CMAKE_BINARY_DIR}/fuzz/smoke" ${TACIT_FUZZ_SMOKE_SECONDS})
  set_tests_properties(fuzz_smoke_${name} PROPERTIES LABELS fuzz TIMEOUT 120)
endfunction()

tacit_add_fuzzer(fuzz_scenario SOURCES fuzz_scenario.cpp LIBS tacit_sim)
tacit_add_fuzzer(fuzz_agent_config SOURCES fuzz_agent_config.cpp LIBS tacit_agent_core)
tacit_add_fuzzer(fuzz_condition SOURCES fuzz_condition.cpp LIBS tacit_arbiter)
tacit_add_fuzzer(fuzz_case_base SOURCES fuzz_case_base.cpp LIBS tacit_cbr)
tacit_add_fuzzer(fuzz_training_log SOURCES fuzz_training_log.cpp LIBS tacit_casebase_builder)
tacit_add_fuzzer(fuzz_colour_table SOURCES fuzz_colour_table.cpp LIBS tacit_perception)
