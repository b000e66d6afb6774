/* SPDX-License-Identifier: MIT */
/* Jacobians, identities and contracts: J_r J_r^-1 = I, J_l = R(Exp v) J_r, combined forms =
 * separate calls, hat/vee/adjoint, and the error contract of the Jacobians and of the circle
 * operators they differentiate (status, message, outputs untouched). Identities are checked
 * with tolerances of a few u times the size of the terms (each side is a handful of correctly
 * rounded-ish operations). */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "testkit.h"
#include "check_main.h"

#define N_POINTS 2000
#define U TK_U

static double mat_maxdiff(const double *a, const double *b, int n) {
    double m = 0; int i;
    for (i = 0; i < n; ++i) m = fmax(m, fabs(a[i] - b[i]));
    return m;
}
static void matmul(const double *A, const double *B, double *C) {
    double t[9]; int i, j, k;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            t[3 * i + j] = 0;
            for (k = 0; k < 3; ++k) t[3 * i + j] += A[3 * i + k] * B[3 * k + j];
        }
    memcpy(C, t, sizeof t);
}

/* slerp: eta = 0 -> q1 bit for bit, eta = 1 -> +-q2 bit for bit (sign of the geodesic's end),
 * midpoint = q1 pow_unit(q1^-1 q2, 1/2), extrapolation stays on the geodesic. */
/* J_r J_r^-1 = I and J_l(v) = R(Exp v) J_r(v), J_l = J_r^T, J_l^-1 = (J_r^-1)^T */
START_TEST(test_jacobian_identities) {
    tk_rng r = {404};
    int n, i, j;
    for (n = 0; n < N_POINTS; ++n) {
        double v[3], Jr[9], Ji[9], P[9], Jl[9], Jli[9], R[9], q[4], RJ[9], I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        double ang, cond;
        switch (n % 4) {
            case 0: ang = tk_range(&r, 0, M_PI); break;
            case 1: ang = exp(tk_range(&r, log(1e-300), log(1e-5))); break;
            case 2: ang = M_PI - exp(tk_range(&r, log(1e-8), log(1e-3))); break;
            default: ang = tk_range(&r, M_PI, 6.0); break; /* beyond pi, before 2 pi */
        }
        tk_rotvec(&r, v, ang);
        ck_assert_int_eq(qc_right_jacobian(v, Jr), QC_OK);
        ck_assert_int_eq(qc_right_jacobian_inverse(v, Ji), QC_OK);
        matmul(Jr, Ji, P);
        /* cond(J_r) ~ ||J_r|| ||J_r^-1||: the product's rounding error is a few u times it */
        cond = 1 + ang * ang / fmax(2 * fabs(sin(ang / 2)), 1e-300);
        ck_assert_msg(mat_maxdiff(P, I, 9) < 16 * U * cond, "J_r J_r^-1 - I = %g at %g",
                      mat_maxdiff(P, I, 9), ang);
        ck_assert_int_eq(qc_left_jacobian(v, Jl), QC_OK);
        ck_assert_int_eq(qc_left_jacobian_inverse(v, Jli), QC_OK);
        ck_assert_int_eq(qc_expmap(v, q), QC_OK);
        ck_assert_int_eq(qc_to_matrix(q, R), QC_OK);
        matmul(R, Jr, RJ);
        ck_assert(mat_maxdiff(RJ, Jl, 9) < 8 * U);
        for (i = 0; i < 3; ++i)
            for (j = 0; j < 3; ++j) {
                ck_assert(fabs(Jl[3 * i + j] - Jr[3 * j + i]) <= 2 * U);
                ck_assert(fabs(Jli[3 * i + j] - Ji[3 * j + i]) <= 2 * U * (1 + fabs(Ji[3 * j + i])));
            }
    }
}
END_TEST

/* combined forms give exactly the separate results (and NULL Jacobians are allowed) */
START_TEST(test_combined_forms) {
    tk_rng r = {505};
    int n;
    for (n = 0; n < 200; ++n) {
        double q1[4], q2[4], v[3], eta = tk_range(&r, -0.5, 1.5);
        double o1[4], o2[4], A1[9], A2[9], B1[9], B2[9], d1[3], d2[3];
        tk_unit_quat(&r, q1);
        ck_assert_int_eq(tk_regime_quat(&r, n % 4, q2), QC_OK);
        tk_rotvec(&r, v, tk_range(&r, 0, 3));
#define SAME(a, b, k) ck_assert(memcmp(a, b, (k) * sizeof(double)) == 0)
        ck_assert_int_eq(qc_compose_j(q1, q2, o1, A1, A2), QC_OK);
        ck_assert_int_eq(qc_jacobian_compose(q1, q2, B1, B2), QC_OK);
        SAME(A1, B1, 9); SAME(A2, B2, 9);
        ck_assert_int_eq(qc_compose(q1, q2, o2), QC_OK);
        ck_assert(tk_dist(o1, o2, 4) < 2 * U);
        ck_assert_int_eq(qc_between_j(q1, q2, o1, A1, NULL), QC_OK);
        ck_assert_int_eq(qc_between(q1, q2, o2), QC_OK);
        SAME(o1, o2, 4);
        ck_assert_int_eq(qc_jacobian_between(q1, q2, B1, NULL), QC_OK);
        SAME(A1, B1, 9);
        ck_assert_int_eq(qc_boxplus_j(q1, v, o1, A1, A2), QC_OK);
        ck_assert_int_eq(qc_boxplus(q1, v, o2), QC_OK);
        SAME(o1, o2, 4);
        ck_assert_int_eq(qc_jacobian_boxplus(q1, v, B1, B2), QC_OK);
        SAME(A1, B1, 9); SAME(A2, B2, 9);
        ck_assert_int_eq(qc_boxminus_j(q2, q1, d1, A1, A2), QC_OK);
        ck_assert_int_eq(qc_boxminus(q2, q1, d2), QC_OK);
        SAME(d1, d2, 3);
        ck_assert_int_eq(qc_jacobian_boxminus(q2, q1, B1, B2), QC_OK);
        SAME(A1, B1, 9); SAME(A2, B2, 9);
        ck_assert_int_eq(qc_slerp_j(q1, q2, eta, o1, A1, A2, d1), QC_OK);
        ck_assert_int_eq(qc_slerp(q1, q2, eta, o2), QC_OK);
        SAME(o1, o2, 4);
        ck_assert_int_eq(qc_jacobian_slerp(q1, q2, eta, B1, B2, d2), QC_OK);
        SAME(A1, B1, 9); SAME(A2, B2, 9); SAME(d1, d2, 3);
        ck_assert_int_eq(qc_pow_unit_j(q2, eta, o1, A1, d1), QC_OK);
        ck_assert_int_eq(qc_pow_unit(q2, eta, o2), QC_OK);
        SAME(o1, o2, 4);
        ck_assert_int_eq(qc_jacobian_pow_unit(q2, eta, B1, d2), QC_OK);
        SAME(A1, B1, 9); SAME(d1, d2, 3);
        ck_assert_int_eq(qc_rotate_j(q1, v, d1, A1, A2), QC_OK);
        ck_assert_int_eq(qc_rotate(q1, v, d2), QC_OK);
        SAME(d1, d2, 3);
        ck_assert_int_eq(qc_jacobian_rotate(q1, v, B1, B2), QC_OK);
        SAME(A1, B1, 9); SAME(A2, B2, 9);
        ck_assert_int_eq(qc_rotate_inverse_j(q1, v, d1, A1, A2), QC_OK);
        ck_assert_int_eq(qc_rotate_inverse(q1, v, d2), QC_OK);
        SAME(d1, d2, 3);
        ck_assert_int_eq(qc_jacobian_rotate_inverse(q1, v, B1, B2), QC_OK);
        SAME(A1, B1, 9); SAME(A2, B2, 9);
        ck_assert_int_eq(qc_expmap_j(v, o1, A1), QC_OK);
        ck_assert_int_eq(qc_expmap(v, o2), QC_OK);
        SAME(o1, o2, 4);
        ck_assert_int_eq(qc_jacobian_expmap(v, B1), QC_OK);
        SAME(A1, B1, 9);
        ck_assert_int_eq(qc_right_jacobian(v, B1), QC_OK);
        SAME(A1, B1, 9);
        ck_assert_int_eq(qc_logmap_j(q2, d1, A1), QC_OK);
        ck_assert_int_eq(qc_logmap(q2, d2), QC_OK);
        SAME(d1, d2, 3);
        ck_assert_int_eq(qc_jacobian_logmap(q2, B1), QC_OK);
        SAME(A1, B1, 9);
        ck_assert_int_eq(qc_right_jacobian_inverse(d2, B1), QC_OK);
        SAME(A1, B1, 9);
        ck_assert_int_eq(qc_inverse_j(q1, o1, A1), QC_OK);
        ck_assert_int_eq(qc_conjugate(q1, o2), QC_OK);
        SAME(o1, o2, 4);
        ck_assert_int_eq(qc_jacobian_inverse(q1, B1), QC_OK);
        SAME(A1, B1, 9);
        /* value-only calls of the combined forms */
        ck_assert_int_eq(qc_slerp_j(q1, q2, eta, o1, NULL, NULL, NULL), QC_OK);
        ck_assert_int_eq(qc_boxplus_j(q1, v, o1, NULL, NULL), QC_OK);
#undef SAME
    }
}
END_TEST

START_TEST(test_hat_vee_adjoint) {
    tk_rng r = {606};
    int n;
    for (n = 0; n < 200; ++n) {
        double v[3], M[9], w[3], u[3], Mu[3], c[3], q[4], Ad[9], R[9], qe[4], lhs[4], rhs[4], Adv[3];
        double N[9];
        int i;
        tk_rotvec(&r, v, tk_range(&r, 0.1, 3));
        tk_rotvec(&r, u, 1.0);
        ck_assert_int_eq(qc_hat(v, M), QC_OK);
        /* M u = v x u */
        for (i = 0; i < 3; ++i) Mu[i] = M[3 * i] * u[0] + M[3 * i + 1] * u[1] + M[3 * i + 2] * u[2];
        c[0] = v[1] * u[2] - v[2] * u[1]; c[1] = v[2] * u[0] - v[0] * u[2]; c[2] = v[0] * u[1] - v[1] * u[0];
        ck_assert(tk_dist(Mu, c, 3) < 8 * U);
        ck_assert_int_eq(qc_vee(M, w), QC_OK);
        ck_assert(memcmp(v, w, sizeof v) == 0);
        /* vee of a non-skew matrix: its skew part's vector (symmetric part ignored) */
        for (i = 0; i < 9; ++i) N[i] = M[i] + (i % 4 == 0 ? 3.0 : 0.0);
        N[1] += 0.5; N[3] += 0.5;
        ck_assert_int_eq(qc_vee(N, w), QC_OK);
        ck_assert(tk_dist(v, w, 3) < 4 * U);
        /* Adjoint: q Exp(u) q^-1 = Exp(Ad u), and Ad = R(q) */
        tk_unit_quat(&r, q);
        ck_assert_int_eq(qc_adjoint(q, Ad), QC_OK);
        ck_assert_int_eq(qc_to_matrix(q, R), QC_OK);
        ck_assert(memcmp(Ad, R, sizeof R) == 0);
        ck_assert_int_eq(qc_expmap(u, qe), QC_OK);
        ck_assert_int_eq(qc_compose(q, qe, lhs), QC_OK);
        ck_assert_int_eq(qc_inverse(q, rhs), QC_OK);
        ck_assert_int_eq(qc_compose(lhs, rhs, lhs), QC_OK);
        for (i = 0; i < 3; ++i) Adv[i] = Ad[3 * i] * u[0] + Ad[3 * i + 1] * u[1] + Ad[3 * i + 2] * u[2];
        ck_assert_int_eq(qc_expmap(Adv, rhs), QC_OK);
        ck_assert(tk_qdist_sign(lhs, rhs) < 16 * U);
    }
}
END_TEST

/* the singular points of J_r^-1 and overflow */
START_TEST(test_domain) {
    double v[3] = {0, 0, 2 * M_PI}, J[9], big[3] = {1e300, 0, 0};
    tk_fill(J, 9);
    ck_assert_int_eq(qc_right_jacobian_inverse(v, J), QC_ERR_DOMAIN);
    ck_assert(tk_untouched(J, 9));
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "qc_right_jacobian_inverse"));
    v[2] = -4 * M_PI;
    ck_assert_int_eq(qc_left_jacobian_inverse(v, J), QC_ERR_DOMAIN);
    ck_assert(tk_untouched(J, 9));
    /* nearby but outside the 1e-12 band: finite, large */
    v[2] = 2 * M_PI * (1 + 1e-9);
    ck_assert_int_eq(qc_right_jacobian_inverse(v, J), QC_OK);
    ck_assert(fabs(J[0]) > 1e8);
    /* J_r at huge |v|: bounded entries (sin t/t I + (1 - sin t/t) u u^T - (1 - cos t)/t [u x]) */
    ck_assert_int_eq(qc_right_jacobian(big, J), QC_OK);
    ck_assert(fabs(J[0] - 1.0) < 1e-200 && fabs(J[4]) < 1e-200 && fabs(J[1]) < 1e-290);
    /* J_r^-1 at |v| > ~3e12: every such |v| is within 1e-12 |v| of a multiple of 2 pi */
    tk_fill(J, 9);
    ck_assert_int_eq(qc_right_jacobian_inverse(big, J), QC_ERR_DOMAIN);
    ck_assert(tk_untouched(J, 9));
    /* |v| > DBL_MAX: not representable */
    big[0] = 1.5e308; big[1] = 1.5e308;
    ck_assert_int_eq(qc_right_jacobian(big, J), QC_ERR_OVERFLOW);
    ck_assert(tk_untouched(J, 9));
}
END_TEST

/* bad input: NULL, non-finite, non-unit, every Jacobian NULL; outputs untouched, message */
START_TEST(test_bad_input) {
    const double q[4] = {1, 0, 0, 0}, p[4] = {0.6, 0.8, 0, 0}, v[3] = {0.1, 0.2, 0.3};
    double nanq[4] = {1, 0, 0, 0}, infv[3] = {0, 0, 0}, nonunit[4] = {1.1, 0, 0, 0};
    double o[4], J1[9], J2[9], d[3];
    nanq[1] = nan("");
    infv[2] = INFINITY;
#define UNTOUCHED() ck_assert(tk_untouched(o, 4) && tk_untouched(J1, 9) && tk_untouched(J2, 9) && tk_untouched(d, 3))
#define EXPECT(call, code, fname)                                                 \
    do {                                                                           \
        tk_fill(o, 4); tk_fill(J1, 9); tk_fill(J2, 9); tk_fill(d, 3);              \
        ck_assert_int_eq(call, code);                                              \
        UNTOUCHED();                                                               \
        ck_assert_ptr_nonnull(strstr(qc_last_error_message(), fname));             \
    } while (0)
    EXPECT(qc_boxplus(NULL, v, o), QC_ERR_NULL_POINTER, "qc_boxplus");
    EXPECT(qc_boxplus(q, v, NULL), QC_ERR_NULL_POINTER, "qc_boxplus");
    EXPECT(qc_boxplus(nanq, v, o), QC_ERR_NOT_FINITE, "qc_boxplus");
    EXPECT(qc_boxplus(q, infv, o), QC_ERR_NOT_FINITE, "qc_boxplus");
    EXPECT(qc_boxplus(nonunit, v, o), QC_ERR_NOT_UNIT, "qc_boxplus");
    EXPECT(qc_boxminus(q, nonunit, d), QC_ERR_NOT_UNIT, "qc_boxminus");
    EXPECT(qc_boxminus(q, NULL, d), QC_ERR_NULL_POINTER, "qc_boxminus");
    EXPECT(qc_between(nanq, p, o), QC_ERR_NOT_FINITE, "qc_between");
    EXPECT(qc_slerp(q, p, NAN, o), QC_ERR_NOT_FINITE, "qc_slerp");
    EXPECT(qc_slerp(q, p, INFINITY, o), QC_ERR_NOT_FINITE, "qc_slerp");
    EXPECT(qc_slerp(nonunit, p, 0.5, o), QC_ERR_NOT_UNIT, "qc_slerp");
    EXPECT(qc_pow_unit(q, NAN, o), QC_ERR_NOT_FINITE, "qc_pow_unit");
    EXPECT(qc_pow_unit(nonunit, 0.5, o), QC_ERR_NOT_UNIT, "qc_pow_unit");
    EXPECT(qc_hat(infv, J1), QC_ERR_NOT_FINITE, "qc_hat");
    EXPECT(qc_vee(NULL, d), QC_ERR_NULL_POINTER, "qc_vee");
    EXPECT(qc_adjoint(nonunit, J1), QC_ERR_NOT_UNIT, "qc_adjoint");
    EXPECT(qc_right_jacobian(infv, J1), QC_ERR_NOT_FINITE, "qc_right_jacobian");
    EXPECT(qc_right_jacobian(v, NULL), QC_ERR_NULL_POINTER, "qc_right_jacobian");
    EXPECT(qc_left_jacobian_inverse(NULL, J1), QC_ERR_NULL_POINTER, "qc_left_jacobian_inverse");
    /* every Jacobian pointer NULL */
    EXPECT(qc_jacobian_compose(q, p, NULL, NULL), QC_ERR_INVALID_ARGUMENT, "qc_jacobian_compose");
    EXPECT(qc_jacobian_inverse(q, NULL), QC_ERR_INVALID_ARGUMENT, "qc_jacobian_inverse");
    EXPECT(qc_jacobian_between(q, p, NULL, NULL), QC_ERR_INVALID_ARGUMENT, "qc_jacobian_between");
    EXPECT(qc_jacobian_rotate(q, v, NULL, NULL), QC_ERR_INVALID_ARGUMENT, "qc_jacobian_rotate");
    EXPECT(qc_jacobian_rotate_inverse(q, v, NULL, NULL), QC_ERR_INVALID_ARGUMENT, "qc_jacobian_rotate_inverse");
    EXPECT(qc_jacobian_expmap(v, NULL), QC_ERR_INVALID_ARGUMENT, "qc_jacobian_expmap");
    EXPECT(qc_jacobian_logmap(q, NULL), QC_ERR_INVALID_ARGUMENT, "qc_jacobian_logmap");
    EXPECT(qc_jacobian_boxplus(q, v, NULL, NULL), QC_ERR_INVALID_ARGUMENT, "qc_jacobian_boxplus");
    EXPECT(qc_jacobian_boxminus(q, p, NULL, NULL), QC_ERR_INVALID_ARGUMENT, "qc_jacobian_boxminus");
    EXPECT(qc_jacobian_slerp(q, p, 0.5, NULL, NULL, NULL), QC_ERR_INVALID_ARGUMENT, "qc_jacobian_slerp");
    EXPECT(qc_jacobian_pow_unit(q, 0.5, NULL, NULL), QC_ERR_INVALID_ARGUMENT, "qc_jacobian_pow_unit");
    /* checks come before the "no output" check: NULL input, non-finite, non-unit */
    EXPECT(qc_jacobian_boxplus(NULL, v, J1, NULL), QC_ERR_NULL_POINTER, "qc_jacobian_boxplus");
    EXPECT(qc_jacobian_slerp(q, nanq, 0.5, J1, J2, d), QC_ERR_NOT_FINITE, "qc_jacobian_slerp");
    EXPECT(qc_jacobian_between(nonunit, p, J1, J2), QC_ERR_NOT_UNIT, "qc_jacobian_between");
    EXPECT(qc_jacobian_rotate(q, infv, J1, J2), QC_ERR_NOT_FINITE, "qc_jacobian_rotate");
    EXPECT(qc_jacobian_pow_unit(q, INFINITY, J1, d), QC_ERR_NOT_FINITE, "qc_jacobian_pow_unit");
    /* combined forms: the value output is required */
    EXPECT(qc_boxplus_j(q, v, NULL, J1, J2), QC_ERR_NULL_POINTER, "qc_boxplus_j");
    EXPECT(qc_slerp_j(q, p, 0.5, NULL, J1, J2, d), QC_ERR_NULL_POINTER, "qc_slerp_j");
    EXPECT(qc_compose_j(nonunit, p, o, J1, J2), QC_ERR_NOT_UNIT, "qc_compose_j");
    EXPECT(qc_logmap_j(nanq, d, J1), QC_ERR_NOT_FINITE, "qc_logmap_j");
    EXPECT(qc_expmap_j(infv, o, J1), QC_ERR_NOT_FINITE, "qc_expmap_j");
    EXPECT(qc_rotate_inverse_j(q, v, NULL, J1, J2), QC_ERR_NULL_POINTER, "qc_rotate_inverse_j");
    EXPECT(qc_pow_unit_j(q, 0.5, NULL, J1, d), QC_ERR_NULL_POINTER, "qc_pow_unit_j");
    EXPECT(qc_inverse_j(nonunit, o, J1), QC_ERR_NOT_UNIT, "qc_inverse_j");
    EXPECT(qc_between_j(q, p, NULL, NULL, NULL), QC_ERR_NULL_POINTER, "qc_between_j");
    EXPECT(qc_boxminus_j(q, nonunit, d, J1, J2), QC_ERR_NOT_UNIT, "qc_boxminus_j");
#undef EXPECT
#undef UNTOUCHED
}
END_TEST

/* in-place use: output aliasing an input */
START_TEST(test_aliasing) {
    double q[4] = {0.6, 0.8, 0, 0}, p[4] = {0, 0, 0.6, 0.8}, ref[4], x[4];
    memcpy(x, q, sizeof x);
    ck_assert_int_eq(qc_slerp(q, p, 0.3, ref), QC_OK);
    ck_assert_int_eq(qc_slerp(x, p, 0.3, x), QC_OK);
    ck_assert(memcmp(x, ref, sizeof x) == 0);
    memcpy(x, q, sizeof x);
    ck_assert_int_eq(qc_boxplus_j(q, q + 1, ref, NULL, NULL), QC_OK);
    ck_assert_int_eq(qc_boxplus_j(x, x + 1, x, NULL, NULL), QC_OK);
    ck_assert(memcmp(x, ref, sizeof x) == 0);
}
END_TEST

int main(void) {
    Suite *s = suite_create("jacobians_api");
    TCase *tc = tcase_create("api");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_jacobian_identities);
    tcase_add_test(tc, test_combined_forms);
    tcase_add_test(tc, test_hat_vee_adjoint);
    tcase_add_test(tc, test_domain);
    tcase_add_test(tc, test_bad_input);
    tcase_add_test(tc, test_aliasing);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
