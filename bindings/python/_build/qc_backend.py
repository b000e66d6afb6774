# SPDX-License-Identifier: MIT
"""The package's PEP 517 build backend: standard library only (pyproject.toml says
requires = []), so `python3 -m pip install ./bindings/python` works offline, build isolation
included.

build_wheel configures the quatcalc sources with CMake (csrc/ of an unpacked sdist, else the
source tree two directories up), builds the C library and the extension quatcalc._ext for the
running interpreter, and writes a wheel with the package, the extension and libquatcalc.so.1
under quatcalc/_lib/ (the runtime's last resort: QUATCALC_LIBRARY and an installed system
library come first). build_sdist writes quatcalc-<version>.tar.gz: this directory's package
files plus, under csrc/, the part of the source tree the library and the extension build from
(CSOURCES), so that `pip install quatcalc-<version>.tar.gz` builds from the archive alone.
Environment:
    QUATCALC_BUILD_DIR   an existing CMake build directory of these sources to build in (an
                         incremental build; default: a fresh temporary one)
    QUATCALC_BUILD_JOBS  parallel jobs (default 2)"""
import base64
import hashlib
import os
import shutil
import subprocess
import sys
import sysconfig
import tempfile
import zipfile

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# the C sources: an unpacked sdist carries them in csrc/; in the source tree, two levels up
ROOT = os.path.join(HERE, "csrc") if os.path.isdir(os.path.join(HERE, "csrc")) else \
    os.path.dirname(os.path.dirname(HERE))
NAME = "quatcalc"
# What the sdist copies of the source tree (paths under ROOT; directories whole): what
# configuring with the options of _cmake_build reads and what the two targets compile
CSOURCES = ("CMakeLists.txt", "LICENSE", "THIRD_PARTY.md", "quatcalc.pc.in", "cmake", "include",
            "src", "packaging", "bindings/CMakeLists.txt", "bindings/python/quatcalc/_ext.c",
            "bindings/python/quatcalc/_ext_table.h", "docs/CMakeLists.txt", "docs/Doxyfile.in")
# the Python project's own files (paths under HERE)
PYFILES = ("pyproject.toml", "README.md", "_build/qc_backend.py")


def _version():
    scope = {}
    with open(os.path.join(HERE, NAME, "_version.py"), encoding="utf-8") as f:
        exec(f.read(), scope)
    return scope["__version__"]


def _tag():
    impl = "cp%d%d" % sys.version_info[:2]
    plat = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return "%s-%s-%s" % (impl, impl, plat)


def _metadata(version):
    readme = open(os.path.join(HERE, "README.md"), encoding="utf-8").read()
    return ("Metadata-Version: 2.1\nName: %s\nVersion: %s\nSummary: Quaternion and SO(3) calculus "
            "with Jacobians over the quatcalc C library\nLicense: MIT\nRequires-Python: >=3.8\n"
            "Requires-Dist: numpy\nDescription-Content-Type: text/markdown\n\n%s"
            % (NAME, version, readme))


def _cmake_build():
    """(libquatcalc.so.1, _ext module) built from the sources at ROOT."""
    if not os.path.exists(os.path.join(ROOT, "CMakeLists.txt")):
        raise RuntimeError("quatcalc: the C sources are not at %s (build the wheel from a "
                           "quatcalc source tree)" % ROOT)
    build = os.environ.get("QUATCALC_BUILD_DIR")
    tmp = None
    if not build:
        tmp = build = tempfile.mkdtemp(prefix="quatcalc-build-")
    jobs = os.environ.get("QUATCALC_BUILD_JOBS", "2")
    # pip's build isolation hides site-packages through PYTHONPATH (a sitecustomize); CMake's
    # probe of numpy's headers must see the interpreter's real site-packages
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONNOUSERSITE",
                                                            "PYTHONHOME")}
    try:
        if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
            subprocess.check_call(["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                                   "-DQC_BUILD_TESTS=OFF", "-DQC_BUILD_EXAMPLES=OFF",
                                   "-DQC_BUILD_FORTRAN=OFF", "-DQC_BUILD_PYTHON_EXT=ON",
                                   "-DQC_BUILD_DOCS=OFF",
                                   "-DPython3_EXECUTABLE=" + sys.executable],
                                  stdout=sys.stderr, env=env)
        subprocess.check_call(["cmake", "--build", build, "-j" + jobs, "--target", "quatcalc",
                               "quatcalc_pyext"], stdout=sys.stderr, env=env)
        lib = ext = None
        for d, _, files in os.walk(build):
            for f in files:
                p = os.path.join(d, f)
                if f == "libquatcalc.so.1" and lib is None:
                    lib = os.path.realpath(p)
                if f.startswith("_ext.") and f.endswith(sysconfig.get_config_var("EXT_SUFFIX")):
                    ext = p
        if not lib or not ext:
            raise RuntimeError("quatcalc: the build in %s made no libquatcalc.so.1 / _ext" % build)
        keep = tempfile.mkdtemp(prefix="quatcalc-out-")
        shutil.copy(lib, os.path.join(keep, "libquatcalc.so.1"))
        shutil.copy(ext, os.path.join(keep, os.path.basename(ext)))
        return os.path.join(keep, "libquatcalc.so.1"), os.path.join(keep, os.path.basename(ext))
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)


def _record_line(arc, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return "%s,sha256=%s,%d" % (arc, digest, len(data))


def get_requires_for_build_wheel(config_settings=None):
    return []


def get_requires_for_build_sdist(config_settings=None):
    return []


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    """The metadata without building (pip asks for it first)."""
    version = _version()
    dist = "%s-%s.dist-info" % (NAME, version)
    os.makedirs(os.path.join(metadata_directory, dist), exist_ok=True)
    with open(os.path.join(metadata_directory, dist, "METADATA"), "w", encoding="utf-8") as f:
        f.write(_metadata(version))
    return dist


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    version = _version()
    lib, ext = _cmake_build()
    tag = _tag()
    name = "%s-%s-%s.whl" % (NAME, version, tag)
    dist = "%s-%s.dist-info" % (NAME, version)
    files = []
    for f in sorted(os.listdir(os.path.join(HERE, NAME))):
        if f.endswith((".py", ".pyi")) or f == "py.typed":
            files.append(("%s/%s" % (NAME, f), os.path.join(HERE, NAME, f)))
    files.append(("%s/%s" % (NAME, os.path.basename(ext)), ext))
    files.append(("%s/_lib/libquatcalc.so.1" % NAME, lib))
    record = []
    path = os.path.join(wheel_directory, name)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for arc, src in files:
            data = open(src, "rb").read()
            info = zipfile.ZipInfo(arc, date_time=(2020, 1, 1, 0, 0, 0))
            info.external_attr = (0o755 if arc.endswith(".so") or ".so." in arc else 0o644) << 16
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, data)
            record.append(_record_line(arc, data))
        meta = {"METADATA": _metadata(version).encode(),
                "WHEEL": ("Wheel-Version: 1.0\nGenerator: qc_backend\nRoot-Is-Purelib: false\n"
                          "Tag: %s\n" % tag).encode(),
                "top_level.txt": b"quatcalc\n"}
        for f, data in meta.items():
            z.writestr("%s/%s" % (dist, f), data)
            record.append(_record_line("%s/%s" % (dist, f), data))
        record.append("%s/RECORD,," % dist)
        z.writestr("%s/RECORD" % dist, "\n".join(record) + "\n")
    shutil.rmtree(os.path.dirname(lib), ignore_errors=True)
    return name


def _walk(base, rel):
    """The files of base/rel (a file, or a directory's files in sorted order), as paths
    relative to base; build directories and caches left out."""
    path = os.path.join(base, rel)
    if os.path.isfile(path):
        return [rel]
    if not os.path.isdir(path):
        raise RuntimeError("quatcalc: %s is missing: the sdist needs it" % path)
    out = []
    for d, dirs, files in os.walk(path):
        dirs[:] = sorted(x for x in dirs if not x.startswith(("build", "__pycache__", ".")))
        out += [os.path.relpath(os.path.join(d, f), base) for f in sorted(files)
                if not f.endswith((".pyc", ".so"))]
    return out


def sdist_members():
    """[(name in the archive, source path)]: the package, its project files and csrc/."""
    members = [(rel, os.path.join(HERE, rel)) for rel in PYFILES]
    members += [(rel, os.path.join(HERE, rel)) for rel in _walk(HERE, NAME)]
    for top in CSOURCES:
        members += [("csrc/" + rel, os.path.join(ROOT, rel)) for rel in _walk(ROOT, top)]
    return members


def build_sdist(sdist_directory, config_settings=None):
    """quatcalc-<version>.tar.gz (PEP 517): PKG-INFO, the package and the C sources it builds
    from; every member with the same time stamp and owner, so the archive depends only on the
    files."""
    import gzip
    import io
    import tarfile
    version = _version()
    base = "%s-%s" % (NAME, version)
    name = base + ".tar.gz"
    path = os.path.join(sdist_directory, name)

    def add(tar, arc, data, mode):
        info = tarfile.TarInfo("%s/%s" % (base, arc))
        info.size, info.mtime, info.mode = len(data), 1577836800, mode
        info.uid = info.gid = 0
        info.uname = info.gname = "root"
        tar.addfile(info, io.BytesIO(data))

    # gzip's header without a time stamp or file name: the same files give the same bytes
    with open(path, "wb") as raw, gzip.GzipFile(filename="", mode="wb", fileobj=raw,
                                                mtime=0) as gz, \
            tarfile.open(fileobj=gz, mode="w", format=tarfile.PAX_FORMAT) as tar:
        add(tar, "PKG-INFO", _metadata(version).encode(), 0o644)
        for arc, src in sdist_members():
            with open(src, "rb") as f:
                data = f.read()
            add(tar, arc, data, 0o755 if os.access(src, os.X_OK) else 0o644)
    return name
