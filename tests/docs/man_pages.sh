#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the development component into a temporary prefix and checks that `man qc_<name>`
# works there for every function of include/quatcalc.h, and that a page reads as the manual.
#   man_pages.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp" --component development >/dev/null
man3=$(find "$tmp" -type d -path '*/man/man3' | head -1)
[ -n "$man3" ] || { echo "no man3 directory installed"; exit 1; }
missing=0 n=0
for f in $(PYTHONPATH="$src/tools" python3 -m qctools.header names "$src/include/quatcalc.h"); do
  n=$((n + 1))
  # a page of its own, or a link (.so) to its group's page, which must be installed too
  # pages are installed gzip-compressed; a .so link names the uncompressed file
  page=$man3/$f.3.gz
  [ -f "$page" ] && target=$(zcat "$page" | sed -n 's/^\.so //p' | head -1) || target=
  body=$page
  [ -z "$target" ] || body=${man3%/man3}/$target.gz
  # (grep without -q reads the whole page: with -q, zcat of a group page longer than the pipe
  # buffer dies of SIGPIPE and pipefail reports a found name as missing)
  if [ ! -f "$page" ] || [ ! -f "$body" ] || ! zcat "$body" | grep "$f" >/dev/null; then
    echo "man $f: no page"; missing=$((missing + 1))
  fi
done
page=$(MANWIDTH=100 man -M "${man3%/man3}" qc_boxplus 2>&1)
for want in "quatcalc_circle" "qc_status qc_boxplus (const double q\[4\], const double v\[3\], double out\[4\])" \
            "Parameters" "\[4; unit quaternion\] the rotation" "Return values" "QC_ERR_NOT_UNIT"; do
  grep -q -- "$want" <<<"$page" || { echo "man qc_boxplus lacks: $want"; missing=$((missing + 1)); }
done
if grep -q "warning\|can't open" <<<"$page"; then echo "man qc_boxplus: troff complains"; missing=$((missing + 1)); fi
echo "man pages: $n functions, $(ls "$man3" | wc -l) pages installed in ${man3#$tmp/}, $missing problems"
[ "$missing" -eq 0 ]
