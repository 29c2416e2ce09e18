# RW_SANITIZE: builds every target of the project (our code and the generated
# IDL code; not the Debian libraries it links) with the compiler's sanitizers.
#   -DRW_SANITIZE=address,undefined   ASan + UBSan (the whole test suite)
#   -DRW_SANITIZE=thread              TSan (the daemon's threaded tests)
# Empty (the default): no sanitizer. UBSan reports are made fatal
# (-fno-sanitize-recover) so that a ctest run fails on the first one; keep
# frame pointers and line tables (-g1) for readable stacks. ASan and TSan cannot be combined.
# Works with GCC and clang; tests/fuzz/README.md has the commands.
set(RW_SANITIZE "" CACHE STRING "Sanitizers: address,undefined | thread | empty")

if(RW_SANITIZE)
  string(REPLACE "," ";" rw_sanitizers "${RW_SANITIZE}")
  foreach(s ${rw_sanitizers})
    if(NOT s MATCHES "^(address|undefined|thread|leak)$")
      message(FATAL_ERROR "RW_SANITIZE: unknown sanitizer '${s}' (address, undefined, thread, leak)")
    endif()
  endforeach()
  if("thread" IN_LIST rw_sanitizers AND "address" IN_LIST rw_sanitizers)
    message(FATAL_ERROR "RW_SANITIZE: thread and address cannot be combined")
  endif()
  add_compile_options(-fsanitize=${RW_SANITIZE} -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${RW_SANITIZE})
  if("thread" IN_LIST rw_sanitizers)
    # The pthread_mutex_clocklock that clang 14's TSan does not intercept
    # (tests/sanitize/tsan_clocklock.cc says why), in every target made
    # after this point; exported so that libfastrtps's calls bind to it.
    add_library(rw_tsan_clocklock OBJECT ${PROJECT_SOURCE_DIR}/tests/sanitize/tsan_clocklock.cc)
    link_libraries(rw_tsan_clocklock)
    add_link_options(-Wl,--export-dynamic-symbol=pthread_mutex_clocklock)
  endif()
  if("undefined" IN_LIST rw_sanitizers)
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
  message(STATUS "rotorwashd: sanitizers ${RW_SANITIZE}")
endif()

# A sanitized test runs several times slower (ASan + UBSan about 2 to 5x,
# TSan 5 to 15x), so rw_sanitize_tests() multiplies the TIMEOUT of every test
# of the calling directory by RW_SANITIZE_TIMEOUT_FACTOR, labels them
# "sanitize" and hands them the runtime options: UBSan stack traces, and the
# suppression files of tests/sanitize/ (Debian libraries only, each with its
# reason) for LSan and TSan. Called at the end of each tests/ CMakeLists.txt
# that registers tests (CMake 3.25 sets test properties only in the test's
# own directory); no effect without RW_SANITIZE.
set(RW_SANITIZE_TIMEOUT_FACTOR 5 CACHE STRING "TIMEOUT multiplier of sanitized tests")
function(rw_sanitize_tests)
  if(NOT RW_SANITIZE)
    return()
  endif()
  set(supp ${PROJECT_SOURCE_DIR}/tests/sanitize)
  # new_delete_type_mismatch=0: Debian's libfastrtps 2.9.1 (built with
  # statistics) allocates StatisticsReaderImpl / StatisticsWriterImpl and
  # frees them as RTPSReader / RTPSWriter of another size (~RTPSReader,
  # ~RTPSWriter in delete_contained_entities: every test that deletes a
  # reader or writer). ASan cannot suppress this report by library, only
  # switch it off; its other checks stay on.
  set(asan detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1)
  set(env
      "UBSAN_OPTIONS=set:print_stacktrace=1:halt_on_error=1"
      "LSAN_OPTIONS=set:suppressions=${supp}/lsan.supp:print_suppressions=0"
      "ASAN_OPTIONS=set:${asan}:new_delete_type_mismatch=0"
      "TSAN_OPTIONS=set:suppressions=${supp}/tsan.supp:halt_on_error=1:second_deadlock_stack=1")
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(t ${tests})
    get_test_property(${t} TIMEOUT timeout)
    if(NOT timeout)
      set(timeout 1500)  # ctest's default
    endif()
    math(EXPR timeout "${timeout} * ${RW_SANITIZE_TIMEOUT_FACTOR}")
    get_test_property(${t} LABELS labels)
    if(NOT labels)
      set(labels "")
    endif()
    list(APPEND labels sanitize)
    set_tests_properties(${t} PROPERTIES TIMEOUT ${timeout} LABELS "${labels}"
                                         ENVIRONMENT_MODIFICATION "${env}")
  endforeach()
endfunction()
