# SPDX-License-Identifier: MIT
import os

import numpy as np
import pytest

ROOT = os.environ.get("QC_SOURCE_DIR") or os.path.normpath(
    os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.fixture
def rng():
    return np.random.default_rng(20261213)


def unit(rng, n=None):
    x = rng.normal(size=(4,) if n is None else (n, 4))
    return x / np.linalg.norm(x, axis=-1, keepdims=True)


def have(name):
    """True when the loaded library exports name (the header may be ahead of a dev build)."""
    import quatcalc
    from quatcalc import _runtime
    return name in quatcalc.FUNCTIONS and name not in _runtime.MISSING


def needs(*names):
    missing = [n for n in names if not have(n)]
    return pytest.mark.skipif(bool(missing), reason="not in this build: " + ", ".join(missing))
