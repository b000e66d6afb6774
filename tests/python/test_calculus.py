# SPDX-License-Identifier: MIT
"""SO(3) calculus through the binding, against an independent numpy reference written here
(Hamilton product, Exp, Log of docs/math.md) and central finite differences through (+)/(-):
circle operators, slerp, hat/vee, every Jacobian and its combined _j form, raw-coordinate
Jacobians and the rate rules."""
import numpy as np
import pytest

import quatcalc as qc
from conftest import unit

H = 1e-6          # FD step: error O(h^2) ~ 1e-12 against rounding O(eps/h) ~ 1e-10
TOL = 2e-8


def mul(q, p):
    w0, v0, w1, v1 = q[0], q[1:], p[0], p[1:]
    return np.concatenate([[w0 * w1 - v0 @ v1], w0 * v1 + w1 * v0 + np.cross(v0, v1)])


def conj(q):
    return np.array([q[0], -q[1], -q[2], -q[3]])


def Exp(v):
    t = np.linalg.norm(v)
    if t == 0:
        return np.array([1.0, 0, 0, 0])
    return np.concatenate([[np.cos(t / 2)], np.sin(t / 2) * v / t])


def Log(q):
    q = q if q[0] >= 0 else -q
    n = np.linalg.norm(q[1:])
    return np.zeros(3) if n == 0 else 2 * np.arctan2(n, q[0]) * q[1:] / n


def rot(q):
    return np.array([mul(mul(q, np.concatenate([[0], e])), conj(q))[1:] for e in np.eye(3)]).T


def plus(q, d):
    return mul(q, Exp(d))


def minus(q, p):
    return Log(mul(conj(p), q))


def fd(f, x, kind):
    """Central differences of f at x along 3 tangent directions: kind 'q' perturbs a rotation
    by (+), 'v' a vector additively; the result is compared through (-) or plainly."""
    cols = []
    for k in range(3):
        d = np.zeros(3)
        d[k] = H
        xp, xm = (plus(x, d), plus(x, -d)) if kind == "q" else (x + d, x - d)
        fp, fm = f(xp), f(xm)
        cols.append(minus(fp, fm) / (2 * H) if fp.shape == (4,) else (fp - fm) / (2 * H))
    return np.array(cols).T


@pytest.fixture
def qs(rng):
    return unit(rng), unit(rng), rng.normal(size=3) * 0.8


def test_operators(qs):
    q, p, v = qs
    assert np.allclose(qc.boxplus(q, v), plus(q, v), atol=1e-15)
    assert np.allclose(qc.boxminus(q, p), minus(q, p), atol=1e-14)
    r = qc.boxplus(p, qc.boxminus(q, p))        # p (+) (q (-) p) = +-q
    assert np.allclose(r * np.sign(r[0]), q * np.sign(q[0]), atol=1e-14)
    assert np.allclose(qc.between(q, p), mul(conj(q), p), atol=1e-15)
    for eta in (-0.3, 0.0, 0.4, 1.0, 1.7):   # extrapolation allowed
        ref = plus(q, eta * minus(p, q))
        assert np.allclose(qc.slerp(q, p, eta), ref, atol=1e-14)
    assert np.array_equal(qc.slerp(q, p, 0.0), q)
    assert np.allclose(qc.pow_unit(q, 0.5), Exp(0.5 * Log(q)), atol=1e-15)
    M = qc.hat(v)
    assert np.allclose(M @ p[1:], np.cross(v, p[1:]), atol=1e-15)
    assert np.allclose(qc.vee(M), v, atol=0)
    assert np.allclose(qc.adjoint(q), rot(q), atol=1e-15)


JACOBIANS = [
    # name, inputs builder, the functions of each differentiable argument, kinds
    ("compose", lambda q, p, v: (q, p), [lambda x, a: mul(x, a[1]), lambda x, a: mul(a[0], x)], "qq"),
    ("inverse", lambda q, p, v: (q,), [lambda x, a: conj(x)], "q"),
    ("between", lambda q, p, v: (q, p), [lambda x, a: mul(conj(x), a[1]),
                                         lambda x, a: mul(conj(a[0]), x)], "qq"),
    ("rotate", lambda q, p, v: (q, v), [lambda x, a: rot(x) @ a[1], lambda x, a: rot(a[0]) @ x], "qv"),
    ("rotate_inverse", lambda q, p, v: (q, v), [lambda x, a: rot(x).T @ a[1],
                                                lambda x, a: rot(a[0]).T @ x], "qv"),
    ("expmap", lambda q, p, v: (v,), [lambda x, a: Exp(x)], "v"),
    ("logmap", lambda q, p, v: (q,), [lambda x, a: Log(x)], "q"),
    ("boxplus", lambda q, p, v: (q, v), [lambda x, a: plus(x, a[1]), lambda x, a: plus(a[0], x)], "qv"),
    ("boxminus", lambda q, p, v: (q, p), [lambda x, a: minus(x, a[1]), lambda x, a: minus(a[0], x)], "qq"),
]


# the C functions the parametrised test calls: qc_jacobian_<name> and qc_<name>_j
COVERS = ["qc_jacobian_compose", "qc_jacobian_inverse", "qc_jacobian_between",
          "qc_jacobian_rotate", "qc_jacobian_rotate_inverse", "qc_jacobian_expmap",
          "qc_jacobian_logmap", "qc_jacobian_boxplus", "qc_jacobian_boxminus",
          "qc_compose_j", "qc_inverse_j", "qc_between_j", "qc_rotate_j", "qc_rotate_inverse_j",
          "qc_expmap_j", "qc_logmap_j", "qc_boxplus_j", "qc_boxminus_j"]


def test_covers_is_the_parametrised_list():
    assert sorted(COVERS) == sorted(["qc_jacobian_%s" % j[0] for j in JACOBIANS] +
                                    ["qc_%s_j" % j[0] for j in JACOBIANS])


@pytest.mark.parametrize("name,build,fs,kinds", JACOBIANS, ids=[j[0] for j in JACOBIANS])
def test_jacobians_against_finite_differences(name, build, fs, kinds, qs):
    args = build(*qs)
    Js = getattr(qc, "jacobian_" + name)(*args)
    Js = Js if isinstance(Js, tuple) else (Js,)
    for J, f, kind, i in zip(Js, fs, kinds, range(len(fs))):
        ref = fd(lambda x: f(x, args), args[i], kind)
        assert J.shape == (3, 3)
        assert np.max(np.abs(J - ref)) <= TOL, (name, i)
    # the combined form: value and the same Jacobians in one call
    both = getattr(qc, name + "_j")(*args)
    assert np.array_equal(both[0], getattr(qc, name)(*args))
    for a, b in zip(both[1:], Js):
        assert np.array_equal(a, b)


def test_slerp_and_pow_jacobians(qs):
    q, p, v = qs
    eta = 0.35
    J1, J2, de = qc.jacobian_slerp(q, p, eta)
    assert np.max(np.abs(J1 - fd(lambda x: plus(x, eta * minus(p, x)), q, "q"))) <= TOL
    assert np.max(np.abs(J2 - fd(lambda x: plus(q, eta * minus(x, q)), p, "q"))) <= TOL
    assert np.allclose(de, minus(p, q), atol=1e-14)
    out, K1, K2, de2 = qc.slerp_j(q, p, eta)
    assert np.array_equal(K1, J1) and np.array_equal(de2, de)
    t = 0.6
    Jq, dt = qc.jacobian_pow_unit(q, t)
    assert np.max(np.abs(Jq - fd(lambda x: Exp(t * Log(x)), q, "q"))) <= TOL
    assert np.allclose(dt, Log(q), atol=1e-14)
    assert np.array_equal(qc.pow_unit_j(q, t)[1], Jq)


def test_exp_jacobians(qs):
    q, p, v = qs
    Jr = qc.right_jacobian(v)
    assert np.max(np.abs(Jr - fd(lambda x: Exp(x), v, "v"))) <= TOL
    assert np.allclose(qc.left_jacobian(v), Jr.T, atol=1e-15)
    assert np.allclose(Jr @ qc.right_jacobian_inverse(v), np.eye(3), atol=1e-14)
    assert np.allclose(qc.left_jacobian(v) @ qc.left_jacobian_inverse(v), np.eye(3), atol=1e-14)
    assert np.allclose(qc.left_jacobian(v), rot(Exp(v)) @ Jr, atol=1e-14)   # J_l = R(Exp v) J_r


def test_raw_jacobians(qs):
    q, p, v = qs
    Jp = qc.plus_jacobian_raw(q)
    assert Jp.shape == (4, 3)
    assert np.allclose(Jp, 0.5 * np.array([mul(q, np.concatenate([[0], e])) for e in np.eye(3)]).T,
                       atol=1e-16)
    Jm = qc.minus_jacobian_raw(q)
    assert Jm.shape == (3, 4) and np.allclose(Jm @ Jp, np.eye(3), atol=1e-15)
    Jq, Jpp = qc.jacobian_compose_raw(q, p)
    E = np.eye(4)
    assert np.allclose(Jq, np.array([mul(e, p) for e in E]).T, atol=1e-16)   # bilinear
    assert np.allclose(Jpp, np.array([mul(q, e) for e in E]).T, atol=1e-16)
    g = np.array([0.3, -0.2, 0.5, 0.1])
    for fn, ref in ((qc.jacobian_exp_raw, qc.exp), (qc.jacobian_log_raw, qc.log)):
        J = fn(g)
        num = np.array([(ref(g + 1e-7 * e) - ref(g - 1e-7 * e)) / 2e-7 for e in E]).T
        assert np.max(np.abs(J - num)) <= 1e-7
    J, dt = qc.jacobian_pow_raw(g, 1.5)
    num = np.array([(qc.pow(g + 1e-7 * e, 1.5) - qc.pow(g - 1e-7 * e, 1.5)) / 2e-7 for e in E]).T
    assert np.max(np.abs(J - num)) <= 1e-7
    assert np.max(np.abs(dt - (qc.pow(g, 1.5 + 1e-7) - qc.pow(g, 1.5 - 1e-7)) / 2e-7)) <= 1e-7


def test_rates(qs):
    q, p, v = qs
    w1, w2 = np.array([0.3, -0.1, 0.7]), np.array([-0.4, 0.2, 0.1])
    assert np.allclose(qc.rate_compose(p, w1, w2), rot(p).T @ w1 + w2, atol=1e-15)
    assert np.allclose(qc.rate_inverse(q, w1), -rot(q) @ w1, atol=1e-15)
    assert np.allclose(qc.rate_between(q, p, w1, w2), w2 - rot(mul(conj(q), p)).T @ w1, atol=1e-15)
    assert np.allclose(qc.rate_boxminus_group(q, p, w1, w2), qc.rate_between(p, q, w2, w1), atol=1e-15)
    # d/dt (q(t) (-) p(t)) by finite differences of q(t) = q Exp(w1 t), p(t) = p Exp(w2 t)
    dt = 1e-6
    num = (minus(plus(q, w1 * dt), plus(p, w2 * dt)) - minus(plus(q, -w1 * dt), plus(p, -w2 * dt))) / (2 * dt)
    assert np.allclose(qc.rate_boxminus(q, p, w1, w2), num, atol=1e-8)
    qd = qc.qdot_from_body_rate(q, w1)
    assert np.allclose(qd, 0.5 * mul(q, np.concatenate([[0], w1])), atol=1e-16)
    assert np.allclose(qc.body_rate_from_qdot(q, qd), w1, atol=1e-15)
    assert np.allclose(qc.world_rate_from_body(q, w1), rot(q) @ w1, atol=1e-15)
    assert np.allclose(qc.body_rate_from_world(q, rot(q) @ w1), w1, atol=1e-15)


def test_errors(qs):
    q, p, v = qs
    with pytest.raises(qc.NotUnitError):
        qc.jacobian_boxplus(2 * q, v)
    J = np.full((3, 3), 5.0)
    with pytest.raises(qc.NotFiniteError):
        qc.jacobian_expmap(np.array([np.nan, 0, 0]), out=J)
    assert np.all(J == 5.0)
