/* SPDX-License-Identifier: MIT */
/* Smoke tests of the algebra and rotation entry points: values worked out by hand and the
 * error contract (status, message, untouched output). */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "testkit.h"
#include "check_main.h"

START_TEST(test_compose_by_hand) {
    /* i j = k, j i = -k (Hamilton) */
    const double i[4] = {0, 1, 0, 0}, j[4] = {0, 0, 1, 0};
    double out[4];
    ck_assert_int_eq(qc_compose(i, j, out), QC_OK);
    ck_assert(out[0] == 0 && out[1] == 0 && out[2] == 0 && out[3] == 1);
    ck_assert_int_eq(qc_compose(j, i, out), QC_OK);
    ck_assert(out[0] == 0 && out[1] == 0 && out[2] == 0 && out[3] == -1);
}
END_TEST

START_TEST(test_rotate_quarter_turn_z) {
    /* 90 degrees about z takes x to y */
    const double axis[3] = {0, 0, 2}, x[3] = {1, 0, 0};
    double q[4], out[3];
    ck_assert_int_eq(qc_from_axis_angle(axis, M_PI / 2, q), QC_OK);
    ck_assert_int_eq(qc_rotate(q, x, out), QC_OK);
    ck_assert_double_eq_tol(out[0], 0.0, 1e-15);
    ck_assert_double_eq_tol(out[1], 1.0, 1e-15);
    ck_assert_double_eq_tol(out[2], 0.0, 1e-15);
}
END_TEST

START_TEST(test_errors_leave_output_untouched) {
    const double zero[4] = {0, 0, 0, 0}, nonunit[4] = {2, 0, 0, 0};
    double nanq[4] = {1, 0, 0, 0};
    double out[4];
    nanq[2] = nan("");
    tk_fill(out, 4);
    ck_assert_int_eq(qc_inverse(zero, out), QC_ERR_ZERO_QUATERNION);
    ck_assert(tk_untouched(out, 4));
    ck_assert_int_eq(qc_logmap(nonunit, out), QC_ERR_NOT_UNIT);
    ck_assert(tk_untouched(out, 3));
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "qc_logmap"));
    ck_assert_int_eq(qc_compose(nanq, zero, out), QC_ERR_NOT_FINITE);
    ck_assert(tk_untouched(out, 4));
    ck_assert_int_eq(qc_compose(NULL, zero, out), QC_ERR_NULL_POINTER);
    ck_assert(tk_untouched(out, 4));
}
END_TEST

int main(void) {
    Suite *s = suite_create("algebra_basic");
    TCase *tc = tcase_create("basic");
    tcase_add_test(tc, test_compose_by_hand);
    tcase_add_test(tc, test_rotate_quarter_turn_z);
    tcase_add_test(tc, test_errors_leave_output_untouched);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
