#!/usr/bin/env bash
# The sanitizer passes of issue 13 (cmake/RwSanitize.cmake, clang):
#   asan  ASan + UBSan build of the whole test suite into <prefix>-asan and
#         the whole ctest (every test labelled "sanitize", timeouts x5);
#   tsan  TSan build of what the daemon's threaded tests need into
#         <prefix>-tsan and those tests: the daemon, the thread pool, the
#         output writers' backlog, the DDS loopback test, and the integration
#         tests that start rotorwashd and stations (daemon_basic, federation,
#         bad_inputs, many_objects).
# Prints the build and test time of each pass; exits non-zero if a build or
# any test fails (a sanitizer report fails its test: UBSan and TSan halt on
# the first report, ASan and LSan always do).
# Usage: bash tests/run_sanitizers.sh [asan|tsan|all]   (default all)
#   RW_SAN_PREFIX build directories' prefix (default <top>/build)
#   RW_SAN_JOBS   build and ctest jobs (default 2)
#   RW_SAN_CTEST  extra ctest arguments, e.g. "-R server_" or "-LE station"
# Where other DDS users share the machine, run it in a private network
# namespace (the engineers' machines: /work/isolate bash tests/run_sanitizers.sh).
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
which=${1:-all}
jobs=${RW_SAN_JOBS:-2}
prefix=${RW_SAN_PREFIX:-"$top/build"}
export RW_DDS_PROFILE="$top/config/dds/loopback.xml"
failed=0
summary=""

# configure <dir> <sanitizers> [cmake arguments...]
configure() {
  local dir=$1 san=$2 launcher=()
  shift 2
  if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi
  mkdir -p "$dir"
  cmake -S "$top" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang "${launcher[@]}" \
    -DRW_SANITIZE="$san" -DRW_BUILD_BENCH=OFF -DRW_BUILD_TESTS=ON "$@" >"$dir/configure.log" 2>&1 ||
    { cat "$dir/configure.log"; return 1; }
}

# Extra cmake arguments of each pass.
asan_cmake=()
# -O1 (the level TSan's documentation suggests): shorter compiles than -O3
# for tests that check synchronization, not speed.
tsan_cmake=("-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG")

# pass <name> <dir> <sanitizers> <ninja targets ("" = all)> <ctest args...>
# (cmake arguments: the array <name>_cmake)
pass() {
  local name=$1 dir=$2 san=$3 targets=$4
  shift 4
  local -n cmake_args="${name}_cmake"
  local t0 t1 t2 rc_build=0 rc_test=0
  t0=$(date +%s)
  configure "$dir" "$san" "${cmake_args[@]}"
  # shellcheck disable=SC2086
  nice -n 10 ninja -C "$dir" -j"$jobs" $targets || rc_build=$?
  t1=$(date +%s)
  if [ "$rc_build" -eq 0 ]; then
    set +e
    # shellcheck disable=SC2086
    ctest --test-dir "$dir" -j"$jobs" --output-on-failure "$@" ${RW_SAN_CTEST:-} \
      2>&1 | tee "$dir/ctest.log"
    rc_test=${PIPESTATUS[0]}
    set -e
  fi
  t2=$(date +%s)
  local result
  result=$(grep -E '^[0-9]+% tests passed' "$dir/ctest.log" 2>/dev/null | tail -1 || true)
  summary+=$(printf '%-5s build %5d s  tests %5d s  %s%s' "$name" $((t1 - t0)) $((t2 - t1)) \
    "${result:-no tests run}" "$([ "$rc_build" -ne 0 ] && echo '  BUILD FAILED')")$'\n'
  if [ "$rc_build" -ne 0 ] || [ "$rc_test" -ne 0 ]; then failed=1; fi
}

if [ "$which" = asan ] || [ "$which" = all ]; then
  pass asan "$prefix-asan" address,undefined ""
fi
if [ "$which" = tsan ] || [ "$which" = all ]; then
  pass tsan "$prefix-tsan" thread \
    "server_daemon_test server_thread_pool_test server_writer_backlog_test server_dds_loopback_test rotorwashd rotorwash-station" \
    -R '^(server_(daemon|thread_pool|writer_backlog|dds_loopback)_test|integration_(daemon_basic|federation|bad_inputs|many_objects))$'
fi
printf '%s' "$summary"
exit "$failed"
