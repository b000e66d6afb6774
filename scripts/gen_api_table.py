#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Generates a C table describing every function of include/quatcalc.h, for the generic
reliability tests (bad-input sweep, fuzz harnesses, concurrency test). Run at build time, so a
function added to the header is covered without anyone remembering to list it.

    gen_api_table.py HEADER ROLES OUT.h

Each parameter gets a role inferred from its declaration:
    const double x[K]  input of K doubles          double x[K]  output of K doubles
    double x           scalar input                double *x    output of 1 double
    uint64_t x         any 64-bit value (seeds, counters: every value is valid)
    int32_t *x         output of 1 int32           size_t n     element count (batch)
    size_t *first_bad / size_t *n_bad              optional batch reports
    const double *x / double *x in a batch function (one with size_t n): K doubles per element,
        K taken from the same-named parameter of the single-element counterpart
        (qc_rotate_n -> qc_rotate, also _1n, _n1, _n_scalar).
    outputs named in a doc sentence saying "may be NULL" are optional.
A quaternion input (K = 4) is a rotation (unit required) when the function, or its counterpart,
documents QC_ERR_NOT_UNIT; a 3x3 input (K = 9) is a rotation matrix when QC_ERR_NOT_ROTATION is
documented. Anything else (int32_t inputs, handles, unsized inputs without a counterpart, inputs
with a restricted domain) needs a line in ROLES (tests/common/api_roles.txt); a function that can
be neither inferred nor found there is listed in qa_unclassified[] and the sweep's
classification test fails, naming it, until its author adds the line.
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import qcheader  # noqa: E402

# C role names (must match qa_role in the emitted header)
ROLES = ["QA_IN", "QA_OUT", "QA_SCALAR", "QA_COUNT", "QA_SIZE_OUT", "QA_INT_IN", "QA_INT_OUT",
         "QA_TRAJ_IN", "QA_TRAJ_OUT", "QA_TIMES", "QA_U64_IN"]
STATUS = {"QC_ERR_NULL_POINTER": 1, "QC_ERR_NOT_FINITE": 2, "QC_ERR_ZERO_QUATERNION": 3,
          "QC_ERR_NOT_UNIT": 4, "QC_ERR_ZERO_AXIS": 5, "QC_ERR_NOT_ROTATION": 6,
          "QC_ERR_OVERFLOW": 7, "QC_ERR_INVALID_ARGUMENT": 8, "QC_ERR_DOMAIN": 9,
          "QC_ERR_TOO_FEW_SAMPLES": 10, "QC_ERR_UNSORTED": 11, "QC_ERR_OUT_OF_RANGE": 12,
          "QC_ERR_NOMEM": 13, "QC_ERR_NOT_CONVERGED": 14, "QC_ERR_INTERNAL": 15}


class Role:
    def __init__(self, role, k=1, per_n=False, optional=False, unit=False, rot=False,
                 ints=None, lo=None, hi=None):
        self.role, self.k, self.per_n, self.optional = role, k, per_n, optional
        self.unit, self.rot, self.ints, self.lo, self.hi = unit, rot, ints or [], lo, hi


class Unclassified(Exception):
    pass


class Skipped(Exception):
    pass


def read_roles(path):
    """ROLES file: `qc_name param=spec ...` or `qc_name skip reason`."""
    ann = {}
    if not path or not os.path.exists(path):
        return ann
    for line in open(path):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        w = line.split()
        ann[w[0]] = w[1:]
    return ann


def counterpart_name(name, names):
    for suf in ("_n_scalar", "_1n", "_n1", "_n"):
        if name.endswith(suf) and name[: -len(suf)] in names:
            return name[: -len(suf)]
    return None


def optional_names(f):
    """Outputs a doc sentence says "may be NULL"; a sentence naming none of them ("Either
    Jacobian pointer may be NULL") makes every output optional."""
    opt = set()
    outs = {p.name for p in f.params if p.pointer and not p.const}
    jac = {n for n in outs if n.startswith("J") or n.startswith("d_")}
    for text, is_group in ((f.doc, False), (f.group, True)):
        for sent in re.split(r"(?<=[.;])\s", " ".join(text.replace("*", " ").split())):
            if "Jacobian" in sent and "NULL" in sent and ("not wanted" in sent or "may be NULL" in sent):
                opt |= jac  # "a NULL Jacobian pointer means not wanted"
            elif "may be NULL" in sent:
                named = set(re.findall(r"[A-Za-z_]\w*", sent)) & outs
                opt |= named if named or is_group else outs
    return opt


def documented_errors(f, by_name, seen=()):
    """QC_ERR_* of the declaration, plus those of functions it refers to ("as qc_x",
    "Same ... as qc_x"), recursively."""
    doc = " ".join(f.doc.replace("*", " ").split())
    errs = set(f.errors) if "Errors:" in doc else set(re.findall(r"QC_ERR_[A-Z_]+", doc))
    if "Errors:" in doc:
        errs |= set(re.findall(r"QC_ERR_[A-Z_]+", doc.split("Errors:", 1)[1]))
        errs |= set(re.findall(r"Also (QC_ERR_[A-Z_]+)", doc))
    group = " ".join(f.group.replace("*", " ").split())
    if "Errors" in group:
        errs |= set(re.findall(r"QC_ERR_[A-Z_]+", group.split("Errors", 1)[1]))
    for ref in re.findall(r"\b[Aa]s (qc_\w+)", doc):
        g = by_name.get(ref)
        if g is not None and ref not in seen and ref != f.name:
            errs |= documented_errors(g, by_name, seen + (f.name,))
    return errs


def parse_spec(spec):
    """in:K, out:K, opt:K (optional output), in_n:K, out_n:K, opt_n:K, scalar[:lo:hi],
    count, size_out, int:V|V|..., int_out, range_n:[K:]lo:hi, range:K:lo:hi, unit (modifier:
    in:4,unit), rot."""
    parts = spec.split(",")
    head = parts[0].split(":")
    kind = head[0]
    mods = set(parts[1:])
    if kind in ("in", "out", "opt", "in_n", "out_n", "opt_n"):
        k = int(head[1])
        per_n = kind.endswith("_n")
        base = kind.replace("_n", "")
        return Role("QA_IN" if base == "in" else "QA_OUT", k, per_n, optional=base == "opt",
                    unit="unit" in mods, rot="rot" in mods)
    if kind == "scalar":
        lo = float(head[1]) if len(head) > 1 else None
        hi = float(head[2]) if len(head) > 2 else None
        return Role("QA_SCALAR", lo=lo, hi=hi)
    if kind == "count":
        return Role("QA_COUNT")
    if kind == "times_n":  # n strictly increasing sample times
        return Role("QA_TIMES", 1, True)
    if kind == "range_n":  # n doubles (or n x K: range_n:K:lo:hi) drawn from [lo, hi]
        k = int(head[1]) if len(head) == 4 else 1
        return Role("QA_IN", k, True, lo=float(head[-2]), hi=float(head[-1]))
    if kind == "range":  # range:K:lo:hi, K doubles drawn from [lo, hi]
        return Role("QA_IN", int(head[1]), False, lo=float(head[2]), hi=float(head[3]))
    if kind == "size_out":
        return Role("QA_SIZE_OUT", optional=True)
    if kind == "int":
        return Role("QA_INT_IN", ints=[int(v) for v in head[1].split("|")])
    if kind == "int_out":
        return Role("QA_INT_OUT")
    raise ValueError("unknown role spec %r" % spec)


def classify(f, by_name, ann):
    """[Role] for f's parameters, or raise Unclassified(reason)."""
    a = ann.get(f.name, [])
    if a and a[0] == "skip":
        raise Skipped(" ".join(a[1:]))
    given = dict(x.split("=", 1) for x in a if "=" in x)
    has_n = any(p.type == "size_t" and p.pointer == 0 for p in f.params)
    cp = by_name.get(counterpart_name(f.name, by_name)) if has_n else None
    errors = documented_errors(f, by_name) | (documented_errors(cp, by_name) if cp else set())
    opt = optional_names(f)
    roles = []
    for i, p in enumerate(f.params):
        if p.name in given:
            r = parse_spec(given[p.name])
        elif p.type == "size_t" and p.pointer == 0 and p.name == "n":
            r = Role("QA_COUNT")
        elif p.type == "size_t" and p.pointer == 1 and not p.const:
            rep = {"first_bad": 1, "n_bad": 2}.get(p.name, 0)
            r = Role("QA_SIZE_OUT", rep, optional=rep > 0 or p.name in opt)
        elif p.type == "qc_trajectory" and p.pointer == 1 and p.const:
            r = Role("QA_TRAJ_IN")
        elif p.type == "qc_trajectory" and p.pointer == 2 and not p.const:
            r = Role("QA_TRAJ_OUT")
        elif p.type == "double" and p.pointer == 0:
            r = Role("QA_SCALAR")
        elif p.type == "uint64_t" and p.pointer == 0:
            r = Role("QA_U64_IN")
        elif p.type == "double" and p.pointer == 1 and p.size and not has_n:
            r = Role("QA_IN" if p.const else "QA_OUT", p.size)
        elif p.type == "double" and p.pointer == 1 and p.size and has_n:
            r = Role("QA_IN" if p.const else "QA_OUT", p.size)  # broadcast operand
        elif p.type == "double" and p.pointer == 1 and not p.const and not has_n:
            r = Role("QA_OUT", 1)
        elif p.type == "int32_t" and p.pointer == 1 and not p.const and not has_n:
            r = Role("QA_INT_OUT")
        elif p.type == "double" and p.pointer == 1 and has_n and cp:
            q = next((x for x in cp.params if x.name == p.name), None)
            own = [x for x in f.params if x.type != "size_t"]
            if q is None and len(own) == len(cp.params):  # same order, other names
                q = cp.params[own.index(p)]
            if q is None or q.type != "double":
                raise Unclassified("parameter %s: no double parameter %s in %s" % (p.name, p.name, cp.name))
            r = Role("QA_IN" if p.const else "QA_OUT", q.size or 1, per_n=True)
        elif p.type == "double" and p.pointer == 1 and has_n and counterpart_name(f.name + "_n", {}) is None:
            raise Unclassified("parameter '%s': per-element size unknown (no single-element "
                               "counterpart of %s declared, and no roles line)" % (p.text, f.name))
        else:
            raise Unclassified("parameter '%s' cannot be inferred" % p.text)
        if r.role in ("QA_OUT", "QA_INT_OUT", "QA_SIZE_OUT") and p.name in opt:
            r.optional = True
        if r.role == "QA_IN" and r.k == 4 and "QC_ERR_NOT_UNIT" in errors and p.name not in given:
            r.unit = True
        if r.role == "QA_IN" and r.k == 9 and "QC_ERR_NOT_ROTATION" in errors and p.name not in given:
            r.rot = True
        roles.append(r)
    if f.ret != "qc_status" and f.params and not all(r.role in ("QA_SCALAR", "QA_INT_IN", "QA_U64_IN") for r in roles):
        raise Unclassified("returns %s but takes pointers" % f.ret)
    return roles, errors, cp


def c_arg(p, r, i):
    if r.role == "QA_SCALAR":
        return "*(const double *)a[%d]" % i
    if r.role == "QA_COUNT":
        return "*(const size_t *)a[%d]" % i
    if r.role == "QA_U64_IN":
        return "*(const uint64_t *)a[%d]" % i
    if r.role == "QA_INT_IN":
        return "*(const %s *)a[%d]" % (p.type, i)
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
    header, roles_path, out = argv[1], argv[2], argv[3]
    funcs = qcheader.read(header)
    by_name = {f.name: f for f in funcs}
    ann = read_roles(roles_path)
    unknown_ann = sorted(set(ann) - set(by_name))
    lines = ["/* SPDX-License-Identifier: MIT */", "/* Generated by scripts/gen_api_table.py from include/quatcalc.h: do not edit. */",
             "#include \"qa_table_types.h\"", ""]
    entries, unclassified, skipped = [], [], []
    for f in funcs:
        try:
            roles, errors, cp = classify(f, by_name, ann)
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
        mask = sum(1 << STATUS[e] for e in errors if e in STATUS)
        ps = []
        for p, r in zip(f.params, roles):
            ints = "{%s}" % ", ".join(str(v) for v in (r.ints or [0]))
            ps.append('{"%s", %s, %d, %d, %d, %d, %d, %d, %s, %s, %s}' % (
                p.name, r.role, r.k, int(r.per_n), int(r.optional), int(r.unit), int(r.rot),
                len(r.ints), ints, "1" if r.lo is not None else "0",
                "{%r, %r}" % (r.lo if r.lo is not None else 0.0, r.hi if r.hi is not None else 0.0)))
        docs = [f.doc + f.group] + [by_name[x].doc for x in re.findall(r"\b[Aa]s (qc_\w+)", f.doc) if x in by_name]
        huge = int(any(re.search(r"huge\s+n\b", " ".join(d.replace("*", " ").split())) for d in docs))
        lines.append('    {"%s", "%s", "%s", %d, %d, 0x%xu, qa_call_%s, (void (*)(void))%s, %d, {%s}},' % (
            f.name, cp.name if cp else "", f.section, int(f.ret == "qc_status"), len(f.params),
            mask, f.name, f.name, huge, ", ".join(ps) if ps else "{0}"))
    lines.append("};")
    lines.append("const size_t qa_nfuncs = sizeof qa_funcs / sizeof qa_funcs[0];")
    lines.append("")
    lines.append("const char *const qa_unclassified[] = {")
    for name, why in unclassified:
        lines.append('    "%s: %s",' % (name, why.replace('"', "'")))
    for name in unknown_ann:
        lines.append('    "%s: listed in api_roles.txt but not declared in the header",' % name)
    lines.append("    NULL};")
    lines.append("const char *const qa_skipped[] = {")
    for name, why in skipped:
        lines.append('    "%s: %s",' % (name, why.replace('"', "'")))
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
    if not os.path.exists(out) or open(out).read() != text:
        open(out, "w").write(text)
    for name, why in unclassified:
        print("gen_api_table: UNCLASSIFIED %s: %s (add it to %s)" % (name, why, roles_path), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
