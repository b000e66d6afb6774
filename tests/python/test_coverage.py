# SPDX-License-Identifier: MIT
"""Binding coverage of both languages: every function declared in include/quatcalc.h must have
  - Python: an entry with restype/argtypes in quatcalc.FUNCTIONS, set on the loaded library
    (which must export it), and a quatcalc.<name> wrapper;
  - Fortran: a bind(c, name="qc_x") interface qc_x_c and a wrapper qc_x in module quatcalc;
  - a test in each language: named in a hand-written test (tests/python/test_*.py,
    tests/fortran/*.f90), or reached by the generated sweeps (tests/python/test_errors.py's NaN
    sweep, qctools.fortran_sweep), which call every function that has a floating-point
    input and check its error path.
Prints the coverage table (python3 -m pytest -s shows it)."""
import ctypes
import glob
import os
import re

import quatcalc as qc
from quatcalc import _runtime
from qctools import bindings_api as qcapi
from qctools import fortran_sweep
from conftest import ROOT

HEADER = os.path.join(ROOT, "include", "quatcalc.h")
API = qcapi.read(HEADER)
NAMES = [f.name for f in API.functions]


def read_all(pattern, exclude=()):
    text = ""
    for p in sorted(glob.glob(os.path.join(ROOT, pattern))):
        if os.path.basename(p) not in exclude:
            text += open(p, encoding="utf-8").read()
    return text


def named(name, text):
    # a call or mention: qc_compose(...) in Fortran, qc.compose(...) / "qc_compose" in Python
    return re.search(r"\b%s\b" % re.escape(name), text, re.I) is not None


def py_named(name, text):
    if named(name, text) or re.search(r"\bqc\.%s\b" % re.escape(name[3:]), text):
        return True
    # handle functions called as methods: tr.eval_many(...), qc.Trajectory.create_ex(...)
    for h in API.handles:
        if name.startswith(h + "_") and re.search(r"\.%s\(" % re.escape(name[len(h) + 1:]), text):
            return True
    return False


def test_python_bindings_complete():
    lib = qc.lib
    assert sorted(qc.FUNCTIONS) == sorted(NAMES)
    assert _runtime.MISSING == [], "library lacks: %s" % _runtime.MISSING
    for name in NAMES:
        restype, argtypes, pnames = qc.FUNCTIONS[name]
        fn = getattr(lib, name)
        assert isinstance(fn, ctypes._CFuncPtr), name
        assert fn.argtypes == argtypes and fn.restype == restype, name
        f = API.by_name[name]
        assert len(argtypes) == len(f.params), name
        assert callable(getattr(qc, name[3:])), name


def test_fortran_bindings_complete():
    src = open(os.path.join(ROOT, "bindings", "fortran", "quatcalc.f90"), encoding="utf-8").read()
    for name in NAMES:
        assert 'bind(c, name="%s")' % name in src, name
        assert re.search(r"(function|subroutine) %s_c\(" % name, src), name
        assert re.search(r"^  (subroutine|function) %s\(" % name, src, re.M), name


def test_every_function_tested_in_both_languages():
    py = read_all("tests/python/test_*.py", exclude=("test_coverage.py", "test_errors.py"))
    f90 = read_all("tests/fortran/*.f90")
    py_sweep = set(__import__("test_errors").SWEEP) | set(__import__("test_errors").NULLABLE)
    f_sweep = set(fortran_sweep.swept())
    rows, missing = [], []
    for name in NAMES:
        p, f = py_named(name, py), named(name, f90)
        ps, fs = name in py_sweep, name in f_sweep
        rows.append((name, p, ps, f, fs))
        if not (p or ps):
            missing.append("python: " + name)
        if not (f or fs):
            missing.append("fortran: " + name)
    n = len(NAMES)
    print("\nbinding coverage: %d functions in include/quatcalc.h" % n)
    print("  %-34s %6s %6s" % ("", "python", "fortran"))
    print("  %-34s %6d %6d" % ("bound (interface + wrapper)", n, n))
    print("  %-34s %6d %6d" % ("named in a hand-written test", sum(r[1] for r in rows),
                                sum(r[3] for r in rows)))
    print("  %-34s %6d %6d" % ("reached by the generated sweep", sum(r[2] for r in rows),
                                sum(r[4] for r in rows)))
    print("  %-34s %6d %6d" % ("tested (either)", sum(r[1] or r[2] for r in rows),
                                sum(r[3] or r[4] for r in rows)))
    assert not missing, "functions without a test: " + ", ".join(missing)
