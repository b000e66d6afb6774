# SPDX-License-Identifier: MIT
"""quatcalc.fast: the qc_fast_* functions under the accurate names. Each name reaches its C
function (single and batch shapes), results stay within the tier's bounds of the accurate
functions' (which are within about 1 u of the truth), errors raise like the accurate ones."""
import numpy as np
import pytest

import quatcalc as qc
from quatcalc import fast
from conftest import unit

U = 2.0 ** -53


def test_names_are_the_fast_functions():
    assert set(fast.__all__) == {k[5:] for k in qc.__all__ if k.startswith("fast_")}
    assert fast.compose is qc.fast_compose
    assert fast.rotate_n is qc.fast_rotate_n
    assert "slerp_j" not in fast.__all__  # only what the tier has


@pytest.mark.parametrize("name,args,bound", [
    ("compose", lambda q, p, v: (q, p), 4),
    ("between", lambda q, p, v: (q, p), 5),
    ("rotate", lambda q, p, v: (q, v), 6),
    ("rotate_inverse", lambda q, p, v: (q, v), 6),
    ("to_matrix", lambda q, p, v: (q,), 5),
    ("normalize", lambda q, p, v: (3.0 * q,), 5),
    ("expmap", lambda q, p, v: (v,), 6),
    ("logmap", lambda q, p, v: (q,), 6),
    ("boxplus", lambda q, p, v: (q, v), 6),
    ("boxminus", lambda q, p, v: (q, p), 7),
])
def test_close_to_the_accurate_tier(rng, name, args, bound):
    q, p, v = unit(rng, 200), unit(rng, 200), rng.normal(size=(200, 3))
    a = args(q, p, v)
    got, ref = getattr(fast, name)(*a), getattr(qc, name)(*a)
    assert got.shape == ref.shape
    scale = np.linalg.norm(v, axis=1) if name.startswith("rotate") else 1.0
    if name in ("logmap", "boxminus"):  # rotation vectors: relative, absolute below 1 rad
        scale = np.maximum(np.linalg.norm(ref, axis=1), 1.0)
    err = np.linalg.norm((got - ref).reshape(200, -1), axis=1) / scale
    assert err.max() <= bound * U
    # the batch call gives the single calls' bits
    single = np.array([getattr(fast, name)(*[x[i] for x in a]) for i in range(200)])
    assert np.array_equal(single, got)


def test_errors_like_the_accurate_tier():
    with pytest.raises(qc.QuatcalcError) as e_fast:
        fast.rotate(np.array([2.0, 0, 0, 0]), np.array([1.0, 0, 0]))
    with pytest.raises(qc.QuatcalcError) as e_acc:
        qc.rotate(np.array([2.0, 0, 0, 0]), np.array([1.0, 0, 0]))
    assert type(e_fast.value) is type(e_acc.value)
    assert "qc_fast_rotate" in str(e_fast.value)


@pytest.mark.parametrize("name", ["compose_j", "rotate_j"])
def test_jacobian_forms(rng, name):
    q, p, v = unit(rng, 100), unit(rng, 100), rng.normal(size=(100, 3))
    b = p if name == "compose_j" else v
    got, ref = getattr(fast, name)(q, b), getattr(qc, name)(q, b)
    assert len(got) == len(ref) == 3
    scale = [1.0, 1.0, 1.0] if name == "compose_j" else [np.linalg.norm(v, axis=1)] * 2 + [1.0]
    for g, r, s, bound in zip(got, ref, scale, (4, 4, 4) if name == "compose_j" else (6, 6, 4)):
        assert g.shape == r.shape
        err = np.linalg.norm((g - r).reshape(100, -1), axis=1) / s
        assert err.max() <= bound * U
    # the batch call gives the single calls' bits, every output
    for i in (0, 37, 99):
        single = getattr(fast, name)(q[i], b[i])
        assert all(np.array_equal(s, g[i]) for s, g in zip(single, got))
    # a Jacobian may be left out (J=False: not computed)
    keys = ("J_q1", "J_q2") if name == "compose_j" else ("J_q", "J_v")
    part = getattr(fast, name)(q, b, **{keys[0]: False})
    assert len(part) == 2 and np.array_equal(part[0], got[0]) and np.array_equal(part[1], got[2])
    with pytest.raises(qc.QuatcalcError):
        getattr(fast, name)(np.array([2.0, 0, 0, 0]), b[0])


@pytest.mark.parametrize("name", ["boxplus_j", "boxminus_j"])
def test_box_jacobian_forms(rng, name):
    q, p, v = unit(rng, 100), unit(rng, 100), rng.normal(size=(100, 3))
    b = v if name == "boxplus_j" else p
    got, ref = getattr(fast, name)(q, b), getattr(qc, name)(q, b)
    assert len(got) == len(ref) == 3
    # the value is the plain function's bits; rotation vectors relative above 1 rad
    assert np.array_equal(got[0], getattr(fast, name[:-2])(q, b))
    scale = 1.0 if name == "boxplus_j" else np.maximum(np.linalg.norm(ref[0], axis=1), 1.0)
    for g, r, s in zip(got, ref, (scale, 1.0, 1.0)):
        assert g.shape == r.shape
        err = np.linalg.norm((g - r).reshape(100, -1), axis=1) / s
        assert err.max() <= 7 * U
    for i in (0, 37, 99):
        single = getattr(fast, name)(q[i], b[i])
        assert all(np.array_equal(s, g[i]) for s, g in zip(single, got))
    keys = ("J_q", "J_v") if name == "boxplus_j" else ("J_q", "J_p")
    part = getattr(fast, name)(q, b, **{keys[1]: False})
    assert len(part) == 2 and np.array_equal(part[0], got[0]) and np.array_equal(part[1], got[1])
    with pytest.raises(qc.NotUnitError):
        getattr(fast, name)(np.array([2.0, 0, 0, 0]), b[0])
