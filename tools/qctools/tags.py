# SPDX-License-Identifier: MIT
"""The machine-readable tags of include/quatcalc.h (grammar: docs/header_tags.md).

A parameter's tag sits in its Doxygen \\param line, right after the name:

    \\param[in]  q   \\qc{4,unit}      the rotation
    \\param[out] J_q \\qc{3x3,opt}     ...
    \\param[in]  t   \\qc{n*1,times}   ...

A function's own facts are \\qcfn{...} lines in its comment. parse() and parse_fn() turn the
text between the braces into Tag / FnTag objects; render() and render_fn() give the wording the
Doxygen filter (qctools.doxyfilter) and the Python docstrings show instead of the tag.
"""
import math
import re

# flags a parameter tag may carry, with the words they render as
FLAGS = {
    "unit": "unit quaternion",
    "rot": "rotation matrix",
    "opt": "optional: NULL when not wanted",
    "times": "strictly increasing",
    "count": "element count",
    "first_bad": "index of the first failing element, n if none; optional",
    "n_bad": "number of failing elements; optional",
    "handle": "handle",
    "callback": "callback",
    "user": "passed to the callback unchanged; may be NULL",
    "string": "NUL-terminated string",
    "traj_time": "a time in the trajectory's range",
    "any": "every value valid",
    "bool": "1 or 0: true or false",
}
# words of a function tag
FN_FLAGS = {
    "state": "Reads or changes state shared by the whole process (the batch dispatch path); "
             "the generic argument tests leave it out.",
    "huge_n": "A count too large to allocate fails with ::QC_ERR_NOMEM before any array is read.",
}

TAG_RE = re.compile(r"\\qc\{([^{}]*)\}")
FN_TAG_RE = re.compile(r"\\qcfn\{([^{}]*)\}")
SHAPE_RE = re.compile(r"^(?:([a-z_]\w*)\*)?(\d+(?:x\d+)*)$")
NUMBER_RE = r"-?(?:\d+(?:\.\d*)?(?:e-?\d+)?|inf)"


class TagError(ValueError):
    pass


class Tag:
    """A parsed \\qc{...}: shape (dims of one element, () for a value), count (the name of the
    count parameter of a per-element array, or None), flags, enum (macro names and PREFIX_*
    patterns), open (other values accepted), range (lo, hi) of a scalar."""

    def __init__(self, text):
        self.text = text
        self.dims, self.count, self.flags, self.enum, self.open, self.range = \
            (), None, set(), [], False, None
        self.default = None
        has_shape = False
        for item in [w.strip() for w in text.split(",")]:
            m = SHAPE_RE.match(item)
            if m:
                if has_shape:
                    raise TagError("two shapes in \\qc{%s}" % text)
                has_shape = True
                self.count = m.group(1)
                self.dims = tuple(int(d) for d in m.group(2).split("x"))
                if any(d < 1 for d in self.dims):
                    raise TagError("empty dimension in \\qc{%s}" % text)
            elif item.startswith("enum:"):
                self.enum = [e for e in item[5:].split("|")]
                if not all(re.match(r"^[A-Z][A-Z0-9_]*\*?$", e) for e in self.enum):
                    raise TagError("enum set %r: macro names or PREFIX_* only" % item)
            elif item.startswith("range:"):
                m = re.match(r"^range:(%s):(%s)$" % (NUMBER_RE, NUMBER_RE), item)
                if not m:
                    raise TagError("range %r: range:LO:HI" % item)
                self.range = (float(m.group(1)), float(m.group(2)))
                if not self.range[0] < self.range[1]:
                    raise TagError("range %r: LO < HI" % item)
            elif item.startswith("default:"):
                self.default = item[8:]
                if not re.match(r"^[A-Z][A-Z0-9_]*$", self.default):
                    raise TagError("default %r: a macro name" % item)
            elif item == "open":
                self.open = True
            elif item in FLAGS:
                self.flags.add(item)
            else:
                raise TagError("unknown word %r in \\qc{%s}" % (item, text))
        self.has_shape = has_shape
        if self.open and not self.enum:
            raise TagError("'open' without an enum set in \\qc{%s}" % text)
        if self.default and not self.enum:
            raise TagError("'default' without an enum set in \\qc{%s}" % text)

    @property
    def size(self):
        """Doubles (or integers) of one element."""
        n = 1
        for d in self.dims:
            n *= d
        return n

    @property
    def per_element(self):
        return self.count is not None

    def __contains__(self, flag):
        return flag in self.flags

    def __repr__(self):
        return "\\qc{%s}" % self.text


class FnTag:
    def __init__(self, text):
        self.text = text
        self.flags = {w.strip() for w in text.split(",")}
        bad = sorted(self.flags - set(FN_FLAGS))
        if bad:
            raise TagError("unknown word %r in \\qcfn{%s}" % (bad[0], text))


def enum_values(tag, constants):
    """[(name, value)] of tag's enum set; constants: [(name, value)] of the header's macros in
    header order. A PREFIX_* pattern takes every macro starting with PREFIX_."""
    out = []
    for e in tag.enum:
        if e.endswith("*"):
            hit = [(n, v) for n, v in constants if n.startswith(e[:-1])]
            if not hit:
                raise TagError("enum pattern %s matches no macro" % e)
            out += hit
        else:
            hit = [(n, v) for n, v in constants if n == e]
            if not hit:
                raise TagError("enum value %s is not a macro of the header" % e)
            out += hit
    return out


def shape_words(tag):
    """'4', '3x3 row-major', 'n x 4', 'n x 3x3 row-major', '4 x 3x3 row-major'."""
    dims = tag.dims
    if not dims:
        return ""
    if len(dims) == 1:
        one = "%d" % dims[0]
    elif len(dims) == 2:
        one = "%dx%d row-major" % dims
    else:
        one = "%d x %s row-major" % (dims[0], "x".join(str(d) for d in dims[1:]))
    if tag.count:
        return "%s x %s" % (tag.count, one) if one != "1" else "%s values" % tag.count
    return one


def render(tag, constants=(), link=True):
    """The note a tag renders as, e.g. '[4; unit quaternion]'. link: Doxygen-linked names."""
    words = []
    s = shape_words(tag)
    if s and s != "1":
        words.append(s)
    for f in ("unit", "rot", "times", "traj_time", "count", "first_bad", "n_bad", "handle",
              "callback", "user", "string", "any", "bool", "opt"):
        if f in tag.flags:
            w = FLAGS[f]
            if f in ("unit", "rot") and tag.count:
                w += "s"
            words.append(w)
    if tag.enum:
        names = [n for n, _ in enum_values(tag, constants)] if constants else tag.enum
        names = [("::" + n if link else n) for n in names]
        words.append("one of " + ", ".join(names) + (" (other values accepted)" if tag.open else ""))
        if tag.default:
            words.append("bindings' default " + ("::" if link else "") + tag.default)
    if tag.range:
        lo, hi = (("-inf" if math.isinf(x) and x < 0 else "inf" if math.isinf(x) else "%g" % x)
                  for x in tag.range)
        words.append("in [%s, %s]" % (lo, hi))
    return "[" + "; ".join(words) + "]" if words else ""


def render_fn(tag):
    return " ".join(FN_FLAGS[f] for f in sorted(tag.flags))
