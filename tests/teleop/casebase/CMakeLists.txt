tacit_add_test(test_casebase_cli
  SOURCES test_log_samples.cpp test_cli.cpp
  LIBS tacit_casebase_builder)
# The end-to-end tests run the real executable.
add_dependencies(test_casebase_cli tacit-casebase)
target_compile_definitions(test_casebase_cli PRIVATE
  TACIT_CASEBASE_EXE="$<TARGET_FILE:tacit-casebase>")
