# SPDX-License-Identifier: MIT
"""quatcalc.fast: the fast tier (the C functions qc_fast_*) under the accurate functions' names.

`from quatcalc import fast as qc` then `qc.compose(q, p)` calls qc_fast_compose: the same
conventions, checks, errors and batch shapes as quatcalc.compose, in plain double arithmetic (a
few u instead of about 1 u; the C header's Fast tier section and docs/fast.md give the bounds
and what the tier does not promise). Only the functions the tier has are here; the
generated wrappers are quatcalc.fast_<name>, re-exported without the prefix, the C batch forms'
names (rotate_n, ...) included as in quatcalc."""
from . import _api

__all__ = [k[len("fast_"):] for k in _api.__all__ if k.startswith("fast_")]
for _k in _api.FUNCTIONS:
    if _k.startswith("qc_fast_"):
        globals()[_k[len("qc_fast_"):]] = getattr(_api, _k[len("qc_"):])
del _k
