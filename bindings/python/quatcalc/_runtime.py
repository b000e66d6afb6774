# SPDX-License-Identifier: MIT
"""The hand-written part of the binding: finding and checking the library, the errors, the
generic caller the generated wrappers fall back to (any argument form, batches), handles and
callbacks. No math here: the C library does it."""
import builtins
import ctypes
import os
import weakref

import numpy as np

_f8 = F8 = np.dtype(np.float64)  # the native float64 dtype (a singleton: tested with `is`)
lib = None
_status_string = None
_last_error = None


# ----------------------------------------------------------------------------------------------
# Errors
# ----------------------------------------------------------------------------------------------

class QuatcalcError(Exception):
    """A quatcalc call failed. status: the C status code (negative); name: its QC_ERR_* name;
    message: the library's sentence (function, argument, value); function: the C function;
    index / count: for batch calls, the first failing element and the number of failures
    (None otherwise). The outputs of the failing element(s) were left untouched."""

    status = None

    def __init__(self, status, function, message, index=None, count=None):
        self.status, self.function, self.message = status, function, message
        self.index, self.count = index, count
        self.name = _status_string(status).decode().split(":")[0] if _status_string else str(status)
        text = "%s: %s" % (self.name, message)
        if index is not None:
            text += " (first failing element %d, %d failed)" % (index, count or 0)
        super().__init__(text)


ERRORS = {}  # status code -> subclass


def define_errors(codes):
    """One QuatcalcError subclass per QC_ERR_* code: QC_ERR_NOT_UNIT -> NotUnitError."""
    out = {}
    for name, code in codes.items():
        if code == 0:
            continue
        words = name[len("QC_ERR_"):].lower().split("_")
        cls_name = "".join(w.capitalize() for w in words) + "Error"
        if cls_name == "NomemError":
            cls_name = "NoMemoryError"
        if cls_name in dir(builtins):  # OverflowError
            cls_name = "Quatcalc" + cls_name
        bases = (QuatcalcError, MemoryError) if code == codes.get("QC_ERR_NOMEM") else \
            (QuatcalcError, ValueError)
        cls = type(cls_name, bases, {"status": code, "__doc__": "Status %s (%d)." % (name, code),
                                     "__module__": "quatcalc"})
        ERRORS[code] = cls
        out[cls_name] = cls
    return out


def fail(status, function, index=None, count=None):
    msg = _last_error().decode(errors="replace") if _last_error else ""
    raise ERRORS.get(status, QuatcalcError)(status, function, msg, index, count)


# ----------------------------------------------------------------------------------------------
# Loading
# ----------------------------------------------------------------------------------------------

def _candidates(major):
    env = os.environ.get("QUATCALC_LIBRARY")
    if env:
        return [env]
    soname = "libquatcalc.so.%d" % major
    return [soname] + [os.path.join(d, soname) for d in
                       ("/usr/local/lib", "/usr/local/lib64", "/usr/local/lib/x86_64-linux-gnu")]


MISSING = []  # functions of the header the loaded library does not export


def _missing(name, path):
    def stub(*args):
        raise NotImplementedError("quatcalc: %s is not in the loaded library %s (built from an "
                                  "older source than the bindings)" % (name, path))
    return stub


def load(functions, major, minor):
    """Opens the library (QUATCALC_LIBRARY, else the installed SONAME), checks its version
    against the header the bindings were generated from, and sets every function's restype
    and argtypes explicitly."""
    global lib, _status_string, _last_error
    errors = []
    for path in _candidates(major):
        try:
            lib = ctypes.CDLL(path)
            break
        except OSError as e:
            errors.append(str(e))
    else:
        raise ImportError("quatcalc: cannot load the C library (set QUATCALC_LIBRARY to the "
                          "path of libquatcalc.so.%d): %s" % (major, "; ".join(errors)))
    lib.qc_version_number.restype = ctypes.c_uint32
    lib.qc_version_number.argtypes = ()
    v = lib.qc_version_number()
    if v // 10000 != major or (v // 100) % 100 < minor:
        raise ImportError("quatcalc: the loaded library %s is version %d.%d.%d; these bindings "
                          "need %d.x with x >= %d" % (lib._name, v // 10000, (v // 100) % 100,
                                                       v % 100, major, minor))
    plib = ctypes.PyDLL(lib._name)  # the same loaded object, called without releasing the GIL
    for name, (restype, argtypes, _names) in functions.items():
        for handle in (lib, plib):
            try:
                fn = getattr(handle, name)
            except AttributeError:
                # a development build older than the header: calling it raises
                if handle is lib:
                    MISSING.append(name)
                setattr(handle, name, _missing(name, lib._name))
                continue
            fn.restype = restype
            fn.argtypes = argtypes
    _status_string = lib.qc_status_string
    _last_error = lib.qc_last_error_message
    return lib, plib


# ----------------------------------------------------------------------------------------------
# Generic caller: every argument form, batches, handles, callbacks
# ----------------------------------------------------------------------------------------------

SPECS = {}
HANDLE_CLASSES = {}
CALLBACKS = {}
_DT = {"d": np.float64, "i": np.int32, "z": np.uintp, "u": np.uint32}


class Spec:
    """How to call one C function. params: (name, kind, shape) per C parameter, kinds:
    n (element count, inferred), f/i (double/integer by value), in?/out? (array of shape,
    ? = d double, i int32, z size_t), in?n/out?n (n elements of shape), in?*/out?* (array of
    unknown shape: passed as given), first_bad/n_bad, str, hin/hout (handle), user, cb, nin
    (an element count passed as an argument: no input array holds the elements)."""

    def __init__(self, name, cfunc, params, restype, status, variants):
        self.name, self.cfunc, self.params, self.status = name, cfunc, params, status
        self.restype = restype
        self.variants = variants
        self.inputs = [p for p in params if not p[1].startswith("out") and
                       p[1] not in ("n", "first_bad", "n_bad", "user", "hout")]
        self.outputs = [p for p in params if p[1].startswith("out") or p[1] == "hout"]
        SPECS[name] = self


def _array(x, dtype, name, fn):
    a = np.ascontiguousarray(x, dtype=dtype)  # no copy for C-contiguous input of that dtype
    return a


def _check_shape(a, shape, name, fn, n=None):
    want = ((n,) if n is not None else ()) + tuple(shape)
    if a.shape == want:
        return a
    # matrices may also come flat: (9,) for (3, 3), (n, 9) for (n, 3, 3)
    flat = ((n,) if n is not None else ()) + ((int(np.prod(shape)),) if len(shape) > 1 else ())
    if len(shape) > 1 and a.shape == flat:
        return a.reshape(want)
    raise ValueError("%s: argument %s has shape %s, expected %s" % (fn, name, a.shape, want))


def _is_batched(value, kind, shape):
    if kind == "f":
        return np.ndim(value) >= 1
    if kind.startswith("in") and not kind.endswith(("n", "*")):
        return np.ndim(value) > len(shape)
    return False


def call(spec, args, outs):
    """Calls spec's C function with numpy conversions; dispatches to a batch form when an
    input holds several elements and the function has one."""
    if spec.variants:
        pattern = tuple(_is_batched(a, p[1], p[2]) for a, p in zip(args, spec.inputs))
        if any(pattern):
            return _call_variant(spec, pattern, args, outs)
    return _call(spec, args, outs)


def _call_variant(spec, pattern, args, outs):
    chosen = None
    for pat, name in spec.variants:
        if tuple(pat) == pattern:
            chosen = SPECS[name]
    if chosen is None:  # broadcast the single operands against the batched ones
        full = [name for pat, name in spec.variants if all(pat)]
        if not full:
            raise ValueError("%s: no batch form takes this combination of single and batched "
                             "arguments" % spec.name)
        chosen = SPECS[full[0]]
        n = None
        for a, p, b in zip(args, spec.inputs, pattern):
            if b:
                n = np.shape(a)[0]
                break
        args = [a if b else np.broadcast_to(np.asarray(a, dtype=_f8), (n,) + np.shape(a))
                for a, b in zip(args, pattern)]
    bouts = None
    if outs:
        names = [p[0] for p in spec.outputs]
        bnames = [p[0] for p in chosen.outputs]
        bouts = {bn: outs.get(sn) for sn, bn in zip(names, bnames)}
    return _call(chosen, args, bouts)


def _call(spec, args, outs):
    fn = spec.name
    args = list(args)
    outs = outs or {}
    if len(args) != len(spec.inputs):
        raise TypeError("%s takes %d arguments (%d given)" % (fn, len(spec.inputs), len(args)))
    given = dict(zip((p[0] for p in spec.inputs), args))
    # the element count: from the first array of elements
    n = None
    for name, kind, shape in spec.params:
        if kind.startswith("in") and kind.endswith(("n", "*")) and name in given:
            n = np.shape(given[name])[0] if np.ndim(given[name]) else 1
            break
    if n is None:
        for name, kind, shape in spec.outputs:
            if kind.endswith(("n", "*")) and outs.get(name) is not None:
                n = np.shape(outs[name])[0]
                break
    for name, kind, shape in spec.params:
        if kind == "nin":  # a count no input array gives (generators): an argument
            n = int(given[name])
    cargs, keep, results, extras, errbox = [], [], [], {}, []
    for name, kind, shape in spec.params:
        if kind in ("n", "nin"):
            if n is None:
                raise TypeError("%s: cannot tell the element count" % fn)
            cargs.append(n)
        elif kind == "f":
            cargs.append(float(given[name]))
        elif kind == "i":
            cargs.append(int(given[name]))
        elif kind == "str":
            v = given[name]
            cargs.append(v.encode() if isinstance(v, str) else v)
        elif kind == "user":
            cargs.append(None)
        elif kind == "cb":
            cb = _callback(shape, given[name], errbox)
            keep.append(cb)
            cargs.append(ctypes.cast(cb, ctypes.c_void_p).value)
        elif kind == "hin":
            h = given[name]
            if not isinstance(h, Handle) or h._h is None:
                raise TypeError("%s: %s must be an open %s" % (fn, name, shape))
            keep.append(h)
            cargs.append(h._h)
        elif kind == "hout":
            box = ctypes.c_void_p()
            keep.append(box)
            cargs.append(ctypes.addressof(box))
            results.append(("h", box, shape))
        elif kind in ("first_bad", "n_bad"):
            box = ctypes.c_size_t(0)
            extras[kind] = box
            cargs.append(ctypes.addressof(box))
        elif kind.startswith("in"):
            a = _array(given[name], _DT[kind[2]], name, fn)
            if kind.endswith("n"):
                a = _check_shape(a, shape, name, fn, n)
            elif not kind.endswith("*"):
                a = _check_shape(a, shape, name, fn)
            keep.append(a)
            cargs.append(a.ctypes.data)
        else:  # outputs
            dt = _DT[kind[3]]
            o = outs.get(name)
            if o is False:  # an optional output not wanted: NULL, and left out of the result
                cargs.append(None)
                continue
            if o is None:
                if kind.endswith("*"):
                    raise TypeError("%s: pass the output array %s=" % (fn, name))
                o = np.empty(((n,) if kind.endswith("n") else ()) + tuple(shape), dtype=dt)
            else:
                if not (isinstance(o, np.ndarray) and o.dtype == dt and o.flags.c_contiguous
                        and o.flags.writeable):
                    raise ValueError("%s: %s= must be a writeable C-contiguous %s array"
                                     % (fn, name, np.dtype(dt).name))
                if kind.endswith("n"):
                    _check_shape(o, shape, name, fn, n)
                elif not kind.endswith("*"):
                    _check_shape(o, shape, name, fn)
            keep.append(o)
            cargs.append(o.ctypes.data)
            results.append(("a", o, shape))
    r = spec.cfunc(*cargs)
    if errbox:
        raise errbox[0]
    if not spec.status:
        return r.decode() if isinstance(r, bytes) else r
    if r:
        if extras:
            fb = extras.get("first_bad")
            nb = extras.get("n_bad")
            fail(r, fn, fb.value if fb is not None else None, nb.value if nb is not None else None)
        fail(r, fn)
    vals = []
    for typ, o, shape in results:
        if typ == "h":
            vals.append(HANDLE_CLASSES[shape](o.value))
        elif o.ndim == 0:
            vals.append(o.item())
        else:
            vals.append(o)
    if not vals:
        return None
    return vals[0] if len(vals) == 1 else tuple(vals)


# ----------------------------------------------------------------------------------------------
# Callbacks and handles
# ----------------------------------------------------------------------------------------------

def _callback(cbname, pyfunc, errbox):
    """A C function pointer of type cbname calling pyfunc with numpy views of its arrays. If
    pyfunc returns an array it is copied into the callback's (only) output array; an exception
    is re-raised after the C call returns (the callback reports QC_ERR_INVALID_ARGUMENT)."""
    ftype, info = CALLBACKS[cbname]

    def tramp(*cargs):
        try:
            pyargs, outs = [], []
            for (pname, ptype, pointer, const, size), a in zip(info, cargs):
                if pointer == 0:
                    pyargs.append(a)
                elif ptype == "void":
                    continue
                else:
                    arr = np.ctypeslib.as_array(a, shape=(size or 1,))
                    pyargs.append(arr)
                    if not const:
                        outs.append(arr)
            r = pyfunc(*pyargs)
            if r is None:
                return 0
            if np.ndim(r) >= 1 and len(outs) == 1:
                outs[0][...] = r
                return 0
            return int(r)
        except BaseException as e:  # never unwind through C
            errbox.append(e)
            return -8

    return ftype(tramp)


class Handle:
    """Base of the handle classes: owns one C object, freed by close(), by the context
    manager, or by a finalizer when garbage-collected."""
    _destroy = None
    _ctype = None

    def __init__(self, ptr):
        if not ptr:
            raise ValueError("null handle")
        self._h = ptr
        self._finalizer = weakref.finalize(self, type(self)._destroy, ptr)

    def close(self):
        """Frees the C object now (idempotent)."""
        if self._h is not None:
            self._finalizer()
            self._h = None

    @property
    def closed(self):
        return self._h is None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __repr__(self):
        return "<quatcalc.%s %s>" % (type(self).__name__,
                                     "closed" if self._h is None else hex(self._h))
