#!/bin/sh
# SPDX-License-Identifier: MIT
# Builds and runs the benchmark, writes bench/results/bench.json (Google Benchmark) and
# bench/results/bench.md (ns per element, minimum and median over repetitions interleaved at
# random, ratios to the baselines of the same run).
#   bench/run.sh [build-dir] [repetitions]        (defaults: build-bench, 9)
# Environment: QC_BENCH_PEERS_DIR (folder with sophus/ and manif/, optional), QC_BENCH_CPU
# (core to pin with taskset, default 1), QC_BENCH_ARGS (extra benchmark flags, e.g.
# --benchmark_filter='^compose/').
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
build=${1:-$root/build-bench}
reps=${2:-9}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DQC_BUILD_BENCH=ON \
      -DQC_BUILD_TESTS=OFF -DQC_BUILD_EXAMPLES=OFF \
      -DQC_BENCH_PEERS_DIR="${QC_BENCH_PEERS_DIR:-}" >/dev/null
cmake --build "$build" -j2 --target qc_bench >/dev/null
mkdir -p "$here/results"
taskset -c "${QC_BENCH_CPU:-1}" "$build/bench/qc_bench" \
    --benchmark_repetitions="$reps" --benchmark_enable_random_interleaving=true \
    --benchmark_min_time=0.05 \
    --benchmark_out="$here/results/bench.json" --benchmark_out_format=json \
    ${QC_BENCH_ARGS:-} >/dev/null
/usr/bin/python3 "$here/make_table.py" "$here/results/bench.json" > "$here/results/bench.md"
cat "$here/results/bench.md"
