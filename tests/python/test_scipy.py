# SPDX-License-Identifier: MIT
"""quatcalc against SciPy's Rotation on random data, for every conversion and operation both
offer (SciPy is the independent reference; skipped without SciPy). SciPy stores quaternions
scalar-last (x, y, z, w); quatcalc.to_scipy / from_scipy reorder, nothing else: both are
active Hamilton rotations."""
import numpy as np
import pytest

import quatcalc as qc
from conftest import needs, unit

scipy_rot = pytest.importorskip("scipy.spatial.transform")
Rotation, Slerp = scipy_rot.Rotation, scipy_rot.Slerp
N = 500
TOL = 1e-13


@pytest.fixture
def q(rng):
    return unit(rng, N)


def same_rotation(a, b, tol=TOL):
    """Same rotations up to the sign of each quaternion."""
    d = np.minimum(np.linalg.norm(a - b, axis=-1), np.linalg.norm(a + b, axis=-1))
    return np.max(d) <= tol


def test_quat_order(q):
    r = qc.to_scipy(q)
    assert np.allclose(r.as_quat(), np.roll(q, -1, axis=1), rtol=0, atol=1e-15)
    assert np.allclose(qc.from_scipy(r), q, rtol=0, atol=1e-15)
    assert np.array_equal(qc.from_scalar_last(qc.to_scalar_last(q)), q)
    assert np.array_equal(qc.to_scalar_last(np.array([1., 2, 3, 4])), [2, 3, 4, 1])


@needs("qc_to_matrix_n", "qc_from_matrix_n")
def test_matrix(q):
    R = qc.to_matrix(q)
    assert np.max(np.abs(R - qc.to_scipy(q).as_matrix())) <= TOL
    Rs = Rotation.random(N, random_state=3)
    assert same_rotation(qc.from_matrix(Rs.as_matrix()), qc.from_scipy(Rs))


@needs("qc_expmap_n", "qc_logmap_n")
def test_rotvec(q, rng):
    v = rng.normal(size=(N, 3)) * rng.uniform(0, 3, size=(N, 1))
    assert same_rotation(qc.expmap(v), qc.from_scipy(Rotation.from_rotvec(v)))
    assert np.max(np.abs(qc.logmap(q) - qc.to_scipy(q).as_rotvec())) <= 1e-12
    # axis-angle: SciPy's magnitude is the angle
    for i in range(20):
        axis, angle = qc.to_axis_angle(q[i])
        assert abs(angle - qc.to_scipy(q[i]).magnitude()) <= 1e-12
        assert np.allclose(axis * angle, qc.to_scipy(q[i]).as_rotvec(), atol=1e-12)


@needs("qc_rotate_n", "qc_rotate_inverse_n", "qc_compose_n", "qc_inverse_n")
def test_apply_compose_inverse(q, rng):
    v = rng.normal(size=(N, 3))
    r = qc.to_scipy(q)
    assert np.max(np.abs(qc.rotate(q, v) - r.apply(v))) <= TOL * 10
    assert np.max(np.abs(qc.rotate_inverse(q, v) - r.inv().apply(v))) <= TOL * 10
    p = np.roll(q, 1, axis=0)
    # SciPy's r1 * r2 applies r2 first, like quatcalc's q p
    assert same_rotation(qc.compose(q, p), qc.from_scipy(r * qc.to_scipy(p)))
    assert same_rotation(qc.inverse(q), qc.from_scipy(r.inv()))
    one = np.array([1., 0, 0, 0])
    for i in range(20):
        assert abs(qc.angular_distance(one, q[i]) - r[i].magnitude()) <= 1e-12
        assert abs(qc.angular_distance(q[i], p[i]) - (r[i].inv() * qc.to_scipy(p[i])).magnitude()) <= 1e-12


@needs("qc_slerp", "qc_slerp_n_scalar")
def test_slerp(q):
    p = np.roll(q, 1, axis=0)
    for eta in (0.0, 0.25, 0.5, 0.9, 1.0):
        ours = qc.slerp(q, p, eta)
        theirs = np.array([qc.from_scipy(Slerp([0, 1], qc.to_scipy(np.stack([q[i], p[i]])))(eta))
                           for i in range(50)])
        assert same_rotation(ours[:50], theirs, 1e-12)


@needs("qc_boxplus")
def test_boxplus_is_body_frame(q, rng):
    # q (+) v = q Exp(v): in SciPy terms r * Rotation.from_rotvec(v) (right perturbation)
    v = rng.normal(size=(N, 3)) * 0.3
    assert same_rotation(qc.boxplus(q, v), qc.from_scipy(qc.to_scipy(q) * Rotation.from_rotvec(v)))


@needs("qc_normalize_n", "qc_canonicalize")
def test_normalize_and_canonical(rng):
    # SciPy normalises in from_quat; quatcalc's normalize is the same map
    x = rng.normal(size=(N, 4)) * rng.uniform(0.1, 10, size=(N, 1))
    ours = qc.normalize(x)
    theirs = qc.from_scipy(Rotation.from_quat(qc.to_scalar_last(x)))
    assert same_rotation(ours, theirs, 1e-15)
    c = np.array([qc.canonicalize(q) for q in ours[:50]])
    assert np.all(c[:, 0] >= 0) and same_rotation(c, theirs[:50], 1e-15)
