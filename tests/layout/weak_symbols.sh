#!/bin/sh
# SPDX-License-Identifier: MIT
# Fails if the two ISA units define a common weak (or unique) function, or a weak function in
# namespace quatcalc at all: the linker keeps one copy of such a function for the whole
# library, compiled for whichever instruction set it happened to pick, which can then run on a
# CPU without it (or be called from baseline code). The ISA traits live in each unit's
# anonymous namespace, so every template keyed on them has internal linkage and no weak
# symbol. Built at -O0, where nothing is inlined away.
#   weak_symbols.sh avx2.o avx512.o     (or one argument "avx2.o;avx512.o", as CMake passes it)
set -eu
IFS=' ;'
set -- $*
unset IFS
weak() {
    readelf -sW -C "$1" |
        awk '$4 == "FUNC" && ($5 == "WEAK" || $5 == "UNIQUE") && $7 != "UND" {
                 n = ""; for (i = 8; i <= NF; ++i) n = n (i > 8 ? " " : "") $i; print n }' |
        sort -u
}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
weak "$1" > "$tmp/a"
weak "$2" > "$tmp/b"
comm -12 "$tmp/a" "$tmp/b" > "$tmp/common"
cat "$tmp/a" "$tmp/b" | grep -E '(^|[ (<,*&])quatcalc::' > "$tmp/ours" || true
status=0
if [ -s "$tmp/common" ]; then
    echo "weak functions defined by both ISA units:"
    cat "$tmp/common"
    status=1
fi
if [ -s "$tmp/ours" ]; then
    echo "weak functions in namespace quatcalc in an ISA unit (key the template on the traits):"
    cat "$tmp/ours"
    status=1
fi
[ $status -eq 0 ] && echo "ISA units: $(wc -l < "$tmp/a") and $(wc -l < "$tmp/b") weak functions, none shared, none of quatcalc's"
exit $status
