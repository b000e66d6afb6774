# SPDX-License-Identifier: MIT
# Batch API: every qc_*_n against the single-element functions, bad elements,
# in-place use, every dispatch path; then the same binary with the path forced through the
# QUATCALC_DISPATCH environment variable (a path the CPU lacks is reported as skipped).
qc_add_check_test(test_batch test_batch.c LIBS quadmath)
foreach(path portable avx2 avx512)
  add_test(NAME test_batch_env_${path} COMMAND test_batch --env-only)
  set_tests_properties(test_batch_env_${path} PROPERTIES LABELS "c" ENVIRONMENT "QUATCALC_DISPATCH=${path}")
endforeach()
