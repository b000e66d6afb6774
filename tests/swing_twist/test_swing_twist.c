/* SPDX-License-Identifier: MIT */
/* Swing-twist decomposition (header section SWING_TWIST): q = swing twist to rounding, the twist
 * about the axis (canonical), the swing about a perpendicular axis moving the axis as q does,
 * known products, the singular case's convention, batches. */
#include <check.h>
#include <stdio.h>

#include "check_main.h"
#include "testkit.h"

START_TEST(test_properties) {
    tk_rng r = {31};
    int k, i;
    for (k = 0; k < 5000; ++k) {
        double q[4], axis[3], u[3], sw[4], tw[4], p[4], a[3], b[3], n;
        tk_unit_quat(&r, q);
        tk_unit_vector(&r, u);
        n = pow(10.0, tk_range(&r, -100, 100));
        for (i = 0; i < 3; ++i) axis[i] = n * u[i];
        ck_assert_int_eq(qc_swing_twist(q, axis, sw, tw), QC_OK);
        qc_compose(sw, tw, p);
        ck_assert_msg(tk_qdist_sign(p, q) < 1e-15, "q != swing twist"); /* four products */
        ck_assert(fabs(tk_len(sw, 4) - 1) < 6e-16 && fabs(tk_len(tw, 4) - 1) < 6e-16);
        ck_assert(tw[0] >= 0.0);
        /* twist about the axis: its vector part is parallel to u */
        ck_assert(fabs(tw[1] * u[1] - tw[2] * u[0]) + fabs(tw[2] * u[2] - tw[3] * u[1]) +
                      fabs(tw[3] * u[0] - tw[1] * u[2]) <
                  1e-15);
        /* swing about an axis perpendicular to u, moving u as q does */
        ck_assert(fabs(sw[1] * u[0] + sw[2] * u[1] + sw[3] * u[2]) < 1e-15);
        qc_rotate(q, u, a);
        qc_rotate(sw, u, b);
        ck_assert(tk_dist(a, b, 3) < 1e-15);
    }
}
END_TEST

START_TEST(test_known_products_and_singular_case) {
    const double z[3] = {0, 0, 3};
    double s1[4], t1[4], q[4], sw[4], tw[4];
    /* q = E_x(0.3) E_z(0.7): swing E_x(0.3) (x is perpendicular to z), twist E_z(0.7) */
    qc_from_axis_angle((const double[3]){1, 0, 0}, 0.3, s1);
    qc_from_axis_angle(z, 0.7, t1);
    qc_compose(s1, t1, q);
    ck_assert_int_eq(qc_swing_twist(q, z, sw, tw), QC_OK);
    ck_assert(tk_dist(sw, s1, 4) < 3e-16 && tk_dist(tw, t1, 4) < 3e-16);
    /* a pure twist: swing = identity */
    ck_assert_int_eq(qc_swing_twist(t1, z, sw, tw), QC_OK);
    ck_assert(tk_dist(sw, (const double[4]){1, 0, 0, 0}, 4) < 3e-16);
    /* singular: a half turn about x with the z axis: twist = identity, swing = q */
    ck_assert_int_eq(qc_swing_twist((const double[4]){0, 1, 0, 0}, z, sw, tw), QC_OK);
    ck_assert(tw[0] == 1.0 && tw[1] == 0.0 && tw[2] == 0.0 && tw[3] == 0.0);
    ck_assert(sw[0] == 0.0 && sw[1] == 1.0);
    /* errors */
    tk_fill(sw, 4);
    ck_assert_int_eq(qc_swing_twist(q, (const double[3]){0, 0, 0}, sw, tw), QC_ERR_ZERO_AXIS);
    ck_assert(tk_untouched(sw, 4));
    ck_assert_int_eq(qc_swing_twist((const double[4]){2, 0, 0, 0}, z, sw, tw), QC_ERR_NOT_UNIT);
}
END_TEST

START_TEST(test_batch) {
    enum { N = 17 };
    tk_rng r = {32};
    double q[4 * N], ax[3 * N], sw[4 * N], tw[4 * N], a[4], b[4];
    size_t fb = 5, nb = 5, i;
    for (i = 0; i < N; ++i) {
        tk_unit_quat(&r, q + 4 * i);
        tk_unit_vector(&r, ax + 3 * i);
    }
    ax[3 * 4] = ax[3 * 4 + 1] = ax[3 * 4 + 2] = 0.0;
    tk_fill(sw, 4 * N);
    ck_assert_int_eq(qc_swing_twist_n(N, q, ax, sw, tw, &fb, &nb), QC_ERR_ZERO_AXIS);
    ck_assert(fb == 4 && nb == 1 && tk_untouched(sw + 16, 4));
    for (i = 0; i < N; ++i) {
        if (i == 4) continue;
        qc_swing_twist(q + 4 * i, ax + 3 * i, a, b);
        ck_assert(!memcmp(a, sw + 4 * i, 32) && !memcmp(b, tw + 4 * i, 32));
    }
}
END_TEST

int main(void) {
    Suite *s = suite_create("swing_twist");
    TCase *tc = tcase_create("swing_twist");
    tcase_add_test(tc, test_properties);
    tcase_add_test(tc, test_known_products_and_singular_case);
    tcase_add_test(tc, test_batch);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
