# SPDX-License-Identifier: MIT
# Rodrigues parameters: MRP (shadow sets, Jacobians, kinematics) and Gibbs vectors.
qc_add_check_test(test_rodrigues test_rodrigues.c LIBS quadmath)
