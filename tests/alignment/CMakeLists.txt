# SPDX-License-Identifier: MIT
# Rotations from vectors: the shortest arc, Wahba / Kabsch (quad Newton reference, covariance by
# finite differences and Monte Carlo, degenerate sets).
qc_add_check_test(test_alignment test_alignment.c LIBS quadmath TIMEOUT 120)
