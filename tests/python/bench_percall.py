# SPDX-License-Identifier: MIT
"""Per-call cost of single-element calls from Python (not a test: run it by hand).
    QUATCALC_LIBRARY=build/libquatcalc.so.1 PYTHONPATH=bindings/python \
        /usr/bin/python3 tests/python/bench_percall.py
Prints the best of 7 repeats of 100000 calls, in microseconds per call, measured in process
CPU time (time.process_time), which other jobs on a busy machine disturb less than wall time."""
import time
import timeit

import numpy as np

import quatcalc as qc

rng = np.random.default_rng(1)
q = rng.normal(size=4)
q /= np.linalg.norm(q)
p = rng.normal(size=4)
p /= np.linalg.norm(p)
v = rng.normal(size=3)
out = np.empty(4)
cases = ["qc.compose(q, p)", "qc.compose(q, p, out=out)", "qc.rotate(q, v)", "qc.expmap(v)",
         "qc.to_matrix(q)", "qc.boxplus(q, v)"]
cases = [c for c in cases if hasattr(qc, c[3:].split("(")[0])]
try:
    from scipy.spatial.transform import Rotation
    rq, rp = Rotation.from_quat(q), Rotation.from_quat(p)
    cases.append("rq * rp")  # SciPy's single-rotation compose
except ImportError:
    pass
N = 100000
print("%-30s %10s" % ("call", "us/call"))
for stmt in cases:
    best = min(timeit.repeat(stmt, number=N, repeat=7, timer=time.process_time,
                             globals=globals())) / N * 1e6
    print("%-30s %10.3f" % (stmt if stmt != "rq * rp" else "scipy: Rotation * Rotation", best))
