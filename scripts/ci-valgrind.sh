#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CI stage: every C test (CTest label "c") under valgrind memcheck, --leak-check=full, Check in
# no-fork mode (CK_FORK=no) so that the tests run in the process valgrind watches, with the
# reduced workload QC_TEST_SCALE (default 0.05 here: memcheck is ~50 times slower; the tests
# draw fewer random samples and assert the same things, tests/common/testkit.h). Each test runs
# with the command, environment and working directory CTest gives it (read from
# `ctest --show-only=json-v1`); a test passes when it exits 0 and its memcheck log has an
# "ERROR SUMMARY: 0 errors" line (which also proves that it ran under memcheck). Logs:
# <build>/valgrind/<test>.vg (memcheck) and <test>.log (the test's output). Uses the normal
# build (build-test/, from scripts/test.sh; BUILD_DIR overrides) and builds it if needed.
# test_fpenv is left out: valgrind does not emulate floating-point traps, rounding modes or
# FTZ/DAZ, which are what it tests (its trap case fails under memcheck for that reason alone);
# the test, asan and tsan stages run it. test_euler_accuracy (MPFR at 256 bits and more) and
# test_expmap_sweep (a fixed sweep of multiples of pi/2 up to 2^25) are left out for time: under
# memcheck they took 100 s and 65 s checking MPFR's memory more than the library's, whose calls
# there the API, batch and property tests make under memcheck too (and asan runs them all).
# Local use: scripts/ci-valgrind.sh; one test: VG_TESTS=test_mean scripts/ci-valgrind.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh ci
dir=${BUILD_DIR:-build-test}
jobs=${JOBS:-$(nproc)}
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$dir" -j"$jobs" >/dev/null
mkdir -p "$dir/valgrind"
rm -f "$dir"/valgrind/*.log "$dir"/valgrind/*.vg
ctest --test-dir "$dir" -L '^c$' -E '^(test_fpenv|test_euler_accuracy|test_expmap_sweep)$' ${VG_TESTS:+-R "$VG_TESTS"} --show-only=json-v1 >"$dir/valgrind/tests.json"
export QC_TEST_SCALE=${QC_TEST_SCALE:-0.05}
/usr/bin/python3 - "$dir/valgrind" "$jobs" <<'EOF'
import concurrent.futures, json, os, re, subprocess, sys, time
out, jobs = os.path.abspath(sys.argv[1]), int(sys.argv[2])
tests = json.load(open(os.path.join(out, "tests.json")))["tests"]
vg = ["valgrind", "--tool=memcheck", "--error-exitcode=101", "--leak-check=full",
      "--errors-for-leak-kinds=definite,indirect", "--show-leak-kinds=definite,indirect",
      "--track-origins=yes"]
def run(t):
    props = {p["name"]: p["value"] for p in t.get("properties", [])}
    env = dict(os.environ, CK_FORK="no", CK_DEFAULT_TIMEOUT="0")
    env.update(e.split("=", 1) for e in props.get("ENVIRONMENT", []))
    name = t["name"]
    log = os.path.join(out, name)
    t0 = time.monotonic()
    with open(log + ".log", "w") as f:
        rc = subprocess.call(vg + ["--log-file=" + log + ".vg"] + t["command"], env=env, stdout=f,
                             stderr=subprocess.STDOUT, cwd=props.get("WORKING_DIRECTORY"))
    vglog = open(log + ".vg", errors="replace").read()
    m = re.search(r"ERROR SUMMARY: (\d+) errors", vglog)
    errors = int(m.group(1)) if m else None
    ok = rc == 0 and errors == 0
    why = "" if ok else " (exit %d, memcheck errors %s: see %s.vg, %s.log)" % (
        rc, "none reported" if errors is None else errors, log, log)
    return ok, errors or 0, "  %-4s %-28s %6.1fs%s" % ("ok" if ok else "FAIL", name, time.monotonic() - t0, why)
# the slowest first (CTest's timings of the last native run, when there is one), so that the
# workers end together
cost = {}
try:
    for line in open(os.path.join(out, "..", "Testing", "Temporary", "CTestCostData.txt")):
        f = line.split()
        if len(f) == 3:
            cost[f[0]] = float(f[2])
except OSError:
    pass
tests.sort(key=lambda t: -cost.get(t["name"], 0.0))
fails = errors = 0
with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
    for fut in concurrent.futures.as_completed([pool.submit(run, t) for t in tests]):
        ok, e, line = fut.result()
        print(line, flush=True)
        fails += not ok
        errors += e
print("ci-valgrind: %s (%d C tests under memcheck, QC_TEST_SCALE=%s, memcheck errors: %d)"
      % ("PASS" if fails == 0 and tests else "FAIL", len(tests), os.environ["QC_TEST_SCALE"], errors))
sys.exit(1 if fails or not tests else 0)
EOF
