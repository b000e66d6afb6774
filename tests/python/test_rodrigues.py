# SPDX-License-Identifier: MIT
"""Modified Rodrigues parameters and Gibbs vectors through the binding, against SciPy's
Rotation.as_mrp / from_mrp (SciPy returns the set with |sigma| <= 1: QC_MRP_SHORTEST) and the
axis-angle definitions; Jacobians and kinematics."""
import numpy as np
import pytest

import quatcalc as qc
from conftest import unit

scipy_rot = pytest.importorskip("scipy.spatial.transform")
Rotation = scipy_rot.Rotation


def test_mrp_against_scipy(rng):
    q = unit(rng, 500)
    s = qc.to_mrp(q, qc.QC_MRP_SHORTEST)
    assert np.allclose(s, qc.to_scipy(q).as_mrp(), atol=1e-15)
    back = qc.from_mrp(s)
    assert np.allclose(qc.from_scipy(Rotation.from_mrp(s)), back, atol=1e-15)
    negative = q * -np.sign(q[:, :1])  # the representatives with q0 < 0: the shadow set
    shadow = qc.to_mrp(negative, qc.QC_MRP_AS_GIVEN)
    assert np.allclose(shadow, qc.mrp_shadow(s), rtol=1e-14, atol=0)
    assert np.allclose(qc.mrp_shadow_n(s), qc.mrp_shadow(s))
    assert np.array_equal(qc.to_mrp_n(q, qc.QC_MRP_SHORTEST), s)
    assert np.array_equal(qc.from_mrp_n(s), back)


def test_gibbs(rng):
    q = unit(rng, 200)
    g = qc.to_gibbs(q)
    axis, angle = np.array([qc.to_axis_angle(x)[0] for x in q]), np.array([qc.to_axis_angle(x)[1] for x in q])
    assert np.allclose(g, axis * np.tan(angle / 2)[:, None], rtol=1e-12)
    d = qc.from_gibbs(g) - q * np.sign(q[:, :1])  # q0 > 0
    assert np.max(np.abs(d)) < 1e-15
    assert np.array_equal(qc.to_gibbs_n(q), g) and np.array_equal(qc.from_gibbs_n(g), qc.from_gibbs(g))
    with pytest.raises(qc.DomainError):
        qc.to_gibbs([0.0, 0.0, 1.0, 0.0])


def test_jacobians_and_kinematics(rng):
    q = qc.canonicalize(unit(rng))
    s = qc.to_mrp(q, qc.QC_MRP_SHORTEST)
    J = qc.jacobian_to_mrp(q, qc.QC_MRP_SHORTEST)
    Jf = qc.jacobian_from_mrp(s)
    assert np.allclose(J @ Jf, np.eye(3), atol=1e-14)
    w = rng.normal(size=3)
    sd = qc.mrp_rate_from_body_rate(s, w)
    B = (1 - s @ s) * np.eye(3) + 2 * qc.hat(s) + 2 * np.outer(s, s)
    assert np.allclose(sd, B @ w / 4, atol=1e-15)
    assert np.allclose(qc.body_rate_from_mrp_rate(s, sd), w, atol=1e-14)
