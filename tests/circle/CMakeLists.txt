# SPDX-License-Identifier: MIT
# Circle operators, SLERP, power; the accuracy table also measures J_r and J_r^-1.
qc_add_check_test(test_circle_api test_circle_api.c)
qc_add_check_test(test_circle_accuracy test_circle_accuracy.c LIBS quadmath)
# Angles from 4 to 1e300 in every function that takes their sin and cos, against MPFR.
qc_add_check_test(test_huge_angles test_huge_angles.c LIBS mpfr gmp)
