# SPDX-License-Identifier: MIT
"""Reads the public declarations of include/quatcalc.h.

The single source of truth for tools that must follow the API as it grows: the exported-name
check (qctools.names), the API table of the generic reliability tests (qctools.api_table) and
the binding generator (qctools.bindings_api builds on read_all with its own Param/Function
subclasses).

    python3 -m qctools.header names [include/quatcalc.h]   one exported name per line
    python3 -m qctools.header dump  [include/quatcalc.h]   name, section, errors, parameters
    python3 -m qctools.header lint  [include/quatcalc.h]   C-ABI rules of the header (exit 1)
"""
import re
import sys

from qctools import HEADER as DEFAULT_HEADER

# Types a signature may use (the header's rule: double, fixed-width integers, size_t, pointers
# to them, and pointers to opaque handle types declared in the header).
SCALAR_TYPES = {"double", "int8_t", "uint8_t", "int16_t", "uint16_t", "int32_t", "uint32_t",
                "int64_t", "uint64_t", "size_t", "char", "void", "qc_status"}


class Param:
    def __init__(self, text):
        self.text = " ".join(text.split())
        m = re.match(r"^(.*?)([A-Za-z_]\w*)\s*(\[\s*(\w*)\s*\])?$", self.text)
        if not m or self.text == "void":
            raise ValueError("cannot parse parameter %r" % text)
        left, self.name, arr, size = m.group(1), m.group(2), m.group(3), m.group(4)
        self.pointer = left.count("*") + (1 if arr else 0)
        words = left.replace("*", " ").split()
        self.const = "const" in words
        words = [w for w in words if w not in ("const", "restrict", "volatile")]
        if len(words) != 1:
            raise ValueError("cannot parse parameter type %r" % text)
        self.type = words[0]
        self.size = int(size) if size and size.isdigit() else None
        # const pointers are inputs; non-const pointers outputs (or in-out handles)
        self.is_input = self.pointer == 0 or self.const

    def __repr__(self):
        return self.text


class Function:
    def __init__(self, name, ret, params, section, doc, line, group=""):
        self.name, self.ret, self.params = name, ret, params
        self.section, self.doc, self.line = section, doc, line
        self.group = group  # the "-----" banner comment heading the function's group
        self.errors = sorted(set(re.findall(r"QC_ERR_[A-Z_]+", doc.split("Errors:", 1)[1])))\
            if "Errors:" in doc else []

    def __repr__(self):
        return "%s %s(%s)" % (self.ret, self.name, ", ".join(p.text for p in self.params))


class Header:
    """What read_all finds, in header order: the QC_API functions, the `#` lines (preprocessor
    directives, e.g. constants) and the typedefs as (text without comments, doc comment)."""

    def __init__(self):
        self.functions, self.directives, self.typedefs = [], [], []


def params_of(plist, param=Param):
    """The parameters of a C parameter list ("void" or empty: none)."""
    plist = plist.strip()
    return [] if plist in ("", "void") else [param(p) for p in plist.split(",")]


def read_all(path=DEFAULT_HEADER, param=Param, function=Function):
    """The header's declarations, each with the doc comment just before it; param and function
    are the classes built for parameters and functions (subclasses add tool-specific views)."""
    text = open(path, encoding="utf-8").read()
    h = Header()
    section = "CORE"
    # tokens: comments (kept, for docs and section markers) and declarations
    last_doc = ""
    group = ""
    prev_doc = None  # a declaration right after another one shares its comment
    tok = re.compile(r"/\*.*?\*/|QC_API\s+[^;{]*?\(.*?\)\s*;|typedef[^;]*;|#[^\n]*", re.S)
    for m in tok.finditer(text):
        s = m.group(0)
        if s.startswith("/*"):
            sm = re.search(r"@@SECTION:(\w+)@@", s)
            if sm:
                section = sm.group(1)
                last_doc = group = ""
            elif "------" in s:
                group = s
                last_doc = ""
            else:
                last_doc = s
            prev_doc = None
            continue
        if s.startswith("#"):
            h.directives.append(s)
            last_doc = ""
            prev_doc = None
            continue
        flat = " ".join(re.sub(r"/\*.*?\*/", " ", s, flags=re.S).split())
        if s.startswith("typedef"):
            h.typedefs.append((flat, last_doc))
            last_doc = ""
            prev_doc = None
            continue
        d = re.match(r"QC_API\s+(.*?)\b(qc_\w+)\s*\((.*)\)\s*;$", flat, re.S)
        if not d:
            raise ValueError("cannot parse declaration: %s" % s)
        ret, name = d.group(1).strip(), d.group(2)
        line = text.count("\n", 0, m.start()) + 1
        doc = last_doc or prev_doc or ""
        h.functions.append(function(name, ret, params_of(d.group(3), param), section, doc, line,
                                    group))
        prev_doc = doc
        last_doc = ""
    return h


def read(path=DEFAULT_HEADER):
    """All QC_API functions of the header, in order, with the doc comment just before each."""
    return read_all(path).functions


def opaque_types(path=DEFAULT_HEADER):
    """Handle types declared as `typedef struct qc_x qc_x;` (incomplete: pointers only)."""
    text = open(path, encoding="utf-8").read()
    return set(re.findall(r"typedef\s+struct\s+\w+\s+(\w+)\s*;", text))


def lint(path=DEFAULT_HEADER):
    """The header's C-ABI rules that a compiler does not check. Returns a list of problems."""
    text = open(path, encoding="utf-8").read()
    problems = []
    nocomment = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    for i, l in enumerate(nocomment.split("\n"), 1):
        if re.match(r"\s*#\s*define\s+\w+\(", l):
            problems.append("line %d: function-like macro" % i)
        if re.search(r"\binline\b", l):
            problems.append("line %d: inline" % i)
        if "..." in l:
            problems.append("line %d: varargs" % i)
    # pointers to functions (callbacks) are pointers too: typedef ret (*name)(...);
    fnptr = set(re.findall(r"typedef\s+[\w\s\*]+\(\s*\*\s*(\w+)\s*\)\s*\(", nocomment))
    allowed = SCALAR_TYPES | opaque_types(path) | fnptr
    seen = set()
    for f in read(path):
        if f.name in seen:
            problems.append("%s: declared twice" % f.name)
        seen.add(f.name)
        rt = f.ret.replace("const", "").replace("*", "").split()
        if len(rt) != 1 or rt[0] not in allowed:
            problems.append("%s: return type %r not allowed" % (f.name, f.ret))
        for p in f.params:
            if p.type not in allowed:
                problems.append("%s: parameter %r has type %s (allowed: %s)"
                                % (f.name, p.text, p.type, ", ".join(sorted(allowed))))
            if p.pointer == 0 and p.type in ("void", "char"):
                problems.append("%s: parameter %r by value" % (f.name, p.text))
    return problems


def main(argv):
    cmd = argv[1] if len(argv) > 1 else "names"
    path = argv[2] if len(argv) > 2 else DEFAULT_HEADER
    if cmd == "names":
        for f in read(path):
            print(f.name)
    elif cmd == "dump":
        for f in read(path):
            print("%-28s %-18s %s\n    errors: %s" % (f.name, f.section, f, " ".join(f.errors)))
    elif cmd == "lint":
        problems = lint(path)
        for p in problems:
            print("quatcalc.h: " + p)
        print("header lint: %d functions, %d problems" % (len(read(path)), len(problems)))
        return 1 if problems else 0
    else:
        print(__doc__)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
