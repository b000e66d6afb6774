#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CI stage: the plain build on a minimal Debian 12. `debootstrap --variant=minbase bookworm`
# makes a fresh root file system, `apt-get install g++ cmake libeigen3-dev` (with Debian's
# default Recommends, which bring make) is all that is added to it, and in a chroot a copy of
# the tree (its git-tracked files) runs the three plain commands
#     cmake -S . -B build && cmake --build build && cmake --install build
# Then: Check, a Fortran compiler and Python are absent, the configure step said in one line how
# to enable the tests, and a C program built with pkg-config against the installed library runs.
# Needs root and the Debian mirror (QC_DEBIAN_MIRROR, default http://deb.debian.org/debian).
# Package files are shared with this machine's apt cache (/var/cache/apt/archives, APT_CACHE
# overrides): debootstrap takes the ones found there (checksums verified against the mirror's
# indices, else downloaded, and kept there for the next run) and the chroot's apt-get gets a
# copy of those it would download (apt checks their hashes too); what is installed does not
# change. The build runs with CMAKE_BUILD_PARALLEL_LEVEL=$(nproc): the commands stay plain.
# The root file system goes to build-ci-minimal/ (BUILD_DIR overrides) and is deleted at the
# end unless KEEP=1. Nothing is mounted into it.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "$(id -u)" -ne 0 ]; then
  echo "ci-minimal: SKIPPED: needs root (debootstrap, chroot)"
  exit 0
fi
scripts/install-deps.sh ci
dir=$(readlink -f "${BUILD_DIR:-build-ci-minimal}")
root=$dir/root
mirror=${QC_DEBIAN_MIRROR:-http://deb.debian.org/debian}
fail() { echo "ci-minimal: FAIL: $*" >&2; exit 1; }
# shellcheck disable=SC2317
cleanup() { [ "${KEEP:-0}" = 1 ] || rm -rf "$dir"; }
trap cleanup EXIT
in_root() {
  chroot "$root" /usr/bin/env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    HOME=/root LANG=C.UTF-8 DEBIAN_FRONTEND=noninteractive "$@"
}
step() { # step NAME LOG COMMAND...: runs, times, shows the log's end on failure
  local name=$1 log=$2 t0=$SECONDS
  shift 2
  "$@" >"$log" 2>&1 || { tail -40 "$log"; fail "$name (log: $log)"; }
  times+=("$name $((SECONDS - t0))s")
}
times=()
rm -rf "$dir"
mkdir -p "$dir"

cache=${APT_CACHE:-/var/cache/apt/archives}
cache_opt=()
[ -d "$cache" ] && [ -w "$cache" ] && cache_opt=(--cache-dir="$(readlink -f "$cache")")
step debootstrap "$dir/debootstrap.log" debootstrap --variant=minbase "${cache_opt[@]}" bookworm "$root" "$mirror"
pkgs="g++ cmake libeigen3-dev"
seed_cache() { # the chroot's apt-get takes what this machine's cache already holds
  in_root apt-get update -qq
  in_root apt-get install -y -qq --print-uris $pkgs | sed -n "s/^'[^']*' \([^ ]*\.deb\) .*/\1/p" |
    while read -r f; do
      if [ -f "$cache/$f" ]; then cp "$cache/$f" "$root/var/cache/apt/archives/" && echo "cached $f"; else echo "download $f"; fi
    done
}
step apt-cache "$dir/apt-cache.log" seed_cache
step apt-get "$dir/apt.log" in_root sh -c "apt-get install -y -qq $pkgs"
for p in check libcheck0 gfortran python3 libpython3-stdlib; do
  ! in_root dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'ok installed' ||
    fail "$p is installed in the minimal system"
done
npkg=$(in_root dpkg-query -W -f='${Status}\n' | grep -c 'ok installed')

mkdir -p "$root/src/quatcalc"
git ls-files -z --cached --others --exclude-standard | while IFS= read -r -d '' f; do [ -e "$f" ] && printf '%s\0' "$f"; done |
  tar --null -T - -cf - | tar -xf - -C "$root/src/quatcalc"
step build "$dir/build.log" in_root env CMAKE_BUILD_PARALLEL_LEVEL="$(nproc)" sh -c \
  'cd /src/quatcalc && cmake -S . -B build && cmake --build build && cmake --install build'
grep -q 'quatcalc: tests not built (Check not found): .*-DQC_BUILD_TESTS=ON' "$dir/build.log" ||
  fail "the configure step did not say how to enable the tests"
for f in lib/libquatcalc.so.1 include/quatcalc.h lib/pkgconfig/quatcalc.pc; do
  [ -e "$root/usr/local/$f" ] || fail "/usr/local/$f not installed"
done
step consumer "$dir/consumer.log" in_root sh -c \
  'ldconfig && cp -r /src/quatcalc/tests/abi/consumers/pkgconfig /tmp/pc && make -s -C /tmp/pc && /tmp/pc/consumer'
cat "$dir/consumer.log"
ncached=$(grep -c '^cached ' "$dir/apt-cache.log" || true)
ndl=$(grep -c '^download ' "$dir/apt-cache.log" || true)
echo "ci-minimal: Debian 12 minbase + g++ cmake libeigen3-dev ($npkg packages; apt-get: $ncached from this machine's cache, $ndl downloaded): configure, build, install, consumer OK (${times[*]})"
