/* SPDX-License-Identifier: MIT */
/* Averages of rotations (header section MEAN): the chordal mean against its defining property
 * (no rotation nearby has a smaller weighted sum of squared Frobenius distances, evaluated in
 * quad) and the closed form for two rotations; the Karcher mean against the closed form for two
 * rotations (the weighted point of their geodesic) and its stationarity; sign invariance,
 * weight scaling, dispersion, non-convergence, ties, bad-element reporting. */
#include <check.h>
#include <stdio.h>
#include <string.h>

#include "check_main.h"
#include "ref128.h"
#include "testkit.h"

/* sum w_i ||R(m) - R(q_i)||_F^2 in quad */
static r128 chordal_cost(size_t n, const double *q, const double *w, const r128 *m) {
    r128 Rm[9], Ri[9], Q[4], s = 0, d;
    size_t i;
    int j;
    r128_to_matrix(m, Rm);
    for (i = 0; i < n; ++i) {
        r128_load(Q, q + 4 * i, 4);
        r128_to_matrix(Q, Ri);
        for (j = 0; j < 9; ++j) d = Rm[j] - Ri[j], s += (r128)w[i] * d * d;
    }
    return s;
}

static void spread_set(tk_rng *r, size_t n, double spread, double *q, double *w) {
    double c[4], v[3], e[4];
    size_t i;
    tk_unit_quat(r, c);
    for (i = 0; i < n; ++i) {
        tk_rotvec(r, v, spread * tk_uniform(r));
        qc_expmap(v, e);
        qc_compose(c, e, q + 4 * i);
        if (tk_next(r) & 1) {
            int k;
            for (k = 0; k < 4; ++k) q[4 * i + k] = -q[4 * i + k];
        } /* either sign */
        w[i] = tk_range(r, 0.1, 3.0);
    }
}

START_TEST(test_chordal_mean) {
    tk_rng r = {51};
    int k, j;
    for (k = 0; k < 200; ++k) {
        enum { N = 12 };
        double q[4 * N], w[N], m[4], m2[4], w2[N];
        r128 M[4], best;
        size_t fb = 1, nb = 1, i;
        spread_set(&r, N, 2.0, q, w);
        ck_assert_int_eq(qc_mean_chordal(N, q, w, m, &fb, &nb), QC_OK);
        ck_assert(fb == N && nb == 0 && m[0] >= 0);
        ck_assert(fabs(tk_len(m, 4) - 1) < 4e-16);
        /* no rotation within 1e-6 rad does better (the cost is quadratic there: a mean off by
         * e loses ~e^2; rounding of m itself is far below) */
        r128_load(M, m, 4);
        best = chordal_cost(N, q, w, M);
        for (j = 0; j < 12; ++j) {
            double v[3], p[4];
            r128 P[4];
            tk_rotvec(&r, v, 1e-6);
            qc_boxplus(m, v, p);
            r128_load(P, p, 4);
            ck_assert(chordal_cost(N, q, w, P) > best);
        }
        /* sign invariance and weight scale: bitwise */
        for (i = 0; i < N; ++i) {
            int c;
            w2[i] = ldexp(w[i], 700);
            if (i % 3 == 0)
                for (c = 0; c < 4; ++c) q[4 * i + c] = -q[4 * i + c];
        }
        ck_assert_int_eq(qc_mean_chordal(N, q, w2, m2, NULL, NULL), QC_OK);
        ck_assert(!memcmp(m, m2, sizeof m));
    }
    /* two rotations, equal weights: normalize(q1 + q2) with aligned signs. M's eigenvalues are
     * 1 + c, 1 - c (c = |q1.q2|), so its top eigenvector moves by ~u/c under M's rounding
     * (measured at most 3.4 u/c over 1e5 draws) */
    {
        double q[8], w[2] = {1, 1}, m[4], s[4], c;
        tk_unit_quat(&r, q);
        tk_unit_quat(&r, q + 4);
        c = q[0] * q[4] + q[1] * q[5] + q[2] * q[6] + q[3] * q[7];
        if (c < 0)
            for (j = 4; j < 8; ++j) q[j] = -q[j];
        for (j = 0; j < 4; ++j) s[j] = q[j] + q[4 + j];
        qc_normalize(s, s);
        qc_canonicalize(s, s);
        ck_assert_int_eq(qc_mean_chordal(2, q, w, m, NULL, NULL), QC_OK);
        ck_assert(tk_dist(m, s, 4) * fabs(c) < 1e-15);
    }
}
END_TEST

START_TEST(test_karcher_mean) {
    tk_rng r = {52};
    int k;
    /* two rotations: the point w2/(w1 + w2) of the geodesic from q1 to q2 */
    for (k = 0; k < 300; ++k) {
        double q[8], w[2], m[4], s[4], cov[9], d[3];
        tk_unit_quat(&r, q);
        tk_rotvec(&r, d, tk_range(&r, 0.01, 2.5));
        qc_boxplus(q, d, q + 4);
        w[0] = tk_range(&r, 0.1, 2);
        w[1] = tk_range(&r, 0.1, 2);
        ck_assert_int_eq(qc_mean_karcher(2, q, w, 1e-15, 100, m, cov, NULL, NULL), QC_OK);
        qc_slerp(q, q + 4, w[1] / (w[0] + w[1]), s);
        qc_canonicalize(s, s);
        ck_assert_msg(tk_dist(m, s, 4) < 2e-15, "two-point Karcher mean");
        /* dispersion: sum w r r^T / sum w with r_1 = -w2/(w1+w2) d, r_2 = w1/(w1+w2) d */
        {
            const double f = (w[0] * w[1] * w[1] + w[1] * w[0] * w[0]) /
                             ((w[0] + w[1]) * (w[0] + w[1]) * (w[0] + w[1]));
            int i, j;
            for (i = 0; i < 3; ++i)
                for (j = 0; j < 3; ++j) ck_assert(fabs(cov[3 * i + j] - f * d[i] * d[j]) < 1e-14);
        }
    }
    /* many rotations: stationary (sum w (q_i (-) m) = 0), not far from the chordal mean */
    for (k = 0; k < 100; ++k) {
        enum { N = 20 };
        double q[4 * N], w[N], m[4], c[4], g[3] = {0, 0, 0}, d[3], ang;
        size_t i;
        spread_set(&r, N, 1.2, q, w);
        ck_assert_int_eq(qc_mean_karcher(N, q, w, 1e-13, 50, m, NULL, NULL, NULL), QC_OK);
        for (i = 0; i < N; ++i) {
            qc_boxminus(q + 4 * i, m, d);
            g[0] += w[i] * d[0], g[1] += w[i] * d[1], g[2] += w[i] * d[2];
        }
        ck_assert_msg(tk_len(g, 3) < 1e-12, "gradient %g", tk_len(g, 3));
        qc_mean_chordal(N, q, w, c, NULL, NULL);
        qc_angular_distance(m, c, &ang);
        ck_assert(ang < 0.2);
    }
}
END_TEST

START_TEST(test_failures) {
    tk_rng r = {53};
    enum { N = 10 };
    double q[4 * N], w[N], m[4], cov[9];
    size_t fb = 0, nb = 0;
    spread_set(&r, N, 2.5, q, w);
    /* one iteration cannot reach 1e-15 from the chordal mean of a wide set */
    tk_fill(m, 4);
    tk_fill(cov, 9);
    ck_assert_int_eq(qc_mean_karcher(N, q, w, 1e-15, 1, m, cov, &fb, &nb), QC_ERR_NOT_CONVERGED);
    ck_assert(tk_untouched(m, 4) && tk_untouched(cov, 9) && fb == N && nb == 0);
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "qc_mean_karcher: the step is still"));
    ck_assert_int_eq(qc_mean_karcher(N, q, w, 0.0, 10, m, cov, &fb, &nb), QC_ERR_INVALID_ARGUMENT);
    ck_assert(fb == 0 && nb == N);
    ck_assert_int_eq(qc_mean_karcher(N, q, w, 1e-9, 0, m, cov, NULL, NULL),
                     QC_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(qc_mean_karcher(N, q, w, 1e-9, 1000001, m, cov, NULL, NULL),
                     QC_ERR_INVALID_ARGUMENT);
    /* ties: two rotations 180 degrees apart with equal weights */
    {
        const double q2[8] = {1, 0, 0, 0, 0, 1, 0, 0}, w2[2] = {1, 1};
        ck_assert_int_eq(qc_mean_chordal(2, q2, w2, m, NULL, NULL), QC_ERR_DOMAIN);
        ck_assert(tk_untouched(m, 4));
        ck_assert_int_eq(qc_mean_karcher(2, q2, w2, 1e-9, 10, m, NULL, NULL, NULL), QC_ERR_DOMAIN);
    }
    /* bad elements are all counted, the first reported; nothing written */
    q[4 * 3] = NAN;
    w[6] = -1.0;
    q[4 * 8] *= 3.0;
    ck_assert_int_eq(qc_mean_chordal(N, q, w, m, &fb, &nb), QC_ERR_NOT_FINITE);
    ck_assert(fb == 3 && nb == 3 && tk_untouched(m, 4));
    ck_assert_ptr_nonnull(
        strstr(qc_last_error_message(), "qc_mean_chordal: element 3 (first of 3 failing)"));
    ck_assert_int_eq(qc_mean_chordal(0, q, w, m, &fb, &nb), QC_ERR_TOO_FEW_SAMPLES);
    ck_assert(fb == 0 && nb == 0);
    {
        const double q1[4] = {1, 0, 0, 0}, z[1] = {0.0};
        ck_assert_int_eq(qc_mean_chordal(1, q1, z, m, &fb, &nb), QC_ERR_TOO_FEW_SAMPLES);
        ck_assert_int_eq(qc_mean_chordal(1, q1, (const double[1]){2.0}, m, &fb, &nb), QC_OK);
        ck_assert(m[0] == 1.0);
    }
}
END_TEST

/* Large sets on every dispatch path: the kernels' blocks and the core's tail give the same
 * result bitwise (chordal and Karcher), the chordal mean is optimal against the quad cost, and
 * bad elements in the middle of blocks are reported alike with nothing written. */
START_TEST(test_every_path) {
    static const char *const paths[3] = {"portable", "avx2", "avx512"};
    enum { N = 1003 };
    static double q[4 * N], w[N];
    const char *saved = qc_batch_dispatch_name();
    double ref_c[4], ref_k[4], ref_cov[9], m[4], cov[9];
    tk_rng r = {57};
    size_t fb, nb, i;
    int p, j, n_run = 0;
    spread_set(&r, N, 1.5, q, w);
    for (i = 0; i < N; i += 17) w[i] = 0.0;
    for (i = 0; i < 4; ++i) q[4 * 9 + i] *= 1.000008; /* accepted, not clearly unit */
    for (p = 0; p < 3; ++p) {
        int32_t ok = 0;
        ck_assert_int_eq(qc_batch_dispatch_supported(paths[p], &ok), QC_OK);
        if (!ok) continue;
        ck_assert_int_eq(qc_batch_set_dispatch(paths[p]), QC_OK);
        fb = nb = 1;
        ck_assert_int_eq(qc_mean_chordal(N, q, w, m, &fb, &nb), QC_OK);
        ck_assert(fb == N && nb == 0);
        if (n_run == 0) {
            r128 M[4], best;
            memcpy(ref_c, m, sizeof m);
            r128_load(M, m, 4);
            best = chordal_cost(N, q, w, M);
            for (j = 0; j < 6; ++j) {
                double v[3], e[4];
                r128 P[4];
                tk_rotvec(&r, v, 1e-6);
                qc_boxplus(m, v, e);
                r128_load(P, e, 4);
                ck_assert(chordal_cost(N, q, w, P) > best);
            }
        }
        ck_assert_msg(memcmp(m, ref_c, sizeof m) == 0, "chordal mean differs on %s", paths[p]);
        ck_assert_int_eq(qc_mean_karcher(N, q, w, 1e-12, 100, m, cov, &fb, &nb), QC_OK);
        if (n_run == 0) memcpy(ref_k, m, sizeof m), memcpy(ref_cov, cov, sizeof cov);
        ck_assert_msg(memcmp(m, ref_k, sizeof m) == 0 && memcmp(cov, ref_cov, sizeof cov) == 0,
                      "Karcher mean differs on %s", paths[p]);
        /* bad elements in the middle of blocks */
        {
            const double w700 = w[700];
            int c;
            for (c = 0; c < 4; ++c) q[4 * 500 + c] *= 2.0; /* (exact both ways) */
            w[700] = NAN;
            tk_fill(m, 4);
            ck_assert_int_eq(qc_mean_chordal(N, q, w, m, &fb, &nb), QC_ERR_NOT_UNIT);
            ck_assert(fb == 500 && nb == 2 && tk_untouched(m, 4));
            ck_assert_int_eq(qc_mean_karcher(N, q, w, 1e-12, 100, m, NULL, &fb, &nb),
                             QC_ERR_NOT_UNIT);
            ck_assert(fb == 500 && nb == 2 && tk_untouched(m, 4));
            for (c = 0; c < 4; ++c) q[4 * 500 + c] *= 0.5;
            w[700] = w700;
        }
        ++n_run;
    }
    ck_assert_int_eq(qc_batch_set_dispatch(saved), QC_OK);
    printf("means of %d rotations: equal bitwise on %d dispatch paths\n", N, n_run);
    ck_assert_int_ge(n_run, 1);
}
END_TEST

int main(void) {
    Suite *s = suite_create("mean");
    TCase *tc = tcase_create("mean");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_chordal_mean);
    tcase_add_test(tc, test_karcher_mean);
    tcase_add_test(tc, test_failures);
    tcase_add_test(tc, test_every_path);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
