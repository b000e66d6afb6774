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

step debootstrap "$dir/debootstrap.log" debootstrap --variant=minbase bookworm "$root" "$mirror"
step apt-get "$dir/apt.log" in_root sh -c 'apt-get update -qq && apt-get install -y -qq g++ cmake libeigen3-dev'
for p in check libcheck0 gfortran python3 libpython3-stdlib; do
  ! in_root dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'ok installed' ||
    fail "$p is installed in the minimal system"
done
npkg=$(in_root dpkg-query -W -f='${Status}\n' | grep -c 'ok installed')

mkdir -p "$root/src/quatcalc"
git ls-files -z --cached --others --exclude-standard | while IFS= read -r -d '' f; do [ -e "$f" ] && printf '%s\0' "$f"; done |
  tar --null -T - -cf - | tar -xf - -C "$root/src/quatcalc"
step build "$dir/build.log" in_root sh -c \
  'cd /src/quatcalc && cmake -S . -B build && cmake --build build && cmake --install build'
grep -q 'quatcalc: tests not built (Check not found): .*-DQC_BUILD_TESTS=ON' "$dir/build.log" ||
  fail "the configure step did not say how to enable the tests"
for f in lib/libquatcalc.so.1 include/quatcalc.h lib/pkgconfig/quatcalc.pc; do
  [ -e "$root/usr/local/$f" ] || fail "/usr/local/$f not installed"
done
step consumer "$dir/consumer.log" in_root sh -c \
  'ldconfig && cp -r /src/quatcalc/tests/abi/consumers/pkgconfig /tmp/pc && make -s -C /tmp/pc && /tmp/pc/consumer'
cat "$dir/consumer.log"
echo "ci-minimal: Debian 12 minbase + g++ cmake libeigen3-dev ($npkg packages): configure, build, install, consumer OK (${times[*]})"
