# RW_FUZZ: builds the libFuzzer targets of tests/fuzz/ (<name>_fuzz). Needs
# clang (CMAKE_CXX_COMPILER=clang++, CMAKE_C_COMPILER=clang) and Debian's
# libFuzzer (libclang-rt-14-dev). Every target of the project is compiled
# with coverage instrumentation (-fsanitize=fuzzer-no-link) so that libFuzzer
# sees our code's branches (and those of the generated CDR code, which is
# inline); the Debian libraries are not instrumented. RW_SANITIZE defaults
# to address,undefined in such a build. Build only the fuzz targets there
# (tests/fuzz/README.md); the normal build makes the <name>_replay drivers
# instead, which need no clang.
option(RW_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

if(RW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RW_FUZZ=ON needs clang: -DCMAKE_CXX_COMPILER=clang++ "
                        "-DCMAKE_C_COMPILER=clang (got ${CMAKE_CXX_COMPILER_ID})")
  endif()
  if(NOT RW_SANITIZE)
    set(RW_SANITIZE "address,undefined" CACHE STRING
        "Sanitizers: address,undefined | thread | empty" FORCE)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  message(STATUS "rotorwashd: libFuzzer targets on (sanitizers ${RW_SANITIZE})")
endif()
