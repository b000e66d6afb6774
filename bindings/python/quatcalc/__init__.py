# SPDX-License-Identifier: MIT
"""quatcalc: quaternion and SO(3) calculus (Persson's notes) over the C library libquatcalc.

Conventions are the C API's: quaternions w, x, y, z (scalar first), Hamilton product, active
rotations, q (+) v = q Exp(v) (body frame), 3x3 matrices and Jacobians as (3, 3) arrays.
Every C function qc_<name> is available as quatcalc.<name>; single elements are (4,) / (3,) /
(3, 3) arrays, batches (n, 4) / (n, 3) / (n, 3, 3) call the C batch forms without copying
C-contiguous float64 input. Errors raise QuatcalcError subclasses. docs/python.md has more.

The C library is found through the QUATCALC_LIBRARY environment variable (a path), else the
installed SONAME libquatcalc.so.1."""
from ._api import *  # noqa: F401,F403
from ._api import FUNCTIONS, STATUS_CODES, QuatcalcError, __all__ as _api_all  # noqa: F401
from . import _api
from .interop import from_scalar_last, to_scalar_last, from_scipy, to_scipy  # noqa: F401
from .rotation import Rotation, Slerp, RotationSpline  # noqa: F401
from ._version import __version__  # noqa: F401

lib = _api._lib

__all__ = list(_api_all) + ["QuatcalcError", "FUNCTIONS", "STATUS_CODES", "lib",
                            "from_scalar_last", "to_scalar_last", "from_scipy", "to_scipy"] + \
    [k for k in dir(_api) if k.endswith("Error") or k.startswith("QC_")]
for _k in dir(_api):
    if _k.endswith("Error") or _k.startswith("QC_") or _k[:1].isupper():
        globals()[_k] = getattr(_api, _k)
