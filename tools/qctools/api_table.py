# SPDX-License-Identifier: MIT
"""Generates a C table describing every function of include/quatcalc.h, for the generic
reliability tests (bad-input sweep, fuzz harnesses, fault injection, concurrency test). Run at
build time, so a function added to the header is covered without anyone remembering to list it.

    python3 -m qctools.api_table HEADER OUT.c

Each parameter's role comes from its declaration and its \\qc{...} tag (docs/header_tags.md),
never from the prose:
    \\qc{K...} on a const double pointer   input of K doubles (per element with COUNT*K)
    \\qc{K...} on a double pointer         output of K doubles; opt: may be NULL
    unit / rot                            a rotation is required (unit quaternion, rotation matrix)
    times                                 strictly increasing sample times
    traj_time                             a time inside the harness trajectory's range
    count                                 the element count; first_bad / n_bad: batch reports
    enum:SET                              an integer from the set of macros SET
    handle                                a trajectory handle (const *: valid; **: receives one)
    range:LO:HI                           valid scalars and input arrays are drawn from [LO, HI]
                                          when finite; an int32_t from {(LO + HI) / 2, HI}
    any                                   a uint64_t (seed, counter) of which every value is valid
The statuses a function may return are its \\retval lines, and for a batch form qc_<op>_n
(_1n, _n1, _n_scalar) also those of qc_<op>. A function with an untagged pointer is listed in
qa_unclassified[] and the sweep's classification test fails, naming it (the header lint fails
too). Functions tagged \\qcfn{state}, functions taking a callback or a string, and functions
returning nothing are listed in qa_skipped[] with the reason.
"""
import os
import sys

from qctools import header as qcheader
from qctools import tags as qctags

# C role names (must match qa_role in the emitted header)
ROLES = ["QA_IN", "QA_OUT", "QA_SCALAR", "QA_COUNT", "QA_SIZE_OUT", "QA_INT_IN", "QA_INT_OUT",
         "QA_TRAJ_IN", "QA_TRAJ_OUT", "QA_TIMES", "QA_U64_IN"]
# the range of valid traj_time values: C macros of qa_table_types.h (they depend on the
# trajectory the harness builds, qa_setup in qa_args.h)
TRAJ_TIME = ("QA_TRAJ_TIME_LO", "QA_TRAJ_TIME_HI")
MAXINTS = 24  # QA_MAXINTS of qa_table_types.h


class Role:
    def __init__(self, role, k=1, per_n=False, optional=False, unit=False, rot=False,
                 ints=None, lo=None, hi=None):
        self.role, self.k, self.per_n, self.optional = role, k, per_n, optional
        self.unit, self.rot, self.ints, self.lo, self.hi = unit, rot, ints or [], lo, hi


class Unclassified(Exception):
    pass


class Skipped(Exception):
    pass


def int_set(tag, constants):
    """The valid values of an enum tag; an open set adds one value outside it, which must be
    accepted too."""
    vals = []
    for _, v in qctags.enum_values(tag, constants):
        if v not in vals:
            vals.append(v)
    if tag.open:
        vals.append(max(vals) + 1)
    if len(vals) > MAXINTS:
        raise Unclassified("enum set of %d values (the table holds %d)" % (len(vals), MAXINTS))
    return vals


def role_of(f, p, constants, handles):
    t = p.tag
    if p.pointer and t is None:
        raise Unclassified("parameter '%s' has no \\qc{...} tag" % p.text)
    fl = t.flags if t else set()
    output = p.pointer and not p.const
    if p.type == "size_t" and p.pointer == 0:
        if "count" in fl:
            return Role("QA_COUNT")
        raise Unclassified("parameter '%s': a size_t value that is not the element count" % p.text)
    if p.type == "size_t" and output:
        rep = 1 if "first_bad" in fl else 2 if "n_bad" in fl else 0
        return Role("QA_SIZE_OUT", rep, optional="opt" in fl)
    if p.type in handles:
        if p.pointer == 1 and p.const:
            return Role("QA_TRAJ_IN")
        if p.pointer == 2 and not p.const:
            return Role("QA_TRAJ_OUT")
        raise Unclassified("parameter '%s': a handle the table cannot pass" % p.text)
    if p.type == "double" and p.pointer == 0:
        if "traj_time" in fl:
            return Role("QA_SCALAR", lo=TRAJ_TIME[0], hi=TRAJ_TIME[1])
        if t and t.range and all(abs(x) != float("inf") for x in t.range):
            return Role("QA_SCALAR", lo=t.range[0], hi=t.range[1])
        return Role("QA_SCALAR")
    if p.type == "double" and p.pointer == 1:
        if not t.has_shape:
            raise Unclassified("parameter '%s': a tag without a shape" % p.text)
        per_n = t.count is not None
        if "times" in fl:
            return Role("QA_TIMES", 1, True)
        r = Role("QA_OUT" if output else "QA_IN", t.size, per_n, optional="opt" in fl,
                 unit="unit" in fl, rot="rot" in fl)
        if "traj_time" in fl:
            r.lo, r.hi = TRAJ_TIME
        elif t.range and not output and all(abs(x) != float("inf") for x in t.range):
            r.lo, r.hi = t.range
        return r
    if p.type == "uint64_t" and p.pointer == 0 and t and "any" in fl:
        return Role("QA_U64_IN")
    if p.type == "int32_t" and p.pointer == 0 and t and t.range and not t.enum:
        # a count such as an iteration limit: the sweep passes HI + 1 and -1, valid calls the
        # middle and the upper end (the lower end may be too few to succeed)
        lo, hi = int(t.range[0]), int(t.range[1])
        return Role("QA_INT_IN", ints=[(lo + hi) // 2, hi])
    if p.type in ("int32_t", "qc_status") and p.pointer == 0:
        if not (t and t.enum):
            raise Unclassified("parameter '%s': an integer without \\qc{enum:...}" % p.text)
        return Role("QA_INT_IN", ints=int_set(t, constants))
    if p.type == "int32_t" and output:
        return Role("QA_INT_OUT", optional="opt" in fl)
    raise Unclassified("parameter '%s': no role for this type" % p.text)


def classify(f, by_name, constants, handles, callbacks):
    """([Role] for f's parameters, statuses, single-element function), or raise Unclassified
    or Skipped (reason)."""
    if "state" in f.fn:
        raise Skipped("reads or changes process-wide state (function tag state)")
    for p in f.params:
        if p.type in callbacks:
            raise Skipped("takes a callback (%s)" % p.type)
        if p.type == "char":
            raise Skipped("takes a string")
    if f.ret == "void":
        raise Skipped("returns nothing: no status to check")
    has_n = any(p.tag is not None and "count" in p.tag.flags for p in f.params)
    cp = qcheader.counterpart(f, by_name) if has_n else None
    errors = set(f.errors) | (set(cp.errors) if cp else set())
    roles = [role_of(f, p, constants, handles) for p in f.params]
    if f.ret != "qc_status" and f.params and not all(r.role in ("QA_SCALAR", "QA_INT_IN", "QA_U64_IN") for r in roles):
        raise Unclassified("returns %s but takes pointers" % f.ret)
    return roles, errors, cp


def c_text(s):
    """s inside a C string literal."""
    return s.replace("\\", "\\\\").replace('"', "'")


def num(x):
    """A C double literal, or the name of a macro."""
    return x if isinstance(x, str) else repr(float(x))


def c_arg(p, r, i):
    if r.role == "QA_SCALAR":
        return "*(const double *)a[%d]" % i
    if r.role == "QA_COUNT":
        return "*(const size_t *)a[%d]" % i
    if r.role == "QA_INT_IN":
        return "*(const %s *)a[%d]" % (p.type, i)
    if r.role == "QA_U64_IN":
        return "*(const uint64_t *)a[%d]" % i
    if r.role == "QA_SIZE_OUT":
        return "(size_t *)a[%d]" % i
    if r.role == "QA_INT_OUT":
        return "(int32_t *)a[%d]" % i
    if r.role == "QA_TRAJ_IN":
        return "(const qc_trajectory *)a[%d]" % i
    if r.role == "QA_TRAJ_OUT":
        return "(qc_trajectory **)a[%d]" % i
    return "(%sdouble *)a[%d]" % ("const " if p.const else "", i)


def main(argv):
    header, out = argv[1], argv[2]
    h = qcheader.read_all(header)
    funcs = h.functions
    # bit (-code) of every QC_ERR_* status, from the header's own macros
    status = {n: -v for n, v in h.constants if n.startswith("QC_ERR_")}
    by_name = {f.name: f for f in funcs}
    text = open(header, encoding="utf-8").read()
    handles, callbacks = qcheader.opaque_types(header), qcheader.callback_types(text)
    lines = ["/* SPDX-License-Identifier: MIT */", "/* Generated by qctools.api_table from include/quatcalc.h: do not edit. */",
             "#include \"qa_table_types.h\"", ""]
    entries, unclassified, skipped = [], [], []
    for f in funcs:
        try:
            roles, errors, cp = classify(f, by_name, h.constants, handles, callbacks)
        except Unclassified as e:
            unclassified.append((f.name, str(e)))
            continue
        except Skipped as e:
            skipped.append((f.name, str(e)))
            continue
        args = ", ".join(c_arg(p, r, i) for i, (p, r) in enumerate(zip(f.params, roles)))
        if f.ret == "qc_status":
            body = "return %s(%s);" % (f.name, args)
        elif "char" in f.ret:
            body = "return %s(%s) == NULL ? QC_ERR_INTERNAL : QC_OK;" % (f.name, args)
        else:
            body = "volatile %s r = %s(%s); (void)r; return QC_OK;" % (f.ret.replace("const", ""), f.name, args)
        # weak: a function declared but not (yet) in the library leaves a NULL address instead
        # of breaking the link; the tests skip it and abi_exported_names reports it.
        if f.name != "qc_version_number":
            lines.append("#pragma weak %s" % f.name)
        lines.append("static qc_status qa_call_%s(void *const *a) { (void)a; %s }" % (f.name, body))
        entries.append((f, roles, errors, cp))
    lines.append("")
    lines.append("/* one strong reference, so that the library is linked even though the table's are weak */")
    lines.append("uint32_t (*const qa_anchor)(void) = qc_version_number;")
    lines.append("")
    lines.append("const qa_func qa_funcs[] = {")
    for f, roles, errors, cp in entries:
        mask = sum(1 << status[e] for e in errors if e in status)
        ps = []
        for p, r in zip(f.params, roles):
            ints = "{%s}" % ", ".join(str(v) for v in (r.ints or [0]))
            rng = "{%s, %s}" % (num(r.lo), num(r.hi)) if r.lo is not None else "{0.0, 0.0}"
            ps.append('{"%s", %s, %d, %d, %d, %d, %d, %d, %s, %s, %s}' % (
                p.name, r.role, r.k, int(r.per_n), int(r.optional), int(r.unit), int(r.rot),
                len(r.ints), ints, "1" if r.lo is not None else "0", rng))
        huge = int("huge_n" in f.fn)
        lines.append('    {"%s", "%s", "%s", %d, %d, 0x%xu, qa_call_%s, (void (*)(void))%s, %d, {%s}},' % (
            f.name, cp.name if cp else "", f.section, int(f.ret == "qc_status"), len(f.params),
            mask, f.name, f.name, huge, ", ".join(ps) if ps else "{0}"))
    lines.append("};")
    lines.append("const size_t qa_nfuncs = sizeof qa_funcs / sizeof qa_funcs[0];")
    lines.append("")
    lines.append("const char *const qa_unclassified[] = {")
    for name, why in unclassified:
        lines.append('    "%s: %s",' % (name, c_text(why)))
    lines.append("    NULL};")
    lines.append("const char *const qa_skipped[] = {")
    for name, why in skipped:
        lines.append('    "%s: %s",' % (name, c_text(why)))
    lines.append("    NULL};")
    if "qc_trajectory_create" in by_name and "qc_trajectory_destroy" in by_name:
        lines += ["#pragma weak qc_trajectory_create",
                  "#pragma weak qc_trajectory_destroy",
                  "static qc_status qa_tc(const double *t, const double *q, size_t n, int32_t k, void **out) {",
                  "    qc_trajectory *h = NULL;",
                  "    qc_status s;",
                  "    if ((void (*)(void))qc_trajectory_create == NULL || (void (*)(void))qc_trajectory_destroy == NULL)",
                  "        return QC_ERR_INTERNAL;",
                  "    s = qc_trajectory_create(t, q, n, k, &h);",
                  "    if (s == QC_OK) *out = h;",
                  "    return s;",
                  "}",
                  "static void qa_td(void *h) { qc_trajectory_destroy((qc_trajectory *)h); }",
                  "const qa_traj_api qa_traj = {qa_tc, qa_td};"]
    else:
        lines.append("const qa_traj_api qa_traj = {NULL, NULL};")
    text = "\n".join(lines) + "\n"
    if not os.path.exists(out) or open(out).read() != text:  # unchanged: no rebuild
        open(out, "w").write(text)
    for name, why in unclassified:
        print("qctools.api_table: UNCLASSIFIED %s: %s (tag it: docs/header_tags.md)" % (name, why),
              file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
