# SPDX-License-Identifier: MIT
# Bad-input sweep over every function of the header, from a table generated at build time.
qc_api_table(_tbl)
qc_add_check_test(test_sweep test_sweep.c ${_tbl})
