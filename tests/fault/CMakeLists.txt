# SPDX-License-Identifier: MIT
# Allocation-failure injection in every function documenting QC_ERR_NOMEM. The test replaces
# the process's malloc, which AddressSanitizer and ThreadSanitizer own: not built under them
# (their builds check the same calls for leaks and races instead).
if(NOT QC_SANITIZE)
  qc_api_table(_tbl)
  qc_add_check_test(test_fault_alloc test_fault_alloc.c ${_tbl})
endif()
