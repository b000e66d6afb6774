# SPDX-License-Identifier: MIT
"""Calculus over time through the binding: the Trajectory class (context manager, finalizer,
close), integration of sampled rates and of a Python callback, differentiation of samples.
Constant-rate motions have the closed form q(t) = q0 Exp(omega t) (eq. 42 exact for a fixed
axis), the independent reference here."""
import gc
import math

import numpy as np
import pytest

import quatcalc as qc

W = np.array([0.2, -0.5, 0.9])
T = np.linspace(0.0, 2.0, 41)


def exp_path(t, w=W):
    return qc.expmap(np.outer(t, w))


def test_trajectory_class():
    Q = exp_path(T)
    with qc.trajectory_create(T, Q, qc.QC_TRAJ_SLERP) as tr:
        assert isinstance(tr, qc.Trajectory) and not tr.closed
        q, om, al = tr.eval(0.73)
        assert np.allclose(q, qc.expmap(0.73 * W), atol=1e-15)
        assert np.allclose(om, W, atol=1e-12) and np.allclose(al, 0, atol=1e-9)
        assert tr.range() == (0.0, 2.0)
        assert tr.sample_count() == 41
        assert tr.info() == (qc.QC_TRAJ_SLERP, qc.QC_RANGE_ERROR)
        ts = np.array([0.1, 0.5, 1.9])
        q3, om3, al3 = tr.eval_many(ts)
        assert q3.shape == (3, 4) and om3.shape == (3, 3)
        assert np.allclose(q3, exp_path(ts), atol=1e-15)
        with pytest.raises(qc.OutOfRangeError):
            tr.eval(2.5)
        with pytest.raises(qc.InvalidArgumentError):
            tr.control_jacobians(0.5)          # only for B-splines
    assert tr.closed
    with pytest.raises(TypeError):
        qc.trajectory_eval(tr, 0.5)            # a closed handle is refused, not used
    tr.close()                                 # idempotent


def test_trajectory_destroy_and_finalizer():
    tr = qc.Trajectory.create_ex(T, exp_path(T), qc.QC_TRAJ_CUBIC_C2, qc.QC_RANGE_CLAMP)
    fin = tr._finalizer
    del tr
    gc.collect()
    assert not fin.alive                       # freed by the finalizer
    # qc_trajectory_destroy closes the object (never frees twice); NULL / None is a no-op
    tr = qc.trajectory_create(T, exp_path(T), qc.QC_TRAJ_SQUAD)
    qc.trajectory_destroy(tr)
    assert tr.closed and not tr._finalizer.alive
    qc.trajectory_destroy(tr)
    qc.trajectory_destroy(None)
    qc.lib.qc_trajectory_destroy(None)


def test_bspline_control_jacobians():
    Q = np.tile([1.0, 0, 0, 0], (12, 1))
    with qc.trajectory_create(np.arange(12.0), Q, qc.QC_TRAJ_BSPLINE) as tr:
        first, J = tr.control_jacobians(5.5)
        assert J.shape == (4, 3, 3) and 0 <= first <= 8
        # equal controls: moving all by d moves q by d (chain rule), so the sum is I
        assert np.allclose(J.sum(axis=0), np.eye(3), atol=1e-14)


def test_create_errors():
    Q = exp_path(T)
    with pytest.raises(qc.UnsortedError):
        qc.trajectory_create(T[::-1].copy(), Q, qc.QC_TRAJ_SLERP)
    with pytest.raises(qc.TooFewSamplesError):
        qc.trajectory_create(T[:1], Q[:1], qc.QC_TRAJ_CUBIC_C2)
    with pytest.raises(qc.InvalidArgumentError):
        qc.trajectory_create(T, Q, 99)
    with pytest.raises(ValueError):
        qc.trajectory_create(T, Q[:-1], qc.QC_TRAJ_SLERP)   # n differs: refused before C


def test_integrate_samples_and_step():
    w = np.tile(W, (len(T), 1))
    for method in (qc.QC_INTEGRATE_ZOH, qc.QC_INTEGRATE_TRAPEZOID, qc.QC_INTEGRATE_CONING,
                   qc.QC_INTEGRATE_MAGNUS4):
        q = qc.integrate_samples(T, w, np.array([1.0, 0, 0, 0]), method)
        assert q.shape == (len(T), 4)
        assert np.allclose(q, exp_path(T), atol=1e-13), method
    q1, Jq0, Jw0, Jw1 = qc.integrate_step(np.array([1.0, 0, 0, 0]), W, W, 0.5, qc.QC_INTEGRATE_ZOH)
    assert np.allclose(q1, qc.expmap(0.5 * W), atol=1e-15)
    assert Jq0.shape == (3, 3)


def test_integrate_callback():
    calls = []

    def rate(t, omega):
        calls.append(t)
        omega[:] = W                   # fill the C buffer ...

    q1, steps = qc.integrate_rate_fn(rate, np.array([1.0, 0, 0, 0]), 0.0, 2.0, 8, 0.0)
    assert steps == 8 and len(calls) == 16     # Magnus-4 with two Gauss points per step
    assert np.allclose(q1, qc.expmap(2.0 * W), atol=1e-14)
    # ... or return the rate; adaptive steps
    q1, steps = qc.integrate_rate_fn(lambda t, om: np.array([0, 0, math.cos(t)]),
                                     np.array([1.0, 0, 0, 0]), 0.0, 1.0, 0, 1e-10)
    assert np.allclose(q1, qc.expmap([0, 0, math.sin(1.0)]), atol=1e-9) and steps >= 1

    # an exception in the callback stops the integration and reaches the caller
    def broken(t, omega):
        raise ZeroDivisionError("from the callback")

    with pytest.raises(ZeroDivisionError):
        qc.integrate_rate_fn(broken, np.array([1.0, 0, 0, 0]), 0.0, 1.0, 4, 0.0)


def test_angular_velocity_and_acceleration():
    Q = exp_path(T)
    Q[::3] *= -1                                # sign flips must not matter
    for method in (qc.QC_DIFF_FORWARD, qc.QC_DIFF_BACKWARD, qc.QC_DIFF_CENTRAL, qc.QC_DIFF_FOURTH):
        om = qc.angular_velocity(T, Q, method, qc.QC_FRAME_BODY)
        assert om.shape == (len(T), 3) and np.allclose(om, W, atol=1e-11), method
        # a constant rate about a fixed axis is the same in the world frame
        assert np.allclose(qc.angular_velocity(T, Q, method, qc.QC_FRAME_WORLD), W, atol=1e-11)
    al = qc.angular_acceleration(T, Q, qc.QC_DIFF_CENTRAL, qc.QC_FRAME_BODY)
    assert np.allclose(al, 0, atol=1e-8)
    with pytest.raises(qc.UnsortedError):
        qc.angular_velocity(T[::-1].copy(), Q, qc.QC_DIFF_CENTRAL, qc.QC_FRAME_BODY)


def test_callback_results_that_are_not_a_status_fail():
    # a rate callback fills omega (returns None or 0), returns the rate (3 numbers), or returns
    # a non-zero int32 status to stop; anything else is an error raised to the caller, never
    # a success (2**32 and 0.5 used to become 0 on the way to C)
    q0 = np.array([1.0, 0, 0, 0])

    def filled(result):
        def fn(t, omega):
            omega[:] = W
            return result
        return fn

    bad = {"2**32": filled(2**32), "-2**31-1": filled(-2**31 - 1), "0.5": filled(0.5),
           "0.0": filled(0.0), "string": filled("0"), "True": filled(True),
           "object": filled(object()), "short rate": lambda t, om: [1.0, 2.0],
           "one number": lambda t, om: np.array([1.0]), "rate of strings": lambda t, om: ["1", "0", "0"],
           "None, omega not written": lambda t, om: None}
    wrong = []
    for what, fn in bad.items():
        for steps, tol in ((4, 0.0), (0, 1e-9)):
            try:
                qc.integrate_rate_fn(fn, q0, 0.0, 1.0, steps, tol)
                wrong.append((what, steps, "succeeded"))
            except (TypeError, ValueError) as e:
                if isinstance(e, qc.QuatcalcError) or "callback" not in str(e):
                    wrong.append((what, steps, repr(e)))
    assert not wrong
    # a valid non-zero status stops the integration: the library's documented failure
    for status in (1, -1, 2**31 - 1, -2**31, np.int32(5)):
        with pytest.raises(qc.QuatcalcError) as info:
            qc.integrate_rate_fn(filled(status), q0, 0.0, 1.0, 4, 0.0)
        assert info.value.function == "qc_integrate_rate_fn"
    # the valid forms succeed: 0, None after filling omega, numpy integers, the rate itself
    ref = qc.expmap(W)
    for fn in (filled(0), filled(None), filled(np.int64(0)), lambda t, om: W,
               lambda t, om: tuple(W), lambda t, om: W.astype(np.float32).astype(float)):
        q1, steps = qc.integrate_rate_fn(fn, q0, 0.0, 1.0, 4, 0.0)
        assert steps == 4 and np.allclose(q1, ref, atol=1e-14)
    # an exception raised by the callback propagates as it is, from either mode
    for steps, tol in ((4, 0.0), (0, 1e-9)):
        with pytest.raises(KeyError, match="from the callback"):
            qc.integrate_rate_fn(lambda t, om: {}["from the callback"], q0, 0.0, 1.0, steps, tol)
