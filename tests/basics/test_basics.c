/* SPDX-License-Identifier: MIT */
/* The version, the status strings, the last error message and the published tolerances. */
#include <check.h>
#include <stdio.h>
#include <string.h>

#include "testkit.h"
#include "check_main.h"

START_TEST(test_version) {
    ck_assert_uint_eq(qc_version_number(), QC_VERSION_NUMBER);
    ck_assert_str_eq(qc_version_string(), QC_VERSION_STRING);
}
END_TEST

/* A success leaves the last error message as it was. */
START_TEST(test_success_keeps_message) {
    double q[4] = {0, 0, 0, 0}, out[4];
    char saved[700];
    ck_assert_int_eq(qc_inverse(q, out), QC_ERR_ZERO_QUATERNION);
    snprintf(saved, sizeof saved, "%s", qc_last_error_message());
    q[0] = 1.0;
    ck_assert_int_eq(qc_inverse(q, out), QC_OK);
    ck_assert_str_eq(qc_last_error_message(), saved);
}
END_TEST

START_TEST(test_status_strings) {
    int c, d;
    for (c = 0; c >= -15; --c) {
        const char *s = qc_status_string(c);
        ck_assert_ptr_nonnull(s);
        ck_assert_str_ne(s, "unknown status code");
        for (d = c - 1; d >= -15; --d) ck_assert_str_ne(s, qc_status_string(d));
    }
    ck_assert_ptr_nonnull(strstr(qc_status_string(QC_ERR_NOT_UNIT), "QC_ERR_NOT_UNIT"));
    ck_assert_str_eq(qc_status_string(12345), "unknown status code");
}
END_TEST

START_TEST(test_tolerance_functions) {
    /* documented values */
    ck_assert(qc_unit_tolerance() == 1e-5);
    ck_assert(qc_rotation_matrix_tolerance() == 1e-5);
}
END_TEST

int main(void) {
    Suite *s = suite_create("basics");
    TCase *tc = tcase_create("basics");
    tcase_add_test(tc, test_version);
    tcase_add_test(tc, test_success_keeps_message);
    tcase_add_test(tc, test_status_strings);
    tcase_add_test(tc, test_tolerance_functions);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
