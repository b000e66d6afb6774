# SPDX-License-Identifier: MIT
# Accuracy against a __float128 reference (libquadmath).
qc_add_check_test(test_accuracy test_accuracy.c LIBS quadmath)
qc_add_check_test(test_logmap_sweep test_logmap_sweep.c LIBS quadmath)
qc_add_check_test(test_expmap_sweep test_expmap_sweep.c LIBS quadmath)
