# SPDX-License-Identifier: MIT
"""Exported names: the header, the version script and the built library must agree.

    python3 -m qctools.names check LIB [--header H] [--map M]
        nm -D --defined-only LIB must list exactly the header's qc_ functions plus the version
        node symbols of the map; an explicit map must list exactly the header's functions
        (a map still holding the development wildcard qc_* is only checked to cover them).
    python3 -m qctools.names map [--node QUATCALC_1.1] [--write]
        Prints (or, with --write, rewrites src/quatcalc.map as) the version script with an
        explicit list. Names already in a node stay there; new ones go into --node (a new node
        inheriting the last one). With the development wildcard, every name goes into the
        first node. Exit 1 if a node would be needed but --node is missing.
"""
import argparse
import fnmatch
import os
import re
import subprocess
import sys

from qctools import HEADER, ROOT
from qctools import header as qcheader


def parse_map(path):
    """[(node, parent, [patterns])] of a GNU ld version script."""
    text = re.sub(r"/\*.*?\*/", " ", open(path).read(), flags=re.S)
    nodes = []
    for m in re.finditer(r"([\w.]+)\s*\{(.*?)\}\s*([\w.]*)\s*;", text, re.S):
        body = m.group(2)
        glob = re.search(r"global\s*:(.*?)(local\s*:|$)", body, re.S)
        pats = [p.strip() for p in (glob.group(1) if glob else body).split(";") if p.strip()]
        nodes.append((m.group(1), m.group(3) or None, pats))
    return nodes


def header_names(header):
    return [f.name for f in qcheader.read(header)]


def cmd_check(a):
    names = set(header_names(a.header))
    nodes = parse_map(a.map)
    ok = True
    pats = [p for _, _, ps in nodes for p in ps]
    wildcard = any(any(c in p for c in "*?[") for p in pats)
    if wildcard:
        miss = sorted(n for n in names if not any(fnmatch.fnmatchcase(n, p) for p in pats))
        print("version script: development wildcard (%s); the explicit list is written by "
              "'python3 -m qctools.names map --write' before release" % ", ".join(p for p in pats if "*" in p))
    else:
        listed = set(pats)
        miss = sorted(names - listed)
        extra = sorted(listed - names)
        if extra:
            ok = False
            print("version script lists names the header does not declare: " + " ".join(extra))
        dup = sorted({p for p in pats if pats.count(p) > 1})
        if dup:
            ok = False
            print("version script lists names twice: " + " ".join(dup))
    if miss:
        ok = False
        print("header functions missing from the version script: " + " ".join(miss))

    out = subprocess.run(["nm", "-D", "--defined-only", a.lib], check=True,
                         stdout=subprocess.PIPE, universal_newlines=True).stdout
    exported, version_nodes, other = set(), set(), []
    for line in out.splitlines():
        f = line.split()
        if len(f) < 3:
            continue
        kind, sym = f[1], f[2].split("@")[0]
        if kind == "A":
            version_nodes.add(sym)
        elif sym.startswith("qc_") and kind in "TW":
            exported.add(sym)
        else:
            other.append(line.strip())
    node_names = {n for n, _, _ in nodes}
    if other:
        ok = False
        print("library exports symbols that are not qc_ functions:\n  " + "\n  ".join(other))
    if version_nodes != node_names:
        ok = False
        print("version nodes: library %s, map %s" % (sorted(version_nodes), sorted(node_names)))
    if exported - names:
        ok = False
        print("library exports undeclared functions: " + " ".join(sorted(exported - names)))
    if names - exported:
        ok = False
        print("declared functions the library does not export: " + " ".join(sorted(names - exported)))
    print("exported names: header %d, library %d (+%d version node%s), version script %s: %s"
          % (len(names), len(exported), len(version_nodes), "" if len(version_nodes) == 1 else "s",
             "wildcard" if wildcard else "%d" % len(pats), "OK" if ok else "MISMATCH"))
    return 0 if ok else 1


def cmd_map(a):
    funcs = qcheader.read(a.header)
    nodes = parse_map(a.map)
    pats = [p for _, _, ps in nodes for p in ps]
    wildcard = any(any(c in p for c in "*?[") for p in pats)
    if wildcard or not nodes:
        nodes = [(nodes[0][0] if nodes else "QUATCALC_1.0", None, [])]
    assigned = {p: n for n, _, ps in nodes for p in ps}
    new = [f for f in funcs if f.name not in assigned]
    if new and not wildcard and nodes[0][2]:
        if not a.node:
            print("new functions need a new version node (--node QUATCALC_x.y): "
                  + " ".join(f.name for f in new), file=sys.stderr)
            return 1
        if a.node != nodes[-1][0]:  # an unreleased last node named again takes the new ones
            nodes.append((a.node, nodes[-1][0], []))
    target = nodes[-1][0]
    for f in new:
        assigned[f.name] = target
    by_name = {f.name: f for f in funcs}
    out = ["/* SPDX-License-Identifier: MIT */", "/* Linker version script: the only exported symbols are the qc_ functions of",
           " * include/quatcalc.h. Functions added after a release go into a new node that inherits the",
           " * previous one; released nodes never change. Generated by qctools.names map --write from the",
           " * header (qctools.names check verifies header, script and library agree). */"]
    for i, (node, parent, _) in enumerate(nodes):
        out.append("%s {" % node)
        out.append("  global:")
        section = None
        for f in funcs:
            if assigned.get(f.name) != node:
                continue
            if f.section != section:
                section = f.section
                out.append("    /* %s */" % section)
            out.append("    %s;" % f.name)
        if i == 0:
            out.append("  local:")
            out.append("    *;")
        out.append("}%s;" % (" " + parent if parent else ""))
    gone = sorted(n for n in assigned if n not in by_name)
    if gone:
        print("names in the version script no longer declared (an ABI break): " + " ".join(gone),
              file=sys.stderr)
        return 1
    text = "\n".join(out) + "\n"
    if a.write:
        open(a.map, "w").write(text)
        print("wrote %s: %d names in %d node(s)" % (a.map, len(funcs), len(nodes)))
    else:
        sys.stdout.write(text)
    return 0


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("cmd", choices=["check", "map"])
    p.add_argument("lib", nargs="?")
    p.add_argument("--header", default=HEADER)
    p.add_argument("--map", default=os.path.join(ROOT, "src", "quatcalc.map"))
    p.add_argument("--node")
    p.add_argument("--write", action="store_true")
    a = p.parse_args()
    if a.cmd == "check":
        if not a.lib:
            p.error("check needs the library path")
        return cmd_check(a)
    return cmd_map(a)


if __name__ == "__main__":
    sys.exit(main())
