# SPDX-License-Identifier: MIT
qc_add_check_test(test_rates test_rates.c)
