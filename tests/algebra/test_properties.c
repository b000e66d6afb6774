/* SPDX-License-Identifier: MIT */
/* Property tests of the algebra and rotations (fixed seeds, thousands of quaternions per
 * property): the identities of the notes (Lemma 1 eq. 18, Theorem 2 eq. 23, Corollary 3
 * eq. 27, the homomorphism eq. 17, the collinear rule eq. 30) and the round trips. Four
 * families: general quaternions (|q| from 1e-3 to 1e3), uniform unit ones, near-identity
 * (angle 1e-12 .. 1e-2) and near-pi (pi - 1e-12 .. pi - 1e-2, and pi exactly), half negated.
 *
 * Tolerances are in u = 2^-53, derived from the accuracy of the parts (see each test):
 * compose and the rotation maps are within ~1.5 u (test_accuracy), inverse, exp, log within a
 * few u; the identities chain several calls, so the bounds add them up with a margin of about
 * 2. A wrong formula, sign or branch shows as an O(1) error, far beyond any of them. */
#include <check.h>
#include <stdio.h>
#include <stdlib.h>

#include "ref128.h"
#include "testkit.h"
#include "check_main.h"

#define N_PER_FAMILY 1500
enum { GENERAL, UNIT, NEAR_ID, NEAR_PI, N_FAMILIES };

static void gen(int family, tk_rng *g, int k, double q[4]) {
    double v[3];
    int i;
    switch (family) {
        case GENERAL: tk_quat(g, q, pow(10.0, tk_range(g, -3.0, 3.0))); break;
        case UNIT: tk_unit_quat(g, q); break;
        case NEAR_ID:
            tk_rotvec(g, v, pow(10.0, tk_range(g, -12.0, -2.0)));
            qc_expmap(v, q);
            break;
        default:
            tk_rotvec(g, v, k % 10 == 0 ? M_PI : M_PI - pow(10.0, tk_range(g, -12.0, -2.0)));
            qc_expmap(v, q);
            if (k % 10 == 0) q[0] = 0.0; /* exactly pi (q0 was cos(M_PI/2) ~ 6e-17) */
            break;
    }
    if (k & 1)
        for (i = 0; i < 4; ++i) q[i] = -q[i];
}

/* a q p q^-1 chain through the library */
static void conj_by(const double q[4], const double p[4], double out[4]) {
    double qi[4], t[4];
    ck_assert_int_eq(qc_inverse(q, qi), QC_OK);
    ck_assert_int_eq(qc_compose(q, p, t), QC_OK);
    ck_assert_int_eq(qc_compose(t, qi, out), QC_OK);
}

/* Lemma 1 (eq. 18): q p q^-1 = [p0, q pv q^-1], for general q and p; the vector part also equals
 * R(q/|q|) pv. Bound: two products (<= ~0.5 ulp per component of |q||p| and |qp||q^-1|) and the
 * inverse (3 roundings per component) give <= ~4 u |p|; rotate and normalize add ~3 u |pv|:
 * 16 u |p|. */
START_TEST(test_lemma1) {
    tk_rng g = {1001};
    int f, k, i;
    for (f = 0; f < N_FAMILIES; ++f)
        for (k = 0; k < tk_samples(N_PER_FAMILY); ++k) {
            double q[4], p[4], lhs[4], pv[4], rhs[4], qn[4], r[3];
            gen(f, &g, k, q);
            gen(GENERAL, &g, k, p);
            conj_by(q, p, lhs);
            ck_assert_double_le(fabs(lhs[0] - p[0]), 16 * TK_U * tk_len(p, 4));
            pv[0] = 0.0; pv[1] = p[1]; pv[2] = p[2]; pv[3] = p[3];
            conj_by(q, pv, rhs);
            ck_assert_double_le(fabs(rhs[0]), 16 * TK_U * tk_len(p, 4));
            ck_assert_double_le(tk_dist(lhs + 1, rhs + 1, 3), 16 * TK_U * tk_len(p, 4));
            ck_assert_int_eq(qc_normalize(q, qn), QC_OK);
            ck_assert_int_eq(qc_rotate(qn, p + 1, r), QC_OK);
            for (i = 0; i < 3; ++i) ck_assert_double_le(fabs(lhs[1 + i] - r[i]), 16 * TK_U * tk_len(p, 4));
        }
}
END_TEST

/* Theorem 2 (eq. 23): log(q p q^-1) = q log(p) q^-1. log's sensitivity to its argument is
 * ~ 1/|pv| (the axis pv/|pv|; and 1/|p| for the scalar log|p|): the argument's error of
 * ~4 u |p| (Lemma 1's bound) becomes ~4 u |p|/|pv| in the result, plus log's own few u and
 * the conjugation of log p (~4 u |log p|). Bound 32 u (|p|/|pv| + |log p|). */
START_TEST(test_theorem2) {
    tk_rng g = {1002};
    int f, k;
    for (f = 0; f < N_FAMILIES; ++f)
        for (k = 0; k < tk_samples(N_PER_FAMILY); ++k) {
            double q[4], p[4], a[4], lhs[4], lp[4], rhs[4];
            gen(f, &g, k, q);
            gen(GENERAL, &g, k + 1, p);
            conj_by(q, p, a);
            ck_assert_int_eq(qc_log(a, lhs), QC_OK);
            ck_assert_int_eq(qc_log(p, lp), QC_OK);
            conj_by(q, lp, rhs);
            ck_assert_double_le(tk_dist(lhs, rhs, 4),
                                32 * TK_U * (tk_len(p, 4) / tk_len(p + 1, 3) + tk_len(lp, 4)));
        }
}
END_TEST

/* Corollary 3 (eq. 27): exp(q p q^-1) = q exp(p) q^-1, on the principal branch |pv| < pi
 * (docs/math.md, errata: the proof goes through log(exp p) = p). exp's relative sensitivity to an
 * absolute error d of its argument is |d|: Lemma 1's ~4 u |p|, plus exp's own few u and the
 * conjugation's ~4 u. Bound 32 u (1 + |p|) relative to |exp p|. */
START_TEST(test_corollary3) {
    tk_rng g = {1003};
    int f, k, i;
    for (f = 0; f < N_FAMILIES; ++f)
        for (k = 0; k < tk_samples(N_PER_FAMILY); ++k) {
            double q[4], p[4], a[4], lhs[4], ep[4], rhs[4], u[3], th;
            gen(f, &g, k, q);
            tk_unit_vector(&g, u);
            th = tk_range(&g, 0.0, 3.14159);
            p[0] = tk_range(&g, -3.0, 3.0);
            for (i = 0; i < 3; ++i) p[i + 1] = th * u[i];
            conj_by(q, p, a);
            ck_assert_int_eq(qc_exp(a, lhs), QC_OK);
            ck_assert_int_eq(qc_exp(p, ep), QC_OK);
            conj_by(q, ep, rhs);
            ck_assert_double_le(tk_dist(lhs, rhs, 4), 32 * TK_U * (1 + tk_len(p, 4)) * tk_len(ep, 4));
        }
}
END_TEST

/* Eq. 17: R(q1) R(q2) = R(q1 q2) and rotate(q1 q2, v) = rotate(q1, rotate(q2, v)) for unit
 * q1, q2 (q1 q2 is within ~u of unit, accepted). R's entries are within ~0.5 ulp, so the
 * product R1 R2 (evaluated here in quad) is within ~2 u per entry; R(q1 q2) adds compose's
 * 1.5 u and its own 1.5 u (Frobenius, of norm sqrt 3): 8 u. Rotations: <= 1 u |v| each, plus
 * compose: 8 u |v|. */
START_TEST(test_homomorphism) {
    tk_rng g = {1004};
    int f1, f2, k, i, j, l;
    for (f1 = UNIT; f1 < N_FAMILIES; ++f1)
        for (f2 = UNIT; f2 < N_FAMILIES; ++f2)
            for (k = 0; k < tk_samples(N_PER_FAMILY / 3); ++k) {
                double q1[4], q2[4], q12[4], R1[9], R2[9], R12[9], v[3], a[3], b[3], c[3];
                r128 P[9];
                gen(f1, &g, k, q1);
                gen(f2, &g, k / 2, q2);
                ck_assert_int_eq(qc_compose(q1, q2, q12), QC_OK);
                ck_assert_int_eq(qc_to_matrix(q1, R1), QC_OK);
                ck_assert_int_eq(qc_to_matrix(q2, R2), QC_OK);
                ck_assert_int_eq(qc_to_matrix(q12, R12), QC_OK);
                for (i = 0; i < 3; ++i)
                    for (j = 0; j < 3; ++j) {
                        P[3 * i + j] = 0;
                        for (l = 0; l < 3; ++l) P[3 * i + j] += (r128)R1[3 * i + l] * R2[3 * l + j];
                    }
                ck_assert_double_le(r128_err(R12, P, 9, 1), 8.0);
                for (i = 0; i < 3; ++i) v[i] = 3.0 * tk_normal(&g);
                ck_assert_int_eq(qc_rotate(q12, v, a), QC_OK);
                ck_assert_int_eq(qc_rotate(q2, v, b), QC_OK);
                ck_assert_int_eq(qc_rotate(q1, b, c), QC_OK);
                ck_assert_double_le(tk_dist(a, c, 3), 8 * TK_U * tk_len(v, 3));
                /* and the inverse rotation undoes it */
                ck_assert_int_eq(qc_rotate_inverse(q12, a, b), QC_OK);
                ck_assert_double_le(tk_dist(b, v, 3), 8 * TK_U * tk_len(v, 3));
            }
}
END_TEST

/* Eq. 30: exp(q) exp(p) = exp(q + p) when qv and pv are collinear (either direction). qv = a u
 * and pv = b u are each rounded, so they are collinear only to ~u: the commutator qv x pv of
 * size ~u |qv||pv| enters, as does the rounding of q + p (which moves the angle by
 * ~u (|qv| + |pv|)). With exp's and compose's few u: 16 u (1 + |qv| + |pv|)^2 relative. */
START_TEST(test_collinear_rule) {
    tk_rng g = {1005};
    int k, i;
    for (k = 0; k < tk_samples(4 * N_PER_FAMILY); ++k) {
        double q[4], p[4], s[4], eq[4], ep[4], lhs[4], rhs[4], u[3];
        double a = tk_range(&g, -4.0, 4.0), b = tk_range(&g, -4.0, 4.0), bound;
        if (k % 4 == 1) b *= 1e-9;  /* small p (eq. 31's regime, but exact here) */
        if (k % 4 == 2) b = -a;     /* q + p real */
        tk_unit_vector(&g, u);
        q[0] = tk_range(&g, -2.0, 2.0);
        p[0] = tk_range(&g, -2.0, 2.0);
        for (i = 0; i < 3; ++i) {
            q[i + 1] = a * u[i];
            p[i + 1] = b * u[i];
            s[i + 1] = q[i + 1] + p[i + 1];
        }
        s[0] = q[0] + p[0];
        ck_assert_int_eq(qc_exp(q, eq), QC_OK);
        ck_assert_int_eq(qc_exp(p, ep), QC_OK);
        ck_assert_int_eq(qc_compose(eq, ep, lhs), QC_OK);
        ck_assert_int_eq(qc_exp(s, rhs), QC_OK);
        bound = 16 * TK_U * (1 + fabs(a) + fabs(b)) * (1 + fabs(a) + fabs(b));
        ck_assert_double_le(tk_dist(lhs, rhs, 4), bound * tk_len(rhs, 4));
    }
}
END_TEST

/* exp(log q) = q for every non-zero q: log's scalar log|q| carries ~u |log|q|| absolute, which
 * exp turns into that relative error; its vector part (angle <= pi) ~2 u; exp's own few u:
 * 16 u (1 + |log |q||) relative. q q^-1 = 1: inverse (3 roundings per component, 2 u
 * normwise) and compose (0.5 ulp): 8 u. */
START_TEST(test_exp_log_and_inverse) {
    tk_rng g = {1006};
    int f, k;
    for (f = 0; f < N_FAMILIES; ++f)
        for (k = 0; k < tk_samples(N_PER_FAMILY); ++k) {
            double q[4], l[4], e[4], qi[4], one[4], n;
            const double id[4] = {1, 0, 0, 0};
            gen(f, &g, k, q);
            ck_assert_int_eq(qc_log(q, l), QC_OK);
            ck_assert_int_eq(qc_exp(l, e), QC_OK);
            n = tk_len(q, 4);
            ck_assert_double_le(tk_dist(e, q, 4), 16 * TK_U * (1 + fabs(log(n))) * n);
            ck_assert_int_eq(qc_inverse(q, qi), QC_OK);
            ck_assert_int_eq(qc_compose(q, qi, one), QC_OK);
            ck_assert_double_le(tk_dist(one, id, 4), 8 * TK_U);
            ck_assert_int_eq(qc_compose(qi, q, one), QC_OK);
            ck_assert_double_le(tk_dist(one, id, 4), 8 * TK_U);
        }
}
END_TEST

/* pow(q, 1/2)^2 = q: pow is exp(t log q), relative error ~u (|t log|q|| + few); squaring
 * doubles it and adds compose's 1.5 u: 16 u (1 + |log |q||) relative. */
START_TEST(test_pow_half_squared) {
    tk_rng g = {1007};
    int f, k;
    for (f = 0; f < N_FAMILIES; ++f)
        for (k = 0; k < tk_samples(N_PER_FAMILY); ++k) {
            double q[4], h[4], s[4], n;
            gen(f, &g, k, q);
            ck_assert_int_eq(qc_pow(q, 0.5, h), QC_OK);
            ck_assert_int_eq(qc_compose(h, h, s), QC_OK);
            n = tk_len(q, 4);
            ck_assert_double_le(tk_dist(s, q, 4), 16 * TK_U * (1 + fabs(log(n))) * n);
        }
}
END_TEST

/* R(q) is orthonormal with det 1 (R^T R and det evaluated in quad from the double R): R's
 * entries are within ~0.5 ulp of R(q/|q|), so R^T R - I and det - 1 are within ~3 u.
 * Round trip from_matrix(to_matrix(q)) = +-q/|q|: 1.5 u + 1.5 u (test_accuracy): 4 u. */
START_TEST(test_matrix_properties) {
    tk_rng g = {1008};
    int f, k, i, j, l;
    for (f = UNIT; f < N_FAMILIES; ++f)
        for (k = 0; k < tk_samples(N_PER_FAMILY); ++k) {
            double q[4], R[9], p[4], qn[4];
            r128 M[9], det, Q[4];
            gen(f, &g, k, q);
            ck_assert_int_eq(qc_to_matrix(q, R), QC_OK);
            for (i = 0; i < 3; ++i)
                for (j = 0; j < 3; ++j) {
                    r128 s = 0;
                    for (l = 0; l < 3; ++l) s += (r128)R[3 * l + i] * R[3 * l + j];
                    M[3 * i + j] = s - (i == j ? 1 : 0);
                    ck_assert_double_le(fabsq(M[3 * i + j]) / R128_U, 3.0);
                }
            det = (r128)R[0] * ((r128)R[4] * R[8] - (r128)R[5] * R[7]) -
                  (r128)R[1] * ((r128)R[3] * R[8] - (r128)R[5] * R[6]) +
                  (r128)R[2] * ((r128)R[3] * R[7] - (r128)R[4] * R[6]);
            ck_assert_double_le(fabsq(det - 1) / R128_U, 3.0);
            ck_assert_int_eq(qc_from_matrix(R, p), QC_OK);
            ck_assert_double_ge(p[0], 0.0);
            r128_load(Q, q, 4);
            r128_normalize4(Q, Q);
            r128_store(qn, Q, 4);
            ck_assert_double_le(tk_qdist_sign(p, qn), 4 * TK_U);
        }
}
END_TEST

/* Exp and Log are inverse on the shortest branch: Log(Exp(v)) = v for |v| < pi, and
 * Exp(Log(q)) = +-q. Bounds from the accuracy goals (1.5 u each) with margin: 4 u. */
START_TEST(test_expmap_logmap_round_trip) {
    tk_rng g = {1009};
    int f, k;
    for (f = UNIT; f < N_FAMILIES; ++f)
        for (k = 0; k < tk_samples(N_PER_FAMILY); ++k) {
            double q[4], v[3], e[4], w[3], qn[4];
            r128 Q[4];
            gen(f, &g, k, q);
            ck_assert_int_eq(qc_logmap(q, v), QC_OK);
            ck_assert_double_le(tk_len(v, 3), M_PI * (1 + 2 * TK_U));
            ck_assert_int_eq(qc_expmap(v, e), QC_OK);
            r128_load(Q, q, 4);
            r128_normalize4(Q, Q);
            r128_store(qn, Q, 4);
            ck_assert_double_le(tk_qdist_sign(e, qn), 4 * TK_U);
            if (tk_len(v, 3) < 3.0) { /* away from the branch cut at pi */
                ck_assert_int_eq(qc_logmap(e, w), QC_OK);
                ck_assert_double_le(tk_dist(v, w, 3), 4 * TK_U * (f == NEAR_ID ? tk_len(v, 3) : 1.0) * 2);
            }
        }
}
END_TEST

int main(void) {
    Suite *s = suite_create("properties");
    TCase *tc = tcase_create("identities");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_lemma1);
    tcase_add_test(tc, test_theorem2);
    tcase_add_test(tc, test_corollary3);
    tcase_add_test(tc, test_homomorphism);
    tcase_add_test(tc, test_collinear_rule);
    tcase_add_test(tc, test_exp_log_and_inverse);
    tcase_add_test(tc, test_pow_half_squared);
    tcase_add_test(tc, test_matrix_properties);
    tcase_add_test(tc, test_expmap_logmap_round_trip);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
