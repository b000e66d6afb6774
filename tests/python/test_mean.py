# SPDX-License-Identifier: MIT
"""Rotation averages through the binding: the chordal mean against SciPy's Rotation.mean (the
same weighted eigenvector method), sign invariance; the Karcher mean against the two-rotation
closed form and its stationarity; the dispersion."""
import numpy as np
import pytest

import quatcalc as qc
from conftest import unit

scipy_rot = pytest.importorskip("scipy.spatial.transform")
Rotation = scipy_rot.Rotation


def test_chordal_against_scipy(rng):
    for _ in range(30):
        n = rng.integers(2, 40)
        q = qc.boxplus(unit(rng), rng.normal(size=(n, 3)) * 0.5)
        w = rng.uniform(0.1, 2, size=n)
        m = qc.mean_chordal(q * rng.choice([-1.0, 1.0], size=(n, 1)), w)
        ref = qc.from_scipy(qc.to_scipy(q).mean(weights=w))
        assert min(np.linalg.norm(m - ref), np.linalg.norm(m + ref)) < 1e-12
        assert m[0] >= 0


def test_karcher(rng):
    q = unit(rng, 2)
    w = np.array([1.0, 3.0])
    m, cov = qc.mean_karcher(q, w, 1e-15, 100)
    s = qc.canonicalize(qc.slerp(q[0], q[1], 0.75))
    assert np.allclose(m, s, atol=2e-15)
    q = qc.boxplus(unit(rng), rng.normal(size=(25, 3)) * 0.4)
    w = rng.uniform(0.1, 2, size=25)
    m, cov = qc.mean_karcher(q, w, 1e-14, 50)
    r = qc.boxminus(q, np.broadcast_to(m, q.shape).copy())
    assert np.linalg.norm(w @ r) < 1e-12
    assert np.allclose(cov, (w[:, None] * r).T @ r / w.sum(), atol=1e-15)
    m2 = qc.mean_karcher(q, w, 1e-14, 50, cov=False)  # the dispersion not wanted: NULL
    assert np.array_equal(m2, m)
    with pytest.raises(qc.NotConvergedError):
        qc.mean_karcher(q, w, 1e-16, 1)
