#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CI stage: the static library (BUILD_SHARED_LIBS=OFF). The whole C and Fortran CTest suite
# runs linked against libquatcalc.a (the same API as the shared library), abi_exported_names
# checks that the archive defines no global symbol but the qc_ functions, and abi_consumers
# builds the static consumers (pkg-config --static, CMake, Fortran). Release build (no debug
# information: every test program carries its own copy of the library); the manual (and its
# docs_man_pages test) is the test stage's. Build: build-ci-static/ (BUILD_DIR overrides).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh test
dir=${BUILD_DIR:-build-ci-static}
jobs=${JOBS:-$(nproc)}
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=OFF -DQC_BUILD_TESTS=ON -DQC_BUILD_DOCS=OFF >/dev/null
cmake --build "$dir" -j"$jobs" >/dev/null
exec ctest --test-dir "$dir" -j"$jobs" --output-on-failure
