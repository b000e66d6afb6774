#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CI stage: the libFuzzer harnesses of tests/fuzz (clang, -fsanitize=fuzzer,address,undefined)
# for FUZZ_SECONDS each (default 60), all at once. Fails on any finding (a crash, a sanitizer
# report or a violated invariant: libFuzzer saves the input as <build>/fuzz/<harness>-crash-*).
# Prints executions and coverage per harness. Seeds: tests/fuzz/corpus/<harness>/ (committed,
# read-only here); the inputs a run finds go to <build>/fuzz/corpus-<harness>/.
# Build: build-ci-fuzz/ (BUILD_DIR overrides). Local use: FUZZ_SECONDS=300 scripts/ci-fuzz.sh
# Reproduce a finding: build-ci-fuzz/tests/fuzz/fuzz_<harness> <crash file>
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh ci
dir=${BUILD_DIR:-build-ci-fuzz}
secs=${FUZZ_SECONDS:-60}
CC=${FUZZ_CC:-clang-14} CXX=${FUZZ_CXX:-clang++-14} cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DQC_FUZZ=ON -DQC_BUILD_EXAMPLES=OFF -DQC_BUILD_FORTRAN=OFF -DQC_BUILD_PYTHON_TESTS=OFF >/dev/null
cmake --build "$dir" -j"${JOBS:-$(nproc)}" --target fuzzers >/dev/null
mkdir -p "$dir/fuzz"
rm -f "$dir"/fuzz/*-crash-* "$dir"/fuzz/*-leak-* "$dir"/fuzz/*-timeout-* "$dir"/fuzz/*-oom-*
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
harnesses=(scalar batch trajectory)
pids=()
for h in "${harnesses[@]}"; do
  mkdir -p "$dir/fuzz/corpus-$h"
  "$dir/tests/fuzz/fuzz_$h" -max_total_time="$secs" -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 \
    -max_len=4096 -artifact_prefix="$dir/fuzz/$h-" "$dir/fuzz/corpus-$h" "tests/fuzz/corpus/$h" \
    >"$dir/fuzz/$h.log" 2>&1 &
  pids+=($!)
done
rc=0
for i in "${!harnesses[@]}"; do
  h=${harnesses[$i]}
  r=0; wait "${pids[$i]}" || r=$?
  log=$dir/fuzz/$h.log
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1 || true)
  cov=$(grep -oE "cov: [0-9]+ ft: [0-9]+" "$log" | tail -1 || true)
  corp=$(grep -oE "corp: [0-9]+/[0-9]+[a-zA-Z]*" "$log" | tail -1 || true)
  finds=$(ls "$dir/fuzz/$h-"* 2>/dev/null | wc -l || true)
  printf '  fuzz_%-11s %s  executions %-9s %s  %s  findings %s\n' "$h" "$([ $r -eq 0 ] && [ "$finds" -eq 0 ] && echo ok || echo FAIL)" \
    "${execs:-?}" "${cov:-cov: ?}" "${corp:-}" "$finds"
  if [ $r -ne 0 ] || [ "$finds" -ne 0 ]; then
    rc=1
    grep -E -B2 -A25 "ERROR: |invariant violated|runtime error|==[0-9]+==" "$log" | head -60 || true
  fi
done
echo "ci-fuzz: $([ $rc -eq 0 ] && echo PASS || echo FAIL) (${secs}s per harness)"
exit $rc
