# SPDX-License-Identifier: MIT
"""The error model through the binding, for every C function of the header:
  - NaN in the first floating-point input -> NotFiniteError (status QC_ERR_NOT_FINITE), the
    message names the C function, outputs passed with out= stay untouched;
  - NULL in each required input pointer (raw ctypes call) -> QC_ERR_NULL_POINTER;
  - every status code maps to its QuatcalcError subclass.
The arguments are built from the generated call descriptions (quatcalc._runtime.SPECS), so a
function added to the header is swept without editing this file."""
import ctypes

import numpy as np
import pytest

import quatcalc as qc
from quatcalc import _runtime

NS = 3  # elements of array arguments


def sample(kind, shape, name):
    """A valid value of an argument."""
    if kind == "f":
        return 0.25
    if kind == "i":
        return 0
    if kind == "nin":
        return NS
    if kind == "str":
        return "portable"
    if kind == "cb":
        return lambda t, omega: None
    if kind.startswith("in"):
        elem = tuple(shape or ())
        if kind.endswith("n") or kind.endswith("*"):
            lead = (NS,)
        else:
            lead = ()
        if elem == () and lead:
            return np.arange(NS, dtype=float)           # times, eta: sorted
        if elem == (4,):
            return np.tile([1.0, 0, 0, 0], lead + (1,)) if lead else np.array([1.0, 0, 0, 0])
        if elem == (3, 3) or elem == (4, 4):
            return np.broadcast_to(np.eye(elem[0]), lead + elem).copy()
        return np.full(lead + elem, 0.125)
    raise KeyError(kind)


_keep = []


def trajectory():
    t = np.arange(4, dtype=float)
    q = np.tile([1.0, 0, 0, 0], (4, 1))
    tr = qc.trajectory_create(t, q, qc.QC_TRAJ_SLERP)
    _keep.append(tr)
    return tr


def arguments(spec):
    args = []
    for name, kind, shape in spec.inputs:
        args.append(trajectory() if kind == "hin" else sample(kind, shape, name))
    return args


def first_float(spec):
    for i, (name, kind, shape) in enumerate(spec.inputs):
        if kind == "f" or (kind.startswith("in") and kind[2] == "d"):
            return i
    return None


SWEEP = sorted(n for n, s in _runtime.SPECS.items() if s.status and first_float(s) is not None)


@pytest.mark.parametrize("name", SWEEP)
def test_nan_is_not_finite(name):
    if name in _runtime.MISSING:
        pytest.skip("not in this build")
    spec = _runtime.SPECS[name]
    args = arguments(spec)
    i = first_float(spec)
    if spec.inputs[i][1] == "f":
        args[i] = float("nan")
    else:
        a = np.array(args[i], dtype=float)
        a.flat[0] = np.nan
        args[i] = a
    # canaries in every output that can be passed with out=
    outs, canaries = {}, {}
    for oname, kind, shape in spec.outputs:
        if kind.startswith("outd") and shape is not None and not kind.endswith("*"):
            lead = (NS,) if kind.endswith("n") else ()
            if lead or tuple(shape):
                outs[oname] = np.full(lead + tuple(shape), 1234.5)
                canaries[oname] = outs[oname].copy()
    with pytest.raises(qc.NotFiniteError) as e:
        _runtime._call(spec, args, outs)  # also via the public wrapper below
    assert e.value.status == qc.QC_ERR_NOT_FINITE
    assert name in e.value.message
    # the failing element's outputs are untouched: all of them, or for a batch (NaN in
    # element 0) element 0
    batch = spec.inputs[i][1] != "f" and np.ndim(args[i]) > len(spec.inputs[i][2] or ())
    for k in outs:
        got, want = (outs[k][:1], canaries[k][:1]) if batch else (outs[k], canaries[k])
        assert np.array_equal(got, want), k
    with pytest.raises(qc.NotFiniteError):
        getattr(qc, name[3:])(*args)


def raw_args(spec):
    """C arguments for a raw ctypes call, and the positions of required input pointers."""
    py = iter(arguments(spec))
    cargs, keep, inputs = [], [], []
    for pos, (name, kind, shape) in enumerate(spec.params):
        if kind == "n":
            cargs.append(NS)
            continue
        if kind in ("first_bad", "n_bad", "user"):
            cargs.append(None)
            continue
        if kind.startswith("out") or kind == "hout":
            elems = (NS if kind.endswith(("n", "*")) else 1) * 16
            buf = np.zeros(max(elems, 16), dtype=np.float64)
            keep.append(buf)
            cargs.append(buf.ctypes.data)
            continue
        v = next(py)
        if kind == "hin":
            cargs.append(v._h)
            keep.append(v)
            inputs.append(pos)
        elif kind == "cb":
            cb = _runtime._callback(shape, v, [])
            keep.append(cb)
            cargs.append(ctypes.cast(cb, ctypes.c_void_p).value)
        elif kind == "str":
            cargs.append(v.encode())
            inputs.append(pos)
        elif kind in ("f", "i", "nin"):
            cargs.append(v)
        else:
            a = np.ascontiguousarray(v, dtype=np.float64)
            keep.append(a)
            cargs.append(a.ctypes.data)
            inputs.append(pos)
    return cargs, keep, inputs


NULLABLE = sorted(n for n, s in _runtime.SPECS.items() if s.status and
                  any(k.startswith("in") or k in ("hin", "str") for _, k, _ in s.params))


@pytest.mark.parametrize("name", NULLABLE)
def test_null_input_pointer(name):
    if name in _runtime.MISSING:
        pytest.skip("not in this build")
    spec = _runtime.SPECS[name]
    cargs, keep, inputs = raw_args(spec)
    assert inputs
    for pos in inputs:
        a = list(cargs)
        a[pos] = None
        s = spec.cfunc(*a)
        assert s == qc.QC_ERR_NULL_POINTER, (name, spec.params[pos][0], s)
        assert name in qc.last_error_message()


def test_status_classes():
    for cname, code in qc.STATUS_CODES.items():
        if code == 0:
            continue
        cls = _runtime.ERRORS[code]
        assert issubclass(cls, qc.QuatcalcError) and cls.status == code
        e = cls(code, "qc_x", "message", 3, 1)
        assert e.name == cname and e.index == 3 and "message" in str(e)
        assert qc.status_string(code).startswith(cname)
    assert issubclass(qc.NoMemoryError, MemoryError)
    assert issubclass(qc.NotUnitError, ValueError)
    assert qc.status_string(12345) == "unknown status code"


def _fields(e):
    return (type(e), e.status, e.name, e.function, e.message, e.index, e.count, e.args, str(e))


def test_every_error_pickles():
    import pickle
    for code, cls in sorted(_runtime.ERRORS.items()):
        for index, count in ((None, None), (7, 2), (0, 1)):
            e = cls(code, "qc_compose_n", "qc_compose_n: element %s failed" % index, index, count)
            e.note = "user attribute"
            for proto in range(pickle.HIGHEST_PROTOCOL + 1):
                f = pickle.loads(pickle.dumps(e, protocol=proto))
                assert _fields(f) == _fields(e), (cls, proto)
                assert f.note == "user attribute"
    # the base class too, and a real error raised by the library
    base = qc.QuatcalcError(qc.QC_ERR_DOMAIN, "qc_x", "text")
    assert _fields(pickle.loads(pickle.dumps(base))) == _fields(base)
    q = np.tile([1.0, 0, 0, 0], (4, 1))
    q[2] = [2.0, 0, 0, 0]
    with pytest.raises(qc.NotUnitError) as info:
        qc.logmap(q)
    e = info.value
    assert e.index == 2 and e.count == 1
    assert _fields(pickle.loads(pickle.dumps(e))) == _fields(e)


def _worker(i):
    # module level: the pool pickles the function by name
    return qc.logmap(np.array([2.0 if i == 1 else 1.0, 0, 0, 0]))


def test_pool_worker_error_reaches_the_parent():
    import multiprocessing
    with multiprocessing.get_context("fork").Pool(2) as pool:
        good = pool.apply_async(_worker, (0,))
        bad = pool.apply_async(_worker, (1,))
        assert np.array_equal(good.get(timeout=30), np.zeros(3))
        with pytest.raises(qc.NotUnitError) as info:
            bad.get(timeout=30)             # before: the result thread died, get() timed out
        assert info.value.status == qc.QC_ERR_NOT_UNIT
        assert info.value.function == "qc_logmap" and "qc_logmap" in info.value.message
