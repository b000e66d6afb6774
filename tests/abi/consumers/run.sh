#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Consumer test: installs the built library into a temporary prefix (cmake --install), checks
# what was installed, then builds and runs the three ways a C programmer uses it:
#   (1) plain Makefile + pkg-config, (2) CMake find_package(quatcalc), (3) dlopen + dlsym.
# usage: run.sh BUILD_DIR SOURCE_DIR SONAME C_COMPILER [EXTRA_FLAGS...]
# EXTRA_FLAGS (e.g. -fsanitize=address) are passed to the consumers so that they match a
# sanitizer build of the library.
set -euo pipefail
build=$1 src=$2 soname=$3 cc=$4
shift 4
extra="$*"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/qc-consumer.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "consumer test FAILED: $*" >&2; exit 1; }

prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
pc=$(find "$prefix" -name quatcalc.pc | head -1)
[ -n "$pc" ] || fail "quatcalc.pc not installed"
libdir=$(dirname "$(dirname "$pc")")
[ -f "$prefix/include/quatcalc.h" ] || fail "header not installed"
[ -L "$libdir/libquatcalc.so" ] && [ -L "$libdir/$soname" ] || fail "SONAME links missing in $libdir"
[ -f "$(readlink -f "$libdir/$soname")" ] || fail "$soname dangles"
cfg=$(find "$prefix" -name quatcalcConfig.cmake | head -1)
[ -n "$cfg" ] || fail "CMake package not installed"

# Eigen is private: not in the .pc (no Requires at all), not in the exported CMake targets.
export PKG_CONFIG_PATH=$libdir/pkgconfig
grep -qi eigen "$pc" && fail "quatcalc.pc mentions Eigen"
[ -z "$(pkg-config --print-requires quatcalc; pkg-config --print-requires-private quatcalc)" ] ||
  fail "quatcalc.pc has Requires"
grep -qil eigen "$(dirname "$cfg")"/*.cmake && fail "exported CMake files mention Eigen"

export LD_LIBRARY_PATH=$libdir
# (1) pkg-config + Makefile (the .pc is relocatable: it must point into the temporary prefix)
pkg-config --cflags quatcalc | grep -q -- "-I$prefix" ||
  [ "$(readlink -f "$(pkg-config --variable=includedir quatcalc)")" = "$(readlink -f "$prefix/include")" ] ||
  fail "pkg-config --cflags does not point into the install prefix: $(pkg-config --cflags quatcalc)"
cp -r "$src/tests/abi/consumers/pkgconfig" "$tmp/pc"
make -s -C "$tmp/pc" CC="$cc" CFLAGS="$extra" LDFLAGS="$extra" >/dev/null
readelf -d "$tmp/pc/consumer" | grep -q "NEEDED.*\[$soname\]" || fail "consumer does not need $soname"
"$tmp/pc/consumer"

# (2) CMake package
cmake -S "$src/tests/abi/consumers/cmake" -B "$tmp/cm" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_C_COMPILER="$cc" -DCMAKE_C_FLAGS="$extra" -DCMAKE_EXE_LINKER_FLAGS="$extra" >/dev/null
cmake --build "$tmp/cm" >/dev/null
"$tmp/cm/consumer"

# (3) dlopen by SONAME, found through LD_LIBRARY_PATH; no link-time dependency on the library
"$cc" -std=c99 -Wall -Wextra -Werror $extra -I"$prefix/include" -o "$tmp/dl" \
  "$src/tests/abi/consumers/dlopen/main.c" -ldl
readelf -d "$tmp/dl" | grep -q "NEEDED.*quatcalc" && fail "dlopen consumer links the library"
"$tmp/dl" "$soname"
echo "consumer test: install, pkg-config, find_package, dlopen: 3 consumers OK"
