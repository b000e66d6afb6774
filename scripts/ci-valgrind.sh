#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CI stage: every C test (CTest label "c") under valgrind memcheck, --error-exitcode=1,
# --leak-check=full, Check in no-fork mode (CK_FORK=no) so that the tests run in the process
# valgrind watches. Uses the normal build (build-test/, from scripts/test.sh; BUILD_DIR
# overrides) and builds it if needed. Local use: scripts/ci-valgrind.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh ci
dir=${BUILD_DIR:-build-test}
jobs=${JOBS:-$(nproc)}
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$dir" -j"$jobs" >/dev/null
mkdir -p "$dir/valgrind"
rm -f "$dir"/valgrind/*.log
# The test commands as CTest knows them (name, then argv), one per line, tab-separated.
ctest --test-dir "$dir" -L '^c$' --show-only=json-v1 | /usr/bin/python3 -c '
import json, sys
for t in json.load(sys.stdin)["tests"]:
    env = [e for p in t.get("properties", []) if p["name"] == "ENVIRONMENT" for e in p["value"]]
    print("\t".join([t["name"], " ".join(env)] + t["command"]))
' > "$dir/valgrind/tests.tsv"
export CK_FORK=no CK_DEFAULT_TIMEOUT=0
run_one() {
  IFS=$'\t' read -r -a f <<<"$1"
  local name=${f[0]} env=${f[1]} log="$VG_DIR/${f[0]}.log"
  if env $env valgrind --tool=memcheck --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect \
      --show-leak-kinds=definite,indirect --track-origins=yes --quiet --log-file="$log.vg" "${f[@]:2}" >"$log" 2>&1; then
    echo "  ok    $name"
  else
    echo "  FAIL  $name (see $log.vg, $log)"; return 1
  fi
}
export -f run_one
export VG_DIR=$dir/valgrind
rc=0
n=$(wc -l <"$dir/valgrind/tests.tsv")
tr '\n' '\0' <"$dir/valgrind/tests.tsv" | xargs -0 -P"$jobs" -I{} bash -c 'run_one "$@"' _ {} || rc=1
errors=$(cat "$dir"/valgrind/*.vg 2>/dev/null | grep -cE "ERROR SUMMARY: [1-9]|definitely lost|Invalid (read|write)|uninitialised" || true)
echo "ci-valgrind: $([ $rc -eq 0 ] && echo PASS || echo FAIL) ($n C tests under memcheck, findings: $errors)"
exit $rc
