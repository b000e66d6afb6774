# SPDX-License-Identifier: MIT
"""Random rotations through the binding: the generator's reproducibility (element i does not
depend on n or on the split), Shoemake's map of numpy's uniforms, the concentrated variant;
a light statistical check (tests/random has the 1e6-sample tests)."""
import numpy as np
import pytest

import quatcalc as qc


def test_stream():
    q = qc.random_rotation_n(1000, 42, 10)
    assert q.shape == (1000, 4) and np.allclose(np.linalg.norm(q, axis=1), 1, atol=3e-16)
    parts = np.vstack([qc.random_rotation_n(300, 42, 10), qc.random_rotation_n(700, 42, 310)])
    assert np.array_equal(parts, q)
    assert np.array_equal(qc.random_rotation(42, 10 + 123), q[123])
    mean = qc.normalize(np.array([1.0, 2, 3, 4]))
    near = qc.random_rotation_near_n(1000, 7, 0, mean, 0.05)
    assert np.array_equal(qc.random_rotation_near(7, 999, mean, 0.05), near[999])
    d = qc.boxminus(near, np.broadcast_to(mean, near.shape).copy())
    assert abs(np.std(d) - 0.05) < 0.005
    with pytest.raises(qc.InvalidArgumentError):
        qc.random_rotation_near(1, 2, mean, -0.1)


def test_uniform_from_caller_uniforms():
    u = np.random.default_rng(3).uniform(size=(20000, 3))
    q = qc.uniform_rotation(u)                                  # qc_uniform_rotation_n
    assert np.array_equal(q, qc.uniform_rotation_n(u))
    theta = 2 * np.arctan2(np.linalg.norm(q[:, 1:], axis=1), np.abs(q[:, 0]))
    x = np.sort((theta - np.sin(theta)) / np.pi)
    D = np.max(np.abs(x - (np.arange(1, len(x) + 1) - 0.5) / len(x)))
    assert np.sqrt(len(x)) * D < 1.95                            # Kolmogorov-Smirnov, 0.1 %
    with pytest.raises(qc.DomainError):
        qc.uniform_rotation([0.5, 1.5, 0.2])
