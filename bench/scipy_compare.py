#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""SciPy Rotation against quatcalc's batch calls on one million rotations.

    /usr/bin/python3 bench/scipy_compare.py [path/to/libquatcalc.so] [--repeat N] [--out FILE]

The library is loaded with a minimal ctypes binding written here (independent of the Python
package); numpy arrays are passed by pointer, without copies (C-contiguous float64 (n, 4) /
(n, 3) / (n, 3, 3) arrays are the batch layout). Times are the minimum over --repeat runs.
SciPy stores quaternions scalar-last, quatcalc scalar-first: each side gets the same
rotations in its own layout, converted outside the timed region.
"""
import argparse
import ctypes
import os
import sys
import time

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

HERE = os.path.dirname(os.path.abspath(__file__))


def load(path):
    lib = ctypes.CDLL(path)
    d = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")
    sz, st = ctypes.c_size_t, ctypes.c_int32
    nul = ctypes.c_void_p  # first_bad / n_bad: passed as None
    sigs = {
        "qc_compose_n": [sz, d, d, d, nul, nul],
        "qc_rotate_n": [sz, d, d, d, nul, nul],
        "qc_inverse_n": [sz, d, d, nul, nul],
        "qc_expmap_n": [sz, d, d, nul, nul],
        "qc_logmap_n": [sz, d, d, nul, nul],
        "qc_to_matrix_n": [sz, d, d, nul, nul],
        "qc_slerp_n": [sz, d, d, d, d, nul, nul],
    }
    for name, args in sigs.items():
        f = getattr(lib, name)
        f.argtypes = args
        f.restype = st
    lib.qc_batch_dispatch_name.restype = ctypes.c_char_p
    lib.qc_last_error_message.restype = ctypes.c_char_p
    return lib


def best(fn, repeat):
    t = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        t = min(t, time.perf_counter() - t0)
    return t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("lib", nargs="?", default=os.environ.get(
        "QC_LIB", os.path.join(os.path.dirname(HERE), "build-bench", "libquatcalc.so")))
    ap.add_argument("--n", type=int, default=1000000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--out", default=os.path.join(HERE, "results", "scipy.md"))
    a = ap.parse_args()
    lib = load(a.lib)
    n = a.n
    rng = np.random.default_rng(7)
    r1 = Rotation.random(n, random_state=11)
    r2 = Rotation.random(n, random_state=12)
    v = rng.normal(size=(n, 3))
    rv = rng.normal(size=(n, 3))
    eta = rng.uniform(size=n)
    # quatcalc layout: w first, C-contiguous
    q1 = np.ascontiguousarray(np.roll(r1.as_quat(), 1, axis=1))
    q2 = np.ascontiguousarray(np.roll(r2.as_quat(), 1, axis=1))
    out4 = np.empty((n, 4))
    out3 = np.empty((n, 3))
    out9 = np.empty((n, 3, 3))

    def call(f, *args):
        s = f(n, *args, None, None)
        if s != 0:
            raise RuntimeError(lib.qc_last_error_message().decode())

    # SciPy's Slerp interpolates along key frames: keys q_0..q_n at times 0..n, evaluated at
    # i + eta_i, is n slerps (key i to key i + 1), the same work as qc_slerp_n(q_i, q_{i+1}).
    keys = Rotation.concatenate([r1, r2[:1]])
    times = np.arange(n + 1, dtype=float)
    ts = np.arange(n) + eta
    qk = np.ascontiguousarray(np.roll(keys.as_quat(), 1, axis=1))
    k1, k2 = np.ascontiguousarray(qk[:-1]), np.ascontiguousarray(qk[1:])

    rows = [
        ("compose", lambda: r1 * r2, lambda: call(lib.qc_compose_n, q1, q2, out4)),
        ("apply (rotate)", lambda: r1.apply(v), lambda: call(lib.qc_rotate_n, q1, v, out3)),
        ("inverse", lambda: r1.inv(), lambda: call(lib.qc_inverse_n, q1, out4)),
        ("from_rotvec (expmap)", lambda: Rotation.from_rotvec(rv), lambda: call(lib.qc_expmap_n, rv, out4)),
        ("as_rotvec (logmap)", lambda: r1.as_rotvec(), lambda: call(lib.qc_logmap_n, q1, out3)),
        ("as_matrix", lambda: r1.as_matrix(), lambda: call(lib.qc_to_matrix_n, q1, out9)),
        ("Slerp (construct + evaluate)", lambda: Slerp(times, keys)(ts),
         lambda: call(lib.qc_slerp_n, k1, k2, eta, out4)),
    ]
    sl = Slerp(times, keys)
    rows.append(("Slerp (evaluate only)", lambda: sl(ts), lambda: call(lib.qc_slerp_n, k1, k2, eta, out4)))

    import scipy
    lines = ["# SciPy Rotation vs quatcalc batch calls\n",
             "n = %d rotations, SciPy %s, numpy %s, quatcalc batch path `%s`, min of %d runs.\n"
             % (n, scipy.__version__, np.__version__, lib.qc_batch_dispatch_name().decode(), a.repeat),
             "| operation | SciPy ns/rotation | quatcalc ns/rotation | speed-up | goal >= 30x |",
             "| --- | ---: | ---: | ---: | :---: |"]
    for name, fs, fq in rows:
        ts_ = best(fs, a.repeat) / n * 1e9
        tq = best(fq, a.repeat) / n * 1e9
        lines.append("| %s | %.1f | %.2f | %.1fx | %s |" % (name, ts_, tq, ts_ / tq, "yes" if ts_ / tq >= 30 else "NO"))
    text = "\n".join(lines) + "\n"
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    with open(a.out, "w") as f:
        f.write(text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
