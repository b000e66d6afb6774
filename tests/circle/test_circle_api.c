/* SPDX-License-Identifier: MIT */
/* Circle operators, identities: p (+) (q (-) p) = q, SLERP's end points, extrapolation and
 * 180-degree rule, pow, near-unit inputs used as q/|q|. Identities are checked with tolerances
 * of a few u times the size of the terms. */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "testkit.h"
#include "check_main.h"

#define N_POINTS 2000
#define U TK_U

/* p (+) (q (-) p) = +-q and (q (+) v) (-) q = v for |v| < pi */
START_TEST(test_circle_identities) {
    tk_rng r = {101};
    int n, reg;
    double worst1 = 0, worst2 = 0;
    for (reg = 0; reg < 4; ++reg)
        for (n = 0; n < N_POINTS / 4; ++n) {
            double q[4], p[4], d[3], back[4], v[3], qv[4], v2[3];
            ck_assert_int_eq(tk_regime_quat(&r, reg, q), QC_OK);
            tk_unit_quat(&r, p);
            if (reg != 0) ck_assert_int_eq(qc_compose(p, q, q), QC_OK); /* q = p * regime rotation */
            ck_assert_int_eq(qc_boxminus(q, p, d), QC_OK);
            ck_assert(tk_len(d, 3) <= M_PI * (1 + 4 * U));
            ck_assert_int_eq(qc_boxplus(p, d, back), QC_OK);
            /* |d| <= pi: a few roundings of O(1) quantities */
            worst1 = fmax(worst1, tk_qdist_sign(back, q));
            /* v with |v| < pi (kept 1e-6 away from pi, where the branch of Log is ill-posed
               at the rounding level: the result may then be the other v of angle pi) */
            tk_rotvec(&r, v, reg == 1 ? exp(tk_range(&r, log(1e-9), log(1e-5)))
                                      : tk_range(&r, 0.0, M_PI - 1e-6));
            ck_assert_int_eq(qc_boxplus(q, v, qv), QC_OK);
            ck_assert_int_eq(qc_boxminus(qv, q, v2), QC_OK);
            /* absolute: q (+) v is rounded (~u per component, ~2u as a rotation), which no
               Log can undo; relative to |v| this would be ~u/|v| for the tiny v */
            worst2 = fmax(worst2, tk_dist(v2, v, 3));
        }
    ck_assert_msg(worst1 < 16 * U, "p (+) (q (-) p) vs q: %g u", worst1 / U);
    ck_assert_msg(worst2 < 16 * U, "(q (+) v) (-) q vs v: %g u", worst2 / U);
}
END_TEST


START_TEST(test_slerp_properties) {
    tk_rng r = {202};
    int n, reg;
    for (reg = 0; reg < 4; ++reg)
        for (n = 0; n < N_POINTS / 4; ++n) {
            double q1[4], q2[4], g[4], out[4], mid[4], b[4], h[4], d[3], e1[4], e2[4], dd[3];
            double eta, dot;
            tk_unit_quat(&r, q1);
            ck_assert_int_eq(tk_regime_quat(&r, reg, g), QC_OK);
            ck_assert_int_eq(qc_compose(q1, g, q2), QC_OK);
            if (n % 2) { q2[0] = -q2[0]; q2[1] = -q2[1]; q2[2] = -q2[2]; q2[3] = -q2[3]; }
            ck_assert_int_eq(qc_slerp(q1, q2, 0.0, out), QC_OK);
            ck_assert(memcmp(out, q1, sizeof out) == 0);
            ck_assert_int_eq(qc_slerp(q1, q2, 1.0, out), QC_OK);
            dot = q1[0] * q2[0] + q1[1] * q2[1] + q1[2] * q2[2] + q1[3] * q2[3];
            if (dot > 0) ck_assert(memcmp(out, q2, sizeof out) == 0);
            else {
                double m[4] = {-q2[0], -q2[1], -q2[2], -q2[3]};
                ck_assert(memcmp(out, m, sizeof out) == 0);
            }
            /* midpoint vs pow (eq. 37 at eta = 1/2) */
            ck_assert_int_eq(qc_slerp(q1, q2, 0.5, mid), QC_OK);
            ck_assert_int_eq(qc_between(q1, q2, b), QC_OK);
            ck_assert_int_eq(qc_pow_unit(b, 0.5, h), QC_OK);
            ck_assert_int_eq(qc_compose(q1, h, h), QC_OK);
            ck_assert_msg(tk_qdist_sign(mid, h) < 8 * U, "slerp midpoint vs pow: %g u",
                          tk_qdist_sign(mid, h) / U);
            /* extrapolation: slerp(eta) (-) q1 = eta d for eta outside [0, 1]; |eta d| < pi */
            ck_assert_int_eq(qc_boxminus(q2, q1, d), QC_OK);
            eta = (n % 3 == 0) ? -0.4 : 1.3;
            if (fabs(eta) * tk_len(d, 3) < M_PI - 1e-3) {
                ck_assert_int_eq(qc_slerp(q1, q2, eta, e1), QC_OK);
                ck_assert_int_eq(qc_boxminus(e1, q1, dd), QC_OK);
                {
                    double want[3] = {eta * d[0], eta * d[1], eta * d[2]};
                    ck_assert_msg(tk_dist(dd, want, 3) < 1e-12 * (1 + tk_len(want, 3)),
                                  "extrapolation off the geodesic: %g", tk_dist(dd, want, 3));
                }
                /* and it is q1 (+) eta d */
                {
                    double w[3] = {eta * d[0], eta * d[1], eta * d[2]};
                    ck_assert_int_eq(qc_boxplus(q1, w, e2), QC_OK);
                    ck_assert(tk_qdist_sign(e1, e2) < 8 * U);
                }
            }
        }
}
END_TEST


/* exactly 180 degrees apart: deterministic, the geodesic of boxminus's rule, same for signs */
START_TEST(test_slerp_180) {
    const double q1[4] = {1, 0, 0, 0}, q2[4] = {0, 0, 1, 0}, q2m[4] = {0, 0, -1, 0};
    double a[4], b[4], d[3], e[4];
    ck_assert_int_eq(qc_slerp(q1, q2, 0.5, a), QC_OK);
    ck_assert_int_eq(qc_slerp(q1, q2m, 0.5, b), QC_OK);
    ck_assert(tk_qdist_sign(a, b) == 0.0);
    ck_assert_int_eq(qc_boxminus(q2, q1, d), QC_OK);
    /* logmap's sign rule: the rotation vector (0, pi, 0) */
    ck_assert(d[0] == 0 && fabs(d[1] - M_PI) < 4 * U && d[2] == 0);
    d[0] *= 0.5; d[1] *= 0.5; d[2] *= 0.5;
    ck_assert_int_eq(qc_boxplus(q1, d, e), QC_OK);
    ck_assert(tk_qdist_sign(a, e) < 4 * U);
    /* eta = 1 returns the end of that geodesic: q1 Exp(d) with d = (0, pi, 0) is +q2, given
       as -q2m bit for bit (zeros included) */
    ck_assert_int_eq(qc_slerp(q1, q2m, 1.0, a), QC_OK);
    {
        double m[4] = {-q2m[0], -q2m[1], -q2m[2], -q2m[3]};
        ck_assert(memcmp(a, m, sizeof a) == 0);
    }
}
END_TEST


START_TEST(test_pow_unit) {
    tk_rng r = {303};
    int n;
    for (n = 0; n < N_POINTS; ++n) {
        double q[4], a[4], b[4], c[4], m[4];
        ck_assert_int_eq(tk_regime_quat(&r, n % 4, q), QC_OK);
        /* q^1 = +-q, q^0 = 1, q^a q^b = q^(a+b) (same axis), (-q)^t = q^t */
        ck_assert_int_eq(qc_pow_unit(q, 1.0, a), QC_OK);
        ck_assert(tk_qdist_sign(a, q) < 4 * U);
        ck_assert_int_eq(qc_pow_unit(q, 0.0, a), QC_OK);
        ck_assert(a[0] == 1 && a[1] == 0 && a[2] == 0 && a[3] == 0);
        ck_assert_int_eq(qc_pow_unit(q, 0.3, a), QC_OK);
        ck_assert_int_eq(qc_pow_unit(q, 0.45, b), QC_OK);
        ck_assert_int_eq(qc_compose(a, b, c), QC_OK);
        ck_assert_int_eq(qc_pow_unit(q, 0.75, b), QC_OK);
        ck_assert(tk_qdist_sign(c, b) < 8 * U);
        m[0] = -q[0]; m[1] = -q[1]; m[2] = -q[2]; m[3] = -q[3];
        ck_assert_int_eq(qc_pow_unit(m, 0.3, b), QC_OK);
        ck_assert(memcmp(a, b, sizeof a) == 0);
    }
}
END_TEST


/* a near-unit input (within qc_unit_tolerance) is used as q/|q| */
START_TEST(test_near_unit_input) {
    tk_rng r = {707};
    int n, i;
    for (n = 0; n < 200; ++n) {
        double q[4], qs[4], p[4], ps[4], v[3], a[4], b[4], d1[3], d2[3], s = 1 + tk_range(&r, -9e-6, 9e-6);
        tk_unit_quat(&r, q);
        tk_unit_quat(&r, p);
        tk_rotvec(&r, v, tk_range(&r, 0, 3));
        for (i = 0; i < 4; ++i) { qs[i] = s * q[i]; ps[i] = p[i] / s; }
        ck_assert_int_eq(qc_boxplus(qs, v, a), QC_OK);
        ck_assert_int_eq(qc_boxplus(q, v, b), QC_OK);
        ck_assert(tk_dist(a, b, 4) < 8 * U);
        ck_assert_int_eq(qc_slerp(qs, ps, 0.7, a), QC_OK);
        ck_assert_int_eq(qc_slerp(q, p, 0.7, b), QC_OK);
        ck_assert(tk_dist(a, b, 4) < 8 * U);
        ck_assert_int_eq(qc_boxminus(qs, ps, d1), QC_OK);
        ck_assert_int_eq(qc_boxminus(q, p, d2), QC_OK);
        ck_assert(tk_dist(d1, d2, 3) < 16 * U);
    }
}
END_TEST

int main(void) {
    Suite *s = suite_create("circle_api");
    TCase *tc = tcase_create("api");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_circle_identities);
    tcase_add_test(tc, test_slerp_properties);
    tcase_add_test(tc, test_slerp_180);
    tcase_add_test(tc, test_pow_unit);
    tcase_add_test(tc, test_near_unit_input);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
