# SPDX-License-Identifier: MIT
"""Euler and Tait-Bryan angles through the binding, against SciPy's Rotation (all 24
conventions: quatcalc's QC_EULER_INTRINSIC_ABC is SciPy's "ABC", QC_EULER_EXTRINSIC_ABC its
"abc"), including SciPy's gimbal-lock convention at exact lock (third angle 0), batches, the
matrix forms, Jacobians and rate maps."""
import warnings

import numpy as np
import pytest

import quatcalc as qc
from conftest import unit

scipy_rot = pytest.importorskip("scipy.spatial.transform")
Rotation = scipy_rot.Rotation
NAMES = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]


def scipy_seq(code):
    return NAMES[code % 12] if code < 12 else NAMES[code % 12].lower()


def wrap(x):
    return (x + np.pi) % (2 * np.pi) - np.pi


@pytest.mark.parametrize("code", range(24))
def test_against_scipy(code, rng):
    q = unit(rng, 300)
    ours = qc.to_euler(code, q, gimbal=False)        # gimbal flags not wanted: NULL
    theirs = qc.to_scipy(q).as_euler(scipy_seq(code))
    assert np.max(np.abs(wrap(ours - theirs))) < 1e-12
    back = qc.from_euler(code, ours)
    ref = qc.from_scipy(Rotation.from_euler(scipy_seq(code), ours))
    d = np.minimum(np.linalg.norm(back - ref, axis=1), np.linalg.norm(back + ref, axis=1))
    assert d.max() < 1e-15
    R = qc.matrix_from_euler(code, ours)
    assert np.max(np.abs(R - Rotation.from_euler(scipy_seq(code), ours).as_matrix())) < 1e-15
    assert np.max(np.abs(wrap(qc.matrix_to_euler(code, R, gimbal=False) - ours))) < 1e-12
    angles, gimbal = qc.to_euler(code, q[0])
    assert gimbal in (0, 1) and np.allclose(angles, ours[0])


@pytest.mark.parametrize("code", [c for c in range(24) if NAMES[c % 12][0] == NAMES[c % 12][2]])
def test_gimbal_convention_matches_scipy(code, rng):
    """Exact gimbal lock (proper sequences, middle angle 0): both set the third angle to 0."""
    for a, c in rng.uniform(-np.pi, np.pi, size=(20, 2)):
        q = qc.from_euler(code, [a, 0.0, c])
        ours, gimbal = qc.to_euler(code, q)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # SciPy warns about gimbal lock
            theirs = qc.to_scipy(q).as_euler(scipy_seq(code))
        assert gimbal == 1 and ours[2] == 0.0 and theirs[2] == 0.0
        assert abs(wrap(ours[0] - theirs[0])) < 1e-12 and abs(ours[1] - theirs[1]) < 1e-12


def test_yaw_pitch_roll_example():
    """docs/conventions.md's example: yaw 30, pitch 20, roll 10 degrees."""
    ypr = np.radians([30.0, 20.0, 10.0])
    q = qc.from_euler(qc.QC_EULER_INTRINSIC_ZYX, ypr)
    assert np.allclose(q, qc.from_scipy(Rotation.from_euler("ZYX", ypr)), atol=1e-15)
    assert np.allclose(q, qc.from_scipy(Rotation.from_euler("xyz", ypr[::-1])), atol=1e-15)
    angles, gimbal = qc.to_euler(qc.QC_EULER_INTRINSIC_ZYX, q)
    assert np.allclose(np.degrees(angles), [30, 20, 10], atol=1e-12) and gimbal == 0


def test_jacobians_and_rates(rng):
    code = qc.QC_EULER_INTRINSIC_ZYX
    t = np.array([0.4, -0.3, 1.1])
    J = qc.jacobian_from_euler(code, t)
    q = qc.from_euler(code, t)
    Ji = qc.jacobian_to_euler(code, q)
    assert np.allclose(Ji @ J, np.eye(3), atol=1e-13)
    rates = rng.normal(size=3)
    wb = qc.angular_velocity_from_euler_rates(code, qc.QC_FRAME_BODY, t, rates)
    ww = qc.angular_velocity_from_euler_rates(code, qc.QC_FRAME_WORLD, t, rates)
    assert np.allclose(wb, J @ rates, atol=1e-15)
    assert np.allclose(ww, qc.rotate(q, wb), atol=1e-15)
    assert np.allclose(qc.euler_rates_from_angular_velocity(code, qc.QC_FRAME_WORLD, t, ww), rates, atol=1e-13)
    assert qc.euler_gimbal_tolerance() == 1e-6
    with pytest.raises(qc.DomainError):
        qc.euler_rates_from_angular_velocity(code, qc.QC_FRAME_BODY, [0.1, np.pi / 2, 0.2], ww)
    with pytest.raises(qc.InvalidArgumentError):
        qc.from_euler(24, t)


def test_batch_forms(rng):
    t = rng.uniform(-1, 1, size=(50, 3))
    q = qc.from_euler_n(qc.QC_EULER_EXTRINSIC_ZXZ, t)
    assert q.shape == (50, 4)
    assert np.array_equal(qc.to_euler_n(qc.QC_EULER_EXTRINSIC_ZXZ, q), qc.to_euler(qc.QC_EULER_EXTRINSIC_ZXZ, q)[0])
    R = qc.matrix_from_euler_n(qc.QC_EULER_EXTRINSIC_ZXZ, t)
    assert np.allclose(qc.matrix_to_euler_n(qc.QC_EULER_EXTRINSIC_ZXZ, R),
                       qc.to_euler_n(qc.QC_EULER_EXTRINSIC_ZXZ, q), atol=1e-12)
