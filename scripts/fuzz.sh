#!/usr/bin/env bash
# `make fuzz`: builds the libFuzzer targets of fuzz/ in $FUZZ_BUILD_DIR (clang, ASan + UBSan),
# seeds each corpus from the test suite's files, runs each target for $FUZZ_SECONDS and prints
# the executions run and the crashes found. Exits 1 when any target crashed; the inputs are in
# $FUZZ_BUILD_DIR/crashes/<target>/ (README, "Robustness checks": each becomes a test).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${FUZZ_BUILD_DIR:-build-fuzz}
seconds=${FUZZ_SECONDS:-60}
jobs=${JOBS:-$(nproc 2>/dev/null || echo 2)}

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DSTSOPT_SANITIZE=address,undefined -DSTSOPT_BUILD_FUZZERS=ON -DSTSOPT_BUILD_TESTS=OFF \
  -DSTSOPT_BUILD_BENCHMARKS=OFF -DSTSOPT_BUILD_PYTHON=OFF "${launcher[@]}" >/dev/null
cmake --build "$build_dir" -j "$jobs" \
  --target scenario_fuzzer bay_fuzzer solution_fuzzer solution_directory_fuzzer

# Seeds: every scenario and solution file of the tests, and the crashes kept as regressions.
separator=$'\n--- trajectory.csv ---\n'  # fuzz/reader_entry_points.h, kTrajectorySeparator
seed() {  # target, files...
  local corpus="$build_dir/corpus/$1"; shift
  mkdir -p "$corpus"
  for file in "$@"; do [[ -f $file ]] && cp "$file" "$corpus/seed-$(basename "$(dirname "$file")")-$(basename "$file")"; done
  return 0
}
seed scenario_fuzzer scenarios/*.json tests/data/*.json tests/data/fuzz-regressions/scenario/*
seed bay_fuzzer tests/data/*bay*.json tests/data/fuzz-regressions/bay/*
seed solution_fuzzer tests/data/*/solution.json tests/data/fuzz-regressions/solution/*
seed solution_directory_fuzzer tests/data/fuzz-regressions/solution_directory/*
for dir in tests/data/*/; do
  if [[ -f $dir/solution.json && -f $dir/trajectory.csv ]]; then
    { cat "$dir/solution.json"; printf '%s' "$separator"; cat "$dir/trajectory.csv"; } \
      > "$build_dir/corpus/solution_directory_fuzzer/seed-pair-$(basename "$dir")"
  fi
done

# Leaks are reported too; IPOPT is not instrumented but is not called by the readers.
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
summary=()
for target in scenario_fuzzer bay_fuzzer solution_fuzzer solution_directory_fuzzer; do
  crashes="$build_dir/crashes/$target"
  mkdir -p "$crashes"
  log="$build_dir/$target.log"
  echo "make fuzz: $target for ${seconds} s (log: $log)"
  # -timeout: one input taking 30 s is a hang; -rss_limit_mb: one growing past 4 GiB is a finding.
  set +e
  "$build_dir/fuzz/$target" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 \
    -max_len=131072 -print_final_stats=1 -artifact_prefix="$crashes/" \
    "$build_dir/corpus/$target" >"$log" 2>&1
  code=$?
  set -e
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  found=$(find "$crashes" -type f | wc -l)
  summary+=("$target: ${executions:-?} executions, $found crash(es) (exit $code)")
  if ((code != 0 || found > 0)); then status=1; fi
done
echo "make fuzz: results"
printf '  %s\n' "${summary[@]}"
exit $status
