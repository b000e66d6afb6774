# SPDX-License-Identifier: MIT
"""The project's version. It lives in one place, CMake's project(VERSION ...) in the top-level
CMakeLists.txt; the header's QC_VERSION_* macros (quatcalc_version.h, written by the build),
the .pc, the CMake package and the Python package are made from it.

    python3 -m qctools.version                       prints it
    python3 -m qctools.version check BUILD PROGRAM   every copy agrees (CTest abi_version):
        PROGRAM prints the header macros and the loaded library's version (tests/abi);
        BUILD is the build directory with quatcalc.pc and quatcalcConfigVersion.cmake
"""
import ast
import os
import re
import subprocess
import sys

from qctools import ROOT

PY_PACKAGE = os.path.join(ROOT, "bindings", "python")
PY_VERSION_FILE = os.path.join(PY_PACKAGE, "quatcalc", "_version.py")


def project_version(root=ROOT):
    """(major, minor, patch) of project(quatcalc VERSION x.y.z)."""
    text = open(os.path.join(root, "CMakeLists.txt"), encoding="utf-8").read()
    m = re.search(r"\bproject\(\s*quatcalc\s+VERSION\s+(\d+)\.(\d+)\.(\d+)\b", text)
    if not m:
        raise SystemExit("qctools.version: no project(quatcalc VERSION x.y.z) in CMakeLists.txt")
    return tuple(int(g) for g in m.groups())


def string(v=None):
    return "%d.%d.%d" % (v or project_version())


def number(v=None):
    major, minor, patch = v or project_version()
    return major * 10000 + minor * 100 + patch


def macros(v=None):
    """The integer QC_VERSION_* macros of quatcalc_version.h, in its order."""
    v = v or project_version()
    return [("QC_VERSION_MAJOR", v[0]), ("QC_VERSION_MINOR", v[1]), ("QC_VERSION_PATCH", v[2]),
            ("QC_VERSION_NUMBER", number(v))]


def _assigned(path, names):
    """Module-level literal assignments of a Python file, read without importing it."""
    out = {}
    for node in ast.parse(open(path, encoding="utf-8").read()).body:
        if isinstance(node, ast.Assign) and len(node.targets) == 1 and \
                isinstance(node.targets[0], ast.Name) and node.targets[0].id in names:
            out[node.targets[0].id] = ast.literal_eval(node.value)
    return out


def python_metadata_version():
    """The version pip would write into the package's metadata: pyproject.toml's static version,
    the in-tree backend's (which it reads from the package), or a setuptools dynamic attr
    (setuptools reads a literal attr statically, as done here)."""
    import importlib.util
    import tomllib
    conf = tomllib.load(open(os.path.join(PY_PACKAGE, "pyproject.toml"), "rb"))
    project = conf["project"]
    if "version" in project:
        return project["version"], "static"
    system = conf.get("build-system", {})
    if "backend-path" in system:  # the in-tree backend: ask it
        name = system["build-backend"]
        path = os.path.join(PY_PACKAGE, system["backend-path"][0], name + ".py")
        spec = importlib.util.spec_from_file_location(name, path)
        backend = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(backend)
        return backend._version(), "backend " + name
    attr = conf["tool"]["setuptools"]["dynamic"]["version"]["attr"]
    module, name = attr.rsplit(".", 1)
    path = os.path.join(PY_PACKAGE, *module.split(".")) + ".py"
    return _assigned(path, {name}).get(name), "attr " + attr


def check(build, program):
    want = project_version()
    ws, wn = string(want), number(want)
    found = []  # (what, value, expected)
    out = subprocess.run([program], check=True, stdout=subprocess.PIPE,
                         universal_newlines=True).stdout.split("\n")
    fields = dict((l.split(" ", 1) + [""])[:2] for l in out if l)
    found.append(("header QC_VERSION_MAJOR.MINOR.PATCH", fields.get("macros"), "%d %d %d" % want))
    found.append(("header QC_VERSION_NUMBER", fields.get("number"), str(wn)))
    found.append(("header QC_VERSION_STRING", fields.get("string"), ws))
    found.append(("library qc_version_number()", fields.get("library_number"), str(wn)))
    found.append(("library qc_version_string()", fields.get("library_string"), ws))
    # the .pc is written at install time from quatcalc.pc.install (cmake/QcPkgConfig.cmake),
    # which carries the version; an older build tree may still hold a finished quatcalc.pc
    pc_path = os.path.join(build, "quatcalc.pc.install")
    if not os.path.exists(pc_path):
        pc_path = os.path.join(build, "quatcalc.pc")
    pc = open(pc_path, encoding="utf-8").read()
    m = re.search(r"^Version:\s*(\S+)", pc, re.M)
    found.append(("quatcalc.pc Version", m and m.group(1), ws))
    cv = open(os.path.join(build, "quatcalcConfigVersion.cmake"), encoding="utf-8").read()
    m = re.search(r'set\(PACKAGE_VERSION "([^"]*)"\)', cv)
    found.append(("quatcalcConfigVersion.cmake PACKAGE_VERSION", m and m.group(1), ws))
    found.append(("Python quatcalc.__version__",
                  _assigned(PY_VERSION_FILE, {"__version__"}).get("__version__"), ws))
    meta, how = python_metadata_version()
    found.append(("Python metadata version (pyproject.toml, %s)" % how, meta, ws))
    api = _assigned(os.path.join(PY_PACKAGE, "quatcalc", "_api.py"), {n for n, _ in macros(want)})
    for n, v in macros(want):
        found.append(("Python _api.%s" % n, api.get(n), v))
    f90 = open(os.path.join(ROOT, "bindings", "fortran", "quatcalc.f90"), encoding="utf-8").read()
    for n, v in macros(want):
        fname = "QC_HEADER_VERSION_NUMBER" if n == "QC_VERSION_NUMBER" else n
        m = re.search(r"parameter, public :: %s = (\d+)_c_int32_t" % fname, f90)
        found.append(("Fortran module %s" % fname, m and int(m.group(1)), v))
    bad = 0
    for what, got, exp in found:
        ok = got == exp
        bad += not ok
        print("  %-58s %-10s %s" % (what, got, "ok" if ok else "MISMATCH (want %s)" % exp))
    print("version %s (project(VERSION) in CMakeLists.txt): %d copies, %d mismatches"
          % (ws, len(found), bad))
    return 1 if bad else 0


def main(argv):
    if len(argv) == 1:
        print(string())
        return 0
    if argv[1] == "check" and len(argv) == 4:
        return check(argv[2], argv[3])
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
