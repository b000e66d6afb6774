# SPDX-License-Identifier: MIT
# Averages of rotations: chordal (eigenvector) and Karcher (Gauss-Newton) means.
qc_add_check_test(test_mean test_mean.c LIBS quadmath)
