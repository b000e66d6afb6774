# SPDX-License-Identifier: MIT
# Swing-twist decomposition.
qc_add_check_test(test_swing_twist test_swing_twist.c)
