# SPDX-License-Identifier: MIT
"""Reads the public declarations of include/quatcalc.h and their Doxygen documentation.

The single reader for every tool that must follow the API as it grows: the exported-name
check (qctools.names), the API table of the generic reliability tests (qctools.api_table), the
binding generator (qctools.bindings_api builds on read_all with its own Param/Function
subclasses) and the Doxygen filter. Facts the tools need come from the declarations and the
machine-readable tags (qctools.tags, docs/header_tags.md), never from the prose.

    python3 -m qctools.header names [include/quatcalc.h]   one exported name per line
    python3 -m qctools.header dump  [include/quatcalc.h]   name, area, statuses, parameters
    python3 -m qctools.header lint  [include/quatcalc.h]   the header's rules (exit 1)
"""
import re
import sys

from qctools import HEADER as DEFAULT_HEADER
from qctools import tags as qctags
from qctools import version

# Types a signature may use (the header's rule: double, fixed-width integers, size_t, pointers
# to them, and pointers to opaque handle types declared in the header).
SCALAR_TYPES = {"double", "int8_t", "uint8_t", "int16_t", "uint16_t", "int32_t", "uint32_t",
                "int64_t", "uint64_t", "size_t", "char", "void", "qc_status"}
INTEGER_TYPES = SCALAR_TYPES - {"double", "char", "void"}
GROUP_PREFIX = "quatcalc_"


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
        # from the doc comment: direction of \param[...], its tag and its text
        self.direction, self.tag, self.doc = None, None, ""

    def __repr__(self):
        return self.text


class Doc:
    """A parsed /** */ comment: brief, details (text with \\verbatim blocks kept), params
    {name: (direction, tag text or None, text)}, retvals [(name, text)], the \\return text and
    the \\qcfn function tags."""

    def __init__(self, comment):
        self.raw = comment
        self.brief, self.details, self.params, self.param_order = "", [], {}, []
        self.retvals, self.returns, self.fntags, self.problems = [], "", [], []
        lines = strip_comment(comment).split("\n")
        cur = None  # ["brief" | "param" name | "retval" name | "return", text lines]
        verbatim = False

        def close():
            nonlocal cur
            if cur is None:
                return
            text = " ".join(" ".join(cur[2]).split())
            if cur[0] == "brief":
                self.brief = text
            elif cur[0] == "param":
                direction, name = cur[1]
                m = qctags.TAG_RE.match(text)
                tag = m.group(1) if m else None
                rest = text[m.end():].strip() if m else text
                if name in self.params:
                    self.problems.append("\\param %s documented twice" % name)
                self.params[name] = (direction, tag, rest)
                self.param_order.append(name)
            elif cur[0] == "retval":
                self.retvals.append((cur[1], text))
            elif cur[0] == "return":
                self.returns = text
            cur = None

        for line in lines:
            s = line.strip()
            if verbatim:
                self.details.append(line)
                if s.startswith("\\endverbatim"):
                    verbatim = False
                continue
            if s.startswith("\\verbatim"):
                close()
                verbatim = True
                self.details.append(line)
                continue
            m = re.match(r"\\(brief|param|retval|return|returns|qcfn)\b(\[[\w,]+\])?\s*(.*)$", s)
            if m:
                close()
                cmd, arg, rest = m.group(1), m.group(2), m.group(3)
                if cmd == "brief":
                    cur = ["brief", None, [rest]]
                elif cmd == "param":
                    pm = re.match(r"(\w+)\s*(.*)$", rest)
                    if not arg or not pm:
                        self.problems.append("\\param without [direction] or name: %r" % s)
                        continue
                    cur = ["param", (arg[1:-1], pm.group(1)), [pm.group(2)]]
                elif cmd == "retval":
                    rm = re.match(r"(?:::|#)?(\w+)\s*(.*)$", rest)
                    cur = ["retval", rm.group(1) if rm else "", [rm.group(2) if rm else ""]]
                elif cmd in ("return", "returns"):
                    cur = ["return", None, [rest]]
                else:
                    fm = qctags.FN_TAG_RE.match(s)
                    if fm:
                        self.fntags.append(fm.group(1))
                    else:
                        self.problems.append("malformed %r" % s)
                continue
            if not s:
                close()
                self.details.append("")
                continue
            if cur is not None:
                cur[2].append(s)
            else:
                self.details.append(line)
        close()
        while self.details and not self.details[0].strip():
            self.details.pop(0)
        while self.details and not self.details[-1].strip():
            self.details.pop()


class Function:
    def __init__(self, name, ret, params, section, doc, line, group=""):
        self.name, self.ret, self.params = name, ret, params
        self.section, self.line = section, line   # section: the area (top-level group)
        self.group = group                          # the innermost group's id
        self.comment = doc                          # the raw /** */ text
        self.docs = Doc(doc) if doc else Doc("/** */")
        self.doc = doc
        for p in params:
            d = self.docs.params.get(p.name)
            if d:
                p.direction, p.doc = d[0], d[2]
                p.tag = qctags.Tag(d[1]) if d[1] is not None else None
        self.fn = set()
        for t in self.docs.fntags:
            self.fn |= qctags.FnTag(t).flags
        self.errors = sorted({n for n, _ in self.docs.retvals if n.startswith("QC_ERR_")})

    def param(self, name):
        return next((p for p in self.params if p.name == name), None)

    def __repr__(self):
        return "%s %s(%s)" % (self.ret, self.name, ", ".join(p.text for p in self.params))


class Header:
    """What read_all finds, in header order: the QC_API functions, the `#` lines (preprocessor
    directives) with their docs, the typedefs as (text without comments, doc comment), the
    groups {id: (title, parent)} and the integer constants [(name, value)] (the version
    macros first, from the project version)."""

    def __init__(self):
        self.functions, self.directives, self.typedefs = [], [], []
        self.groups, self.constants, self.macro_docs, self.problems = {}, [], {}, []


def params_of(plist, param=Param):
    """The parameters of a C parameter list ("void" or empty: none)."""
    plist = plist.strip()
    return [] if plist in ("", "void") else [param(p) for p in plist.split(",")]


def strip_comment(comment):
    """The text of a /* */ or /** */ comment without its frame and leading ' * '."""
    body = re.sub(r"^/\*\*?<?", "", comment)
    body = re.sub(r"\*/$", "", body)
    out = []
    for line in body.split("\n"):
        out.append(re.sub(r"^\s*\* ?", "", line).rstrip() if out else line.strip())
    return "\n".join(out).strip("\n")


def area(groups, gid):
    """The area of a group: its top-level ancestor's id without the prefix, upper case."""
    seen = set()
    while gid and groups.get(gid, ("", None))[1] and gid not in seen:
        seen.add(gid)
        gid = groups[gid][1]
    return (gid[len(GROUP_PREFIX):] if gid and gid.startswith(GROUP_PREFIX) else gid or "").upper()


def read_all(path=DEFAULT_HEADER, param=Param, function=Function):
    """The header's declarations, each with the doc comment just before it; param and function
    are the classes built for parameters and functions (subclasses add tool-specific views)."""
    text = open(path, encoding="utf-8").read()
    h = Header()
    stack = []  # open groups
    pending = ""  # the last doc comment, for the next declaration
    hidden = False  # inside \cond ... \endcond
    tok = re.compile(r"/\*.*?\*/|QC_API\s+[^;{]*?\(.*?\)\s*;|typedef[^;]*;|#[^\n]*", re.S)
    for m in tok.finditer(text):
        s = m.group(0)
        line = text.count("\n", 0, m.start()) + 1
        if s.startswith("/*"):
            if "\\endcond" in s:
                hidden = False
                continue
            if "\\cond" in s:
                hidden = True
                continue
            if not s.startswith("/**"):
                continue  # a plain comment: not documentation
            g = re.search(r"\\(defgroup|addtogroup)\s+(\w+)\s*([^\n]*)", s)
            if g:
                gid = g.group(2)
                if g.group(1) == "defgroup":
                    title = re.sub(r"\s*\*/$", "", g.group(3)).strip()
                    h.groups[gid] = (title, stack[-1] if stack else None)
                elif gid not in h.groups:
                    h.problems.append("line %d: \\addtogroup %s of an undefined group" % (line, gid))
                if "@{" in s:
                    stack.append(gid)
                pending = ""
                continue
            if re.match(r"^/\*\*\s*@\}\s*\*/$", s):
                if not stack:
                    h.problems.append("line %d: @} without an open group" % line)
                else:
                    stack.pop()
                pending = ""
                continue
            pending = s
            continue
        if hidden:
            continue
        group = stack[-1] if stack else ""
        if s.startswith("#"):
            h.directives.append(s)
            d = re.match(r"#\s*define\s+(QC_[A-Z0-9_]+)\s+\(?\s*(-?\d+)\s*\)?\s*(/\*.*)?$", s)
            if d:
                h.constants.append((d.group(1), int(d.group(2))))
            d = re.match(r"#\s*define\s+(\w+)", s)
            if d and "/**<" in s:
                h.macro_docs[d.group(1)] = s[s.index("/**<"):]
            elif d and pending:
                h.macro_docs[d.group(1)] = pending
            pending = ""
            continue
        flat = " ".join(re.sub(r"/\*.*?\*/", " ", s, flags=re.S).split())
        if s.startswith("typedef"):
            h.typedefs.append((flat, pending))
            pending = ""
            continue
        d = re.match(r"QC_API\s+(.*?)\b(qc_\w+)\s*\((.*)\)\s*;$", flat, re.S)
        if not d:
            raise ValueError("cannot parse declaration: %s" % s)
        ret, name = d.group(1).strip(), d.group(2)
        h.functions.append(function(name, ret, params_of(d.group(3), param),
                                    area(h.groups, group), pending, line, group))
        pending = ""
    if stack:
        h.problems.append("groups left open at the end: %s" % ", ".join(stack))
    h.constants = list(version.macros()) + h.constants
    return h


def read(path=DEFAULT_HEADER):
    """All QC_API functions of the header, in order, with their documentation."""
    return read_all(path).functions


def opaque_types(path=DEFAULT_HEADER):
    """Handle types declared as `typedef struct qc_x qc_x;` (incomplete: pointers only)."""
    text = open(path, encoding="utf-8").read()
    return set(re.findall(r"typedef\s+struct\s+\w+\s+(\w+)\s*;", text))


def callback_types(text):
    return set(re.findall(r"typedef\s+[\w\s\*]+\(\s*\*\s*(\w+)\s*\)\s*\(", text))


def counterpart(f, by_name):
    """The single-element function a batch form qc_<op>_n / _1n / _n1 / _n_scalar applies."""
    for suf in ("_n_scalar", "_1n", "_n1", "_n"):
        if f.name.endswith(suf) and f.name[: -len(suf)] in by_name:
            return by_name[f.name[: -len(suf)]]
    return None


def lint_tags(f, p, constants, handles, callbacks):
    """Problems of parameter p's documentation and tag."""
    out = []
    where = "%s: parameter %s" % (f.name, p.name)
    if p.direction is None:
        return ["%s has no \\param line" % where]
    t = p.tag
    if p.pointer and t is None:
        return ["%s: a pointer without a \\qc{...} tag (docs/header_tags.md)" % where]
    if p.pointer == 0 and p.type in INTEGER_TYPES - {"size_t"} and \
            (t is None or not (t.enum or t.range or "any" in t.flags)):
        return ["%s: an integer by value needs \\qc{enum:...}, \\qc{range:LO:HI} or \\qc{any}"
                % where]
    if p.pointer == 0 and p.type == "size_t" and t is not None and t.flags != {"count"}:
        out.append("%s: a size_t by value takes no tag or \\qc{count}" % where)
    # non-const pointers are outputs, except user data and a handle passed by value
    output = p.pointer > 0 and not p.const and p.type != "void" and \
        not (p.type in handles and p.pointer == 1)
    want = "out" if output else "in"
    if p.direction not in (want, "in,out"):
        out.append("%s is %s: \\param[%s], not [%s]" % (where, "an output" if output else "an input",
                                                          want, p.direction))
    if t is None:
        return out
    fl = t.flags
    if p.type in handles:
        if fl != {"handle"} or t.has_shape:
            out.append("%s: a handle is tagged \\qc{handle}" % where)
        return out
    if p.type in callbacks:
        if fl != {"callback"}:
            out.append("%s: a callback is tagged \\qc{callback}" % where)
        return out
    if p.type == "void":
        if fl != {"user"}:
            out.append("%s: a void pointer is tagged \\qc{user}" % where)
        return out
    if p.type == "char":
        if fl != {"string"}:
            out.append("%s: a string is tagged \\qc{string}" % where)
        return out
    if "count" in fl and not (p.type == "size_t" and p.pointer == 0):
        out.append("%s: count is a size_t by value" % where)
    if p.pointer:
        if not t.has_shape:
            out.append("%s: a pointer's tag starts with its shape" % where)
        elif p.size is not None and (t.count or t.size != p.size):
            out.append("%s: declared [%d], tagged %s" % (where, p.size, t.text))
        elif p.size is None and t.count is None and t.size != 1:
            out.append("%s: an unsized pointer is 1 element or COUNT*SHAPE, tagged %s" % (where, t.text))
        if t.count:
            c = f.param(t.count)
            if c is None or c.tag is None or "count" not in c.tag.flags:
                out.append("%s: %s is not a parameter tagged \\qc{count}" % (where, t.count))
    elif t.has_shape:
        out.append("%s: a value has no shape" % where)
    if "unit" in fl and (p.type != "double" or t.dims != (4,)):
        out.append("%s: unit is for quaternions (4 doubles)" % where)
    if "rot" in fl and (p.type != "double" or t.dims != (3, 3)):
        out.append("%s: rot is for 3x3 matrices" % where)
    if "times" in fl and (p.type != "double" or not t.count or t.dims != (1,)):
        out.append("%s: times is COUNT*1 doubles" % where)
    if "traj_time" in fl and p.type != "double":
        out.append("%s: traj_time is for doubles" % where)
    if fl & {"first_bad", "n_bad"} and (p.type != "size_t" or not output or "opt" not in fl):
        out.append("%s: first_bad / n_bad are optional size_t outputs" % where)
    if "opt" in fl and not output:
        out.append("%s: opt is for outputs" % where)
    if fl & {"handle", "callback", "user", "string"}:
        out.append("%s: %s is for another type" % (where, sorted(fl & {"handle", "callback", "user", "string"})))
    if t.enum:
        if p.type not in INTEGER_TYPES:
            out.append("%s: enum is for integers" % where)
        try:
            qctags.enum_values(t, constants)
        except qctags.TagError as e:
            out.append("%s: %s" % (where, e))
        if t.default and t.default not in [n for n, _ in qctags.enum_values(t, constants)]:
            out.append("%s: default %s is not in the enum set" % (where, t.default))
    if "bool" in fl and (p.type != "int32_t" or not output or t.dims != (1,)):
        out.append("%s: bool is for one int32_t output" % where)
    if "any" in fl and (p.type != "uint64_t" or p.pointer):
        out.append("%s: any is for uint64_t values" % where)
    if t.range and not ((p.type == "double" and (p.pointer == 0 or p.const)) or
                        (p.type == "int32_t" and p.pointer == 0)):
        out.append("%s: range is for doubles (values, input arrays) and int32_t values" % where)
    if t.range and p.type == "int32_t" and not all(x == int(x) for x in t.range):
        out.append("%s: an integer range has integer ends" % where)
    return out


def lint_docs(f, by_name, constants, handles, callbacks):
    """Problems of f's documentation: \\brief, one \\param per parameter in order, tags,
    \\retval names."""
    out = ["%s: %s" % (f.name, p) for p in f.docs.problems]
    if not f.comment:
        return out + ["%s: no /** */ documentation" % f.name]
    if not f.docs.brief:
        out.append("%s: no \\brief" % f.name)
    names = [p.name for p in f.params]
    extra = [n for n in f.docs.param_order if n not in names]
    if extra:
        out.append("%s: \\param for no parameter: %s" % (f.name, ", ".join(extra)))
    documented = [n for n in f.docs.param_order if n in names]
    if documented != [n for n in names if n in documented]:
        out.append("%s: \\param lines not in declaration order" % f.name)
    for p in f.params:
        try:
            out += lint_tags(f, p, constants, handles, callbacks)
        except qctags.TagError as e:
            out.append("%s: parameter %s: %s" % (f.name, p.name, e))
    status = {n for n, _ in constants if n == "QC_OK" or n.startswith("QC_ERR_")}
    retvals = [n for n, _ in f.docs.retvals]
    if f.ret == "qc_status":
        if "QC_OK" not in retvals:
            out.append("%s: no \\retval ::QC_OK" % f.name)
        for n in retvals:
            if n == "other":
                if counterpart(f, by_name) is None:
                    out.append("%s: \\retval other (the single-element function's statuses) "
                               "without a single-element function" % f.name)
            elif n not in status:
                out.append("%s: \\retval %s is not a status code" % (f.name, n))
        if len(set(retvals)) != len(retvals):
            out.append("%s: a \\retval listed twice" % f.name)
    else:
        if retvals:
            out.append("%s: \\retval on a function that returns %s" % (f.name, f.ret))
        if f.ret != "void" and not f.docs.returns:
            out.append("%s: no \\return" % f.name)
    return out


def lint(path=DEFAULT_HEADER):
    """The header's rules that a compiler does not check. Returns a list of problems."""
    text = open(path, encoding="utf-8").read()
    problems = []
    marker = "@" * 2  # the section markers the tools once read; never again
    if marker in text:
        problems.append("line %d: an internal %s marker" % (text[:text.index(marker)].count("\n") + 1,
                                                            marker))
    nocomment = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    for i, l in enumerate(nocomment.split("\n"), 1):
        if re.match(r"\s*#\s*define\s+\w+\(", l):
            problems.append("line %d: function-like macro" % i)
        if re.search(r"\binline\b", l):
            problems.append("line %d: inline" % i)
        if "..." in l:
            problems.append("line %d: varargs" % i)
    # pointers to functions (callbacks) are pointers too: typedef ret (*name)(...);
    fnptr = callback_types(nocomment)
    handles = opaque_types(path)
    allowed = SCALAR_TYPES | handles | fnptr
    h = read_all(path)
    problems += h.problems
    by_name = {f.name: f for f in h.functions}
    seen = set()
    for f in h.functions:
        if f.name in seen:
            problems.append("%s: declared twice" % f.name)
        seen.add(f.name)
        if not f.group:
            problems.append("%s: outside every \\defgroup" % f.name)
        rt = f.ret.replace("const", "").replace("*", "").split()
        if len(rt) != 1 or rt[0] not in allowed:
            problems.append("%s: return type %r not allowed" % (f.name, f.ret))
        for p in f.params:
            if p.type not in allowed:
                problems.append("%s: parameter %r has type %s (allowed: %s)"
                                % (f.name, p.text, p.type, ", ".join(sorted(allowed))))
            if p.pointer == 0 and p.type in ("void", "char"):
                problems.append("%s: parameter %r by value" % (f.name, p.text))
        try:
            problems += lint_docs(f, by_name, h.constants, handles, fnptr)
        except qctags.TagError as e:
            problems.append("%s: %s" % (f.name, e))
    for s in h.directives:
        d = re.match(r"#\s*define\s+(QC_\w+)", s)
        if d and d.group(1) not in h.macro_docs:
            problems.append("%s: a macro without documentation" % d.group(1))
    for flat, doc in h.typedefs:
        if not doc:
            problems.append("typedef without documentation: %s" % flat)
    return problems


def main(argv):
    cmd = argv[1] if len(argv) > 1 else "names"
    path = argv[2] if len(argv) > 2 else DEFAULT_HEADER
    if cmd == "names":
        for f in read(path):
            print(f.name)
    elif cmd == "dump":
        for f in read(path):
            print("%-28s %-14s %s\n    statuses: %s" % (f.name, f.section, f, " ".join(f.errors)))
            for p in f.params:
                print("    %-12s [%s] %s" % (p.name, p.direction, p.tag or ""))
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
