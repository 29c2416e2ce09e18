#!/usr/bin/env bash
# Bounded libFuzzer pass over every fuzz target of tests/fuzz/: configures a
# clang build with RW_FUZZ=ON (ASan + UBSan), builds the <name>_fuzz
# executables and runs each one for RUNS executions (or MAX_S seconds,
# whichever ends first), starting from the committed corpus. New inputs go
# to <build>/fuzz-work/<name>/ (the committed corpus is only read); a crash,
# leak, sanitizer report or hang (> 10 s on one input) stops that target,
# leaves its input in <build>/fuzz-artifacts/ and makes the script exit 1.
# Prints the executions of every target.
# Usage (from anywhere): bash tests/fuzz/run_fuzz.sh [build-dir] [runs] [max-seconds]
#   defaults: build-fuzz/, 1000000 runs, 1800 s per target.
# Targets: RW_FUZZ_TARGETS="config input_samples" (default: all four).
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-"$top/build-fuzz"}
runs=${2:-1000000}
max_s=${3:-1800}
targets=${RW_FUZZ_TARGETS:-"config object_config station_script input_samples"}
jobs=${RW_FUZZ_JOBS:-2}

cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DRW_FUZZ=ON -DRW_BUILD_BENCH=OFF \
  >"$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
names=()
for t in $targets; do names+=("${t}_fuzz"); done
cmake --build "$build" -j"$jobs" --target "${names[@]}"

mkdir -p "$build/fuzz-artifacts"
failed=0
summary=""
for t in $targets; do
  work="$build/fuzz-work/$t"
  mkdir -p "$work"
  log="$build/fuzz-work/$t.log"
  echo "run_fuzz: $t ($runs runs, at most $max_s s)"
  set +e
  "$build/bin/${t}_fuzz" "$work" "$top/tests/fuzz/corpus/$t" \
    -runs="$runs" -max_total_time="$max_s" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$t-" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  summary+=$(printf '%-16s %12s executions  exit %d\n' "$t" "${execs:-?}" "$rc")$'\n'
  if [ "$rc" -ne 0 ]; then
    failed=1
    echo "run_fuzz: $t FAILED (exit $rc), see $log and $build/fuzz-artifacts/" >&2
    grep -m5 -E "ERROR|SUMMARY|runtime error|terminate|Timeout" "$log" >&2 || true
  fi
done
printf '%s' "$summary"
exit "$failed"
