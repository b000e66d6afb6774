#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Per-call cost of the Python package against SciPy 1.10 and plain numpy, side by side in one
run, and the package's overhead over the C batch call at large n.

    QUATCALC_LIBRARY=build/libquatcalc.so.1 \\
    QUATCALC_EXTENSION=build/bindings/python/_ext.cpython-311-x86_64-linux-gnu.so \\
    PYTHONPATH=bindings/python /usr/bin/python3 bench/python_percall.py [--repeat 15] [--out FILE]

(or with the package installed by pip, no variables). Every case times each contender for a
batch of calls, the contenders interleaved, --repeat times; the table gives the minimum and
the median per call (process CPU time: other jobs on a busy machine disturb it less than wall
time) and the ratio of the minima to SciPy's. "C batch" calls qc_<op>_n through plain ctypes
(the library alone, no package code): the package's own cost at n = 1e6 is its ratio to that.
The numpy contenders are the formulas written with numpy operations on the same arrays."""
import argparse
import ctypes
import statistics
import sys
import time

import numpy as np
from scipy.spatial.transform import Rotation
import scipy

import quatcalc as qc


def np_compose(q, p):
    w1, v1 = q[..., :1], q[..., 1:]
    w2, v2 = p[..., :1], p[..., 1:]
    return np.concatenate([w1 * w2 - np.sum(v1 * v2, -1, keepdims=True),
                           w1 * v2 + w2 * v1 + np.cross(v1, v2)], -1)


def np_rotate(q, v):
    w, u = q[..., :1], q[..., 1:]
    t = 2 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def np_expmap(v):
    th = np.linalg.norm(v, axis=-1, keepdims=True)
    s = np.where(th > 0, np.sin(th / 2) / np.where(th > 0, th, 1), 0.5)
    return np.concatenate([np.cos(th / 2), s * v], -1)


def np_boxplus(q, v):
    return np_compose(q, np_expmap(v))


def cases(n_big):
    rng = np.random.default_rng(1)

    def units(n):
        x = rng.normal(size=(n, 4))
        return x / np.linalg.norm(x, axis=1, keepdims=True)
    q, p = units(1)[0], units(1)[0]
    v = rng.normal(size=3) * 0.3
    Q1, P1, V1 = q[None].copy(), p[None].copy(), v[None].copy()
    rq, rp = Rotation.from_quat(qc.to_scalar_last(q)), Rotation.from_quat(qc.to_scalar_last(p))
    rq1, rp1 = Rotation.from_quat(qc.to_scalar_last(Q1)), Rotation.from_quat(qc.to_scalar_last(P1))
    out = [
        ("compose, single", 20000, {
            "quatcalc": lambda: qc.compose(q, p), "scipy": lambda: rq * rp,
            "numpy": lambda: np_compose(q, p)}),
        ("rotate, single", 20000, {
            "quatcalc": lambda: qc.rotate(q, v), "scipy": lambda: rq.apply(v),
            "numpy": lambda: np_rotate(q, v)}),
        ("boxplus, single", 20000, {
            "quatcalc": lambda: qc.boxplus(q, v),
            "scipy": lambda: rq * Rotation.from_rotvec(v),
            "numpy": lambda: np_boxplus(q, v)}),
        ("compose, batch of 1", 20000, {
            "quatcalc": lambda: qc.compose(Q1, P1), "scipy": lambda: rq1 * rp1,
            "numpy": lambda: np_compose(Q1, P1)}),
        ("rotate, batch of 1", 20000, {
            "quatcalc": lambda: qc.rotate(Q1, V1), "scipy": lambda: rq1.apply(V1),
            "numpy": lambda: np_rotate(Q1, V1)}),
        ("boxplus, batch of 1", 20000, {
            "quatcalc": lambda: qc.boxplus(Q1, V1),
            "scipy": lambda: rq1 * Rotation.from_rotvec(V1),
            "numpy": lambda: np_boxplus(Q1, V1)}),
    ]
    lib = ctypes.CDLL(qc.lib._name)
    for name in ("qc_compose_n", "qc_rotate_n", "qc_boxplus_n"):
        getattr(lib, name).argtypes = (ctypes.c_size_t, ctypes.c_void_p, ctypes.c_void_p,
                                       ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p)
    QN, PN = units(n_big), units(n_big)
    VN = rng.normal(size=(n_big, 3)) * 0.3
    O4, O3 = np.empty((n_big, 4)), np.empty((n_big, 3))
    RQ, RP = Rotation.from_quat(qc.to_scalar_last(QN)), Rotation.from_quat(qc.to_scalar_last(PN))

    def cbatch(fn, a, b, o):
        return lambda: fn(n_big, a.ctypes.data, b.ctypes.data, o.ctypes.data, None, None)
    out += [
        ("compose, n = %g" % n_big, 1, {
            "quatcalc": lambda: qc.compose(QN, PN, out=O4), "scipy": lambda: RQ * RP,
            "numpy": lambda: np_compose(QN, PN), "C batch": cbatch(lib.qc_compose_n, QN, PN, O4)}),
        ("rotate, n = %g" % n_big, 1, {
            "quatcalc": lambda: qc.rotate(QN, VN, out=O3), "scipy": lambda: RQ.apply(VN),
            "numpy": lambda: np_rotate(QN, VN), "C batch": cbatch(lib.qc_rotate_n, QN, VN, O3)}),
        ("boxplus, n = %g" % n_big, 1, {
            "quatcalc": lambda: qc.boxplus(QN, VN, out=O4),
            "scipy": lambda: RQ * Rotation.from_rotvec(VN),
            "numpy": lambda: np_boxplus(QN, VN), "C batch": cbatch(lib.qc_boxplus_n, QN, VN, O4)}),
    ]
    return out


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=15)
    ap.add_argument("--n", type=float, default=1e6)
    ap.add_argument("--out")
    args = ap.parse_args(argv)
    if qc._runtime.ext is None:
        print("warning: quatcalc._ext is not loaded (set QUATCALC_EXTENSION): ctypes path",
              file=sys.stderr)
    lines = ["quatcalc %s (%s), SciPy %s, numpy %s, Python %s" % (
        qc.__version__, qc.lib._name, scipy.__version__, np.__version__, sys.version.split()[0]),
        "per call, us: min / median of %d interleaved repetitions (process time)" % args.repeat,
        "", "| case | contender | min us | median us | SciPy min / its min |", "|---|---|---|---|---|"]
    for title, number, contenders in cases(int(args.n)):
        times = {k: [] for k in contenders}
        for _ in range(args.repeat):
            for k, fn in contenders.items():
                t0 = time.process_time()
                for _ in range(number):
                    fn()
                times[k].append((time.process_time() - t0) / number * 1e6)
        ref = min(times["scipy"])
        for k, ts in times.items():
            lines.append("| %s | %s | %.3f | %.3f | %.2f |" % (
                title, k, min(ts), statistics.median(ts), ref / min(ts)) if k != "scipy" else
                "| %s | %s | %.3f | %.3f | 1 |" % (title, k, min(ts), statistics.median(ts)))
        if "C batch" in times:
            lines.append("| %s | quatcalc min / C batch min | | | %.3f |" % (
                title, min(times["quatcalc"]) / min(times["C batch"])))
    text = "\n".join(lines)
    print(text)
    if args.out:
        with open(args.out, "w", encoding="utf-8") as f:
            f.write(text + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])
