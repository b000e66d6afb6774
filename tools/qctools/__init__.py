# SPDX-License-Identifier: MIT
"""The project's generators and checkers, one package. Run from the repository root as

    PYTHONPATH=tools python3 -m qctools.<tool> [arguments]

(CMake sets PYTHONPATH itself). Every tool reads include/quatcalc.h through qctools.header:

    header        the header's declarations and doc comments; `lint` checks its rules
    api_table     the C table of every function for the generic reliability tests
    bindings_api  the header as the binding generator sees it (shapes, handles, callbacks)
    genbindings   the Fortran module and the Python package's _api.py (--check: current?)
    fortran_sweep the Fortran NaN sweep over every wrapper
    names         exported names: header, version script and library agree
    doxyfilter    Doxygen input filter of the header
"""
import os

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
HEADER = os.path.join(ROOT, "include", "quatcalc.h")
