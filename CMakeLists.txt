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
option(HOOKE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HOOKE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies HOOKE_SANITIZE)" OFF)
option(HOOKE_PYTHON "Build the Python module (import hooke; needs pybind11-dev)" ON)

# docs/reliability.md: a separate build each, never the one that is installed.
if(HOOKE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HOOKE_FUZZ needs clang's libFuzzer: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(HOOKE_SANITIZE ON)
endif()
if(HOOKE_SANITIZE)
  # Any report stops the program (no recovery), so that a test or a fuzz run fails on it; the
  # line tables name the source lines of a report at little compile-time cost.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/HookeTrilinos.cmake)

# Warnings for our own code only: Trilinos headers come in as SYSTEM includes.
add_library(hooke_warnings INTERFACE)
target_compile_options(hooke_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  $<$<BOOL:${HOOKE_WARNINGS_AS_ERRORS}>:-Werror>)

set(HOOKE_PARAMS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/xml-params")

if(HOOKE_PYTHON)
  # Debian's interpreter, the one whose packages scripts/install-deps.sh installs.
  if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  # The static library goes into the module, a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
add_subdirectory(src)
if(HOOKE_PYTHON)
  add_subdirectory(python)
endif()
if(HOOKE_ENABLE_BENCH)
  add_subdirectory(bench)
endif()

if(HOOKE_ENABLE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HOOKE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
