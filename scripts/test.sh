#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds everything and runs every test (C, Fortran, Python, ABI, consumers) through CTest.
# Installs missing Debian packages. The build goes to build-test/ (BUILD_DIR overrides).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh test
dir=${BUILD_DIR:-build-test}
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DQC_BUILD_TESTS=ON >/dev/null
cmake --build "$dir" -j"$(nproc)"
# -V shows each suite's own output (Check's "Checks: N, Failures: 0" lines, accuracy tables);
# the last line is CTest's "100% tests passed, 0 tests failed out of N".
exec ctest --test-dir "$dir" -V -j"$(nproc)"
