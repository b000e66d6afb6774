#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CI stage: the whole CTest suite under AddressSanitizer + UndefinedBehaviorSanitizer (gcc),
# any finding fatal (-fno-sanitize-recover=all, halt_on_error). Build: build-ci-asan/
# (BUILD_DIR overrides). Local use: scripts/ci-asan.sh
# Python tests load the instrumented library into an uninstrumented interpreter: the ASan
# runtime must come first in the process, so they run with LD_PRELOAD=libasan.so, and with
# leak detection off (CPython does not free its own objects at exit; leaks of the library are
# covered by the C, Fortran and consumer tests, which run with detect_leaks=1).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh ci
dir=${BUILD_DIR:-build-ci-asan}
jobs=${JOBS:-$(nproc)}
# -O1 -g1 (line tables: enough for the reports' stack traces) compiles the library in about half
# the CPU time of -O2 -g (docs/reliability.md); the manual is the test stage's.
opt="-O1 -g1 -DNDEBUG"
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DQC_SANITIZE=address,undefined -DQC_BUILD_DOCS=OFF \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$opt" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$opt" \
  -DCMAKE_Fortran_FLAGS_RELWITHDEBINFO="$opt" >/dev/null
cmake --build "$dir" -j"$jobs" >/dev/null
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
log=$dir/ci-asan.log
rc=0
ctest --test-dir "$dir" -j"$jobs" -LE python --output-on-failure >"$log" 2>&1 || rc=1
# python_heavy (pip install, a Dask cluster) runs in the test stage only
npy=$(ctest --test-dir "$dir" -N -L python -LE python_heavy | sed -n 's/^Total Tests: //p')
if [ "${npy:-0}" -gt 0 ]; then
  LD_PRELOAD="$(gcc -print-file-name=libasan.so)" ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" \
    ctest --test-dir "$dir" -j"$jobs" -L python -LE python_heavy --output-on-failure >>"$log" 2>&1 || rc=1
fi
findings=$(grep -cE "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:" "$log" || true)
grep -E "tests passed|tests failed|The following tests FAILED|^\s+[0-9]+ - " "$log" || true
[ "$findings" -eq 0 ] || { grep -E -A20 "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:" "$log" | head -80; rc=1; }
echo "ci-asan: $([ $rc -eq 0 ] && echo PASS || echo FAIL) (sanitizer findings: $findings; log $log)"
exit $rc
