#!/bin/sh
# SPDX-License-Identifier: MIT
# Creation time and peak memory per keyframe of every trajectory kind (bench/traj_create.c),
# for several builds of the library side by side: each (kind, n) runs in its own process, the
# builds alternate within every repetition, and the table gives the minimum and median over
# the repetitions and, for every build after the first, its ratio to the first.
#   bench/traj_create.sh LIBDIR [LIBDIR...]
# LIBDIR: a directory holding libquatcalc.so.1 (e.g. build-test). Environment: QC_TRAJ_SIZES
# (default "1e5 1e6 1e7"), QC_TRAJ_REPS (default 3), QC_BENCH_CPU (core for taskset, default 1).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
[ $# -ge 1 ] || { echo "usage: $0 LIBDIR [LIBDIR...]" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cc -O2 -I"$root/include" "$here/traj_create.c" -o "$tmp/traj_create" -L"$1" -lquatcalc -lm
reps=${QC_TRAJ_REPS:-3}
for n in ${QC_TRAJ_SIZES:-1e5 1e6 1e7}; do
    for kind in 0 1 2 3; do
        r=1
        while [ "$r" -le "$reps" ]; do
            b=0
            for lib in "$@"; do
                LD_LIBRARY_PATH=$lib taskset -c "${QC_BENCH_CPU:-1}" "$tmp/traj_create" "$kind" "$n" |
                    sed "s/^/$b /" >> "$tmp/raw"
                b=$((b + 1))
            done
            r=$((r + 1))
        done
    done
done
python3 - "$tmp/raw" "$@" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
libs = sys.argv[2:]
names = ["SLERP", "SQUAD", "CUBIC_C2", "BSPLINE"]
data = {}
for b, k, n, s, m in rows:
    data.setdefault((int(k), int(n)), {}).setdefault(int(b), []).append((float(s), float(m)))
for i, l in enumerate(libs):
    print("build %d: %s" % (i, l))
print("%-9s %9s %5s  %9s %9s  %10s %10s  %s" % ("kind", "n", "build", "s min", "s median", "B/kf min",
                                             "B/kf med", "ratio to build 0 (time med, bytes med)"))
for (k, n) in sorted(data, key=lambda x: (x[1], x[0])):
    base = None
    for b in sorted(data[(k, n)]):
        s = [x[0] for x in data[(k, n)][b]]
        m = [x[1] for x in data[(k, n)][b]]
        med = (statistics.median(s), statistics.median(m))
        ratio = "" if base is None else "%.3f, %.3f" % (med[0] / base[0], med[1] / base[1])
        base = base or med
        print("%-9s %9d %5d  %9.3f %9.3f  %10.1f %10.1f  %s" % (names[k], n, b, min(s), med[0], min(m), med[1],
                                                             ratio))
PY
