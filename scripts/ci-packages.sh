#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CI stage: the Debian packages (docs/packaging.md).
#  1. builds as a distribution would (prefix /usr, dpkg-buildflags' hardening flags) and runs
#     `cpack -G "DEB;TGZ"`;
#  2. lintian on the .deb files: any error or warning not accepted, with its reason, in
#     packaging/deb/lintian-accepted fails; the report is kept in <build>/lintian.txt;
#  3. the packages hold every file `cmake --install` puts down, and each .tar.gz the files
#     of its .deb;
#  4. installs the .deb files into this machine (dpkg -i), builds and runs the C consumers
#     (pkg-config, CMake) and the Fortran ones against /usr, without LD_LIBRARY_PATH, then
#     removes them (dpkg --purge) and checks that no file and no dpkg record is left. A trap
#     purges them whatever fails on the way, so no run leaves them installed.
# Needs root (skipped otherwise); refuses to run when a quatcalc package is already installed.
# Build: build-ci-packages/ (BUILD_DIR overrides), made afresh (CMake reads the flags once).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "$(id -u)" -ne 0 ]; then
  echo "ci-packages: SKIPPED: needs root (it installs the packages into this machine)"
  exit 0
fi
scripts/install-deps.sh ci
dir=${BUILD_DIR:-build-ci-packages}
jobs=${JOBS:-$(nproc)}
pkgs=(libquatcalc-dev libquatcalc-fortran1 libquatcalc1) # removal order
fail() { echo "ci-packages: FAIL: $*" >&2; exit 1; }
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'ok installed'; }
known() { dpkg-query -W "$1" >/dev/null 2>&1; } # installed or with leftover config
for p in "${pkgs[@]}"; do
  ! known "$p" || fail "$p is already known to dpkg on this machine: not touching it"
done

# 1. build and package
rm -rf "$dir"
CFLAGS="$(dpkg-buildflags --get CFLAGS) $(dpkg-buildflags --get CPPFLAGS)" \
CXXFLAGS="$(dpkg-buildflags --get CXXFLAGS) $(dpkg-buildflags --get CPPFLAGS)" \
FFLAGS="$(dpkg-buildflags --get FFLAGS)" LDFLAGS="$(dpkg-buildflags --get LDFLAGS)" \
  cmake -S . -B "$dir" -DCMAKE_INSTALL_PREFIX=/usr -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DQC_BUILD_TESTS=OFF -DQC_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "$dir" -j"$jobs" >/dev/null
(cd "$dir" && cpack -G "DEB;TGZ" >cpack.log 2>&1) || { cat "$dir/cpack.log"; fail "cpack"; }
debs=()
for p in "${pkgs[@]}"; do
  f=$(ls "$dir"/"${p}"_*.deb 2>/dev/null || true)
  [ -f "$f" ] || fail "cpack made no $p .deb"
  debs+=("$f")
done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/qc-packages.XXXXXX")

# 2. lintian
lintian --display-info --pedantic --tag-display-limit 0 "${debs[@]}" 2>&1 | grep -v 'running with root privileges' \
  >"$dir/lintian.txt" || true
cat "$dir/lintian.txt"
accepted=$(sed -n 's/^\([a-z0-9][a-z0-9-]*\).*/\1/p' packaging/deb/lintian-accepted)
bad=$(awk '$1 ~ /^[EW]:$/ { print $3 }' "$dir/lintian.txt" | sort -u | grep -vxF "$accepted" || true)
[ -z "$bad" ] || fail "lintian reports $(echo $bad) (fix them, or accept them with a reason in packaging/deb/lintian-accepted)"

# 3. contents: what cmake --install puts down is in the packages (the licence text is in each
# package's copyright file instead); each archive holds what its .deb holds
list_deb() { dpkg-deb --fsys-tarfile "$1" | tar -t | sed 's|^\./|/|' | grep -v '/$' | sort; }
DESTDIR=$tmp/all cmake --install "$dir" >/dev/null
(cd "$tmp/all" && find . ! -type d | sed 's|^\.||' | sort) | grep -vx '/usr/share/doc/quatcalc/LICENSE' >"$tmp/install.list"
for d in "${debs[@]}"; do list_deb "$d"; done | sort >"$tmp/debs.list"
missing=$(comm -23 "$tmp/install.list" "$tmp/debs.list")
[ -z "$missing" ] || fail "installed by cmake --install but in no package (install() without COMPONENT?): $missing"
for p in "${pkgs[@]}"; do
  tgz=$(ls "$dir"/"${p}"-*.tar.gz 2>/dev/null || true)
  [ -f "$tgz" ] || fail "cpack made no $p .tar.gz"
  diff <(list_deb "$dir/${p}"_*.deb) <(tar -tzf "$tgz" | sed 's|^\./||; s|^|/|' | grep -v '/$' | sort) >/dev/null ||
    fail "$tgz and the $p .deb hold different files"
done
for p in "${pkgs[@]}"; do
  echo "--- dpkg -c $(basename "$dir/${p}"_*.deb)"
  dpkg-deb -c "$dir/${p}"_*.deb
  dpkg-deb -f "$dir/${p}"_*.deb Depends | sed 's/^/Depends: /'
done

# 4. round trip through dpkg
purge() {
  local p
  for p in "${pkgs[@]}"; do
    if known "$p"; then dpkg --purge "$p" >/dev/null 2>&1 || echo "ci-packages: could not purge $p" >&2; fi
  done
}
trap 'purge; rm -rf "$tmp"' EXIT
dpkg -i "${debs[@]}" >/dev/null
for p in "${pkgs[@]}"; do
  installed "$p" || fail "$p not installed after dpkg -i"
  dpkg -L "$p" | while read -r f; do [ -d "$f" ] || echo "$f"; done >>"$tmp/files.list"
done
while read -r f; do [ -e "$f" ] || [ -L "$f" ] || fail "dpkg -L lists $f, which is missing"; done <"$tmp/files.list"
ldconfig -p | grep -q 'libquatcalc.so.1 ' || fail "ldconfig's cache lacks libquatcalc.so.1 (trigger?)"
lib=/usr/lib/$(dpkg-architecture -qDEB_HOST_MULTIARCH)
for so in libquatcalc.so.1 libquatcalc_fortran.so.1; do
  ! readelf -d "$lib/$so" | grep -qE 'RPATH|RUNPATH' || fail "$lib/$so has a RUNPATH"
done
# the system's pkg-config: system directories are left out
unset PKG_CONFIG_PATH LD_LIBRARY_PATH
[ -z "$(pkg-config --cflags quatcalc | tr -d ' ')" ] || fail "pkg-config --cflags quatcalc: $(pkg-config --cflags quatcalc)"
[ "$(pkg-config --libs quatcalc | sed 's/ *$//')" = "-lquatcalc" ] || fail "pkg-config --libs quatcalc: $(pkg-config --libs quatcalc)"
cp -r tests/abi/consumers/pkgconfig "$tmp/pc"
make -s -C "$tmp/pc" >/dev/null
"$tmp/pc/consumer"
cmake -S tests/abi/consumers/cmake -B "$tmp/cm" >/dev/null && cmake --build "$tmp/cm" >/dev/null
"$tmp/cm/consumer"
cp -r tests/abi/consumers/fortran "$tmp/fpc"
make -s -C "$tmp/fpc" RPATH= >/dev/null
"$tmp/fpc/consumer"
cmake -S tests/abi/consumers/fortran -B "$tmp/fcm" >/dev/null && cmake --build "$tmp/fcm" >/dev/null
"$tmp/fcm/consumer"

# removal leaves nothing
for p in "${pkgs[@]}"; do dpkg --purge "$p" >/dev/null; done
for p in "${pkgs[@]}"; do
  ! known "$p" || fail "$p still known to dpkg after --purge"
  ! dpkg -L "$p" >/dev/null 2>&1 || fail "dpkg -L $p still lists files"
done
while read -r f; do ! [ -e "$f" ] && ! [ -L "$f" ] || fail "$f left after dpkg --purge"; done <"$tmp/files.list"
! ldconfig -p | grep -q 'libquatcalc' || fail "ldconfig's cache still lists libquatcalc after removal"
echo "ci-packages: ${debs[*]##*/}: lintian, contents, dpkg -i, 4 consumers against /usr, dpkg --purge ($(wc -l <"$tmp/files.list") files, none left): PASS"
