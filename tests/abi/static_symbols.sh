#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A static libquatcalc.a defines exactly the functions of the version script as global
# symbols: nothing else of the library (C++ internals, Eigen's or the standard library's
# template instances) can meet a consumer's own symbols at its link.
# usage: static_symbols.sh ARCHIVE VERSION_SCRIPT
set -euo pipefail
archive=$1 map=$2
fail() { echo "static symbols FAILED: $*" >&2; exit 1; }
[ -f "$archive" ] || fail "$archive missing"
# nm prints "member:" headers and blank lines between members; definitions have 3 fields
defined=$(nm -g --defined-only "$archive" | awk 'NF == 3 { print $3 }' | sort)
[ -n "$defined" ] || fail "$archive defines no global symbol"
other=$(grep -v '^qc_' <<<"$defined" || true)
[ -z "$other" ] || fail "non-qc_ global symbols defined in $archive:
$(c++filt <<<"$other" | head -40)"
# the version script's names, one "qc_name;" a line (a development wildcard qc_*; matches all)
expected=$(sed -n 's/^[[:space:]]*\(qc_[A-Za-z0-9_]*\)[[:space:]]*;.*/\1/p' "$map" | sort -u)
if ! grep -q '^[[:space:]]*qc_\*[[:space:]]*;' "$map"; then
  missing=$(comm -13 <(echo "$defined" | sort -u) <(echo "$expected") || true)
  extra=$(comm -23 <(echo "$defined" | sort -u) <(echo "$expected") || true)
  [ -z "$missing" ] || fail "functions of the version script not defined: $missing"
  [ -z "$extra" ] || fail "qc_ symbols the version script does not list: $extra"
fi
dups=$(uniq -d <<<"$defined")
[ -z "$dups" ] || fail "defined more than once: $dups"
echo "static symbols: $(wc -l <<<"$defined") global definitions in $(basename "$archive"), all qc_ functions of the version script"
