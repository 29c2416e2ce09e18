# rotorwash-bench: the Google Benchmark executable (the frame of a wake and
# its field points, the real-time curve, particles, the direct kernel, cost
# growth, the hazard grid, and whole-site frames through the site pipeline).
# It reports; it is not a ctest test. Run: build/bin/rotorwash-bench
# [--benchmark_format=json].
find_package(benchmark REQUIRED)
add_executable(rotorwash-bench rotorwash_bench.cc)
target_link_libraries(rotorwash-bench PRIVATE rw_core rw_physics benchmark::benchmark Threads::Threads)
target_include_directories(rotorwash-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
rw_target_flags(rotorwash-bench)
set_target_properties(rotorwash-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
