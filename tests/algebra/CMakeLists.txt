# SPDX-License-Identifier: MIT
qc_add_check_test(test_algebra_basic test_algebra_basic.c)
# Every algebra and rotation function and error path; identities of the notes (quad references inside).
qc_add_check_test(test_algebra_units test_algebra_units.c LIBS quadmath)
qc_add_check_test(test_properties test_properties.c LIBS quadmath)
