# rotorwashd: real-time rotorwash physics server.
# Modules (one target each, dependencies one way): rw_server -> rw_physics -> rw_core.
cmake_minimum_required(VERSION 3.22)
project(rotorwashd VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RW_BUILD_TESTS "Build the unit and integration tests" ON)
option(RW_BUILD_BENCH "Build the Google Benchmark executable rotorwash-bench" ON)
option(RW_BUILD_SERVER "Build the DDS daemon, the IDL library and the tools" ON)
option(RW_WERROR "Treat warnings as errors" OFF)
# The kernels are written to auto-vectorize; "native" targets the build
# machine (CI builds and runs on the same machine). Set to "" for a portable
# x86-64 baseline build (e.g. a Docker image for other hosts).
set(RW_ARCH "native" CACHE STRING "Value for -march (empty: compiler default)")

set(RW_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference
    -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(RW_WERROR)
  list(APPEND RW_WARNING_FLAGS -Werror)
endif()

# Applies the project's warning and code-generation flags to a target of ours
# (never to generated IDL code, which is not warning-clean).
function(rw_target_flags target)
  target_compile_options(${target} PRIVATE ${RW_WARNING_FLAGS})
  if(RW_ARCH)
    target_compile_options(${target} PRIVATE -march=${RW_ARCH})
  endif()
  # Keep asserts on in RelWithDebInfo (STYLE.md): only Release drops them.
  if(CMAKE_BUILD_TYPE STREQUAL "RelWithDebInfo")
    target_compile_options(${target} PRIVATE -UNDEBUG)
  endif()
endfunction()

# RW_FUZZ (libFuzzer targets) and RW_SANITIZE (ASan/UBSan, TSan) for every
# target added below.
include(cmake/RwFuzz.cmake)
include(cmake/RwSanitize.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(yaml-cpp REQUIRED)

add_subdirectory(core)
add_subdirectory(physics)
if(RW_BUILD_SERVER)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
  add_subdirectory(idl)
  add_subdirectory(server)
endif()

# cmake --install: binaries, config, catalog, DDS profiles, systemd unit.
include(cmake/RwInstall.cmake)

if(RW_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
