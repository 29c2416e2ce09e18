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
  if("undefined" IN_LIST rw_sanitizers)
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
  message(STATUS "rotorwashd: sanitizers ${RW_SANITIZE}")
endif()
