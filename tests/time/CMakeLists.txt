# SPDX-License-Identifier: MIT
qc_add_check_test(test_time_differentiation test_time_differentiation.c)
qc_add_check_test(test_time_integration test_time_integration.c)
find_package(Threads REQUIRED)
qc_add_check_test(test_time_trajectory test_time_trajectory.c LIBS Threads::Threads)
