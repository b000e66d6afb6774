# SPDX-License-Identifier: MIT
"""Checks that every area of the library has one name in all its homes.

An area is a top-level group `quatcalc_<area>` of include/quatcalc.h. Its homes:
  src/capi/<area>_api.cpp   the extern "C" definitions of exactly the area's functions
  src/core/<area>.hpp, src/lanes/<area>.hpp or src/<area>/ (or src/core/<section>.hpp,
                            src/lanes/<section>.hpp for a section, a group inside the area)
  tests/<area>/             its tests (a CMakeLists.txt)
  docs/<area>.md            its page
and every src/capi/*_api.cpp is the file of an area (docs/architecture.md has the table).

    python3 -m qctools.layout [ROOT]      (CTest layout_areas)
"""
import glob
import os
import re
import sys

from qctools import header

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
DEFINITION = re.compile(r"^\s*QC_API\b[^(;]*?\b(qc_\w+)\s*\(", re.M)
# A macro that defines entry points from its first parameter: qc_jacobian_##fname, qc_##fname##_j.
MACRO = re.compile(r"^#define (\w+)\((\w+)[,)]((?:.*\\\n)*.*)", re.M)


def areas(h):
    """{area: [section, ...]} from the header's groups, in header order."""
    out = {}
    for gid, (_title, parent) in h.groups.items():
        if parent is None:
            out.setdefault(gid[len(header.GROUP_PREFIX):], [])
    for gid, (_title, parent) in h.groups.items():
        if parent is not None:
            out[header.area(h.groups, gid).lower()].append(gid[len(header.GROUP_PREFIX):])
    return out


def defined_in(path):
    """The qc_ functions a source file defines, those its macros define included."""
    with open(path, encoding="utf-8") as fh:
        text = fh.read()
    names = set(DEFINITION.findall(re.sub(r"^#define .*(?:\\\n.*)*", "", text, flags=re.M)))
    for macro, param, body in MACRO.findall(text):
        body = body.replace("\\\n", " ")
        forms = re.findall(r"QC_API\b[^(;]*?\b(qc_\w*(?:\s*##\s*\w+)+)\s*\(", body)
        for arg in re.findall(r"^%s\((\w+)" % macro, text, re.M):
            for form in forms:
                names.add("".join(arg if t == param else t
                                  for t in (x.strip() for x in form.split("##"))))
    return names


def check(root=ROOT):
    problems = []
    h = header.read_all(os.path.join(root, "include", "quatcalc.h"))
    found = areas(h)
    capi = {os.path.basename(p)[: -len("_api.cpp")]: p
            for p in glob.glob(os.path.join(root, "src", "capi", "*_api.cpp"))}
    for area, sections in found.items():
        def exists(*parts):
            return os.path.exists(os.path.join(root, *parts))
        if area not in capi:
            problems.append("area %s: no src/capi/%s_api.cpp" % (area, area))
        if not (exists("src", "core", area + ".hpp") or exists("src", "lanes", area + ".hpp")
                or exists("src", area)
                or any(exists("src", room, s + ".hpp") for s in sections for room in ("core", "lanes"))):
            problems.append("area %s: no src/core/%s.hpp, src/lanes/%s.hpp, src/%s/ or a file of a "
                            "section there" % (area, area, area, area))
        if not exists("tests", area, "CMakeLists.txt"):
            problems.append("area %s: no tests/%s/CMakeLists.txt" % (area, area))
        if not exists("docs", area + ".md"):
            problems.append("area %s: no docs/%s.md" % (area, area))
    for name in sorted(set(capi) - set(found)):
        problems.append("src/capi/%s_api.cpp: no header group %s%s" % (name, header.GROUP_PREFIX, name))
    where = {}
    for name, path in capi.items():
        for fn in defined_in(path):
            where[fn] = name
    for f in h.functions:
        area = f.section.lower()
        if area in capi and where.get(f.name) != area:
            problems.append("%s (group %s%s): defined in %s, not in src/capi/%s_api.cpp"
                            % (f.name, header.GROUP_PREFIX, area,
                               "src/capi/%s_api.cpp" % where[f.name] if f.name in where
                               else "no src/capi/*_api.cpp", area))
    return problems, found


def main(argv):
    root = argv[1] if len(argv) > 1 else ROOT
    problems, found = check(root)
    for p in problems:
        print(p)
    print("layout: %d areas (%s), %d problems" % (len(found), ", ".join(found), len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
