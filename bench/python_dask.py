#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Throughput of compose and rotate on 1e7 rotations: one process against a
distributed.LocalCluster of two worker processes (docs/dask.md has the table).

    QUATCALC_LIBRARY=build/libquatcalc.so.1 \\
    QUATCALC_EXTENSION=build/bindings/python/_ext.cpython-311-x86_64-linux-gnu.so \\
    PYTHONPATH=bindings/python /usr/bin/python3 bench/python_dask.py [--n 1e7] [--repeat 5]

The inputs are in memory before timing (numpy arrays in this process, persisted chunks on the
workers); each timed run makes a fresh result and leaves it where it was computed. Wall time,
minimum and median; the one-process and cluster runs alternate."""
import argparse
import statistics
import sys
import time

import dask.array as da
import distributed
import numpy as np

import quatcalc as qc


def units(rs, n, chunk):
    x = rs.uniform(-1, 1, size=(n, 4), chunks=(chunk, 4))
    return x.map_blocks(lambda b: b / np.linalg.norm(b, axis=-1, keepdims=True), dtype=np.float64)


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=float, default=1e7)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args(argv)
    n = int(args.n)
    chunk = n // 4
    rs = da.random.RandomState(1)
    Q, P, V = units(rs, n, chunk), units(rs, n, chunk), rs.uniform(-1, 1, size=(n, 3), chunks=(chunk, 3))
    q, p, v = (x.compute(scheduler="sync") for x in (Q, P, V))
    ops = {"compose": (qc.compose, p, P), "rotate": (qc.rotate, v, V)}
    one = {k: [] for k in ops}
    two = {k: [] for k in ops}
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cl, \
            distributed.Client(cl) as client:
        Q, P, V = client.persist([Q, P, V])
        distributed.wait([Q, P, V])
        ops = {"compose": (qc.compose, p, P), "rotate": (qc.rotate, v, V)}
        for _ in range(args.repeat):
            for k, (fn, b, B) in ops.items():
                t = time.perf_counter()
                fn(q, b)
                one[k].append(time.perf_counter() - t)
                t = time.perf_counter()
                r = client.persist(qc.blockwise(fn, Q, B))
                distributed.wait(r)
                two[k].append(time.perf_counter() - t)
                del r
    print("| operation | one process, min / median | 2-worker LocalCluster, min / median | "
          "cluster / one process (min) |")
    print("|---|---|---|---|")
    for k in ops:
        print("| %s | %.2f s / %.2f s (%.0f M/s) | %.2f s / %.2f s (%.0f M/s) | %.1f |" % (
            k, min(one[k]), statistics.median(one[k]), n / min(one[k]) / 1e6, min(two[k]),
            statistics.median(two[k]), n / min(two[k]) / 1e6, min(two[k]) / min(one[k])))


if __name__ == "__main__":
    main(sys.argv[1:])
