# SPDX-License-Identifier: MIT
qc_add_check_test(test_raw_jacobians test_raw_jacobians.c)
