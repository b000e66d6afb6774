#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the library (Release) and runs the demo program. Installs missing Debian packages.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh build
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DQC_BUILD_TESTS=OFF >/dev/null
cmake --build build -j"$(nproc)" --target demo
build/examples/demo
