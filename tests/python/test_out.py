# SPDX-License-Identifier: MIT
"""The out= rules, the same on every path (single-element fast path, generic caller, batch
forms), for every generated function with an output argument: out= must be a writeable
C-contiguous numpy array of the result's dtype (float64; int32 / size_t for integer outputs)
and shape, else TypeError (not an array) or ValueError naming the argument, raised before
anything is computed or written. Partially overlapping out= and inputs give the result of the
non-overlapping call (the input is copied first); exactly the same memory (in place) is used as
it is; outputs overlapping each other are refused. The argument lists are built from the
generated call descriptions (quatcalc._runtime.SPECS), so a new function is swept too."""
import numpy as np
import pytest

import quatcalc as qc
from quatcalc import _runtime

N = 3
_DT = {"d": np.float64, "i": np.int32, "z": np.uintp, "b": np.bool_}
_keep = []


# integers for which 0 is not valid
INTS = {"max_iterations": 100}


def trajectory():
    # uniform times, 6 keyframes: valid for every kind (B-spline range [1, 4])
    t = np.arange(6, dtype=float)
    tr = qc.trajectory_create(t, qc.expmap(np.outer(t, [0.0, 0.0, 0.3])), qc.QC_TRAJ_BSPLINE)
    _keep.append(tr)
    return tr


def value(kind, shape, lead, handle):
    if kind == "f":
        return 2.5 if handle else 0.25
    if kind == "i":
        return 0
    if kind == "nin":  # the element count of a generator
        return N
    if kind == "str":
        return "portable"
    if kind == "cb":
        return lambda t, omega: [0.0, 0.0, 1.0]
    if kind == "hin":
        return trajectory()
    elem = tuple(shape or ())
    lead = (N,) if kind.endswith("n") else lead
    if elem == () and lead:
        return np.linspace(1.0, 4.0, N)            # times, eta: sorted, in a B-spline's range
    if elem == (4,):
        return np.tile(qc.expmap([0.1, 0.2, 0.3]), lead + (1,))
    if elem in ((3, 3), (4, 4)):
        return np.broadcast_to(np.eye(elem[0]), lead + elem).copy()
    if elem == (3,) and lead == (N,):  # N vectors, not collinear (a set Wahba can solve)
        return 0.125 * (1 + np.eye(3)[np.arange(N) % 3])
    return np.full(lead + elem, 0.125)


def cases():
    """(public function, spec the call goes to, positional args, output names/kinds/shapes)."""
    out = []
    for name, spec in sorted(_runtime.SPECS.items()):
        outs = [o for o in spec.outputs if o[1].startswith("out") and not o[1].endswith("*")]
        if not spec.status or not outs or name in _runtime.MISSING:
            continue
        fn = getattr(qc, name[3:])
        handle = any(k == "hin" for _, k, _ in spec.inputs)
        args = [INTS.get(a, value(k, s, (), handle)) if k == "i" else value(k, s, (), handle)
                for a, k, s in spec.inputs]
        out.append(pytest.param(fn, spec, args, (), id=name[3:] + "-single"))
        full = [v for pat, v in spec.variants if all(pat)]
        if full and full[0] not in _runtime.MISSING:
            bargs = [value(k, s, (N,), handle) if k.startswith("in") else value(k, s, (), handle)
                     for _, k, s in spec.inputs]
            out.append(pytest.param(fn, spec, bargs, (N,), id=name[3:] + "-batch"))
    return out


def shapes(spec, lead):
    res = []
    for oname, kind, shape in spec.outputs:
        if kind.startswith("out") and not kind.endswith("*"):
            sh = ((N,) if kind.endswith("n") else lead) + tuple(shape)
            res.append((oname, _DT[kind[3]], sh))
    return res


def bad_outs(dt, sh):
    """Each kind of unusable out= for a result of dtype dt and shape sh."""
    other = np.int64 if dt != np.int64 else np.float64
    yield "dtype " + np.dtype(other).name, np.full(sh, 7, dtype=other)
    if dt == np.float64:
        yield "float32", np.full(sh, 7, dtype=np.float32)
    yield "wrong shape", np.full((2,) + sh, 7, dtype=dt)
    if sh:
        yield "non-contiguous", np.full(sh[:-1] + (2 * sh[-1],), 7, dtype=dt)[..., ::2]
    ro = np.full(sh, 7, dtype=dt)
    ro.flags.writeable = False
    yield "read-only", ro
    yield "a list", [7] * (sh[0] if sh else 1)


@pytest.mark.parametrize("fn, spec, args, lead", cases())
def test_bad_out_is_refused(fn, spec, args, lead):
    outs = shapes(spec, lead)
    # a good out= of each output works (so that a refusal below is about the out= alone)
    good = {o: np.full(sh, 7, dtype=dt) for o, dt, sh in outs}
    fn(*args, **good)
    for o, dt, sh in outs:
        for what, bad in bad_outs(dt, sh):
            kw = {o: bad}
            before = np.array(bad, copy=True)
            with pytest.raises((TypeError, ValueError)) as info:
                fn(*args, **kw)
            e = info.value
            assert not isinstance(e, qc.QuatcalcError), (o, what, e)
            assert o + "=" in str(e), (o, what, str(e))
            assert np.array_equal(np.asarray(bad), before), (o, what)   # nothing written


def test_scalar_out_is_filled():
    # a scalar result with out=: the 0-d array is filled on every path, as documented
    q, p = qc.expmap([0.1, 0.2, 0.3]), qc.expmap([0.3, 0.2, 0.1])
    o = np.zeros(())
    r = qc.angular_distance(q, p, out=o)
    assert r == o[()] and r > 0
    o = np.zeros(())
    assert qc.norm(q, out=o) == o[()] and abs(o[()] - 1) < 1e-15


OVERLAPPING = [  # operand widths
    ("compose", (4, 4)), ("between", (4, 4)), ("boxminus", (4, 4)), ("rotate", (4, 3)),
    ("boxplus", (4, 3)), ("rotate_inverse", (4, 3))]


@pytest.mark.parametrize("name, widths", OVERLAPPING)
def test_partial_overlap_gives_the_non_overlapping_result(name, widths, rng):
    fn = getattr(qc, name)
    if not any(s.name.startswith("qc_" + name + "_n") for s in _runtime.SPECS.values()):
        pytest.skip("no batch form")
    wo = {"boxminus": 3, "rotate": 3, "rotate_inverse": 3}.get(name, 4)
    checked = [0, 0]
    for trial in range(80):
        k = trial % 2                                    # the operand that overlaps out=
        M = int(rng.integers(4, 40))
        L = int(rng.integers(1, M))
        ops = []
        for w in widths:
            x = rng.normal(size=(M, w))
            ops.append(x / np.linalg.norm(x, axis=1, keepdims=True) if w == 4 else x)
        w = widths[k]
        flat = ops[k].reshape(-1)
        if flat.size < wo * L:
            continue
        a = int(rng.integers(0, M - L + 1))
        b = int(rng.integers(0, (flat.size - wo * L) // w + 1))
        inp = flat[w * a:w * (a + L)].reshape(L, w)
        dst = flat[w * b:w * b + wo * L].reshape(L, wo)
        if not np.shares_memory(inp, dst) or (a == b and w == wo):
            continue                                     # disjoint, or in place
        args = [inp if i == k else ops[i][:L] for i in range(2)]
        expect = fn(*[x.copy() for x in args])
        keep = flat.copy()
        got = fn(*args, out=dst)
        assert got is dst and np.array_equal(dst, expect), (k, M, L, a, b)
        # everything outside dst is untouched
        mask = np.ones(flat.size, bool)
        mask[w * b:w * b + wo * L] = False
        assert np.array_equal(flat[mask], keep[mask])
        checked[k] += 1
    assert min(checked) >= 10, checked


def test_the_issue_example_and_in_place(rng):
    C = qc.normalize(rng.normal(size=(50, 4)))
    P = qc.normalize(rng.normal(size=(49, 4)))
    expect = qc.compose(C[:-1].copy(), P)
    qc.compose(C[:-1], P, out=C[1:])
    assert np.array_equal(C[1:], expect)
    # in place (exactly the same memory) stays allowed, batch and single
    D = qc.normalize(rng.normal(size=(50, 4)))
    expect = qc.compose(D.copy(), P[:1].repeat(50, 0))
    assert qc.compose(D, P[:1].repeat(50, 0), out=D) is D and np.array_equal(D, expect)
    q = qc.normalize(rng.normal(size=4))
    expect = qc.compose(q.copy(), P[0])
    assert qc.compose(q, P[0], out=q) is q and np.array_equal(q, expect)
    # a single element whose out= straddles its input
    buf = np.zeros(8)
    buf[:4] = qc.normalize(rng.normal(size=4))
    expect = qc.compose(buf[:4].copy(), P[0])
    qc.compose(buf[:4], P[0], out=buf[2:6])
    assert np.array_equal(buf[2:6], expect)


def test_outputs_overlapping_each_other_are_refused(rng):
    q, p = qc.normalize(rng.normal(size=(5, 4))), qc.normalize(rng.normal(size=(5, 4)))
    J = np.zeros((5, 3, 3))
    with pytest.raises(ValueError, match="overlap"):
        qc.jacobian_compose(q, p, J_q1=J, J_q2=J)
    with pytest.raises(ValueError, match="overlap"):
        qc.compose_j(q[0], p[0], J_q1=J[0], J_q2=J[0])


@pytest.fixture(params=["ext", "ctypes"])
def path(request, monkeypatch):
    """The element-wise wrappers through quatcalc._ext, or through its ctypes counterpart."""
    if request.param == "ctypes":
        monkeypatch.setattr(qc._api, "_ap", _runtime.apply_py)
    elif _runtime.ext is None:
        pytest.skip("quatcalc._ext not loaded")
    return request.param


def test_optional_output_false_is_left_out(path, rng):
    q = rng.normal(size=(5, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    seq = qc.Euler.INTRINSIC_ZYX
    angles, gimbal = qc.to_euler(seq, q[0])
    alone = qc.to_euler(seq, q[0], gimbal=False)
    assert isinstance(alone, np.ndarray) and np.array_equal(alone, angles)
    batch = qc.to_euler(seq, q, gimbal=False)
    assert batch.shape == (5, 3)
    assert np.array_equal(batch, qc.to_euler_n(seq, q))  # the batch form has no gimbal flags
    for i in range(5):
        assert np.array_equal(batch[i], qc.to_euler(seq, q[i])[0])
    if path == "ctypes":  # batched input runs qc_to_euler_n, which cannot give the flags
        with pytest.raises(ValueError, match="gimbal=False"):
            qc.to_euler(seq, q)
    else:
        assert np.array_equal(qc.to_euler(seq, q)[0], batch)


def test_optional_output_false_on_a_required_output_is_refused():
    if _runtime.ext is None:
        pytest.skip("quatcalc._ext not loaded")
    with pytest.raises(TypeError, match="not optional"):
        qc.to_euler(qc.Euler.INTRINSIC_ZYX, [1.0, 0, 0, 0], angles=False)


def test_generators_take_the_count_and_uint64_indices(path):
    top = 2**64 - 1
    q = qc.random_rotation_n(3, top, top - 1)
    assert q.shape == (3, 4)
    # element i is index first + i modulo 2^64
    for i, index in enumerate((top - 1, top, 0)):
        assert np.array_equal(q[i], qc.random_rotation(top, index))
    assert qc.random_rotation_n(0, 1, 2).shape == (0, 4)
    with pytest.raises(ValueError, match="uint64"):
        qc.random_rotation(2**64, 0)
    with pytest.raises(ValueError, match="uint64"):
        qc.random_rotation_n(2, -1, 0)
    with pytest.raises(ValueError, match="negative"):
        qc.random_rotation_n(-1, 1, 0)
    with pytest.raises(TypeError):
        qc.random_rotation_n(True, 1, 0)
