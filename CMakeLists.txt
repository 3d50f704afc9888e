# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(debond VERSION 0.1.0 LANGUAGES CXX)

option(DEBOND_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(DEBOND_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(DEBOND_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(DEBOND_WARNINGS_AS_ERRORS "Treat warnings as errors" OFF)
option(DEBOND_ASSERTS "Check the engine's invariants at run time (DEBOND_ASSERT); on in the sanitizer build" ${DEBOND_SANITIZE})
option(DEBOND_NATIVE "Optimise for the building machine's CPU (-march=native)" ON)
# A configuration of its own (clang, see fuzz/run.sh): only the scenario
# parser and its libFuzzer target, with the sanitizers.
option(DEBOND_FUZZ "Build only the scenario parser's fuzz target (clang, libFuzzer)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
if(NOT DEBOND_FUZZ)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
endif()

# Common compile settings for every target of the project.
add_library(debond_options INTERFACE)
# What is marked BUILD_INTERFACE stays in this build; an installed copy's
# consumers (see install rules below) get the rest.
target_compile_options(debond_options INTERFACE "$<BUILD_INTERFACE:-Wall;-Wextra;-pedantic>"
  # Results must not depend on whether the compiler fuses a*b+c: bitwise
  # reproducibility across thread counts and builds is a promise we test.
  -ffp-contract=off)
target_include_directories(debond_options INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
# The build runs where it is built (make run, make test, CI): let the compiler
# use the machine's vector instructions. With -ffp-contract=off no FMA is
# fused: the arithmetic is operation for operation that of a generic build. errno from
# sqrt is never read; without it the square root is one instruction.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native DEBOND_HAS_MARCH_NATIVE)
if(DEBOND_NATIVE AND DEBOND_HAS_MARCH_NATIVE)
  target_compile_options(debond_options INTERFACE $<BUILD_INTERFACE:-march=native>)
endif()
# omp simd loops vectorise in every target, with or without the OpenMP runtime.
target_compile_options(debond_options INTERFACE $<BUILD_INTERFACE:-fno-math-errno> -fopenmp-simd)
if(DEBOND_WARNINGS_AS_ERRORS)
  target_compile_options(debond_options INTERFACE $<BUILD_INTERFACE:-Werror>)
endif()
if(DEBOND_ASSERTS)
  target_compile_definitions(debond_options INTERFACE DEBOND_ASSERTS)
endif()
if(DEBOND_SANITIZE)
  # Undefined behaviour is an error, not a note: the test that meets it fails.
  target_compile_options(debond_options INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(debond_options INTERFACE -fsanitize=address,undefined)
endif()
target_compile_definitions(debond_options INTERFACE DEBOND_VERSION="${PROJECT_VERSION}")

if(DEBOND_FUZZ)
  # Coverage for libFuzzer in every library the target links; undefined
  # behaviour aborts, so that the fuzzer counts it as a crash.
  target_compile_options(debond_options INTERFACE -g -fno-omit-frame-pointer
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  target_link_options(debond_options INTERFACE -fsanitize=address,undefined)
  include(src/scenario/sources.cmake)
  add_subdirectory(fuzz)
  return()
endif()

# Each layer lists its own sources in a sources.cmake beside them.
include(src/engine.cmake)
include(src/specimen/sources.cmake)
include(src/io/sources.cmake)
include(src/scenario/sources.cmake)
include(src/setup/sources.cmake)
include(src/calibrate/sources.cmake)
include(src/dcb/sources.cmake)
include(src/report/sources.cmake)
include(src/run/sources.cmake)
include(app/sources.cmake)
include(cmake/install.cmake)
# The Python module links the static libraries into a shared object.
set_target_properties(debond_core debond_specimen debond_io debond_scenario debond_setup
  debond_calibrate debond_report debond_run debond_dcb_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(DEBOND_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(DEBOND_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(python)
