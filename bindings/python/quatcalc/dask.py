# SPDX-License-Identifier: MIT
"""Element-wise quatcalc functions on dask arrays, block by block (docs/dask.md).

    import dask.array as da, quatcalc as qc
    Q = da.from_array(quaternions, chunks=(10**6, 4))        # (n, 4), one chunk over the 4
    V = qc.blockwise(qc.rotate, Q, points)                   # lazy (n, 3)
    V.compute()                                              # or on a distributed.Client

Nothing here schedules: dask.array.apply_gufunc does, with the function's element shapes as
the gufunc signature, so leading axes broadcast and chunk as dask's rules say. quatcalc's
functions, arrays and exceptions pickle, so a distributed cluster runs them unchanged."""
import numpy as np

from . import _runtime as _rt


def signature(fn):
    """The gufunc signature of an element-wise function, e.g. rotate -> '(q0),(v0)->(o0)', with
    the fixed sizes of the output dimensions and the output dtypes."""
    spec = _rt.SPECS.get("qc_" + getattr(fn, "__name__", ""))
    if spec is None or not any(p[1].startswith("out") for p in spec.outputs):
        raise TypeError("blockwise: %r is not a quatcalc function" % (fn,))
    sizes, parts_in, parts_out, dtypes = {}, [], [], []
    for name, kind, shape in spec.inputs:
        if kind == "i":
            continue  # enum arguments go by keyword
        if kind not in ("ind", "f"):
            raise TypeError("blockwise: %s is not element-wise (argument %s)" % (spec.name, name))
        parts_in.append("(%s)" % ",".join("%s%d" % (name, j) for j in range(len(shape or ()))))
    for name, kind, shape in spec.outputs:
        if kind not in ("outd", "outi", "outb"):
            raise TypeError("blockwise: %s is not element-wise (output %s)" % (spec.name, name))
        dims = ["%s_%d" % (name, j) for j in range(len(shape or ()))]
        sizes.update(zip(dims, shape or ()))
        parts_out.append("(%s)" % ",".join(dims))
        dtypes.append({"d": np.float64, "i": np.int32, "b": np.bool_}[kind[3]])
    sig = ",".join(parts_in) + "->" + ",".join(parts_out)
    return sig, sizes, dtypes


def blockwise(fn, *args, **kwargs):
    """fn (an element-wise quatcalc function) applied to dask arrays (or numpy arrays and
    numbers mixed with them) block by block: dask.array.apply_gufunc with fn's element shapes.
    The element axes (the last 1 or 2 of each array) must each be one chunk (dask rechunks
    them otherwise when allow_rechunk=True is passed). Enum arguments go by keyword
    (method='coning'). Returns a dask array, or a tuple of them for several outputs; the
    values are those of fn on the whole arrays, bit for bit (the same C calls per element)."""
    import dask.array as da
    sig, sizes, dtypes = signature(fn)
    allow = kwargs.pop("allow_rechunk", False)
    many = len(dtypes) > 1
    return da.apply_gufunc(fn, sig, *args, output_dtypes=tuple(dtypes) if many else dtypes[0],
                           output_sizes=sizes, allow_rechunk=allow, vectorize=False, **kwargs)
