# SPDX-License-Identifier: MIT
# SO(3) calculus: circle operators, SLERP, power, Jacobians of every operation.
qc_add_check_test(test_calculus_api test_calculus_api.c)
qc_add_check_test(test_calculus_fd test_calculus_fd.c)
qc_add_check_test(test_calculus_accuracy test_calculus_accuracy.c LIBS quadmath)
