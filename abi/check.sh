#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# ABI gate: compares a built libquatcalc.so with the committed baseline abi/quatcalc.abi
#   abi/check.sh [LIB]      LIB: a library built with debug info (RelWithDebInfo or Debug);
#                           without it, builds one in build-abi/ (BUILD_DIR overrides)
# Fails on ANY nonzero abidiff status: a struct or signature change can set only the "change"
# bit, not the "incompatible" one. Added functions are not reported (--no-added-syms); they go
# into a new version-script node (docs/abi.md). Also checks that header, version script and
# library export the same names (qctools.names).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
lib=${1:-}
if [ -z "$lib" ]; then
  dir=${BUILD_DIR:-build-abi}
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DQC_BUILD_TESTS=OFF -DQC_BUILD_EXAMPLES=OFF >/dev/null
  cmake --build "$dir" -j"${JOBS:-$(nproc)}" --target quatcalc >/dev/null
  lib=$dir/libquatcalc.so
fi
lib=$(readlink -f "$lib")
command -v abidiff >/dev/null || { echo "abi/check.sh: abidiff missing (apt-get install abigail-tools)" >&2; exit 2; }
[ -f abi/quatcalc.abi ] || { echo "abi/check.sh: no baseline abi/quatcalc.abi (abi/update-baseline.sh)" >&2; exit 2; }
readelf -S "$lib" | grep -q debug_info || { echo "abi/check.sh: $lib has no debug info" >&2; exit 2; }
rc=0
abidiff --no-added-syms --headers-dir2 include abi/quatcalc.abi "$lib" >"${TMPDIR:-/tmp}/qc-abidiff.$$" 2>&1 || rc=$?
if [ $rc -ne 0 ]; then
  cat "${TMPDIR:-/tmp}/qc-abidiff.$$"
  echo "abidiff status $rc (bits: 1 error, 2 usage, 4 change, 8 incompatible change)"
fi
rm -f "${TMPDIR:-/tmp}/qc-abidiff.$$"
base=$(grep -c "<elf-symbol name='qc_" abi/quatcalc.abi || true)
now=$(nm -D --defined-only "$lib" | grep -c " T qc_" || true)
names=0
PYTHONPATH=tools /usr/bin/python3 -m qctools.names check "$lib" || names=1
echo "abi gate: baseline $base functions, library $now; abidiff status $rc; names $([ $names -eq 0 ] && echo OK || echo MISMATCH)"
[ $rc -eq 0 ] && [ $names -eq 0 ]
