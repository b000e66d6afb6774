# SPDX-License-Identifier: MIT
"""(n, 4) / (n, 3) / (n, 3, 3) arrays dispatch to the qc_*_n batch calls: results equal the
single-element calls (the header promises bitwise equality), C-contiguous float64 input is not
copied, out= is filled in place, bad elements raise with their index and leave their rows
untouched, the broadcast forms (_1n, _n1, scalar eta) are chosen for mixed arguments."""
import numpy as np
import pytest

import quatcalc as qc
from quatcalc import _runtime
from conftest import needs, unit

N = 257


def loop(fn, args, batched):
    """The single-element call for each row; operands not batched are shared by all rows."""
    rows = [fn(*[a[i] if b else a for a, b in zip(args, batched)]) for i in range(N)]
    if isinstance(rows[0], tuple):
        return tuple(np.array(r) for r in zip(*rows))
    return np.array(rows)


@pytest.fixture
def data(rng):
    return dict(q=unit(rng, N), p=unit(rng, N), v=rng.normal(size=(N, 3)),
                eta=rng.uniform(-0.5, 1.5, size=N))


# (python function, C batch function it must reach, arguments, which arguments are batched)
CASES = [
    ("compose", "qc_compose_n", lambda d: (d["q"], d["p"]), (1, 1)),
    ("compose", "qc_compose_1n", lambda d: (d["q"][0], d["p"]), (0, 1)),
    ("compose", "qc_compose_n1", lambda d: (d["q"], d["p"][0]), (1, 0)),
    ("inverse", "qc_inverse_n", lambda d: (d["q"],), (1,)),
    ("normalize", "qc_normalize_n", lambda d: (d["q"] * 3.0,), (1,)),
    ("rotate", "qc_rotate_n", lambda d: (d["q"], d["v"]), (1, 1)),
    ("rotate", "qc_rotate_1n", lambda d: (d["q"][0], d["v"]), (0, 1)),
    ("rotate_inverse", "qc_rotate_inverse_n", lambda d: (d["q"], d["v"]), (1, 1)),
    ("rotate_inverse", "qc_rotate_inverse_1n", lambda d: (d["q"][0], d["v"]), (0, 1)),
    ("expmap", "qc_expmap_n", lambda d: (d["v"],), (1,)),
    ("logmap", "qc_logmap_n", lambda d: (d["q"],), (1,)),
    ("to_matrix", "qc_to_matrix_n", lambda d: (d["q"],), (1,)),
    ("from_matrix", "qc_from_matrix_n", lambda d: (qc.to_matrix(d["q"]),), (1,)),
    ("boxplus", "qc_boxplus_n", lambda d: (d["q"], d["v"]), (1, 1)),
    ("boxminus", "qc_boxminus_n", lambda d: (d["q"], d["p"]), (1, 1)),
    ("between", "qc_between_n", lambda d: (d["q"], d["p"]), (1, 1)),
    ("slerp", "qc_slerp_n", lambda d: (d["q"], d["p"], d["eta"]), (1, 1, 1)),
    ("slerp", "qc_slerp_n_scalar", lambda d: (d["q"], d["p"], 0.3), (1, 1, 0)),
    ("jacobian_compose", "qc_jacobian_compose_n", lambda d: (d["q"], d["p"]), (1, 1)),
    ("jacobian_rotate", "qc_jacobian_rotate_n", lambda d: (d["q"], d["v"]), (1, 1)),
    ("jacobian_boxplus", "qc_jacobian_boxplus_n", lambda d: (d["q"], d["v"]), (1, 1)),
    ("jacobian_boxminus", "qc_jacobian_boxminus_n", lambda d: (d["q"], d["p"]), (1, 1)),
]


def _same(a, b):
    if isinstance(a, tuple):
        return len(a) == len(b) and all(np.array_equal(x, y) for x, y in zip(a, b))
    return np.array_equal(a, b)


@pytest.mark.parametrize("pyname,cname,build,batched", CASES, ids=[c[1] for c in CASES])
def test_batch_equals_single(pyname, cname, build, batched, data):
    if cname in _runtime.MISSING or ("qc_" + pyname) in _runtime.MISSING:
        pytest.skip("not in this build")
    fn = getattr(qc, pyname)
    args = build(data)
    # the dispatcher picks the intended C function ...
    spec = _runtime.SPECS["qc_" + pyname]
    pattern = tuple(_runtime._is_batched(a, p[1], p[2]) for a, p in zip(args, spec.inputs))
    assert pattern == tuple(bool(b) for b in batched)
    assert cname in [name for pat, name in spec.variants if tuple(pat) == pattern]
    got = fn(*args)
    # ... whose results equal the single-element calls bit for bit (header: bitwise equal)
    assert _same(got, loop(fn, args, batched))
    # and the wrapper named after the batch function gives the same
    assert _same(getattr(qc, cname[3:])(*args), got)


@needs("qc_compose_n")
def test_no_copy_and_out(data):
    q, p = data["q"], data["p"]
    # C-contiguous float64 input reaches C as is
    assert _runtime._array(q, np.float64, "q", "t") is q
    out = np.empty_like(q)
    r = qc.compose(q, p, out=out)
    assert r is out and np.shares_memory(r, out)
    # in place: the output may be an input
    ref = qc.compose(q, p)
    qq = q.copy()
    qc.compose(qq, p, out=qq)
    assert np.array_equal(qq, ref)
    # non-contiguous or other dtypes work (copied), same values
    qf = np.asfortranarray(q)
    assert np.array_equal(qc.compose(qf, p), ref)
    assert np.array_equal(qc.compose(q.astype(np.float32).astype(np.float64), p),
                          qc.compose(q.astype(np.float32), p))
    # an out= that cannot be written in place is refused
    with pytest.raises(ValueError):
        qc.compose(q, p, out=np.empty((N, 4), dtype=np.float32))
    with pytest.raises(ValueError):
        qc.compose(q, p, out=np.empty((N, 3)))


@needs("qc_logmap_n")
def test_bad_elements(data):
    q = data["q"].copy()
    q[5] = [0.5, 0, 0, 0]          # not unit
    q[9] = [np.nan, 0, 0, 0]       # not finite
    out = np.full((N, 3), 42.0)
    with pytest.raises(qc.NotUnitError) as e:
        qc.logmap(q, out=out)
    assert e.value.index == 5 and e.value.count == 2
    assert "qc_logmap_n" in e.value.message
    assert np.all(out[5] == 42.0) and np.all(out[9] == 42.0)
    good = [i for i in range(N) if i not in (5, 9)]
    assert np.array_equal(out[good], qc.logmap(data["q"][good]))


@needs("qc_rotate_n")
def test_shapes_refused(data):
    with pytest.raises(ValueError):
        qc.rotate(data["q"], data["v"][:-1])     # n differs
    with pytest.raises(ValueError):
        qc.rotate(data["q"][:, :3], data["v"])
    assert qc.rotate(data["q"][:0], data["v"][:0]).shape == (0, 3)   # n = 0 is fine


@needs("qc_batch_dispatch_name", "qc_batch_set_dispatch", "qc_batch_dispatch_supported")
def test_dispatch_paths(data):
    name = qc.batch_dispatch_name()
    assert name in ("portable", "avx2", "avx512")
    assert qc.batch_dispatch_supported("portable") == 1
    ref = qc.compose(data["q"], data["p"])
    try:
        for path in ("portable", "avx2", "avx512"):
            if qc.batch_dispatch_supported(path):
                qc.batch_set_dispatch(path)
                assert qc.batch_dispatch_name() == path
                assert np.array_equal(qc.compose(data["q"], data["p"]), ref)
        with pytest.raises(qc.InvalidArgumentError):
            qc.batch_set_dispatch("sse9")
    finally:
        qc.batch_set_dispatch(name)


@needs("qc_pow_unit_j_n", "qc_slerp_j_n")
def test_batch_forms_with_optional_outputs_not_wanted(data):
    # False for an optional output: the batch form runs with NULL there (no Jacobians
    # computed); the values stay those of the single calls and of the full batch call
    q, p, eta = data["q"], data["p"], data["eta"]
    t = np.linspace(-3.0, 3.0, N)
    got = qc.pow_unit_j(q, t, J_q=False, d_t=False)
    assert np.array_equal(got, np.array([qc.pow_unit(q[i], t[i]) for i in range(N)]))
    full = qc.pow_unit_j(q, t)
    assert np.array_equal(got, full[0])
    val, d_t = qc.pow_unit_j(q, t, J_q=False)
    assert np.array_equal(val, full[0]) and np.array_equal(d_t, full[2])
    val, K1 = qc.slerp_j(q, p, eta, J_q2=False, d_eta=False)
    want = qc.slerp_j(q, p, eta)
    assert np.array_equal(val, want[0]) and np.array_equal(K1, want[1])
    assert np.array_equal(val, np.array([qc.slerp(q[i], p[i], eta[i]) for i in range(N)]))
