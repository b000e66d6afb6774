# SPDX-License-Identifier: MIT
"""numpy semantics of the element-wise functions: broadcasting over any leading axes, dtypes,
out= and overlap, predicates, enums, pickling of errors (property tests with Hypothesis)."""
import multiprocessing
import pickle

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from hypothesis.extra import numpy as hnp

import quatcalc as qc
from quatcalc import _runtime

pytestmark = pytest.mark.skipif(_runtime.ext is None, reason="quatcalc._ext not built")
SETTINGS = settings(max_examples=60, deadline=None)


def units(shape, seed):
    x = np.random.default_rng(seed).normal(size=tuple(shape) + (4,))
    return x / np.linalg.norm(x, axis=-1, keepdims=True)


def each(fn, *arrays, core):
    """The reference: fn on every element of the broadcast arrays, one call each."""
    lead = np.broadcast_shapes(*(np.shape(a)[:np.ndim(a) - c] for a, c in zip(arrays, core)))
    out = None
    for idx in np.ndindex(*lead):
        args = []
        for a, c in zip(arrays, core):
            a = np.asarray(a, dtype=float)
            b = np.broadcast_to(a, lead + a.shape[a.ndim - c:])
            args.append(np.array(b[idx]))
        r = np.asarray(fn(*args))
        if out is None:
            out = np.empty(lead + r.shape, dtype=r.dtype)
        out[idx] = r
    return out


shapes2 = hnp.mutually_broadcastable_shapes(num_shapes=2, max_dims=3, max_side=3)


@SETTINGS
@given(shapes2, st.integers(0, 2**31))
def test_compose_broadcasts_like_numpy(s, seed):
    q, p = units(s.input_shapes[0], seed), units(s.input_shapes[1], seed + 1)
    r = qc.compose(q, p)
    assert r.shape == s.result_shape + (4,)
    assert np.array_equal(r, each(qc.compose, q, p, core=(1, 1)))


@SETTINGS
@given(shapes2, st.integers(0, 2**31))
def test_rotate_and_slerp_broadcast(s, seed):
    q = units(s.input_shapes[0], seed)
    v = np.random.default_rng(seed).normal(size=s.input_shapes[1] + (3,))
    assert np.array_equal(qc.rotate(q, v), each(qc.rotate, q, v, core=(1, 1)))
    t = np.random.default_rng(seed).uniform(size=s.input_shapes[1])
    p = units((), seed + 2)
    assert np.array_equal(qc.slerp(q, p, t), each(qc.slerp, q, p, t, core=(1, 1, 0)))


@SETTINGS
@given(hnp.array_shapes(min_dims=0, max_dims=3, max_side=3), st.integers(0, 2**31))
def test_functions_without_a_c_batch_form_broadcast(shape, seed):
    q, p = units(shape, seed), units(shape, seed + 1)
    assert np.array_equal(qc.angular_distance(q, p), each(qc.angular_distance, q, p, core=(1, 1)))
    assert np.array_equal(qc.right_jacobian(qc.logmap(q)),
                          each(qc.right_jacobian, qc.logmap(q), core=(1,)))
    out, J1, J2 = qc.compose_j(q, p)
    assert out.shape == shape + (4,) and J1.shape == shape + (3, 3)
    eq = qc.rotation_equal(q, -q, 1e-9)
    assert (eq is True) if shape == () else (eq.dtype == np.bool_ and eq.all())


@SETTINGS
@given(st.sampled_from([np.float16, np.float32, np.float64, np.longdouble, np.int8, np.int64,
                        np.uint16]))
def test_real_dtypes_are_computed_in_float64(dt):
    v = np.array([1, 0, 0], dtype=dt)
    r = qc.expmap(v)
    assert r.dtype == np.float64
    assert np.array_equal(r, qc.expmap(v.astype(np.float64)))


@pytest.mark.parametrize("bad", [None, "1", ["1", "0", "0", "0"], [1j, 0, 0, 0],
                                 np.array([1, 0, 0, 0], dtype=object), [True, False, False, False],
                                 [[1, 0], [0, 0, 0]]])
def test_non_real_input_is_a_type_error_naming_the_argument(bad):
    with pytest.raises(TypeError, match="argument p"):
        qc.compose([1.0, 0, 0, 0], bad)


def test_shapes_that_do_not_broadcast_are_a_value_error():
    with pytest.raises(ValueError, match="broadcast"):
        qc.compose(units((3,), 0), units((2,), 1))
    with pytest.raises(ValueError, match="argument q"):
        qc.compose(np.ones((3, 5)), units((3,), 1))


@SETTINGS
@given(st.integers(1, 6), st.integers(1, 3), st.integers(0, 2**31))
def test_partial_overlap_is_copied_first(n, shift, seed):
    C = units((n + shift,), seed)
    P = units((n,), seed + 1)
    want = qc.compose(C[:n].copy(), P)
    qc.compose(C[:n], P, out=C[shift:])
    assert np.array_equal(C[shift:], want)
    # exactly the same array: in place
    Q = units((n,), seed + 2)
    want = qc.compose(Q.copy(), P)
    assert qc.compose(Q, P, out=Q) is Q and np.array_equal(Q, want)


def test_out_rules_and_outputs_that_overlap():
    q = units((2, 3), 0)
    o = np.empty((2, 3, 4))
    assert qc.compose(q, q, out=o) is o
    for bad in (np.empty((3, 4)), np.empty((2, 3, 4), np.float32), np.empty((2, 3, 8))[..., ::2]):
        with pytest.raises(ValueError, match="out="):
            qc.compose(q, q, out=bad)
    ro = np.empty((2, 3, 4))
    ro.flags.writeable = False
    with pytest.raises(ValueError, match="read-only"):
        qc.compose(q, q, out=ro)
    with pytest.raises(TypeError, match="out="):
        qc.compose(q, q, out=[0.0] * 4)
    J = np.empty((2, 3, 3, 3))
    with pytest.raises(ValueError, match="overlap"):
        qc.jacobian_compose(q, q, J_q1=J, J_q2=J)


def test_enums_strings_and_defaults(rng):
    t = np.linspace(0, 1, 12)
    q = qc.expmap(np.outer(t, [0.3, -0.2, 0.5]))
    w = qc.angular_velocity(t, q)
    assert np.array_equal(w, qc.angular_velocity(t, q, qc.Diff.CENTRAL, qc.Frame.BODY))
    assert np.array_equal(qc.angular_velocity(t, q, "fourth", "WORLD"),
                          qc.angular_velocity(t, q, qc.QC_DIFF_FOURTH, qc.QC_FRAME_WORLD))
    np.testing.assert_allclose(w, np.tile([0.3, -0.2, 0.5], (12, 1)), atol=1e-12)
    with pytest.raises(ValueError, match="method='coning'"):
        qc.angular_velocity(t, q, method="coning")
    with pytest.raises(TypeError, match="method"):
        qc.angular_velocity(t, q, method=True)
    with pytest.raises(TypeError, match="Diff"):
        qc.angular_velocity(t, q, method=qc.Frame.BODY)


def test_public_names_are_curated():
    import ctypes
    for name in qc.__all__:
        obj = getattr(qc, name)
        # a batch form is the element-wise function under another name, except the generators,
        # which take the count n and the first index instead of one index
        if name.endswith(("_n", "_1n", "_n1", "_n_scalar")):
            assert name in ("random_rotation_n", "random_rotation_near_n"), name
            assert obj.__code__.co_varnames[0] == "n", name
        assert not (isinstance(obj, type) and issubclass(obj, ctypes._SimpleCData)), name
    assert "CFUNCTYPE" not in dir(qc) and "POINTER" not in dir(qc)
    assert qc.compose_n is not None  # the C names stay attributes


def test_docstrings_are_numpydoc():
    for name in qc.__all__:
        obj = getattr(qc, name)
        if callable(obj) and not isinstance(obj, type) and obj.__module__ == "quatcalc._api":
            doc = obj.__doc__ or ""
            assert "C function:" in doc, name
            if obj.__code__.co_argcount:
                assert "Parameters\n    ----------" in doc, name
                assert "\n    Raises\n" in doc or "destroy" in name, name


def test_errors_pickle_with_status_message_and_index():
    with pytest.raises(qc.NotUnitError) as info:
        qc.logmap(np.array([[1.0, 0, 0, 0], [2.0, 0, 0, 0], [0, 0, 0, 0]]))
    e = info.value
    assert (e.index, e.count) == (1, 2)
    e2 = pickle.loads(pickle.dumps(e))
    assert type(e2) is qc.NotUnitError
    assert (e2.status, e2.message, e2.index, e2.count, str(e2)) == \
        (e.status, e.message, e.index, e.count, str(e))


def _worker(x):
    return qc.logmap(np.asarray(x, dtype=float))


def test_a_worker_that_raises_reaches_the_parent():
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(2) as pool:
        r = pool.map_async(_worker, [[1.0, 0, 0, 0], [0.0, 0, 0, 0]])
        with pytest.raises(qc.NotUnitError) as info:
            r.get(timeout=60)
    assert info.value.status == qc.QC_ERR_NOT_UNIT


def test_trajectory_repr_says_what_it_holds():
    tr = qc.trajectory_create(np.arange(4.0), np.tile([1.0, 0, 0, 0], (4, 1)), "slerp")
    assert repr(tr) == "<quatcalc.Trajectory kind=slerp, policy=error, 4 samples, t in [0.0, 3.0]>"
    tr.close()
    assert repr(tr) == "<quatcalc.Trajectory, closed>"


def test_no_ctypes_error_reaches_the_user():
    import ctypes
    for call in (lambda: qc.batch_set_dispatch(123), lambda: qc.status_string("x"),
                 lambda: qc.integrate_step([1.0, 0, 0, 0], [0, 0, 1.0], [0, 0, 1.0], None),
                 lambda: qc.trajectory_create(np.arange(4.0), None)):
        with pytest.raises(TypeError) as info:
            call()
        assert not isinstance(info.value, ctypes.ArgumentError)


def test_small_sequences_convert_like_numpy():
    """Lists and tuples of one element's numbers (the fast conversion in _ext) give what the
    same numbers as a float64 array give; anything else takes numpy's conversion and rules."""
    q, p = [0.5, -0.5, 0.5, 0.5], (1, 0, 0, 0)
    want = qc.compose(np.array(q), np.array(p, dtype=float))
    assert np.array_equal(qc.compose(q, p), want)
    assert np.array_equal(qc.rotate(q, [1, 2.5, -3]), qc.rotate(np.array(q), np.array([1, 2.5, -3.0])))
    with pytest.raises(TypeError, match="argument q"):
        qc.compose([2**2000, 0, 0, 0], p)  # beyond double: numpy's object array, refused
    with pytest.raises(TypeError, match="argument p"):
        qc.compose(q, [1.0, 0.0, 0.0, "0"])
    with pytest.raises(ValueError, match="shape"):
        qc.compose(q, [1.0, 0.0, 0.0])
