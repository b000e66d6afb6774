# SPDX-License-Identifier: MIT
"""Reads include/quatcalc.h for the binding generator: functions, constants, handle and callback
typedefs, with each declaration's doc comment. The reading of declarations and doc comments is
qctools.header's (one parser for all tools); this module adds what the bindings need:
output/batch views of parameters and functions, constants, handles, callbacks, batch shapes."""
import re

from qctools import header as qcheader
from qctools import version


class Param(qcheader.Param):
    """One C parameter (see qcheader.Param), plus the element shape of a batch array."""

    def __init__(self, text):
        super().__init__(text)
        # filled in by the shape pass: element shape of a batch array (None: unknown)
        self.elem = None

    @property
    def is_output(self):
        return self.pointer == 1 and not self.const and self.type not in ("void", "char")


# names of a `size_t` parameter that is the element count of the function's unsized arrays
# (other size_t values, e.g. `steps`, are plain numbers; unsized pointers are then scalars)
COUNT_NAMES = ("n", "m", "count", "n_samples", "length")


class Function(qcheader.Function):
    """One QC_API function (see qcheader.Function); doc is the comment text without its frame."""

    def __init__(self, *args):
        super().__init__(*args)
        self.doc = clean_doc(self.doc) if self.doc else ""

    @property
    def returns_status(self):
        return self.ret == "qc_status"

    @property
    def count_param(self):
        """The element count `size_t n` of a function over arrays, or None."""
        for p in self.params:
            if p.name in COUNT_NAMES and p.type == "size_t" and p.pointer == 0:
                return p
        return None

    @property
    def is_batch(self):
        return self.count_param is not None


class Callback:
    def __init__(self, name, ret, params, doc):
        self.name, self.ret, self.params, self.doc = name, ret, params, doc


class Api:
    def __init__(self, functions, constants, handles, callbacks):
        self.functions, self.constants, self.handles, self.callbacks = \
            functions, constants, handles, callbacks
        self.by_name = {f.name: f for f in functions}


def clean_doc(comment):
    """The text of a /* ... */ comment without the frame."""
    body = comment[2:-2]
    lines = []
    for l in body.split("\n"):
        l = re.sub(r"^\s*\* ?", "", l)
        lines.append(l.rstrip())
    if lines:
        lines[0] = lines[0].lstrip()
    while lines and not lines[0].strip():
        lines.pop(0)
    while lines and not lines[-1].strip():
        lines.pop()
    return "\n".join(lines)


def read(path):
    h = qcheader.read_all(path, Param, Function)
    constants, handles, callbacks = list(version.macros()), [], []
    for s in h.directives:
        d = re.match(r"#\s*define\s+(QC_[A-Z0-9_]+)\s+\(?\s*(-?\d+)\s*\)?\s*(/\*.*)?$", s)
        if d and d.group(1) != "QC_API":
            constants.append((d.group(1), int(d.group(2))))
    for flat, doc in h.typedefs:
        t = re.match(r"typedef struct (\w+) (\w+) ;$", flat.replace(";", " ;"))
        if t:
            handles.append(t.group(2))
        c = re.match(r"typedef (.*?)\(\s*\*\s*(\w+)\s*\)\s*\((.*)\)\s*;$", flat)
        if c:
            callbacks.append(Callback(c.group(2), c.group(1).strip(),
                                      qcheader.params_of(c.group(3), Param),
                                      clean_doc(doc) if doc else ""))
    api = Api(h.functions, constants, handles, callbacks)
    infer_shapes(api)
    return api


BATCH_SUFFIXES = ("_n_scalar", "_1n", "_n1", "_n")
BATCH_EXTRA = ("first_bad", "n_bad")


def single_of(api, f):
    """The single-element function a qc_<op>_n batch form applies per element, or None."""
    if not f.is_batch:
        return None
    for suf in BATCH_SUFFIXES:
        if f.name.endswith(suf):
            s = api.by_name.get(f.name[: -len(suf)])
            if s and not s.is_batch:
                return s
    return None


def core_params(f):
    """A batch function's per-element parameters (without n, first_bad, n_bad)."""
    return [p for p in f.params if p is not f.count_param and p.name not in BATCH_EXTRA]


def infer_shapes(api):
    """Element sizes of the unsized arrays of batch forms, position by position from the
    single-element function (inputs to inputs, outputs to outputs)."""
    for f in api.functions:
        s = single_of(api, f)
        if not s:
            continue
        bi = [p for p in core_params(f) if not p.is_output]
        bo = [p for p in core_params(f) if p.is_output]
        si = [p for p in s.params if not p.is_output]
        so = [p for p in s.params if p.is_output]
        if len(bi) != len(si) or len(bo) != len(so):
            continue
        for b, q in list(zip(bi, si)) + list(zip(bo, so)):
            if b.pointer and b.size is None:
                b.elem = q.size if q.pointer else 1
