# SPDX-License-Identifier: MIT
"""Reads include/quatcalc.h for the binding generator: functions, constants, handle and callback
typedefs, with each declaration's documentation. The reading of declarations, doc comments and
tags is qctools.header's (one parser for all tools); this module adds what the bindings need:
output/batch views of parameters and functions, element shapes from the tags, and the doc
comments as plain text for the Python docstrings."""
import re
import textwrap

from qctools import header as qcheader
from qctools import tags as qctags


class Param(qcheader.Param):
    """One C parameter (see qcheader.Param), with the views the generators use."""

    @property
    def is_output(self):
        return self.pointer == 1 and not self.const and self.type not in ("void", "char")

    @property
    def is_report(self):
        """A batch report: *first_bad or *n_bad."""
        return self.tag is not None and bool(self.tag.flags & {"first_bad", "n_bad"})

    @property
    def dims(self):
        """The shape of one element from the tag, () without one."""
        return self.tag.dims if self.tag is not None else ()

    @property
    def elem(self):
        """Doubles per element of an array over the count parameter, or None."""
        return self.tag.size if self.tag is not None and self.tag.count else None


class Function(qcheader.Function):
    """One QC_API function (see qcheader.Function); doc is its documentation as plain text."""

    def __init__(self, *args):
        super().__init__(*args)
        self.doc = ""  # set by read(), which knows the constants the tags refer to

    @property
    def returns_status(self):
        return self.ret == "qc_status"

    @property
    def count_param(self):
        """The element count (the size_t tagged \\qc{count}) of a function over arrays, or None."""
        for p in self.params:
            if p.tag is not None and "count" in p.tag.flags:
                return p
        return None

    @property
    def is_batch(self):
        return self.count_param is not None


class Callback:
    def __init__(self, name, ret, params, doc):
        self.name, self.ret, self.params, self.doc = name, ret, params, doc


class Api:
    def __init__(self, functions, constants, handles, callbacks):
        self.functions, self.constants, self.handles, self.callbacks = \
            functions, constants, handles, callbacks
        self.by_name = {f.name: f for f in functions}


def plain(text):
    """Doxygen markup of a sentence as plain text: links, references and code spans."""
    text = re.sub(r'\\ref\s+\w+\s+"([^"]*)"', r"\1", text)
    text = re.sub(r"\\ref\s+(\w+)", r"\1", text)
    text = re.sub(r"(?<![\w:])(?:::|#)(?=[A-Za-z_])", "", text)
    return text.replace("\\note", "Note:")


WIDTH = 92


def doc_text(f, constants):
    """f's documentation as the plain text of a Python docstring: the brief, the details
    (verbatim blocks indented), the parameters with their tag notes and the statuses."""
    d = f.docs
    out = [plain(d.brief)] if d.brief else []
    para = []
    verbatim = False
    for line in d.details:
        s = line.strip()
        if s.startswith("\\verbatim"):
            verbatim = True
            out += ([" ".join(para)] if para else []) + [""]
            para = []
            continue
        if s.startswith("\\endverbatim"):
            verbatim = False
            out.append("")
            continue
        if verbatim:
            out.append("    " + line.rstrip())
        elif not s:
            if para:
                out += ["", plain(" ".join(para))]
            para = []
        else:
            para.append(s)
    if para:
        out += ["", plain(" ".join(para))]
    out = [w for l in out for w in (textwrap.wrap(l, WIDTH) if l and not l.startswith("    ") else [l])]
    for t in f.docs.fntags:
        out += ["", plain(qctags.render_fn(qctags.FnTag(t)))]
    lines = []
    for l in out:  # collapse runs of blank lines
        if l or (lines and lines[-1]):
            lines.append(l.rstrip())
    if f.params:
        lines += ["", "Parameters (C):"]
        for p in f.params:
            note = plain(qctags.render(p.tag, constants, link=False)) if p.tag else ""
            lines += textwrap.wrap("%s (%s): %s" % (p.name, p.direction, " ".join(
                x for x in (note, plain(p.doc)) if x)), WIDTH, initial_indent="    ",
                subsequent_indent="        ")
    if d.retvals:
        lines += ["", "Statuses (C):"]
        for n, t in d.retvals:
            lines += textwrap.wrap("%s: %s" % (n, plain(t)), WIDTH, initial_indent="    ",
                                   subsequent_indent="        ")
    if d.returns:
        lines += ["", "Returns (C): " + plain(d.returns)]
    while lines and not lines[-1]:
        lines.pop()
    return "\n".join(lines)


def read(path):
    h = qcheader.read_all(path, Param, Function)
    handles, callbacks = [], []
    for flat, doc in h.typedefs:
        t = re.match(r"typedef struct (\w+) (\w+) ;$", flat.replace(";", " ;"))
        if t:
            handles.append(t.group(2))
        c = re.match(r"typedef (.*?)\(\s*\*\s*(\w+)\s*\)\s*\((.*)\)\s*;$", flat)
        if c:
            callbacks.append(Callback(c.group(2), c.group(1).strip(),
                                      qcheader.params_of(c.group(3), Param),
                                      plain(qcheader.strip_comment(doc)) if doc else ""))
    for f in h.functions:
        f.doc = doc_text(f, h.constants)
    return Api(h.functions, list(h.constants), handles, callbacks)


BATCH_SUFFIXES = ("_n_scalar", "_1n", "_n1", "_n")


def single_of(api, f):
    """The single-element function a qc_<op>_n batch form applies per element, or None."""
    if not f.is_batch:
        return None
    for suf in BATCH_SUFFIXES:
        if f.name.endswith(suf):
            s = api.by_name.get(f.name[: -len(suf)])
            if s and not s.is_batch:
                return s
    return None


def core_params(f):
    """A batch function's per-element parameters (without n, first_bad, n_bad)."""
    return [p for p in f.params if p is not f.count_param and not p.is_report]
