# SPDX-License-Identifier: MIT
# Hat, vee, adjoint, the Jacobians of Exp and of every operation.
qc_add_check_test(test_jacobians_api test_jacobians_api.c)
qc_add_check_test(test_jacobians_fd test_jacobians_fd.c)
