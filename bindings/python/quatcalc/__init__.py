# SPDX-License-Identifier: MIT
"""quatcalc: quaternion and SO(3) calculus (Persson's notes) over the C library libquatcalc.

Conventions are the C API's: quaternions w, x, y, z (scalar first), Hamilton product, active
rotations, q (+) v = q Exp(v) (body frame), 3x3 matrices and Jacobians as (3, 3) arrays.
Every C function qc_<name> is available as quatcalc.<name>.

numpy semantics (the element-wise functions: every function whose arguments are fixed-shape
arrays and numbers): an argument is one element, (4,) / (3,) / (3, 3) / a number, or an array
of them with any leading axes; the leading axes broadcast by numpy's rules and the result has
the broadcast leading shape. The C batch forms run when the inputs are whole C-contiguous
batches or single elements, otherwise a loop in C over the element function; no Python runs
per element. Inputs may be any real numbers (float16/32/64, longdouble, integer dtypes, lists),
computed in float64 (longdouble is rounded to float64); results are float64 (bool for the
predicates, a Python float / bool for a single element). None, complex, strings, objects and
bools raise TypeError naming the argument.

out= (or each output by its name): a C-contiguous, writeable numpy array of the result's dtype
and shape (no casting), else TypeError / ValueError before anything is written. An input whose
memory overlaps an out= is copied first (so the result is the non-overlapping call's), unless
it is exactly that array (in-place use); outputs overlapping each other raise ValueError.

Errors raise QuatcalcError subclasses (status, message, function, index, count), which pickle.
docs/python.md has more. The C library is found through the QUATCALC_LIBRARY environment
variable (a path), else the installed SONAME libquatcalc.so.1, else the copy bundled in the
package by pip install."""
from . import _api
from ._api import *  # noqa: F401,F403
from ._api import FUNCTIONS, STATUS_CODES, __all__ as _api_all  # noqa: F401
from .interop import from_scalar_last, to_scalar_last, from_scipy, to_scipy  # noqa: F401
from .rotation import Rotation, Slerp, RotationSpline  # noqa: F401
from .dask import blockwise  # noqa: F401
from ._version import __version__  # noqa: F401

lib = _api._lib  # the ctypes library (argtypes and restype set): not in __all__

# the header's QC_* constants stay attributes (the enums are the Python spelling); the C batch
# forms too (compose_n is compose)
for _k in dir(_api):
    if _k.startswith("QC_") or (_k.endswith(("_n", "_1n", "_n1", "_n_scalar")) and
                                callable(getattr(_api, _k))):
        globals()[_k] = getattr(_api, _k)
del _k

__all__ = list(_api_all) + ["Rotation", "Slerp", "RotationSpline", "from_scalar_last",
                            "to_scalar_last", "from_scipy", "to_scipy", "blockwise", "FUNCTIONS",
                            "STATUS_CODES", "__version__"]
