#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Renews the ABI baseline abi/quatcalc.abi: the ONE command for it (docs/abi.md).
#   abi/update-baseline.sh [--pre-release] [LIB]
# A released ABI never changes, so the baseline may only be renewed together with a SONAME
# bump (project(VERSION) major in CMakeLists.txt, QC_VERSION_MAJOR in the header): the script
# refuses when the library's SONAME equals the baseline's, unless --pre-release (the ABI of an
# unreleased major version, still being written). Builds the library with debug info in
# build-abi/ (BUILD_DIR overrides) unless LIB is given.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
pre=0
if [ "${1:-}" = "--pre-release" ]; then pre=1; shift; fi
lib=${1:-}
if [ -z "$lib" ]; then
  dir=${BUILD_DIR:-build-abi}
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DQC_BUILD_TESTS=OFF -DQC_BUILD_EXAMPLES=OFF >/dev/null
  cmake --build "$dir" -j"${JOBS:-$(nproc)}" --target quatcalc >/dev/null
  lib=$dir/libquatcalc.so
fi
lib=$(readlink -f "$lib")
soname=$(readelf -d "$lib" | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
if [ -f abi/quatcalc.abi ]; then
  old=$(sed -n "s/.*soname='\([^']*\)'.*/\1/p" abi/quatcalc.abi | head -1)
  if [ "$old" = "$soname" ] && [ $pre -eq 0 ]; then
    echo "update-baseline: $soname is the baseline's SONAME: a released ABI is not renewed." >&2
    echo "  Bump the major version (SONAME) first, or pass --pre-release while $soname is unreleased." >&2
    exit 1
  fi
fi
names() { PYTHONPATH=tools /usr/bin/python3 -m qctools.names check "$lib"; }
names >/dev/null || { names; exit 1; }
abidw --headers-dir include --drop-private-types --exported-interfaces-only --drop-undefined-syms \
  --no-corpus-path --no-comp-dir-path --no-show-locs \
  --out-file abi/quatcalc.abi.tmp "$lib"
mv abi/quatcalc.abi.tmp abi/quatcalc.abi
# the new baseline must pass the gate it defines
abidiff --no-added-syms --headers-dir2 include abi/quatcalc.abi "$lib" >/dev/null
echo "update-baseline: abi/quatcalc.abi from $soname: $(grep -c "<elf-symbol name='qc_" abi/quatcalc.abi) functions"
