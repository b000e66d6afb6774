# SPDX-License-Identifier: MIT
"""The one-step install: `python3 -m pip install ./bindings/python` into a virtual environment
that sees Debian's numpy builds the C library and quatcalc._ext with CMake (the in-tree
backend, offline: --no-index) and bundles them; the installed package then works with no
library installed, and QUATCALC_LIBRARY still takes precedence over the bundled copy.
QC_BUILD_DIR (set by CTest) is reused as the CMake build directory, so the build is
incremental; without it the test is skipped (a fresh build takes minutes)."""
import os
import subprocess
import sys
import venv

import pytest

from conftest import ROOT

BUILD = os.environ.get("QC_BUILD_DIR")
pytestmark = pytest.mark.skipif(not BUILD, reason="QC_BUILD_DIR not set (CTest sets it)")

CHECK = ("import numpy as np, quatcalc as qc; "
         "assert qc._runtime.ext is not None; "
         "q = qc.compose(np.ones((2, 1, 4)) / 2, [[0.0, 1, 0, 0]] * 3); assert q.shape == (2, 3, 4); "
         "print(qc.lib._name)")


def clean_env(**extra):
    env = {k: v for k, v in os.environ.items()
           if k not in ("QUATCALC_LIBRARY", "QUATCALC_EXTENSION", "PYTHONPATH")}
    env.update(extra)
    return env


def test_pip_install_bundles_the_library(tmp_path):
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(system_site_packages=True, with_pip=True).create(env_dir)
    py = str(env_dir / "bin" / "python")
    subprocess.run([py, "-m", "pip", "install", "--no-index", "--no-cache-dir", "-q",
                    os.path.join(ROOT, "bindings", "python")], check=True, cwd=str(tmp_path),
                   env=clean_env(QUATCALC_BUILD_DIR=BUILD), timeout=600)
    r = subprocess.run([py, "-c", CHECK], check=True, cwd=str(tmp_path), env=clean_env(),
                       capture_output=True, text=True, timeout=120)
    loaded = r.stdout.strip()
    # the bundled copy, unless this machine has the library installed (which comes first)
    import ctypes.util
    if ctypes.util.find_library("quatcalc") is None:
        assert loaded.endswith(os.path.join("site-packages", "quatcalc", "_lib", "libquatcalc.so.1")), loaded
    # QUATCALC_LIBRARY first
    own = os.path.join(BUILD, "libquatcalc.so.1")
    r = subprocess.run([py, "-c", CHECK], check=True, cwd=str(tmp_path),
                       env=clean_env(QUATCALC_LIBRARY=own), capture_output=True, text=True,
                       timeout=120)
    assert r.stdout.strip() == own
    # type information travels with the package
    site = subprocess.run([py, "-c", "import quatcalc, os; print(os.path.dirname(quatcalc.__file__))"],
                          check=True, env=clean_env(), capture_output=True, text=True).stdout.strip()
    assert os.path.exists(os.path.join(site, "py.typed"))
    assert os.path.exists(os.path.join(site, "_api.pyi"))
