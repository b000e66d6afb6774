# SPDX-License-Identifier: MIT
"""Conversions to the conventions people come from. Only reordering, no math: quatcalc stores
w, x, y, z (scalar first); SciPy, Eigen's coeffs(), ROS and JPL-style code store x, y, z, w.
Both describe the same active Hamilton rotation, so reordering is all SciPy needs (a JPL
quaternion also needs its vector part negated: see docs/conventions.md)."""
import numpy as np


def to_scalar_last(q):
    """[w, x, y, z] -> [x, y, z, w], for (4,) or (n, 4) arrays (new array)."""
    q = np.asarray(q, dtype=np.float64)
    return np.concatenate([q[..., 1:4], q[..., 0:1]], axis=-1)


def from_scalar_last(q):
    """[x, y, z, w] -> [w, x, y, z], for (4,) or (n, 4) arrays (new array)."""
    q = np.asarray(q, dtype=np.float64)
    return np.concatenate([q[..., 3:4], q[..., 0:3]], axis=-1)


def to_scipy(q):
    """A scipy.spatial.transform.Rotation of the quaternion(s) q (w, x, y, z)."""
    from scipy.spatial.transform import Rotation
    return Rotation.from_quat(to_scalar_last(q))


def from_scipy(rotation):
    """The quaternion(s) (w, x, y, z) of a scipy Rotation, (4,) or (n, 4)."""
    return from_scalar_last(rotation.as_quat())
