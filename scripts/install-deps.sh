#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian 12 packages a profile needs, only those missing. Needs root (or sudo).
#   scripts/install-deps.sh build   compiler, CMake, Eigen: enough to build the library and demo
#   scripts/install-deps.sh test    + Check, Fortran, Python/numpy/pytest/scipy, reference math,
#                                   clang-format (the formatting test)
#   scripts/install-deps.sh ci      + ABI tools, valgrind, clang sanitizers/fuzzer, packaging
#                                   (dpkg-dev, file, lintian, debootstrap)
#   scripts/install-deps.sh bench   + Google Benchmark, Clang (second peer compiler), valgrind
set -euo pipefail
profile=${1:-test}
pkgs=(cmake make g++ gcc pkgconf libeigen3-dev)
case "$profile" in
  build) ;;
  test) pkgs+=(check libsubunit-dev gfortran python3 python3-numpy python3-pytest python3-scipy libmpfr-dev doxygen man-db
             python3-dev python3-venv python3-pip python3-hypothesis python3-dask python3-distributed
             clang-format) ;;
  ci) pkgs+=(check libsubunit-dev gfortran python3 python3-numpy python3-pytest python3-scipy libmpfr-dev
             python3-dev python3-venv python3-pip python3-hypothesis python3-dask python3-distributed
             abigail-tools valgrind clang libclang-rt-14-dev libbenchmark-dev doxygen man-db clang-format
             dpkg-dev file lintian debootstrap) ;;
  bench) pkgs+=(check libsubunit-dev python3 python3-numpy python3-scipy python3-dev libbenchmark-dev clang valgrind) ;;
  *) echo "usage: $0 build|test|ci|bench" >&2; exit 2 ;;
esac
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
