# SPDX-License-Identifier: MIT
qc_add_check_test(test_basics test_basics.c)
