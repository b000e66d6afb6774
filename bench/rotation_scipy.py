#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""quatcalc.Rotation against SciPy's Rotation and against the C batch call it makes.

    QUATCALC_LIBRARY=build/libquatcalc.so.1 PYTHONPATH=bindings/python \\
        /usr/bin/python3 bench/rotation_scipy.py [--sizes 1,1000,1000000] [--repeat 7] \\
        [--ops as_mrp,mean]

For each operation and size, three contenders run interleaved in every repetition (the
machine is shared: the order rotates between repetitions): SciPy 1.10, quatcalc.Rotation, and
the C batch function alone (called through ctypes into a fresh output array, the floor any
binding returning a new array pays; for as_quat, which makes no C call, a copy of the
array). A repetition times a loop of calls sized to about 0.05 s (process time); the table gives the
minimum and median time per call over the repetitions and the ratios of the medians:
scipy/Rotation (speed-up) and Rotation/C (the binding's overhead)."""
import argparse
import ctypes
import time

import numpy as np
from scipy.spatial.transform import Rotation as SR, Slerp as SSlerp

import quatcalc as qc
from quatcalc import Rotation, Slerp


def c_floor(name, *arrays):
    """A zero-argument callable making the raw C batch call on the given arrays (the last is
    the output's template): into a fresh output array, as every Rotation operation returns
    one (at n = 1e6 its first-touch page faults are a visible part of the cost)."""
    fn = getattr(qc.lib, name)
    ptrs = [a.ctypes.data for a in arrays[:-1]]
    n, shape = arrays[0].shape[0], arrays[-1].shape

    def call(keep=arrays):  # holds the input arrays alive
        out = np.empty(shape)
        fn(n, *ptrs, out.ctypes.data, None, None)
        return out
    return call


def cases(n, rng):
    qs = SR.random(n, random_state=1)
    ps = SR.random(n, random_state=2)
    qr, pr = Rotation.from_quat(qs.as_quat()), Rotation.from_quat(ps.as_quat())
    Q, P = qr.as_quat(scalar_first=True), pr.as_quat(scalar_first=True)
    v = rng.normal(size=(n, 3))
    xyzw = qs.as_quat()
    M = qs.as_matrix()
    o4, o3, o33 = np.empty((n, 4)), np.empty((n, 3)), np.empty((n, 3, 3))
    t = np.arange(max(n, 2), dtype=float)
    keys = SR.random(max(n, 2), random_state=3)
    keyq = Rotation.from_quat(keys.as_quat())
    tt = np.linspace(0, t[-1], n)
    ss, qsl = SSlerp(t, keys), Slerp(t, keyq)
    traj = qsl._traj

    def traj_c(keep=(tt, qsl)):
        out = np.empty((n, 4))
        qc.lib.qc_trajectory_eval_many(traj._h, tt.ctypes.data, n, out.ctypes.data, None, None)

    table = {
        "a * b": (lambda: qs * ps, lambda: qr * pr, c_floor("qc_compose_n", Q, P, o4)),
        "apply": (lambda: qs.apply(v), lambda: qr.apply(v), c_floor("qc_rotate_n", Q, v, o3)),
        "inv": (lambda: qs.inv(), lambda: qr.inv(), c_floor("qc_inverse_n", Q, o4)),
        "as_matrix": (lambda: qs.as_matrix(), lambda: qr.as_matrix(),
                      c_floor("qc_to_matrix_n", Q, o33)),
        "from_matrix": (lambda: SR.from_matrix(M), lambda: Rotation.from_matrix(M),
                        c_floor("qc_from_matrix_n", M, o4)),
        "as_rotvec": (lambda: qs.as_rotvec(), lambda: qr.as_rotvec(),
                      c_floor("qc_logmap_n", Q, o3)),
        "from_rotvec": (lambda: SR.from_rotvec(v), lambda: Rotation.from_rotvec(v),
                        c_floor("qc_expmap_n", v, o4)),
        "magnitude": (lambda: qs.magnitude(), lambda: qr.magnitude(),
                      c_floor("qc_logmap_n", Q, o3)),
        "from_quat": (lambda: SR.from_quat(xyzw), lambda: Rotation.from_quat(xyzw),
                      c_floor("qc_normalize_n", Q, o4)),
        "as_quat": (lambda: qs.as_quat(), lambda: qr.as_quat(), lambda: Q.copy()),
        "Slerp(t)": (lambda: ss(tt), lambda: qsl(tt), traj_c),
    }
    if hasattr(Rotation, "from_euler"):  # the library's Euler angles, MRP, means, Wahba
        lib, seq = qc.lib, qc.QC_EULER_INTRINSIC_ZYX
        ang = qs.as_euler("ZYX")
        w = np.ones(n)

        def raw(fn, *args, out):
            def call(keep=args):
                o = np.empty(out)
                fn(*[a.ctypes.data if isinstance(a, np.ndarray) else a for a in args],
                   o.ctypes.data, None, None)
                return o
            return call
        table.update({
            "from_euler": (lambda: SR.from_euler("ZYX", ang), lambda: Rotation.from_euler(
                "ZYX", ang), raw(lib.qc_from_euler_n, n, seq, ang, out=(n, 4))),
            "as_euler": (lambda: qs.as_euler("ZYX"), lambda: qr.as_euler("ZYX"),
                         raw(lib.qc_to_euler_n, n, seq, Q, out=(n, 3))),
            "as_mrp": (lambda: qs.as_mrp(), lambda: qr.as_mrp(),
                       raw(lib.qc_to_mrp_n, n, Q, qc.QC_MRP_SHORTEST, out=(n, 3))),
            "mean": (lambda: qs.mean(), lambda: qr.mean(),
                     raw(lib.qc_mean_chordal, n, Q, w, out=(4,))),
        })
        a, b = qs.apply(v), v

        def align_c(keep=(a, b, w)):
            q, loss = np.empty(4), np.empty(1)
            lib.qc_align_vectors(n, b.ctypes.data, a.ctypes.data, w.ctypes.data, q.ctypes.data,
                                 loss.ctypes.data, None, None, None, None)
            return q
        table["align_vectors"] = (lambda: SR.align_vectors(a, b),
                                  lambda: Rotation.align_vectors(a, b), align_c)
        mrp = qs.as_mrp()
        half = v * 0.5
        exps = np.full(n, 0.5)

        def pow_c(keep=(Q, exps)):  # the library's batch power, value only (Jacobians NULL)
            o = np.empty((n, 4))
            lib.qc_pow_unit_j_n(n, Q.ctypes.data, exps.ctypes.data, o.ctypes.data, None, None,
                                None, None)
            return o

        def log_exp_c(keep=Q):  # what ** runs: Exp(0.5 Log q) by the logmap / expmap kernels
            v = np.empty((n, 3))
            lib.qc_logmap_n(n, Q.ctypes.data, v.ctypes.data, None, None)
            v *= 0.5
            o = np.empty((n, 4))
            lib.qc_expmap_n(n, v.ctypes.data, o.ctypes.data, None, None)
            return o
        table.update({
            "from_mrp": (lambda: SR.from_mrp(mrp), lambda: Rotation.from_mrp(mrp),
                         raw(lib.qc_from_mrp_n, n, mrp, out=(n, 4))),
            "apply(inverse)": (lambda: qs.apply(v, inverse=True),
                               lambda: qr.apply(v, inverse=True),
                               c_floor("qc_rotate_inverse_n", Q, v, o3)),
            "a ** 0.5": (None, lambda: qr ** 0.5, log_exp_c),  # SciPy 1.11
            "qc_pow_unit_j_n(q, 0.5)": (None, pow_c, log_exp_c),  # the batch power, for scale
            "approx_equal": (None, lambda: qr.approx_equal(pr),  # SciPy 1.11
                             c_floor("qc_boxminus_n", P, Q, o3)),
            # beyond SciPy: its nearest formulation as the SciPy contender
            "boxplus": (lambda: qs * SR.from_rotvec(half), lambda: qr.boxplus(half),
                        c_floor("qc_boxplus_n", Q, half, o4)),
            "boxminus": (lambda: (ps.inv() * qs).as_rotvec(), lambda: qr.boxminus(pr),
                         c_floor("qc_boxminus_n", Q, P, o3)),
        })
        if n >= 3:  # the central difference needs 3 samples
            tq = np.linspace(0.0, 1.0, n)
            smooth = Rotation.from_rotvec(np.outer(tq, [0.3, -0.2, 0.5]))
            sq = smooth.as_quat(scalar_first=True)

            def angvel_c(keep=(tq, sq)):
                o = np.empty((n, 3))
                lib.qc_angular_velocity(tq.ctypes.data, sq.ctypes.data, n, qc.QC_DIFF_CENTRAL,
                                        qc.QC_FRAME_BODY, o.ctypes.data)
                return o
            # SciPy has no sampled angular velocity: its RotationSpline's first derivative
            table["angular_velocity"] = (None, lambda: smooth.angular_velocity(tq), angvel_c)
    return table


def per_call(f, budget=0.05):
    """Seconds per call of f, over a loop that lasts about budget seconds (process time: the
    other jobs of a busy machine disturb it less than wall time)."""
    t0 = time.perf_counter()
    f()
    one = max(time.perf_counter() - t0, 1e-7)
    k = max(1, min(100000, int(budget / one)))
    t0 = time.process_time()
    for _ in range(k):
        f()
    return (time.process_time() - t0) / k


def fmt(s):
    for unit, scale in (("s", 1), ("ms", 1e-3), ("us", 1e-6)):
        if s >= scale:
            return "%.3g %s" % (s / scale, unit)
    return "%.3g ns" % (s * 1e9)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", default="1,1000,1000000")
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--ops", default="", help="comma-separated subset of the ops (default: all)")
    args = ap.parse_args()
    only = set(args.ops.split(",")) if args.ops else None
    rng = np.random.default_rng(0)
    print("| op | n | SciPy min / median | Rotation min / median | C call min / median "
          "| SciPy / Rotation | Rotation / C |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for n in (int(s) for s in args.sizes.split(",")):
        table = cases(n, rng)
        for op, fns in table.items():
            if only is not None and op not in only:
                continue
            times = [[], [], []]
            for r in range(args.repeat):
                for k in range(3):
                    j = (k + r) % 3  # rotate the order: no contender always runs first
                    if fns[j] is not None:  # None: SciPy has no such method
                        times[j].append(per_call(fns[j]))
            mins = [min(x) if x else None for x in times]
            meds = [float(np.median(x)) if x else None for x in times]
            scipy = "%s / %s" % (fmt(mins[0]), fmt(meds[0])) if mins[0] else "(none)"
            ratio = "%.1f" % (meds[0] / meds[1]) if meds[0] else "-"
            print("| %s | %d | %s | %s / %s | %s / %s | %s | %.2f |" % (
                op, n, scipy, fmt(mins[1]), fmt(meds[1]), fmt(mins[2]), fmt(meds[2]), ratio,
                meds[1] / meds[2]), flush=True)


if __name__ == "__main__":
    main()
