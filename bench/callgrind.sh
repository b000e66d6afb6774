#!/bin/sh
# SPDX-License-Identifier: MIT
# Instructions per element (callgrind) of the benchmark's contenders at n = 1000: load-proof
# figures beside bench/run.sh's times. Valgrind does not emulate AVX-512, so the avx512 rows
# are skipped; the avx2 and portable paths run.
#   bench/callgrind.sh [build-dir] [regex]   (defaults: build-bench, '/qc_')
# Prints "benchmark  instructions/element". The count is everything under the benchmark's run
# function (entry, checks, kernel, stores), with symbols bound at load time (LD_BIND_NOW).
# Peers compiled -march=native on an AVX-512 machine stop on an instruction valgrind lacks:
# they show as skipped too.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
build=${1:-$root/build-bench}
regex=${2:-/qc_}
bin=$build/bench/qc_bench
[ -x "$bin" ] || { echo "callgrind.sh: build $bin first (bench/run.sh)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" --benchmark_list_tests | grep '/1000/' | grep -E -- "$regex" | while read -r name; do
    filt="^$name\$"  # names hold no regex metacharacters
    LD_BIND_NOW=1 valgrind --tool=callgrind --callgrind-out-file="$tmp/cg" --collect-atstart=no \
        "--toggle-collect=(anonymous namespace)::run(*" "$bin" --benchmark_filter="$filt" \
        --benchmark_min_time=0 --benchmark_format=json >"$tmp/json" 2>/dev/null || true
    it=$(sed -n 's/.*"iterations": \([0-9]*\).*/\1/p' "$tmp/json" | head -1)
    ir=$(callgrind_annotate "$tmp/cg" 2>/dev/null | sed -n 's/^ *\([0-9,]*\) .*PROGRAM TOTALS.*/\1/p' | tr -d ,)
    if grep -q '"error_occurred": true' "$tmp/json" || [ -z "$it" ] || [ -z "$ir" ]; then
        printf '%-40s skipped\n' "$name"
    else
        awk -v n="$name" -v ir="$ir" -v it="$it" 'BEGIN { printf "%-40s %8.1f\n", n, ir / (it * 1000) }'
    fi
done
