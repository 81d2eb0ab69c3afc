cmake_minimum_required(VERSION 3.16)
project(Hooke VERSION 0.1.0 DESCRIPTION "Implicit mass-spring networks on Trilinos" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# Kokkos's exported configuration forces extensions off and warns when they are left on.
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HOOKE_ENABLE_TESTS "Build the test suite" ON)
option(HOOKE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(HOOKE_ENABLE_BENCH "Build the benchmark kernels (bench/)" ON)

include(cmake/HookeTrilinos.cmake)

# Warnings for our own code only: Trilinos headers come in as SYSTEM includes.
add_library(hooke_warnings INTERFACE)
target_compile_options(hooke_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  $<$<BOOL:${HOOKE_WARNINGS_AS_ERRORS}>:-Werror>)

set(HOOKE_PARAMS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/xml-params")

add_subdirectory(src)
if(HOOKE_ENABLE_BENCH)
  add_subdirectory(bench)
endif()

if(HOOKE_ENABLE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
