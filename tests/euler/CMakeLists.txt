# SPDX-License-Identifier: MIT
# Euler and Tait-Bryan angles: accuracy per regime of distance to gimbal lock against MPFR
# (the table is printed), conventions, Jacobians and rate maps by finite differences, batches.
qc_add_check_test(test_euler_accuracy test_euler_accuracy.c LIBS quadmath mpfr gmp TIMEOUT 300)
qc_add_check_test(test_euler test_euler.c)
# docs/conventions.md's mapping to Eigen's eulerAngles, checked against Eigen itself (C++).
qc_add_check_test(test_euler_eigen test_euler_eigen.cpp LIBS Eigen3::Eigen)
