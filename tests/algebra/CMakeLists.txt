# SPDX-License-Identifier: MIT
qc_add_check_test(test_algebra_basic test_algebra_basic.c)
# Accuracy against a __float128 reference (libquadmath).
qc_add_check_test(test_accuracy test_accuracy.c LIBS quadmath)
# Every algebra and rotation function and error path; identities of the notes (quad references inside).
qc_add_check_test(test_algebra_units test_algebra_units.c LIBS quadmath)
qc_add_check_test(test_properties test_properties.c LIBS quadmath)
qc_add_check_test(test_logmap_sweep test_logmap_sweep.c LIBS quadmath)
qc_add_check_test(test_expmap_sweep test_expmap_sweep.c LIBS quadmath)
