# SPDX-License-Identifier: MIT
"""The sdist (the in-tree backend's build_sdist): an archive that builds from itself.

Fast checks, always: the archive holds every tracked file of the source-tree parts the build
reads (git ls-files, when this is a git checkout) and the package's files; its csrc/
configures with CMake on its own, with the options the backend uses; its copy of _ext.c
compiles against its own headers. The full route (pip installs the archive into a
--system-site-packages venv offline, which compiles the library, then imports it) takes
minutes of compilation: it runs when QC_SDIST_FULL_BUILD=1."""
import os
import shutil
import subprocess
import sys
import sysconfig
import tarfile
import venv

import pytest

from conftest import ROOT

PYDIR = os.path.join(ROOT, "bindings", "python")
sys.path.insert(0, os.path.join(PYDIR, "_build"))
import qc_backend  # noqa: E402


@pytest.fixture(scope="module")
def sdist(tmp_path_factory):
    d = tmp_path_factory.mktemp("sdist")
    name = qc_backend.build_sdist(str(d))
    assert name == "quatcalc-%s.tar.gz" % qc_backend._version()
    with tarfile.open(os.path.join(str(d), name)) as tar:
        tar.extractall(str(d))
    return os.path.join(str(d), name), os.path.join(str(d), name[:-len(".tar.gz")])


def tracked(paths):
    r = subprocess.run(["git", "-C", ROOT, "ls-files", "--"] + list(paths), capture_output=True,
                       text=True)
    if r.returncode != 0:
        pytest.skip("not a git checkout")
    return set(r.stdout.split())


def test_archive_holds_the_sources(sdist):
    path, top = sdist
    with tarfile.open(path) as tar:
        names = {m.name.split("/", 1)[1] for m in tar.getmembers()}
        assert all(m.name.startswith(os.path.basename(top) + "/") for m in tar.getmembers())
    for rel in tracked(qc_backend.CSOURCES):
        assert "csrc/" + rel in names, rel
    for rel in tracked([os.path.join("bindings", "python")]):
        rel = os.path.relpath(rel, os.path.join("bindings", "python"))
        assert rel in names, rel
    assert "PKG-INFO" in names
    meta = open(os.path.join(top, "PKG-INFO"), encoding="utf-8").read()
    assert "Name: quatcalc\n" in meta and "Version: %s\n" % qc_backend._version() in meta
    # nothing from a build directory or a cache
    assert not [n for n in names if "__pycache__" in n or n.endswith((".so", ".pyc"))]


def test_archive_is_reproducible(sdist, tmp_path):
    path, _ = sdist
    again = qc_backend.build_sdist(str(tmp_path))
    assert open(os.path.join(str(tmp_path), again), "rb").read() == open(path, "rb").read()


@pytest.mark.skipif(shutil.which("cmake") is None or shutil.which("cc") is None,
                    reason="no cmake or C compiler")
def test_csrc_configures_alone_and_the_extension_compiles(sdist, tmp_path):
    _, top = sdist
    build = tmp_path / "b"
    # the backend's options (qc_backend._cmake_build), configure step only
    r = subprocess.run(["cmake", "-S", os.path.join(top, "csrc"), "-B", str(build),
                        "-DCMAKE_BUILD_TYPE=Release", "-DQC_BUILD_TESTS=OFF",
                        "-DQC_BUILD_EXAMPLES=OFF", "-DQC_BUILD_FORTRAN=OFF",
                        "-DQC_BUILD_PYTHON_EXT=ON", "-DQC_BUILD_DOCS=OFF",
                        "-DPython3_EXECUTABLE=" + sys.executable],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "quatcalc_pyext" in open(str(build / "Makefile")).read()
    # the archive's _ext.c against the archive's headers (and the configured version header)
    import numpy
    cmd = ["cc", "-fsyntax-only", "-Wall", "-Werror", "-I" + os.path.join(top, "csrc", "include"),
           "-I" + str(build / "include"), "-I" + sysconfig.get_paths()["include"],
           "-I" + numpy.get_include(),
           os.path.join(top, "csrc", "bindings", "python", "quatcalc", "_ext.c")]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]


@pytest.mark.skipif(os.environ.get("QC_SDIST_FULL_BUILD") != "1",
                    reason="QC_SDIST_FULL_BUILD=1 runs the full build (minutes)")
def test_pip_installs_the_archive(sdist, tmp_path):
    path, _ = sdist
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(system_site_packages=True, with_pip=True).create(env_dir)
    py = str(env_dir / "bin" / "python")
    env = {k: v for k, v in os.environ.items()
           if k not in ("QUATCALC_LIBRARY", "QUATCALC_EXTENSION", "PYTHONPATH",
                        "QUATCALC_BUILD_DIR")}
    subprocess.run([py, "-m", "pip", "install", "--no-index", "--no-cache-dir", "-q", path],
                   check=True, cwd=str(tmp_path), env=env, timeout=3000)
    r = subprocess.run([py, "-c", "import quatcalc as qc; assert qc._runtime.ext is not None; "
                        "print(qc.compose([1.0, 0, 0, 0], [0, 1.0, 0, 0]))"], check=True,
                       cwd=str(tmp_path), env=env, capture_output=True, text=True, timeout=120)
    assert r.stdout.split() == ["[0.", "1.", "0.", "0.]"]
