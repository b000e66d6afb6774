#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Consumer test: installs the built library into a temporary prefix (cmake --install), checks
# what was installed, builds and runs the ways a C or Fortran programmer uses it, then removes
# it again with the `uninstall` target:
#   (1) plain Makefile + pkg-config, (2) CMake find_package(quatcalc), (3) dlopen + dlsym,
#   (4) Fortran + CMake find_package(quatcalc COMPONENTS fortran), (5) Fortran + Makefile +
#   pkg-config (quatcalc-fortran.pc); the Fortran programs run without LD_LIBRARY_PATH.
# A static build (BUILD_SHARED_LIBS=OFF) is tested the same way, with pkg-config --static, and
# the consumers' links must not see any non-qc_ symbol of the library.
# usage: run.sh BUILD_DIR SOURCE_DIR C_COMPILER FORTRAN_COMPILER|none [EXTRA_FLAGS...]
# EXTRA_FLAGS (e.g. -fsanitize=address) are passed to the consumers so that they match a
# sanitizer build of the library.
set -euo pipefail
build=$1 src=$2 cc=$3 fc=$4
shift 4
extra="$*"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/qc-consumer.XXXXXX")
# cmake --install rewrites the build directory's install_manifest.txt, which the uninstall
# target reads: keep the user's own one.
manifest=$build/install_manifest.txt
[ -f "$manifest" ] && cp -p "$manifest" "$tmp/manifest.saved"
restore() {
  if [ -f "$tmp/manifest.saved" ]; then cp -p "$tmp/manifest.saved" "$manifest"; else rm -f "$manifest"; fi
  rm -rf "$tmp"
}
trap restore EXIT
fail() { echo "consumer test FAILED: $*" >&2; exit 1; }
pc() { pkg-config "$@" | sed 's/[[:space:]]*$//'; } # pkgconf ends its output with a blank

prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
pc=$(find "$prefix" -name quatcalc.pc | head -1)
[ -n "$pc" ] || fail "quatcalc.pc not installed"
libdir=$(dirname "$(dirname "$pc")")
[ -f "$prefix/include/quatcalc.h" ] || fail "header not installed"
for f in LICENSE THIRD_PARTY.md; do
  [ -f "$prefix/share/doc/quatcalc/$f" ] || fail "share/doc/quatcalc/$f not installed"
done
if [ -e "$libdir/libquatcalc.so" ]; then
  kind=shared
  soname=$(readelf -d "$libdir/libquatcalc.so" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')
  [ -L "$libdir/libquatcalc.so" ] && [ -L "$libdir/$soname" ] || fail "SONAME links missing in $libdir"
  [ -f "$(readlink -f "$libdir/$soname")" ] || fail "$soname dangles"
  [ ! -e "$libdir/libquatcalc.a" ] || fail "a shared build installed libquatcalc.a"
else
  kind=static
  [ -f "$libdir/libquatcalc.a" ] || fail "neither libquatcalc.so nor libquatcalc.a installed"
  [ -z "$(find "$prefix" -name 'libquatcalc*.so*')" ] || fail "a static build installed a shared library"
  "$src/tests/abi/static_symbols.sh" "$libdir/libquatcalc.a" "$src/src/quatcalc.map"
fi
cfg=$(find "$prefix" -name quatcalcConfig.cmake | head -1)
[ -n "$cfg" ] || fail "CMake package not installed"

# Eigen is private: not in the .pc (no Requires at all), not in the exported CMake targets.
export PKG_CONFIG_PATH=$libdir/pkgconfig
grep -qi eigen "$pc" && fail "quatcalc.pc mentions Eigen"
[ -z "$(pkg-config --print-requires quatcalc; pkg-config --print-requires-private quatcalc)" ] ||
  fail "quatcalc.pc has Requires"
grep -qil eigen "$(dirname "$cfg")"/*.cmake && fail "exported CMake files mention Eigen"

# The .pc prints the install's own paths, normalised (no pkgconfig/../..), so that pkg-config
# can strip system directories; a moved tree is reached with --define-variable=prefix=.
pcs=quatcalc
[ "$fc" != none ] && pcs="quatcalc quatcalc-fortran"
for p in $pcs; do
  [ "$(pkg-config --variable=prefix "$p")" = "$prefix" ] ||
    fail "$p.pc: prefix $(pkg-config --variable=prefix "$p"), not $prefix"
  out=$(pkg-config --static --cflags --libs "$p")
  case "$out" in *..*|*pcfiledir*) fail "$p.pc prints unnormalised paths: $out" ;; esac
done
[ "$(pc --cflags quatcalc)" = "-I$prefix/include" ] ||
  fail "pkg-config --cflags quatcalc: $(pc --cflags quatcalc)"
[ "$(pc --define-variable=prefix=/moved --cflags quatcalc)" = "-I/moved/include" ] ||
  fail "quatcalc.pc paths do not follow --define-variable=prefix="
# Libs.private: what a static link needs besides the C compiler's own libraries
libs_private=$(sed -n 's/^Libs.private: *//p' "$pc")
for l in -lstdc++ -lm; do
  case " $libs_private " in *" $l "*) ;; *) fail "quatcalc.pc Libs.private lacks $l: $libs_private" ;; esac
done

# (1) pkg-config + Makefile
cp -r "$src/tests/abi/consumers/pkgconfig" "$tmp/pc"
if [ $kind = shared ]; then
  make -s -C "$tmp/pc" CC="$cc" CFLAGS="$extra" LDFLAGS="$extra" >/dev/null
  readelf -d "$tmp/pc/consumer" | grep -q "NEEDED.*\[$soname\]" || fail "consumer does not need $soname"
else
  # without --static the C++ runtime is missing: the link must fail, and succeed with it
  if make -s -C "$tmp/pc" CC="$cc" CFLAGS="$extra" LDFLAGS="$extra" >/dev/null 2>&1; then
    fail "a static consumer linked without pkg-config --static (Libs.private unused?)"
  fi
  make -s -C "$tmp/pc" CC="$cc" CFLAGS="$extra" LDFLAGS="$extra" PCFLAGS=--static >/dev/null
  readelf -d "$tmp/pc/consumer" | grep -q "NEEDED.*quatcalc" && fail "static consumer needs a shared quatcalc"
  # a C program defines no C++ symbol: any global one came from the library
  leaked=$(nm -g --defined-only "$tmp/pc/consumer" | awk 'NF == 3 && $3 ~ /^_Z/ { print $3 }')
  [ -z "$leaked" ] || fail "the static consumer defines the library's symbols: $(c++filt <<<"$leaked" | head -5)"
fi
LD_LIBRARY_PATH=$libdir "$tmp/pc/consumer"

# (2) CMake package
cmake -S "$src/tests/abi/consumers/cmake" -B "$tmp/cm" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_C_COMPILER="$cc" -DCMAKE_C_FLAGS="$extra" -DCMAKE_EXE_LINKER_FLAGS="$extra" >/dev/null
cmake --build "$tmp/cm" >/dev/null
[ $kind = static ] && readelf -d "$tmp/cm/consumer" | grep -q "NEEDED.*quatcalc" &&
  fail "static CMake consumer needs a shared quatcalc"
LD_LIBRARY_PATH=$libdir "$tmp/cm/consumer"

# (3) dlopen by SONAME, found through LD_LIBRARY_PATH; no link-time dependency on the library
if [ $kind = shared ]; then
  "$cc" -std=c99 -Wall -Wextra -Werror $extra -I"$prefix/include" -o "$tmp/dl" \
    "$src/tests/abi/consumers/dlopen/main.c" -ldl
  readelf -d "$tmp/dl" | grep -q "NEEDED.*quatcalc" && fail "dlopen consumer links the library"
  LD_LIBRARY_PATH=$libdir "$tmp/dl" "$soname"
fi
n=$([ $kind = shared ] && echo 3 || echo 2)

if [ "$fc" != none ]; then
  flib=$libdir/libquatcalc_fortran.so.1
  # The module sits in <libdir>/fortran/gfortran-mod-N, N the module format of this compiler
  # (read from a module it writes here).
  mkdir "$tmp/probe"
  printf 'module qc_probe\nend module qc_probe\n' >"$tmp/probe/p.f90"
  (cd "$tmp/probe" && "$fc" -c p.f90)
  modver=$(gzip -dc "$tmp/probe/qc_probe.mod" | sed -n "1s/^GFORTRAN module version '\([0-9]*\)'.*/\1/p")
  [ -n "$modver" ] || fail "cannot read the module version of $fc"
  [ -f "$libdir/fortran/gfortran-mod-$modver/quatcalc.mod" ] ||
    fail "quatcalc.mod not in $libdir/fortran/gfortran-mod-$modver: $(find "$prefix" -name '*.mod')"
  [ "$(pkg-config --variable=fmoddir quatcalc-fortran)" = "$libdir/fortran/gfortran-mod-$modver" ] ||
    fail "quatcalc-fortran.pc fmoddir: $(pkg-config --variable=fmoddir quatcalc-fortran)"
  if [ $kind = shared ]; then
    # libquatcalc_fortran finds libquatcalc beside it by itself: loaded by path into a program
    # that links neither, without LD_LIBRARY_PATH
    [ "$(readelf -d "$flib" | sed -n 's/.*(RUNPATH).*\[\(.*\)\]/\1/p')" = '$ORIGIN' ] ||
      fail "$flib: RUNPATH is not \$ORIGIN: $(readelf -d "$flib" | grep -E 'RPATH|RUNPATH' || echo none)"
    env -u LD_LIBRARY_PATH "$tmp/dl" "$flib" >/dev/null || fail "$flib does not find $soname by itself"
  fi
  # (4) CMake, fortran component
  cmake -S "$src/tests/abi/consumers/fortran" -B "$tmp/fcm" -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_Fortran_COMPILER="$fc" -DCMAKE_Fortran_FLAGS="$extra" -DCMAKE_EXE_LINKER_FLAGS="$extra" >/dev/null
  cmake --build "$tmp/fcm" >/dev/null
  env -u LD_LIBRARY_PATH "$tmp/fcm/consumer"
  # (5) make + quatcalc-fortran.pc
  cp -r "$src/tests/abi/consumers/fortran" "$tmp/fpc"
  pcflags=$([ $kind = static ] && echo --static || true)
  make -s -C "$tmp/fpc" FC="$fc" FFLAGS="$extra" LDFLAGS="$extra" PCFLAGS="$pcflags" >/dev/null
  if [ $kind = shared ]; then
    readelf -d "$tmp/fpc/consumer" | grep -q "NEEDED.*\[libquatcalc_fortran.so.1\]" ||
      fail "Fortran consumer does not need libquatcalc_fortran.so.1"
  fi
  env -u LD_LIBRARY_PATH "$tmp/fpc/consumer"
  n=$((n + 2))
fi

# uninstall removes every file the install put down
cmake --build "$build" --target uninstall >/dev/null
left=$(find "$prefix" ! -type d)
[ -z "$left" ] || fail "uninstall left files: $left"
cmake --build "$build" --target uninstall >/dev/null || fail "a second uninstall failed"
echo "consumer test ($kind): install, $n consumers, uninstall OK"
