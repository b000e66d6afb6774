#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Turns qc_bench's JSON (--benchmark_out, repetitions) into Markdown: per operation and size,
every contender's ns per element (minimum and median over the repetitions), its ratio to
Eigen-clang and to the fastest peer of the same run, to the streaming copy moving the same
bytes (op/copy), single calls against the batch call on the same path; then the performance goals
(docs/batch.md, docs/fast.md), measured on the minima. Usage: make_table.py bench.json"""
import json
import statistics
import sys


def load(path):
    with open(path) as f:
        doc = json.load(f)
    runs = {}
    for b in doc["benchmarks"]:
        if b.get("run_type") != "iteration" or b.get("error_occurred"):
            continue
        op, who, n = b["run_name"].split("/")[:3]
        n = int(n)
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
        runs.setdefault((op, n), {}).setdefault(who, []).append(b["real_time"] * scale / n)
    return doc.get("context", {}), {k: {w: (min(v), statistics.median(v), len(v))
                                         for w, v in c.items()} for k, c in runs.items()}


def is_peer(who):
    return who.endswith("-gcc") or who.endswith("-clang")


def fastest_peer(c):
    peers = [(s[0], w) for w, s in c.items() if is_peer(w)]
    return min(peers) if peers else (float("nan"), "")


def main():
    ctx, runs = load(sys.argv[1])
    reps = max(s[2] for c in runs.values() for s in c.values())
    print("# quatcalc benchmark: quatcalc and its peers side by side\n")
    print("Host: %s CPUs at %s MHz, automatic path `%s`, %s; %d repetitions interleaved at "
          "random, ns per element; ratios use the minima.\n" % (
              ctx.get("num_cpus"), ctx.get("mhz_per_cpu"), ctx.get("qc_batch_dispatch"),
              ctx.get("date", ""), reps))
    ops = []
    for op, n in runs:
        if op not in ops:
            ops.append(op)
    for op in ops:
        for n in sorted(k[1] for k in runs if k[0] == op):
            c = runs[(op, n)]
            eig = c.get("eigen-clang", (float("nan"),))[0]
            best, best_who = fastest_peer(c)
            copy = c.get("copy", (float("nan"),))[0]
            print("\n## %s, n = %d\n" % (op, n))
            print("| contender | min | median | / eigen-clang | / fastest peer (%s) | / copy | "
                  "single / batch |" % best_who)
            print("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
            for who, s in sorted(c.items(), key=lambda kv: kv[1][0]):
                sb = ""
                if who.startswith("qc_single@"):
                    batch = c.get("qc_n@" + who.split("@")[1])
                    if batch:
                        sb = "%.2f" % (s[0] / batch[0])
                print("| %s | %.3f | %.3f | %.2f | %.2f | %.2f | %s |" % (
                    who, s[0], s[1], s[0] / eig, s[0] / best, s[0] / copy, sb))
    goals(runs)


def goals(runs):
    nan = float("nan")

    def t(op, who, n=1000):
        return runs.get((op, n), {}).get(who, (nan,))[0]

    rows = []
    single_ops = sorted({op for (op, n), c in runs.items() if "qc_single@avx512" in c})
    for path in ("avx512", "avx2"):
        for op in single_ops:
            s, b = t(op, "qc_single@" + path), t(op, "qc_n@" + path)
            if b == b:
                rows.append(("%s single <= 2 x batch + 4 ns (%s)" % (op, path), s, 2 * b + 4,
                             s <= 2 * b + 4))
    rows.append(("qc_rotate single <= 8 ns (avx512)", t("rotate", "qc_single@avx512"), 8,
                 t("rotate", "qc_single@avx512") <= 8))
    rows.append(("qc_compose single <= 4 ns (avx512)", t("compose", "qc_single@avx512"), 4,
                 t("compose", "qc_single@avx512") <= 4))
    for op in ("expmap", "logmap", "boxplus", "boxminus", "slerp"):
        best, who = fastest_peer(runs.get((op, 1000), {}))
        s = t(op, "qc_single@avx512")
        rows.append(("%s single < fastest peer (%s)" % (op, who), s, best, s < best))
    e = t("from_matrix", "eigen-clang")
    rows.append(("from_matrix batch <= Eigen-clang", t("from_matrix", "qc_n@avx512"), e,
                 t("from_matrix", "qc_n@avx512") <= e))
    for op in ("compose", "rotate", "rotate_inverse", "to_matrix"):
        e = t(op, "eigen-clang")
        b = t(op, "qc_n@avx512")
        rows.append(("%s batch <= 1.3 x Eigen-clang, n = 1000" % op, b, 1.3 * e, b <= 1.3 * e))
        c = t(op, "copy", 1000000)
        if c == c:
            b = t(op, "qc_n@avx512", 1000000)
            rows.append(("%s batch <= 1.2 x copy, n = 1e6" % op, b, 1.2 * c, b <= 1.2 * c))
    for (op, n), c in sorted(runs.items()):
        a2, a5 = c.get("qc_n@avx2", (nan,))[0], c.get("qc_n@avx512", (nan,))[0]
        if a5 == a5 and a2 == a2:
            rows.append(("%s avx2 batch <= 2.2 x avx512, n = %d" % (op, n), a2, 2.2 * a5,
                         a2 <= 2.2 * a5))
    for (op, n), c in sorted(runs.items()):
        if not op.endswith("_j"):
            continue
        rivals = [(s[0], w) for w, s in c.items() if w.startswith(("manif", "sophus"))]
        if not rivals:
            continue
        best, who = min(rivals)
        for w in ("qc_n@avx512", "qc_single@avx512"):
            if w in c:
                rows.append(("%s %s faster than manif and Sophus (%s)" % (op, w, who), c[w][0],
                             best, c[w][0] < best))
    # the fast tier (qc_fast_*_n, qc_fast_*): every batch function at least as fast as the
    # fastest peer and, for these four, 1.3x faster than the faster plain loop; within 1.1x of
    # the copy at n = 1e6; single calls within 1.5x of a plain function behind the C ABI
    for op in ("compose", "rotate", "rotate_inverse", "to_matrix"):
        c = runs.get((op, 1000), {})
        for path in ("avx512", "avx2"):
            f = t(op, "fast_n@" + path)
            if f != f:
                continue
            best, who = fastest_peer(c)
            rows.append(("fast %s batch <= fastest peer (%s), %s" % (op, who, path), f, best,
                         f <= best))
            plain = min(t(op, "plain-gcc"), t(op, "plain-clang"))
            rows.append(("fast %s batch <= plain loop / 1.3, %s" % (op, path), f, plain / 1.3,
                         f <= plain / 1.3))
        f5, f2 = t(op, "fast_n@avx512"), t(op, "fast_n@avx2")
        if f5 == f5 and f2 == f2:
            rows.append(("fast %s avx2 batch <= 2.2 x avx512" % op, f2, 2.2 * f5, f2 <= 2.2 * f5))
        c = t(op, "copy", 1000000)
        f = t(op, "fast_n@avx512", 1000000)
        if c == c and f == f:
            rows.append(("fast %s batch <= 1.1 x copy, n = 1e6" % op, f, 1.1 * c, f <= 1.1 * c))
    for op in ("compose", "rotate"):
        s, b = t(op, "fast_single@avx512"), t(op, "plain_abi")
        rows.append(("qc_fast_%s single <= 1.5 x plain C function" % op, s, 1.5 * b,
                     s <= 1.5 * b))
    print("\n## Goals (minima, ns per element)\n")
    print("| goal | measured | bound | met |")
    print("| --- | ---: | ---: | :---: |")
    for text, m, bound, ok in rows:
        print("| %s | %.2f | %.2f | %s |" % (text, m, bound, "yes" if ok else "NO"))


if __name__ == "__main__":
    main()
