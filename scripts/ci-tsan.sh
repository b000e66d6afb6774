#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CI stage: the concurrency test (tests/concurrency) under ThreadSanitizer: threads hammering
# every function and shared read-only trajectory handles, per-thread error messages. Any
# report fails. Build: build-ci-tsan/ (BUILD_DIR overrides). Local use: scripts/ci-tsan.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh ci
dir=${BUILD_DIR:-build-ci-tsan}
jobs=${JOBS:-$(nproc)}
opt="-O1 -g1 -DNDEBUG" # as in ci-asan.sh: half the compile time, line tables for the reports
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DQC_SANITIZE=thread -DQC_BUILD_EXAMPLES=OFF -DQC_BUILD_DOCS=OFF \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$opt" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$opt" >/dev/null
cmake --build "$dir" -j"$jobs" --target test_concurrency >/dev/null
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:exitcode=66"
log=$dir/ci-tsan.log
rc=0
# TSan needs the classic address-space layout on kernels with high mmap randomisation.
run=()
if setarch "$(uname -m)" -R true 2>/dev/null; then run=(setarch "$(uname -m)" -R); fi
QC_THREADS=${QC_THREADS:-4} "${run[@]}" "$dir/tests/concurrency/test_concurrency" >"$log" 2>&1 || rc=1
reports=$(grep -c "WARNING: ThreadSanitizer" "$log" || true)
cat "$log" | grep -v "^$" | head -60
echo "ci-tsan: $([ $rc -eq 0 ] && [ "$reports" -eq 0 ] && echo PASS || echo FAIL) (ThreadSanitizer reports: $reports)"
[ "$reports" -eq 0 ] || rc=1
exit $rc
