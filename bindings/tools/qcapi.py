"""Reads include/quatcalc.h for the binding generator: functions, constants, handle and callback
typedefs, with each declaration's doc comment. No C compiler needed: the header follows strict
rules (see its top and the helper brief), which this small parser relies on."""
import re

SCALARS = {"double", "int8_t", "uint8_t", "int16_t", "uint16_t", "int32_t", "uint32_t",
           "int64_t", "uint64_t", "size_t", "char", "void", "qc_status", "int"}


class Param:
    """One C parameter: type word, pointer depth, const, name, fixed array size."""

    def __init__(self, text):
        self.text = " ".join(text.split())
        m = re.match(r"^(.*?)([A-Za-z_]\w*)\s*(\[\s*(\w*)\s*\])?$", self.text)
        if not m:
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
        # filled in by the shape pass: element shape of a batch array (None: unknown)
        self.elem = None

    @property
    def is_output(self):
        return self.pointer == 1 and not self.const and self.type not in ("void", "char")

    def __repr__(self):
        return self.text


# names of a `size_t` parameter that is the element count of the function's unsized arrays
# (other size_t values, e.g. `steps`, are plain numbers; unsized pointers are then scalars)
COUNT_NAMES = ("n", "m", "count", "n_samples", "length")


class Function:
    def __init__(self, name, ret, params, section, doc):
        self.name, self.ret, self.params, self.section, self.doc = name, ret, params, section, doc

    @property
    def returns_status(self):
        return self.ret == "qc_status"

    @property
    def count_param(self):
        """The element count `size_t n` of a function over arrays, or None."""
        for p in self.params:
            if p.name in COUNT_NAMES and p.type == "size_t" and p.pointer == 0:
                return p
        return None

    @property
    def is_batch(self):
        return self.count_param is not None

    def __repr__(self):
        return "%s %s(%s)" % (self.ret, self.name, ", ".join(p.text for p in self.params))


class Callback:
    def __init__(self, name, ret, params, doc):
        self.name, self.ret, self.params, self.doc = name, ret, params, doc


class Api:
    def __init__(self, functions, constants, handles, callbacks):
        self.functions, self.constants, self.handles, self.callbacks = \
            functions, constants, handles, callbacks
        self.by_name = {f.name: f for f in functions}


def _params(plist):
    plist = plist.strip()
    return [] if plist in ("", "void") else [Param(p) for p in plist.split(",")]


def clean_doc(comment):
    """The text of a /* ... */ comment without the frame."""
    body = comment[2:-2]
    lines = []
    for l in body.split("\n"):
        l = re.sub(r"^\s*\* ?", "", l)
        lines.append(l.rstrip())
    if lines:
        lines[0] = lines[0].lstrip()
    while lines and not lines[0].strip():
        lines.pop(0)
    while lines and not lines[-1].strip():
        lines.pop()
    return "\n".join(lines)


def read(path):
    text = open(path, encoding="utf-8").read()
    functions, constants, handles, callbacks = [], [], [], []
    section, last_doc, prev_end = "CORE", "", None
    tok = re.compile(r"/\*.*?\*/|QC_API\s+[^;{]*?\(.*?\)\s*;|typedef[^;]*;|#[^\n]*", re.S)
    for m in tok.finditer(text):
        s = m.group(0)
        if s.startswith("/*"):
            sm = re.search(r"@@SECTION:(\w+)@@", s)
            if sm:
                section, last_doc = sm.group(1), ""
            else:
                last_doc = s
            continue
        if s.startswith("#"):
            d = re.match(r"#\s*define\s+(QC_[A-Z0-9_]+)\s+\(?\s*(-?\d+)\s*\)?\s*(/\*.*)?$", s)
            if d and d.group(1) != "QC_API":
                constants.append((d.group(1), int(d.group(2))))
            if not s.rstrip().endswith("*/") or "/*" not in s:
                last_doc = ""
            continue
        flat = " ".join(re.sub(r"/\*.*?\*/", " ", s, flags=re.S).split())
        if s.startswith("typedef"):
            h = re.match(r"typedef struct (\w+) (\w+) ;$", flat.replace(";", " ;"))
            if h:
                handles.append(h.group(2))
            c = re.match(r"typedef (.*?)\(\s*\*\s*(\w+)\s*\)\s*\((.*)\)\s*;$", flat)
            if c:
                callbacks.append(Callback(c.group(2), c.group(1).strip(), _params(c.group(3)),
                                          clean_doc(last_doc) if last_doc else ""))
            last_doc = ""
            continue
        d = re.match(r"QC_API\s+(.*?)\b(qc_\w+)\s*\((.*)\)\s*;$", flat, re.S)
        if not d:
            raise ValueError("cannot parse declaration: %s" % s)
        doc = clean_doc(last_doc) if last_doc else ""
        # a declaration on the line right after another shares its comment (the header
        # documents qc_jacobian_x and its combined form qc_x_j once)
        if not doc and functions and prev_end is not None and \
                text[prev_end:m.start()].count("\n") == 1 and not text[prev_end:m.start()].strip():
            doc = functions[-1].doc
        functions.append(Function(d.group(2), d.group(1).strip(), _params(d.group(3)), section,
                                  doc))
        prev_end = m.end()
        last_doc = ""
    api = Api(functions, constants, handles, callbacks)
    infer_shapes(api)
    return api


BATCH_SUFFIXES = ("_n_scalar", "_1n", "_n1", "_n")
BATCH_EXTRA = ("first_bad", "n_bad")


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
    return [p for p in f.params if p is not f.count_param and p.name not in BATCH_EXTRA]


def infer_shapes(api):
    """Element sizes of the unsized arrays of batch forms, position by position from the
    single-element function (inputs to inputs, outputs to outputs)."""
    for f in api.functions:
        s = single_of(api, f)
        if not s:
            continue
        bi = [p for p in core_params(f) if not p.is_output]
        bo = [p for p in core_params(f) if p.is_output]
        si = [p for p in s.params if not p.is_output]
        so = [p for p in s.params if p.is_output]
        if len(bi) != len(si) or len(bo) != len(so):
            continue
        for b, q in list(zip(bi, si)) + list(zip(bo, so)):
            if b.pointer and b.size is None:
                b.elem = q.size if q.pointer else 1
