tacit_add_test(test_particle_filter SOURCES test_particle_filter.cpp LIBS tacit_localization)
target_include_directories(test_particle_filter PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")

# The same filter sources built with Eigen's run-time allocation check: predict, correct and
# estimate must not touch the heap. Separate executable, so every translation unit that sees
# Eigen is built with the same EIGEN_RUNTIME_NO_MALLOC setting (and asserts enabled).
get_target_property(_pf_dir tacit_localization SOURCE_DIR)
get_target_property(_pf_relative tacit_localization SOURCES)
set(_pf_sources "")
foreach(_src IN LISTS _pf_relative)
  if(NOT IS_ABSOLUTE "${_src}")
    set(_src "${_pf_dir}/${_src}")
  endif()
  list(APPEND _pf_sources "${_src}")
endforeach()
tacit_add_test(test_particle_filter_no_malloc
  SOURCES test_particle_filter_no_malloc.cpp ${_pf_sources}
  LIBS tacit_common Eigen3::Eigen)
target_include_directories(test_particle_filter_no_malloc PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}" "${_pf_dir}")
target_compile_definitions(test_particle_filter_no_malloc PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(test_particle_filter_no_malloc PRIVATE -UNDEBUG)

tacit_add_benchmark(bench_particle_filter SOURCES bench_particle_filter.cpp LIBS tacit_localization)
target_include_directories(bench_particle_filter PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
