# SPDX-License-Identifier: MIT
"""The hand-written part of the binding: finding and checking the library, the errors, the
generic caller the generated wrappers fall back to (any argument form, batches), handles and
callbacks, and the link to quatcalc._ext (element-wise calls with numpy semantics in C). No
math here: the C library does it."""
import builtins
import ctypes
import enum
import importlib.machinery
import importlib.util
import os
import threading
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
    (None otherwise). The outputs of the failing element(s) were left untouched.
    Every error class pickles with these fields (and any attribute set on the instance), so it
    crosses process boundaries: multiprocessing, concurrent.futures."""

    status = None

    def __init__(self, status, function, message, index=None, count=None):
        self.status, self.function, self.message = status, function, message
        self.index, self.count = index, count
        self.name = _status_string(status).decode().split(":")[0] if _status_string else str(status)
        text = "%s: %s" % (self.name, message)
        if index is not None:
            text += " (first failing element %d, %d failed)" % (index, count or 0)
        super().__init__(text)

    def __reduce__(self):
        # the default rebuilds from args (the text alone), which __init__ cannot take
        return (type(self), (self.status, self.function, self.message, self.index, self.count),
                self.__dict__)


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
    """QUATCALC_LIBRARY alone when set; else the installed SONAME (the loader's search, then
    /usr/local), and last the copy pip install bundled in the package (quatcalc/_lib)."""
    env = os.environ.get("QUATCALC_LIBRARY")
    if env:
        return [env]
    soname = "libquatcalc.so.%d" % major
    return [soname] + [os.path.join(d, soname) for d in
                       ("/usr/local/lib", "/usr/local/lib64", "/usr/local/lib/x86_64-linux-gnu")] + \
        [os.path.join(os.path.dirname(os.path.abspath(__file__)), "_lib", soname)]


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
    for name, (restype, argtypes, _names) in functions.items():
        try:
            fn = getattr(lib, name)
        except AttributeError:
            # a development build older than the header: calling it raises
            MISSING.append(name)
            setattr(lib, name, _missing(name, lib._name))
            continue
        fn.restype = restype
        fn.argtypes = argtypes
    _status_string = lib.qc_status_string
    _last_error = lib.qc_last_error_message
    NAMES[:] = list(functions)
    _load_ext(functions)
    return lib


# ----------------------------------------------------------------------------------------------
# quatcalc._ext: the element-wise functions' numpy semantics in C
# ----------------------------------------------------------------------------------------------

NAMES = []   # the header's functions in order: index = the function's id in _ext
ext = None   # the extension module, or None (then apply_py does the same through ctypes)


def _load_ext(functions):
    """Imports _ext (QUATCALC_EXTENSION names a built one, e.g. in a build tree; else the one
    bundled in the package) and gives it the addresses of the loaded library's functions."""
    global ext, apply, series
    path = os.environ.get("QUATCALC_EXTENSION")
    try:
        if path:
            loader = importlib.machinery.ExtensionFileLoader("quatcalc._ext", path)
            spec = importlib.util.spec_from_file_location("quatcalc._ext", path, loader=loader)
            mod = importlib.util.module_from_spec(spec)
            loader.exec_module(mod)
        else:
            from . import _ext as mod
    except ImportError:
        if path:
            raise
        return
    mod.bind(tuple(None if name in MISSING else ctypes.cast(getattr(lib, name), ctypes.c_void_p).value
                   for name in functions))
    mod.set_fail(fail)
    ext = mod
    apply = mod.apply
    series = mod.series


def apply_py(fid, ins, outs, ints=(), labels=None):
    """What _ext.apply and _ext.series do, through ctypes and the generic caller: single
    elements and the C batch forms only (no broadcasting over several leading axes, no
    element loop), one series (no leading axes)."""
    spec = SPECS[NAMES[fid]]
    ins, ints = list(ins), list(ints)
    args = [ints.pop(0) if p[1] in ("i", "hin") else ins.pop(0) for p in spec.inputs]
    r = call(spec, args, {p[0]: o for p, o in zip(spec.outputs, outs)})
    return r


apply = series = apply_py  # series_py would be the same: one series, through ctypes


def series_h(fid, ins, outs, ints, hpos):
    """_ext.series for a function taking handles: ints holds them (at the positions hpos) as
    Handle objects, each held open (counted in flight) while the C call runs and passed as its
    address. Without _ext, the generic caller (one series)."""
    if ext is None:
        return apply_py(fid, ins, outs, ints)
    vals, held = list(ints), []
    try:
        for j, k in enumerate(hpos):
            h = vals[k]
            if not isinstance(h, Handle):
                fn = NAMES[fid]
                name, _, ctype = [p for p in SPECS[fn].inputs if p[1] == "hin"][j]
                raise TypeError("%s: %s must be an open %s, not %s"
                                % (fn, name, ctype, type(h).__name__))
            vals[k] = h._enter(NAMES[fid])
            held.append(h)
        return ext.series(fid, ins, outs, tuple(vals))
    finally:
        for h in held:
            h._exit()


_ENUM_VALUES = {}  # enum class -> {member name: int}: a dict lookup, not Enum's __getitem__


def enum_arg(value, cls, name, fn):
    """An enum argument as its int: a member of cls, its name in any case, or an int (the C
    function checks the value)."""
    t = type(value)
    if t is str:
        names = _ENUM_VALUES.get(cls)
        if names is None:
            names = _ENUM_VALUES[cls] = {k: int(v) for k, v in cls.__members__.items()}
        r = names.get(value.upper())
        if r is None:
            raise ValueError("%s: %s=%r is not one of %s" % (
                fn, name, value, ", ".join(repr(m.lower()) for m in cls.__members__)))
        return r
    if t is cls or (t is int and -2147483648 <= value < 2147483648):
        return int(value)
    if isinstance(value, enum.Enum) and not isinstance(value, cls):
        raise TypeError("%s: %s must be a %s, not %r" % (fn, name, cls.__name__, value))
    return int_arg(value, name, fn)


def count_arg(value, name, fn):
    """An element count (size_t) passed as an argument: a non-negative int."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError("%s: %s must be an int, not %s" % (fn, name, type(value).__name__))
    if value < 0:
        raise ValueError("%s: %s=%d is negative" % (fn, name, value))
    return int(value)


_INT_BITS = {"int8_t": (8, True), "uint8_t": (8, False), "int16_t": (16, True),
             "uint16_t": (16, False), "int32_t": (32, True), "uint32_t": (32, False),
             "int64_t": (64, True), "uint64_t": (64, False), "int": (32, True),
             "qc_status": (32, True), "size_t": (64, False)}


def int_arg(value, name, fn, ctype="int32_t"):
    """An integer argument of C type ctype, checked against that type's range."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError("%s: %s must be an int, not %s" % (fn, name, type(value).__name__))
    value = int(value)
    bits, signed = _INT_BITS[ctype]
    lo, hi = (-2**(bits - 1), 2**(bits - 1)) if signed else (0, 2**bits)
    if not lo <= value < hi:
        raise ValueError("%s: %s=%d is out of the range of %s" % (fn, name, value, ctype))
    return value


# ----------------------------------------------------------------------------------------------
# Generic caller: every argument form, batches, handles, callbacks
# ----------------------------------------------------------------------------------------------

SPECS = {}
HANDLE_CLASSES = {}
CALLBACKS = {}
_DT = {"d": np.float64, "i": np.int32, "z": np.uintp, "u": np.uint32, "b": np.bool_}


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


def _array(x, dtype, name, fn, scalar=False):
    """x as a C-contiguous array of dtype (no copy when it is one); TypeError naming the
    argument for anything but real numbers (None, complex, strings, objects, bools)."""
    if x is None:
        raise TypeError("%s: argument %s is None (expected real numbers)" % (fn, name))
    if not (isinstance(x, np.ndarray) and x.dtype == dtype):
        try:
            raw = np.asarray(x)
        except (TypeError, ValueError) as e:
            raise TypeError("%s: argument %s is not an array of real numbers (%s)"
                            % (fn, name, e)) from None
        if raw.dtype.kind not in "fiu":
            raise TypeError("%s: argument %s must be real numbers, not dtype %s"
                            % (fn, name, raw.dtype))
        x = raw
    return np.asarray(x, dtype=dtype) if scalar else np.ascontiguousarray(x, dtype=dtype)


def _check_shape(a, shape, name, fn, n=None):
    """a in the shape (n,) + shape (n None: shape); name says what a is ("argument q", "out=")."""
    want = ((n,) if n is not None else ()) + tuple(shape)
    if a.shape == want:
        return a
    # matrices may also come flat: (9,) for (3, 3), (n, 9) for (n, 3, 3)
    flat = ((n,) if n is not None else ()) + ((int(np.prod(shape)),) if len(shape) > 1 else ())
    if len(shape) > 1 and a.shape == flat:
        return a.reshape(want)
    raise ValueError("%s: %s has shape %s, expected %s" % (fn, name, a.shape, want))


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
    bouts = labels = None
    names = [p[0] for p in spec.outputs]
    bnames = [p[0] for p in chosen.outputs]
    lacking = [n for n in names[len(bnames):] if (outs or {}).get(n) is not False]
    if lacking:  # the batch form has no such output (qc_to_euler_n: no gimbal flags)
        raise ValueError("%s: without quatcalc._ext, batched input needs %s, which has no "
                         "output %s (pass %s)" % (spec.name, chosen.name, ", ".join(lacking),
                                                  ", ".join(n + "=False" for n in lacking)))
    if outs:
        bouts = {bn: outs.get(sn) for sn, bn in zip(names, bnames)}
        labels = dict(zip(bnames, names))  # errors name the keyword the caller used
    return _call(chosen, args, bouts, labels)


def _call(spec, args, outs, labels=None):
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
            if kind.endswith(("n", "*")) and outs.get(name) is not None and \
                    outs.get(name) is not False:
                n = np.shape(outs[name])[0]
                break
    for name, kind, shape in spec.params:
        if kind == "nin":  # a count no input array gives (generators): an argument
            n = count_arg(given[name], name, fn)
    held = []  # the handles this call holds (counted in flight) until it returns
    try:
        return _call_c(spec, fn, n, given, outs, labels or {}, held)
    finally:
        for h in held:  # a close() meanwhile frees the object on the last _exit()
            h._exit()


def _check_out(o, dt, name, fn):
    """The out= rules, the same for every path (single, batch, broadcast forms)."""
    if not isinstance(o, np.ndarray):
        raise TypeError("%s: %s= must be a numpy array, not %s" % (fn, name, type(o).__name__))
    if o.dtype != dt:
        raise ValueError("%s: %s= has dtype %s, expected %s (no conversion: the result is "
                         "written in place)" % (fn, name, o.dtype, np.dtype(dt).name))
    flags = o.flags
    if not flags.c_contiguous:
        raise ValueError("%s: %s= must be C-contiguous" % (fn, name))
    if not flags.writeable:
        raise ValueError("%s: %s= is read-only" % (fn, name))


def _outputs_apart(fn, arrays_out):
    """Outputs overlapping each other cannot all be honoured: refused."""
    for i, (oname, o, _) in enumerate(arrays_out):
        for oname2, o2, _ in arrays_out[i + 1:]:
            if np.may_share_memory(o, o2):
                raise ValueError("%s: outputs %s= and %s= overlap" % (fn, oname, oname2))


def _separate(fn, cargs, keep, arrays_in, arrays_out):
    """Partial overlap of an out= with an input: the input is copied first, so the result is the
    non-overlapping call's; exactly the same memory (same start, same size) is in-place use,
    which the C functions support, and stays as it is. Every array here is C-contiguous, so
    the bounds test on [address, address + nbytes) is exact (what np.shares_memory finds)."""
    _outputs_apart(fn, arrays_out)
    spans = [(cargs[opos], cargs[opos] + o.nbytes) for _, o, opos in arrays_out]
    for k, (iname, a, pos) in enumerate(arrays_in):
        lo, hi = cargs[pos], cargs[pos] + a.nbytes
        for olo, ohi in spans:
            if lo < ohi and olo < hi and (lo, hi) != (olo, ohi):
                a = a.copy()
                keep.append(a)
                cargs[pos] = a.ctypes.data
                arrays_in[k] = (iname, a, pos)
                break


def _call_c(spec, fn, n, given, outs, labels, held):
    cargs, keep, results, extras, errbox = [], [], [], {}, []
    arrays_in, arrays_out = [], []  # (name, array, position in cargs): for the overlap rule
    for name, kind, shape in spec.params:
        if kind in ("n", "nin"):
            if n is None:
                raise TypeError("%s: cannot tell the element count" % fn)
            cargs.append(n)
        elif kind == "f":
            v = _array(given[name], _f8, name, fn, scalar=True)
            if v.ndim:
                raise ValueError("%s: argument %s must be a single number, not shape %s"
                                 % (fn, name, v.shape))
            cargs.append(float(v))
        elif kind == "i":
            cargs.append(given[name])  # checked by the wrapper (int_arg); ctypes converts
        elif kind == "str":
            v = given[name]
            if not isinstance(v, (str, bytes)):  # else ctypes' ArgumentError would escape
                raise TypeError("%s: %s must be a str, not %s" % (fn, name, type(v).__name__))
            cargs.append(v.encode() if isinstance(v, str) else v)
        elif kind == "user":
            cargs.append(None)
        elif kind == "cb":
            cb = _callback(shape, given[name], errbox)
            keep.append(cb)
            cargs.append(ctypes.cast(cb, ctypes.c_void_p).value)
        elif kind == "hin":
            h = given[name]
            if not isinstance(h, Handle):
                raise TypeError("%s: %s must be an open %s, not %s"
                                % (fn, name, shape, type(h).__name__))
            ptr = h._enter(fn, name)
            held.append(h)
            cargs.append(ptr)
        elif kind == "hout":
            box = ctypes.c_void_p()
            keep.append(box)
            cargs.append(ctypes.addressof(box))
            results.append(("h", box, shape, None, None))
        elif kind in ("first_bad", "n_bad"):
            box = ctypes.c_size_t(0)
            extras[kind] = box
            cargs.append(ctypes.addressof(box))
        elif kind.startswith("in"):
            a = _array(given[name], _DT[kind[2]], name, fn)
            if kind.endswith("n"):
                a = _check_shape(a, shape, "argument " + name, fn, n)
            elif not kind.endswith("*"):
                a = _check_shape(a, shape, "argument " + name, fn)
            keep.append(a)
            arrays_in.append((name, a, len(cargs)))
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
                label = labels.get(name, name)
                _check_out(o, dt, label, fn)
                if kind.endswith("n"):
                    _check_shape(o, shape, label + "=", fn, n)
                elif not kind.endswith("*"):
                    _check_shape(o, shape, label + "=", fn)
                arrays_out.append((label, o, len(cargs)))
            user = o
            if kind[3] == "b":  # C writes an int32 1 / 0: copied into the bool result after
                o = np.zeros(o.shape, dtype=np.int32)
            keep.append(o)
            cargs.append(o.ctypes.data)
            results.append(("a", o, shape, kind[3], user))
    if arrays_out:
        _separate(fn, cargs, keep, arrays_in, arrays_out)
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
    for typ, o, shape, code, user in results:
        if typ == "h":
            vals.append(HANDLE_CLASSES[shape](o.value))
        elif code == "b":
            if user is not o:
                user[...] = o != 0
                vals.append(user)
            else:
                vals.append(bool(o) if o.ndim == 0 else o != 0)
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
    """A C function pointer of type cbname calling pyfunc with numpy views of its arrays.
    pyfunc reports through its return value:
      None          it wrote the (only) output array, which is NaN until written;
      an int        a status: 0 success, any other int32 stops the C function, which then
                    fails with its documented status (qc_integrate_rate_fn: the header's);
      array-like    the output itself, copied into the callback's only output array (exactly
                    its shape, real numbers).
    Anything else (a float, a bool, a string, an int beyond int32, a wrong shape, None with the
    output unwritten) and any exception pyfunc raises are not a success: the trampoline
    returns a non-zero status so the C function stops and fails, and the caller re-raises the
    Python exception (TypeError / ValueError naming the callback for a bad result) after the C
    call returns. Nothing unwinds through C."""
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
                        if ptype == "double":
                            arr[...] = np.nan  # a None result must have written it
                        outs.append((pname, arr))
            r = pyfunc(*pyargs)
            return _callback_status(cbname, r, outs)
        except BaseException as e:  # never unwind through C
            errbox.append(e)
            return -8

    return ftype(tramp)


def _callback_status(cbname, r, outs):
    what = "%s callback" % cbname
    if r is None:
        if any(np.isnan(o).any() for _, o in outs):
            raise ValueError("%s returned None but left %s unwritten (return the value or "
                             "fill the array)" % (what, ", ".join(n for n, _ in outs)))
        return 0
    if isinstance(r, (int, np.integer)) and not isinstance(r, bool):
        r = int(r)
        if not -2**31 <= r < 2**31:
            raise ValueError("%s returned %d, which is not an int32 status" % (what, r))
        return r
    if len(outs) == 1 and not isinstance(r, (float, bool, str, bytes, np.generic)):
        name, o = outs[0]
        try:
            a = np.asarray(r)
        except Exception:
            a = None
        if a is None or a.dtype.kind not in "fiu":
            raise TypeError("%s returned %r: %s must be real numbers" % (what, r, name))
        if a.shape != o.shape:
            raise ValueError("%s returned %r: %s must have shape %s" % (what, r, name, o.shape))
        o[...] = a
        return 0
    raise TypeError("%s returned %r (%s): expected None (output written), an int status (0: "
                    "success) or the output values" % (what, r, type(r).__name__))


class Handle:
    """Base of the handle classes: owns one C object, freed by close(), by the context
    manager, or by a finalizer when garbage-collected. Safe to share between threads, close()
    included: every call holds the handle while it runs (a count of calls in flight under a
    lock); close() marks the handle closed at once, so that later calls raise TypeError
    ("... is closed"), and the C object is freed by close() when no call is in flight, else by
    the last call in flight when it returns. close() never blocks and never frees under a
    running call."""
    _destroy = None
    _ctype = None

    def __init__(self, ptr):
        if not ptr:
            raise ValueError("null handle")
        self._h = ptr
        self._lock = threading.Lock()
        self._calls = 0
        self._finalizer = weakref.finalize(self, type(self)._destroy, ptr)

    def _enter(self, fn, name="handle"):
        """A call starts: its C pointer, counted in flight until _exit()."""
        with self._lock:
            if self._h is None:
                raise TypeError("%s: %s is a closed %s (close() was called)"
                                % (fn, name, type(self).__name__))
            self._calls += 1
            return self._h

    def _exit(self):
        with self._lock:
            self._calls -= 1
            last = self._calls == 0 and self._h is None
        if last:
            self._finalizer()

    def close(self):
        """Frees the C object: now, or when the last call in flight on another thread
        returns. Idempotent; calls after close() raise TypeError."""
        with self._lock:
            if self._h is None:
                return
            self._h = None
            idle = self._calls == 0
        if idle:
            self._finalizer()

    @property
    def closed(self):
        return self._h is None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __repr__(self):
        """What the handle holds, from its own query methods (a Trajectory: its kind, sample
        count, time range and range policy), or that it is closed."""
        name = type(self).__name__
        if self._h is None:
            return "<quatcalc.%s, closed>" % name
        try:
            return "<quatcalc.%s %s>" % (name, self._describe())
        except Exception:  # a query failing (closed meanwhile) must not break repr
            return "<quatcalc.%s at %s>" % (name, hex(self._h or 0))

    def _describe(self):
        """The handle's contents in words, from its query methods when it has them."""
        words = []
        if hasattr(self, "info"):
            words += [_enum_name(k, v) for k, v in zip(("kind", "policy"), self.info())]
        if hasattr(self, "sample_count"):
            words.append("%d samples" % self.sample_count())
        if hasattr(self, "range"):
            words.append("t in [%r, %r]" % tuple(self.range()))
        return ", ".join(words)


ENUMS = {}  # argument name -> IntEnum class, for reprs (filled by the generated module)


def _enum_name(arg, value):
    cls = ENUMS.get(arg)
    try:
        return "%s=%s" % (arg, cls(value).name.lower()) if cls else "%s=%d" % (arg, value)
    except ValueError:
        return "%s=%d" % (arg, value)
