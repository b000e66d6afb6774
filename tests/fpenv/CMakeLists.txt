# SPDX-License-Identifier: MIT
# The floating-point environment contract (rounding modes, FTZ/DAZ, exception flags and traps)
# and the overlap rule of the batch API, over every function of the generated API table.
qc_api_table(_tbl)
qc_add_check_test(test_fpenv test_fpenv.c ${_tbl} TIMEOUT 900)
