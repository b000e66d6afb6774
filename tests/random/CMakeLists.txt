# SPDX-License-Identifier: MIT
# Random rotations: statistics of 1e6 samples (printed), the documented bit stream,
# reproducibility across calls, threads and dispatch paths.
find_package(Threads REQUIRED)
qc_add_check_test(test_random test_random.c LIBS Threads::Threads TIMEOUT 120)
