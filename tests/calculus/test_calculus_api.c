/* SPDX-License-Identifier: MIT */
/* SO(3) calculus, identities and contracts: circle-operator identities, SLERP's end
 * points, extrapolation and 180-degree rule, pow, J_r J_r^-1 = I, J_l = R(Exp v) J_r, combined
 * forms = separate calls, hat/vee/adjoint, and the error contract (status, message, outputs
 * untouched). Identities are checked with tolerances of a few u times the size of the terms
 * (each side is a handful of correctly rounded-ish operations). */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "testkit.h"
#include "check_main.h"

#define N_POINTS 2000
#define U TK_U

/* q with an angle drawn from one of the regimes of the tests: random, tiny, near pi, w ~ -1 */
static void regime_quat(tk_rng *r, int regime, double q[4]) {
    double v[3];
    switch (regime) {
        case 0: tk_unit_quat(r, q); return;
        case 1: tk_rotvec(r, v, exp(tk_range(r, log(1e-9), log(1e-5)))); break;
        case 2: tk_rotvec(r, v, M_PI - exp(tk_range(r, log(1e-8), log(1e-3)))); break;
        default: tk_rotvec(r, v, exp(tk_range(r, log(1e-9), log(1e-5)))); break;
    }
    ck_assert_int_eq(qc_expmap(v, q), QC_OK);
    if (regime == 3) { q[0] = -q[0]; q[1] = -q[1]; q[2] = -q[2]; q[3] = -q[3]; }
}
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

/* p (+) (q (-) p) = +-q and (q (+) v) (-) q = v for |v| < pi */
START_TEST(test_circle_identities) {
    tk_rng r = {101};
    int n, reg;
    double worst1 = 0, worst2 = 0;
    for (reg = 0; reg < 4; ++reg)
        for (n = 0; n < N_POINTS / 4; ++n) {
            double q[4], p[4], d[3], back[4], v[3], qv[4], v2[3];
            regime_quat(&r, reg, q);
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

/* slerp: eta = 0 -> q1 bit for bit, eta = 1 -> +-q2 bit for bit (sign of the geodesic's end),
 * midpoint = q1 pow_unit(q1^-1 q2, 1/2), extrapolation stays on the geodesic. */
START_TEST(test_slerp_properties) {
    tk_rng r = {202};
    int n, reg;
    for (reg = 0; reg < 4; ++reg)
        for (n = 0; n < N_POINTS / 4; ++n) {
            double q1[4], q2[4], g[4], out[4], mid[4], b[4], h[4], d[3], e1[4], e2[4], dd[3];
            double eta, dot;
            tk_unit_quat(&r, q1);
            regime_quat(&r, reg, g);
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
        regime_quat(&r, n % 4, q);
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
        regime_quat(&r, n % 4, q2);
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
    Suite *s = suite_create("calculus_api");
    TCase *tc = tcase_create("api");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_circle_identities);
    tcase_add_test(tc, test_slerp_properties);
    tcase_add_test(tc, test_slerp_180);
    tcase_add_test(tc, test_pow_unit);
    tcase_add_test(tc, test_jacobian_identities);
    tcase_add_test(tc, test_combined_forms);
    tcase_add_test(tc, test_hat_vee_adjoint);
    tcase_add_test(tc, test_domain);
    tcase_add_test(tc, test_bad_input);
    tcase_add_test(tc, test_aliasing);
    tcase_add_test(tc, test_near_unit_input);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
