# SPDX-License-Identifier: MIT
"""The swing-twist decomposition through the binding."""
import numpy as np

import quatcalc as qc
from conftest import unit


def test_swing_twist(rng):
    q = unit(rng, 200)
    axis = rng.normal(size=(200, 3))
    swing, twist = qc.swing_twist(q, axis)                       # qc_swing_twist_n
    p = qc.compose(swing, twist)
    d = np.minimum(np.linalg.norm(p - q, axis=1), np.linalg.norm(p + q, axis=1))
    assert d.max() < 1e-15
    u = axis / np.linalg.norm(axis, axis=1, keepdims=True)
    assert np.max(np.abs(np.cross(twist[:, 1:], u))) < 1e-15     # twist about the axis
    assert np.max(np.abs(np.sum(swing[:, 1:] * u, axis=1))) < 1e-15  # swing perpendicular
    assert np.all(twist[:, 0] >= 0)
    s1, t1 = qc.swing_twist_n(q, axis)
    assert np.array_equal(s1, swing) and np.array_equal(t1, twist)
    s, t = qc.swing_twist([0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0])  # the singular case
    assert np.array_equal(t, [1.0, 0, 0, 0]) and np.array_equal(s, [0.0, 1.0, 0, 0])
