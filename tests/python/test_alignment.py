# SPDX-License-Identifier: MIT
"""Rotations from vectors through the binding. Wahba / Kabsch against SciPy's
Rotation.align_vectors (SciPy 1.10's align_vectors(a, b) maps its b onto its a, so quatcalc's
align_vectors(a, b, w), which maps a onto b, is SciPy's align_vectors(b, a)), its rssd
(sqrt(2 loss)) and sensitivity matrix (quatcalc's cov = R^T S R / mean(w): SciPy's error is a
left perturbation in frame A, scaled by the harmonic mean of the variances), and against a
Kabsch SVD in numpy. The shortest arc against its defining properties."""
import numpy as np
import pytest

import quatcalc as qc
from conftest import unit

scipy_rot = pytest.importorskip("scipy.spatial.transform")
Rotation = scipy_rot.Rotation


def kabsch(a, b, w):
    """The SVD reference: R maximising tr(R^T B), B = sum w b a^T."""
    B = (w[:, None] * b).T @ a
    U, _, Vt = np.linalg.svd(B)
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(U @ Vt))])
    return U @ D @ Vt


def test_against_scipy_and_svd(rng):
    for _ in range(50):
        n = rng.integers(3, 30)
        a = rng.normal(size=(n, 3))
        r = Rotation.random(random_state=rng.integers(1 << 30))
        b = r.apply(a) + 0.05 * rng.normal(size=(n, 3))
        w = rng.uniform(0.1, 3.0, size=n)
        q, loss, cov, unique = qc.align_vectors(a, b, w)
        assert unique == 1 and q[0] >= 0
        R = qc.to_matrix(q)
        assert np.max(np.abs(R - kabsch(a, b, w))) < 1e-13
        est, rssd, sens = Rotation.align_vectors(b, a, weights=w, return_sensitivity=True)
        assert np.max(np.abs(est.as_matrix() - R)) < 1e-13       # SciPy: its b (our a) onto its a
        assert abs(rssd ** 2 / 2 - loss) < 1e-12 * (1 + loss)
        assert np.allclose(cov, R.T @ sens @ R / np.mean(w), rtol=1e-9, atol=1e-15)
        # the other direction is the inverse rotation
        inv, _ = Rotation.align_vectors(a, b, weights=w)
        assert np.max(np.abs(inv.as_matrix() - R.T)) < 1e-13


def test_degenerate_sets(rng):
    a = rng.normal(size=(1, 3))
    b = rng.normal(size=(1, 3))
    q, loss, unique = qc.align_vectors(a, b, np.ones(1), cov=False)
    assert unique == 0 and np.array_equal(q, qc.rotation_between_vectors(a[0], b[0]))
    with pytest.raises(qc.DomainError):
        qc.align_vectors(a, b, np.ones(1))   # the covariance is infinite about the free axis
    u, v = rng.normal(size=3), rng.normal(size=3)
    k = rng.uniform(-2, 2, size=6)
    q, _, unique = qc.align_vectors(np.outer(k, u), np.outer(2 * k, v), np.ones(6), cov=False)
    assert unique == 0
    assert np.allclose(q, qc.rotation_between_vectors(u, v), atol=1e-14)
    with pytest.raises(qc.TooFewSamplesError):
        qc.align_vectors(a, b, np.zeros(1))


def test_shortest_arc(rng):
    a = rng.normal(size=(100, 3)) * 10.0 ** rng.uniform(-100, 100, size=(100, 1))
    b = rng.normal(size=(100, 3))
    q = qc.rotation_between_vectors(a, b)                     # qc_rotation_between_vectors_n
    ra = qc.rotate(q, a / np.linalg.norm(a, axis=1, keepdims=True))
    assert np.max(np.abs(ra - b / np.linalg.norm(b, axis=1, keepdims=True))) < 1e-15
    ang = np.arccos(np.clip(np.sum(a * b, axis=1) / np.linalg.norm(a, axis=1) / np.linalg.norm(b, axis=1), -1, 1))
    assert np.allclose(2 * np.arctan2(np.linalg.norm(q[:, 1:], axis=1), q[:, 0]), ang, atol=1e-7)
    assert np.array_equal(qc.rotation_between_vectors_n(a, b), q)
    x = np.array([1.0, 2.0, 3.0])
    h = qc.rotation_between_vectors(x, -x)   # opposite: the documented perpendicular axis
    axis = np.cross(x, [1.0, 0, 0])
    assert np.allclose(h, np.r_[0.0, axis / np.linalg.norm(axis)], atol=1e-16)
