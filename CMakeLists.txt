cmake_minimum_required(VERSION 3.22)
project(tacit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(TACIT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in CI)" OFF)
# Designated initialisers may leave members at their defaults: that is the point of them.
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wno-missing-field-initializers)
if(TACIT_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()
# A fuzzing build (its own build dir, clang++): the libraries with coverage and sanitizers,
# and only the libFuzzer targets of tests/fuzz. deploy/tacit test and deploy/fuzz.sh make it.
option(TACIT_FUZZ "Build the libFuzzer targets (tests/fuzz) instead of the tests; needs clang++" OFF)
if(TACIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TACIT_FUZZ=ON needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(box2d REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

# Where the shipped configuration lives, so binaries find it without flags.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(TACIT_DEPLOY_DIR "${CMAKE_CURRENT_SOURCE_DIR}/deploy")

enable_testing()

add_subdirectory(idl)
add_subdirectory(sim_bridge)
add_subdirectory(agents)
add_subdirectory(arbiter)
add_subdirectory(teleop)
add_subdirectory(tests)
