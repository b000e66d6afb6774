#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Turns qc_bench's JSON (--benchmark_out) into a Markdown table: ns per element (min, median,
max over the repetitions), speed-up against the Eigen loop, and time against the STREAM-like
copy's bandwidth for the bytes each operation moves. Usage: make_table.py bench.json"""
import json
import statistics
import sys

# bytes read + written per element (doubles of 8 bytes)
BYTES = {"copy": 64, "compose": 96, "rotate": 80, "rotate_1n": 48, "expmap": 56,
         "logmap": 56, "slerp": 104, "to_matrix": 104, "boxplus": 88, "boxminus": 88}


def load(path):
    with open(path) as f:
        doc = json.load(f)
    runs = {}
    for b in doc["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        # BM_<op>_<variant>/<n>/real_time
        parts = b["name"].split("/")
        n = int(parts[1])
        name = parts[0][3:]
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
        runs.setdefault((name, n), []).append(b["real_time"] * scale / n)
    return doc.get("context", {}), runs


def main():
    ctx, runs = load(sys.argv[1])
    stat = {k: (min(v), statistics.median(v), max(v), len(v)) for k, v in runs.items()}
    print("# quatcalc batch benchmarks\n")
    print("Host: %s CPUs at %s MHz, batch path `%s`, %s; %s repetitions, min over them is used "
          "for the ratios.\n" % (ctx.get("num_cpus"), ctx.get("mhz_per_cpu"),
                                 ctx.get("qc_batch_dispatch"), ctx.get("date", ""),
                                 max(s[3] for s in stat.values())))
    print("| benchmark | n | ns/element min | median | max | Eigen / this | this / copy-bandwidth time |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    goals = []
    order = ["copy_stream", "compose_eigen", "compose_plain", "compose_qc_n", "compose_qc_single",
             "rotate_eigen", "rotate_plain", "rotate_qc_n", "rotate_qc_1n", "rotate_qc_single", "expmap_eigen", "expmap_qc_n",
             "logmap_eigen", "logmap_qc_n", "slerp_eigen", "slerp_qc_n", "to_matrix_eigen",
             "to_matrix_qc_n", "boxplus_eigen", "boxplus_qc_n", "boxminus_eigen", "boxminus_qc_n"]
    for n in (1000, 1000000):
        copy = stat.get(("copy_stream", n))
        for name in order:
            s = stat.get((name, n))
            if s is None:
                continue
            op = name.rsplit("_qc_", 1)[0].rsplit("_eigen", 1)[0].rsplit("_plain", 1)[0]
            base = stat.get((op + "_eigen", n))
            speed = "" if base is None or name.endswith("_eigen") else "%.2fx" % (base[0] / s[0])
            plain = stat.get((op + "_plain", n))
            if plain is not None and "_qc_" in name:
                speed += " (plain loop / this: %.2fx)" % (plain[0] / s[0])
            key = "rotate_1n" if name == "rotate_qc_1n" else op.replace("copy_stream", "copy")
            bw = ""
            if copy is not None and key in BYTES and not name.endswith("single"):
                equiv = copy[0] * BYTES[key] / BYTES["copy"]
                bw = "%.2f" % (s[0] / equiv)
            print("| %s | %d | %.3f | %.3f | %.3f | %s | %s |" % (name, n, s[0], s[1], s[2], speed, bw))
        if copy is not None:
            print("| (copy bandwidth: %.1f GB/s at n = %d) | | | | | | |" % (BYTES["copy"] / copy[0], n))

    def ratio(a, b):
        return stat[b][0] / stat[a][0] if a in stat and b in stat else float("nan")

    def bw(name, key, n):
        if (name, n) not in stat or ("copy_stream", n) not in stat:
            return float("nan")
        return stat[(name, n)][0] / (stat[("copy_stream", n)][0] * BYTES[key] / BYTES["copy"])

    goals = [
        ("compose_n vs Eigen loop, n = 1000 (>= 2.5x faster)", ratio(("compose_qc_n", 1000), ("compose_eigen", 1000)), lambda r: r >= 2.5),
        ("rotate_n vs Eigen loop, n = 1000 (>= 2.5x faster)", ratio(("rotate_qc_n", 1000), ("rotate_eigen", 1000)), lambda r: r >= 2.5),
        ("compose_n at 1e6 / copy time for its bytes (<= 1.15)", bw("compose_qc_n", "compose", 1000000), lambda r: r <= 1.15),
        ("rotate_n at 1e6 / copy time for its bytes (<= 1.15)", bw("rotate_qc_n", "rotate", 1000000), lambda r: r <= 1.15),
        ("expmap_n vs Eigen loop, n = 1000 (>= 3x faster)", ratio(("expmap_qc_n", 1000), ("expmap_eigen", 1000)), lambda r: r >= 3),
        ("logmap_n vs Eigen loop, n = 1000 (>= 3x faster)", ratio(("logmap_qc_n", 1000), ("logmap_eigen", 1000)), lambda r: r >= 3),
        ("slerp_n vs Eigen loop, n = 1000 (>= 3x faster)", ratio(("slerp_qc_n", 1000), ("slerp_eigen", 1000)), lambda r: r >= 3),
        ("single qc_compose calls vs Eigen loop, n = 1000 (Eigen/this >= 1/1.5)", ratio(("compose_qc_single", 1000), ("compose_eigen", 1000)), lambda r: r >= 1 / 1.5),
        ("single qc_rotate calls vs Eigen loop, n = 1000 (Eigen/this >= 1/1.5)", ratio(("rotate_qc_single", 1000), ("rotate_eigen", 1000)), lambda r: r >= 1 / 1.5),
    ]
    print("\n## Goals\n")
    print("| goal | measured | met |")
    print("| --- | ---: | :---: |")
    for text, r, ok in goals:
        print("| %s | %.2f | %s |" % (text, r, "yes" if r == r and ok(r) else "NO"))


if __name__ == "__main__":
    main()
