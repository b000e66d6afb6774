# SPDX-License-Identifier: MIT
"""Series functions over leading batch axes (quatcalc._ext.series): every series of a batch
gives what the one-series call gives it, bit for bit; leading axes broadcast by numpy's rules;
shape, out= and failure rules. Also the C batch forms that take an enum (to_mrp_n,
to_euler_n, from_euler_n): bitwise equal to their element-by-element calls."""
import numpy as np
import pytest

import quatcalc as qc
from conftest import unit

pytestmark = pytest.mark.skipif(qc._runtime.ext is None, reason="needs quatcalc._ext")


def smooth_series(rng, lead, n=12):
    """(lead..., n, 4) unit quaternions along constant-rate rotations, times (n,)."""
    t = np.linspace(0.0, 1.0, n)
    rates = rng.normal(size=lead + (3,)) * 0.5
    q0 = unit(rng, int(np.prod(lead)) if lead else None).reshape(lead + (4,))
    steps = qc.expmap(rates[..., None, :] * t[:, None])
    return t, qc.compose(q0[..., None, :], steps)


@pytest.mark.parametrize("fn", [qc.angular_velocity, qc.angular_acceleration])
def test_rates_over_leading_axes(rng, fn):
    t, q = smooth_series(rng, (3, 2))
    w = fn(t, q, "fourth", "world")
    assert w.shape == (3, 2, 12, 3)
    for i in range(3):
        for j in range(2):
            assert np.array_equal(w[i, j], fn(t, q[i, j], "fourth", "world"))
    # times broadcast: per-series times (3, 1, n) against (3, 2, n, 4)
    tt = np.stack([t, 2 * t, 3 * t])[:, None, :]
    w2 = fn(tt, q)
    for i in range(3):
        for j in range(2):
            assert np.array_equal(w2[i, j], fn(tt[i, 0], q[i, j]))


def test_integrate_samples_over_leading_axes(rng):
    t = np.linspace(0, 2, 9)
    omega = rng.normal(size=(4, 9, 3))
    q0 = unit(rng, 4)
    q = qc.integrate_samples(t, omega, q0, "magnus4")
    assert q.shape == (4, 9, 4)
    for i in range(4):
        assert np.array_equal(q[i], qc.integrate_samples(t, omega[i], q0[i], "magnus4"))
    # one start for every series
    q1 = qc.integrate_samples(t, omega, q0[0])
    for i in range(4):
        assert np.array_equal(q1[i], qc.integrate_samples(t, omega[i], q0[0]))


def test_means_and_alignment_over_leading_axes(rng):
    q = unit(rng, 30).reshape(5, 6, 4)
    w = rng.uniform(0.5, 1.0, size=6)
    m = qc.mean_chordal(q, w)
    assert m.shape == (5, 4)
    for i in range(5):
        assert np.array_equal(m[i], qc.mean_chordal(q[i], w))
    a, b = rng.normal(size=(2, 3, 7, 3)), rng.normal(size=(3, 7, 3))
    r, loss, cov, unique = qc.align_vectors(a, b, np.ones(7))
    assert r.shape == (2, 3, 4) and loss.shape == (2, 3) and cov.shape == (2, 3, 3, 3)
    assert unique.dtype == np.int32 and unique.shape == (2, 3)
    for i in range(2):
        for j in range(3):
            r1, l1, c1, u1 = qc.align_vectors(a[i, j], b[j], np.ones(7))
            assert np.array_equal(r[i, j], r1) and loss[i, j] == l1
            assert np.array_equal(cov[i, j], c1) and unique[i, j] == u1
    # a single series: plain numbers for the scalar outputs, as before
    r1, l1, _, u1 = qc.align_vectors(a[0, 0], b[0], np.ones(7))
    assert isinstance(l1, float) and isinstance(u1, int)


def test_series_shape_and_out_rules(rng):
    t, q = smooth_series(rng, (2,))
    with pytest.raises(ValueError, match="elements"):
        qc.angular_velocity(t[:-1], q)
    with pytest.raises(ValueError, match="broadcast"):
        qc.angular_velocity(np.stack([t, t, t]), q)
    with pytest.raises(TypeError, match="argument q"):
        qc.angular_velocity(t, "q")
    out = np.empty((2, 12, 3))
    assert qc.angular_velocity(t, q, omega=out) is out
    assert np.array_equal(out, qc.angular_velocity(t, q))
    with pytest.raises(ValueError, match="shape"):
        qc.angular_velocity(t, q, omega=np.empty((12, 3)))
    with pytest.raises(ValueError, match="read-only"):
        ro = np.empty((2, 12, 3))
        ro.flags.writeable = False
        qc.angular_velocity(t, q, omega=ro)
    # an out= overlapping an input: the input is read before it is overwritten
    buf = np.zeros((2, 12, 4))
    buf[...] = q
    expect = qc.integrate_samples(t, q[..., 1:] * 0.1, q[:, 0])
    omega = np.ascontiguousarray(q[..., 1:] * 0.1)
    got = qc.integrate_samples(t, omega, buf[:, 0], q=buf)
    assert got is buf and np.array_equal(buf, expect)


def test_series_failure_names_the_series(rng):
    t, q = smooth_series(rng, (2, 3))
    bad = q.copy()
    bad[1, 2, 5] = [2.0, 0, 0, 0]
    out = np.full((2, 3, 12, 3), 7.0)
    with pytest.raises(qc.NotUnitError) as ei:
        qc.angular_velocity(t, bad, omega=out)
    assert ei.value.index == 5 and ei.value.count == 1  # flat series index of (1, 2)
    assert np.array_equal(out[0, 0], qc.angular_velocity(t, q[0, 0]))  # others written
    assert np.all(out[1, 2] == 7.0)  # the failing series untouched
    # one series: the C function's first failing element
    with pytest.raises(qc.NotUnitError) as ei:
        qc.mean_chordal(bad[1, 2], np.ones(12))
    assert ei.value.index == 5 and ei.value.count == 1


def test_enum_batch_forms_equal_element_calls(rng):
    q = unit(rng, 64)
    q[::7] *= -1
    mrp = qc.to_mrp(q, "shortest")
    euler = qc.to_euler("extrinsic_xyz", q, gimbal=False)  # the batch form (no gimbal flags)
    for i in range(64):
        assert np.array_equal(mrp[i], qc.to_mrp(q[i], "shortest"))
        assert np.array_equal(euler[i], qc.to_euler("extrinsic_xyz", q[i])[0])
    back = qc.from_euler("extrinsic_xyz", euler)
    for i in range(64):
        assert np.array_equal(back[i], qc.from_euler("extrinsic_xyz", euler[i]))
    assert np.array_equal(qc.to_euler_n("extrinsic_xyz", q), euler)


def test_trajectory_eval_many_over_leading_axes(rng):
    t = np.linspace(0.0, 3.0, 4)
    traj = qc.trajectory_create(t, unit(rng, 4), "cubic_c2")
    tt = rng.uniform(0.0, 3.0, size=(2, 3, 5))
    q, w, a = qc.trajectory_eval_many(traj, tt)
    assert q.shape == (2, 3, 5, 4) and w.shape == a.shape == (2, 3, 5, 3)
    for i in range(2):
        for j in range(3):
            q1, w1, a1 = qc.trajectory_eval_many(traj, tt[i, j])
            assert np.array_equal(q[i, j], q1) and np.array_equal(w[i, j], w1)
            assert np.array_equal(a[i, j], a1)
    only = qc.trajectory_eval_many(traj, tt, omega=False, alpha=False)  # q alone
    assert np.array_equal(only, q)
    with pytest.raises(TypeError, match="qc_trajectory"):
        qc.trajectory_eval_many("traj", tt)
    traj.close()
    with pytest.raises(TypeError, match="closed"):
        qc.trajectory_eval_many(traj, tt)
