# SPDX-License-Identifier: MIT
"""Calculus over time in Python (as examples/time_integration.c): integrate the body rates of a
coning motion (half-angle 10 degrees, 1 Hz, 10 s, 100 Hz) with every method, differentiate the
attitude back, integrate the same rate given as a Python callback, and interpolate with a
Trajectory (a context manager over the C handle)."""
import math

import numpy as np

import quatcalc as qc

beta, om = math.radians(10), 2 * math.pi
t = np.arange(1001) / 100.0
truth = np.stack([np.full_like(t, math.cos(beta / 2)), math.sin(beta / 2) * np.cos(om * t),
                  math.sin(beta / 2) * np.sin(om * t), np.zeros_like(t)], axis=1)


def rate(t):
    return np.array([-om * math.sin(beta) * math.sin(om * t), om * math.sin(beta) * math.cos(om * t),
                     -om * (1 - math.cos(beta))])


w = np.array([rate(x) for x in t])
for name, method in (("ZOH", qc.QC_INTEGRATE_ZOH), ("trapezoid", qc.QC_INTEGRATE_TRAPEZOID),
                     ("coning", qc.QC_INTEGRATE_CONING), ("Magnus-4", qc.QC_INTEGRATE_MAGNUS4)):
    q = qc.integrate_samples(t, w, truth[0], method)
    print("%-10s: attitude error after 10 s = %.3e rad" % (name, qc.angular_distance(q[-1], truth[-1])))
wd = qc.angular_velocity(t, q, qc.QC_DIFF_FOURTH, qc.QC_FRAME_BODY)
print("rate differentiated back, max error: %.3e" % np.max(np.abs(wd[2:-2] - w[2:-2])))
q1, steps = qc.integrate_rate_fn(lambda s, omega: rate(s), truth[0], 0.0, 10.0, 0, 1e-10)
print("callback, adaptive: %d steps, error %.3e rad" % (steps, qc.angular_distance(q1, truth[-1])))
with qc.trajectory_create(t, q, qc.QC_TRAJ_CUBIC_C2) as traj:
    qi, wi, ai = traj.eval(2.505)
    print("C2 spline at t = 2.505: q =", qi)
