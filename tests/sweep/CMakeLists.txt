# SPDX-License-Identifier: MIT
# Bad-input sweep over every function of the header, from a table generated at build time.
qc_api_table(_tbl)
qc_add_check_test(test_sweep test_sweep.c ${_tbl})
# The same on each dispatch path (a path the CPU lacks falls back to the best it has).
foreach(path portable avx2 avx512)
  add_test(NAME test_sweep_env_${path} COMMAND test_sweep)
  set_tests_properties(test_sweep_env_${path} PROPERTIES LABELS "c" ENVIRONMENT "QUATCALC_DISPATCH=${path}")
endforeach()
