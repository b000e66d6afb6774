# SPDX-License-Identifier: MIT
# The fast tier: accuracy against the __float128 reference in the accuracy regimes, and results
# bitwise equal between the single-element functions, the batch forms and every dispatch path.
qc_add_check_test(test_fast_accuracy test_fast_accuracy.c LIBS quadmath)
qc_add_check_test(test_fast_paths test_fast_paths.c)
qc_add_check_test(test_fast_jacobians test_fast_jacobians.c LIBS quadmath)
