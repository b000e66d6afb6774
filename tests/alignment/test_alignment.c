/* SPDX-License-Identifier: MIT */
/* Rotations from vectors (header section ALIGNMENT).
 * Shortest arc: R(q) a/|a| = b/|b| by the smallest angle, accuracy against a quad reference
 * (the half-vector formula from the exact inputs) per regime of the angle, the exactly
 * opposite rule, any magnitudes.
 * Wahba / Kabsch: against a reference computed in quad by Newton's method on the optimality
 * condition (M = R^T B symmetric) from the exact inputs, for well-conditioned and nearly
 * degenerate (nearly collinear) sets; the loss against its direct quad evaluation; the
 * covariance against the finite-difference Hessian of the loss and against a Monte Carlo run
 * of the measurement model it documents; the single-pair and collinear rules; weights and
 * scales; errors. (tests/python/test_alignment.py compares with SciPy and numpy's SVD.) */
#include <check.h>
#include <stdio.h>
#include <string.h>

#include "check_main.h"
#include "ref128.h"
#include "testkit.h"

/* ---- shortest arc ------------------------------------------------------------------------ */

static void ref_arc(const double *a, const double *b, r128 *q) {
    r128 A[3], B[3], c[3], na, nb, d, w, n;
    int i;
    r128_load(A, a, 3);
    r128_load(B, b, 3);
    r128_cross(A, B, c);
    na = r128_norm(A, 3);
    nb = r128_norm(B, 3);
    d = r128_dot(A, B, 3);
    w = d >= 0 ? na * nb + d : r128_dot(c, c, 3) / (na * nb - d);
    n = r128_sqrt(w * w + r128_dot(c, c, 3));
    q[0] = w / n;
    for (i = 0; i < 3; ++i) q[1 + i] = c[i] / n;
}

START_TEST(test_shortest_arc) {
    static const char *name[4] = {"angle < 1e-8 (nearly parallel)", "1e-8 .. 1", "1 .. pi - 1e-3",
                                  "pi - 1e-3 .. pi (nearly opposite)"};
    double emax[4] = {0, 0, 0, 0};
    long cnt[4] = {0, 0, 0, 0};
    tk_rng r = {41};
    int k, i;
    for (k = 0; k < tk_samples(40000); ++k) {
        double a[3], b[3], q[4], sa, sb, th, ra[3], nb[3], v[3], e;
        r128 Q[4];
        int g;
        /* a = (1, small, small) and b near it or near -a, with the angle log-uniform */
        th = pow(10.0, tk_range(&r, -300, 0));
        tk_unit_vector(&r, v);
        a[0] = 1.0;
        a[1] = th * v[0];
        a[2] = th * v[1];
        tk_unit_vector(&r, v);
        b[0] = 1.0;
        b[1] = a[1] + th * v[0];
        b[2] = a[2] + th * v[1];
        if (k % 4 == 1) {
            tk_unit_vector(&r, a);
            tk_unit_vector(&r, b);
        } /* any angle */
        if (k % 4 == 2)
            for (i = 0; i < 3; ++i) b[i] = -b[i]; /* nearly opposite */
        sa = pow(10.0, tk_range(&r, -150, 150));
        sb = pow(10.0, tk_range(&r, -150, 150));
        for (i = 0; i < 3; ++i) a[i] *= sa, b[i] *= sb;
        ck_assert_int_eq(qc_rotation_between_vectors(a, b, q), QC_OK);
        ck_assert(q[0] >= 0.0);
        ref_arc(a, b, Q);
        e = r128_err_rel_sign(q, Q);
        {
            const r128 ang = 2 * atan2q(r128_norm(Q + 1, 3), Q[0]);
            g = ang < 1e-8Q ? 0 : ang < 1 ? 1 : ang < M_PIq - 1e-3Q ? 2 : 3;
        }
        emax[g] = fmax(emax[g], e);
        ++cnt[g];
        /* R(q) a/|a| = b/|b| */
        qc_rotate(q, a, ra);
        for (i = 0; i < 3; ++i) nb[i] = b[i] / tk_len(b, 3), ra[i] /= tk_len(a, 3);
        ck_assert(tk_dist(ra, nb, 3) < 1e-15);
    }
    printf("shortest arc: max normwise error against quad (u), per angle regime:\n");
    for (k = 0; k < 4; ++k) printf("  %-36s %7ld samples  %.3f\n", name[k], cnt[k], emax[k]);
    fflush(stdout);
    ck_assert(emax[0] <= 2.0);
    for (k = 1; k < 4; ++k) ck_assert(emax[k] <= 2.5);
    /* exactly parallel and opposite */
    {
        double q[4];
        const double a[3] = {0.5, -2.0, 1e-3}, m[3] = {-1.0, 4.0, -2e-3};
        ck_assert_int_eq(qc_rotation_between_vectors(a, (const double[3]){5, -20, 1e-2}, q), QC_OK);
        ck_assert(q[0] == 1.0 && q[1] == 0.0 && q[2] == 0.0 && q[3] == 0.0);
        ck_assert_int_eq(qc_rotation_between_vectors(a, m, q), QC_OK);
        /* half turn about a x e_z / |a x e_z| (z is a's smallest component) */
        ck_assert(q[0] == 0.0);
        ck_assert(fabs(q[1] - (-2.0) / sqrt(4.25)) < 1e-16 &&
                  fabs(q[2] - (-0.5) / sqrt(4.25)) < 1e-16 && q[3] == 0.0);
        ck_assert_int_eq(qc_rotation_between_vectors((const double[3]){0, 0, 0}, m, q),
                         QC_ERR_ZERO_AXIS);
        ck_assert_int_eq(qc_rotation_between_vectors(a, (const double[3]){0, 0, 0}, q),
                         QC_ERR_ZERO_AXIS);
        ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "argument 'b' is the zero vector"));
    }
}
END_TEST

/* ---- Wahba's problem ---------------------------------------------------------------------- */

/* A^-1 of a 3 x 3 matrix (row-major) by cofactors, in quad */
static void inverse3(const r128 *A, r128 *out) {
    r128 c[9], det;
    int i;
    c[0] = A[4] * A[8] - A[5] * A[7];
    c[1] = A[2] * A[7] - A[1] * A[8];
    c[2] = A[1] * A[5] - A[2] * A[4];
    c[3] = A[5] * A[6] - A[3] * A[8];
    c[4] = A[0] * A[8] - A[2] * A[6];
    c[5] = A[2] * A[3] - A[0] * A[5];
    c[6] = A[3] * A[7] - A[4] * A[6];
    c[7] = A[1] * A[6] - A[0] * A[7];
    c[8] = A[0] * A[4] - A[1] * A[3];
    det = A[0] * c[0] + A[1] * c[3] + A[2] * c[6];
    for (i = 0; i < 9; ++i) out[i] = c[i] / det;
}

/* Newton's method in quad on -tr(R(q (+) d)^T B), from q0: the exact minimiser for the exact
 * double data (B = sum w b a^T in quad) */
static void ref_wahba(size_t n, const double *a, const double *b, const double *w, const double *q0,
                      r128 *q) {
    r128 B[9] = {0}, R[9], M[9], H[9], h[3], d[3], e[4], inv[9];
    size_t i;
    int it, j, k, l;
    for (i = 0; i < n; ++i)
        for (j = 0; j < 3; ++j)
            for (k = 0; k < 3; ++k) B[3 * j + k] += (r128)w[i] * b[3 * i + j] * a[3 * i + k];
    r128_load(q, q0, 4);
    for (it = 0; it < 4; ++it) {
        r128_to_matrix(q, R);
        for (j = 0; j < 3; ++j)
            for (k = 0; k < 3; ++k) {
                M[3 * j + k] = 0;
                for (l = 0; l < 3; ++l) M[3 * j + k] += R[3 * l + j] * B[3 * l + k];
            }
        h[0] = M[7] - M[5];
        h[1] = M[2] - M[6];
        h[2] = M[3] - M[1];
        for (j = 0; j < 3; ++j)
            for (k = 0; k < 3; ++k)
                H[3 * j + k] =
                    (j == k ? M[0] + M[4] + M[8] : 0) - (M[3 * j + k] + M[3 * k + j]) / 2;
        inverse3(H, inv);
        for (j = 0; j < 3; ++j) d[j] = inv[3 * j] * h[0] + inv[3 * j + 1] * h[1] + inv[3 * j + 2] * h[2];
        r128_expmap(d, e);
        r128_compose(q, e, q);
        r128_normalize4(q, q);
    }
    r128_canonical(q, q);
}

/* n unit vectors a_i = dir + spread x_i (normalised), b_i = R a_i + noise, weights */
static void make_set(tk_rng *r, size_t n, double spread, double noise, const double *qt, double *a,
                     double *b, double *w) {
    double dir[3], x[3], y[3];
    size_t i;
    int j;
    tk_unit_vector(r, dir);
    for (i = 0; i < n; ++i) {
        tk_unit_vector(r, x);
        for (j = 0; j < 3; ++j) y[j] = dir[j] + spread * x[j];
        for (j = 0; j < 3; ++j) a[3 * i + j] = y[j] / tk_len(y, 3);
        qc_rotate(qt, a + 3 * i, b + 3 * i);
        for (j = 0; j < 3; ++j) b[3 * i + j] += noise * tk_normal(r);
        w[i] = tk_range(r, 0.5, 2.0);
    }
}

static double quad_loss(size_t n, const double *a, const double *b, const double *w,
                        const double *q) {
    r128 Q[4], A[3], Ra[3], s = 0, d;
    size_t i;
    int j;
    r128_load(Q, q, 4);
    for (i = 0; i < n; ++i) {
        r128_load(A, a + 3 * i, 3);
        r128_rotate(Q, A, Ra);
        for (j = 0; j < 3; ++j) d = (r128)b[3 * i + j] - Ra[j], s += (r128)w[i] * d * d / 2;
    }
    return (double)s;
}

START_TEST(test_wahba_accuracy) {
    static const double spreads[] = {1.0, 1e-2, 1e-4, 1e-6};
    tk_rng r = {42};
    int si, k;
    printf(
        "Wahba: max normwise error of q against a quad Newton reference (u), per spread of a\n"
        "nearly collinear set (1 = generic), 10 vectors, noise 1e-3:\n");
    for (si = 0; si < 4; ++si) {
        double emax = 0, lmax = 0;
        for (k = 0; k < 300; ++k) {
            enum { N = 10 };
            double a[3 * N], b[3 * N], w[N], qt[4], q[4], loss, e;
            int32_t unique = -1;
            r128 Q[4];
            tk_unit_quat(&r, qt);
            make_set(&r, N, spreads[si], 1e-3, qt, a, b, w);
            ck_assert_int_eq(qc_align_vectors(N, a, b, w, q, &loss, NULL, &unique, NULL, NULL),
                             QC_OK);
            ck_assert(unique == 1 && q[0] >= 0);
            ref_wahba(N, a, b, w, q, Q);
            e = r128_err_rel_sign(q, Q);
            emax = fmax(emax, e);
            { /* absolute: the residuals b - R a are formed from vectors of size |b|, so the
               * loss carries ~u |b| per residual: |error| <= u sqrt(2 L sum w |b|^2) */
                double L = quad_loss(N, a, b, w, q), sb = 0;
                int i;
                for (i = 0; i < N; ++i) sb += w[i] * tk_len(b + 3 * i, 3) * tk_len(b + 3 * i, 3);
                e = fabs(loss - L) / (0x1p-53 * sqrt(2 * L * sb));
                lmax = fmax(lmax, e);
            }
        }
        printf("  spread %-6g  q: %.3f   loss: %.3f u sqrt(2 L sum w |b|^2)\n", spreads[si], emax,
               lmax);
        ck_assert_msg(emax <= 4.0, "spread %g: error %.3f u", spreads[si], emax);
        ck_assert(lmax <= 4.0);
    }
    fflush(stdout);
}
END_TEST

START_TEST(test_wahba_covariance) {
    enum { N = 6, TRIALS = 3000 };
    tk_rng r = {43};
    const double s = 1e-3, h = 1e-4;
    double a[3 * N], b[3 * N], w[N], qt[4], q[4], cov[9], Hfd[9], Hc[9], S[9] = {0}, C[9] = {0};
    int i, j, k, t;
    size_t fb, nb;
    /* the inverse of cov is the Hessian of L(q (+) d) at d = 0 */
    tk_unit_quat(&r, qt);
    make_set(&r, N, 1.0, 1e-2, qt, a, b, w);
    ck_assert_int_eq(qc_align_vectors(N, a, b, w, q, NULL, cov, NULL, &fb, &nb), QC_OK);
    ck_assert(fb == N && nb == 0);
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            double L[4], dd[3], qq[4];
            int m;
            for (m = 0; m < 4; ++m) {
                dd[0] = dd[1] = dd[2] = 0;
                dd[i] += (m & 1 ? -h : h);
                dd[j] += (m & 2 ? -h : h);
                qc_boxplus(q, dd, qq);
                L[m] = quad_loss(N, a, b, w, qq);
            }
            Hfd[3 * i + j] = (L[0] - L[1] - L[2] + L[3]) / (4 * h * h);
        }
    /* Hc = cov^-1 */
    {
        r128 C9[9], I9[9];
        r128_load(C9, cov, 9);
        inverse3(C9, I9);
        r128_store(Hc, I9, 9);
    }
    for (i = 0; i < 9; ++i)
        ck_assert_msg(fabs(Hc[i] - Hfd[i]) < 1e-5 * (fabs(Hfd[0]) + fabs(Hfd[4]) + fabs(Hfd[8])),
                      "Hessian");
    ck_assert(fabs(cov[1] - cov[3]) < 1e-15 * cov[0]);
    /* Monte Carlo: b_i = R a_i + N(0, s^2 I), w_i = 1/s^2: the sample covariance of
     * d = q_true (-) q (q_true = q (+) d) against the mean of the covariances returned */
    make_set(&r, N, 1.0, 0.0, qt, a, b, w);
    for (i = 0; i < N; ++i) w[i] = 1.0 / (s * s);
    for (t = 0; t < TRIALS; ++t) {
        double bn[3 * N], d[3];
        for (i = 0; i < 3 * N; ++i) bn[i] = b[i] + s * tk_normal(&r);
        ck_assert_int_eq(qc_align_vectors(N, a, bn, w, q, NULL, cov, NULL, NULL, NULL), QC_OK);
        qc_boxminus(qt, q, d);
        for (j = 0; j < 3; ++j)
            for (k = 0; k < 3; ++k)
                S[3 * j + k] += d[j] * d[k] / TRIALS, C[3 * j + k] += cov[3 * j + k] / TRIALS;
    }
    printf(
        "Wahba covariance, Monte Carlo (%d trials, noise %g): sample diag %.4g %.4g %.4g, "
        "returned diag %.4g %.4g %.4g\n",
        TRIALS, s, S[0], S[4], S[8], C[0], C[4], C[8]);
    fflush(stdout);
    for (j = 0; j < 3; ++j) ck_assert(fabs(S[4 * j] / C[4 * j] - 1.0) < 0.12);
    for (j = 0; j < 9; ++j) ck_assert(fabs(S[j] - C[j]) < 0.12 * sqrt(C[0] * C[4]));
}
END_TEST

START_TEST(test_wahba_degenerate_and_rules) {
    tk_rng r = {44};
    double a[3 * 8], b[3 * 8], w[8], q[4], q2[4], cov[9], loss, ref[4], u[3], v[3];
    int32_t unique = -1;
    size_t fb = 9, nb = 9;
    int i, j;
    /* one pair: the shortest arc, not unique, no covariance */
    tk_unit_vector(&r, a);
    tk_unit_vector(&r, b);
    a[0] *= 3;
    w[0] = 2.0;
    ck_assert_int_eq(qc_align_vectors(1, a, b, w, q, &loss, NULL, &unique, &fb, &nb), QC_OK);
    qc_rotation_between_vectors(a, b, ref);
    ck_assert(!memcmp(q, ref, sizeof q) && unique == 0 && fb == 1 && nb == 0);
    tk_fill(q, 4);
    ck_assert_int_eq(qc_align_vectors(1, a, b, w, q, NULL, cov, NULL, NULL, NULL), QC_ERR_DOMAIN);
    ck_assert(tk_untouched(q, 4));
    /* collinear: a_i on one line, b_i on another: the shortest arc between them */
    tk_unit_vector(&r, u);
    tk_unit_vector(&r, v);
    for (i = 0; i < 5; ++i) {
        const double k = (i & 1 ? -1 : 1) * tk_range(&r, 0.5, 2), m = tk_range(&r, 0.5, 2);
        for (j = 0; j < 3; ++j) a[3 * i + j] = k * u[j], b[3 * i + j] = k * m * v[j];
        w[i] = 1.0;
    }
    ck_assert_int_eq(qc_align_vectors(5, a, b, w, q, NULL, NULL, &unique, NULL, NULL), QC_OK);
    qc_rotation_between_vectors(u, v, ref);
    ck_assert(unique == 0 && tk_qdist_sign(q, ref) < 1e-14);
    /* weights 0 and zero vectors take no part (bitwise the same result) */
    for (i = 0; i < 6; ++i) {
        tk_unit_vector(&r, a + 3 * i);
        tk_unit_vector(&r, b + 3 * i);
        w[i] = tk_range(&r, 0.5, 2);
    }
    ck_assert_int_eq(qc_align_vectors(4, a, b, w, q, NULL, NULL, &unique, NULL, NULL), QC_OK);
    ck_assert(unique == 1);
    w[4] = 0.0;
    a[15] = a[16] = a[17] = 0.0;
    ck_assert_int_eq(qc_align_vectors(6, a, b, w, q2, NULL, NULL, NULL, NULL, NULL), QC_OK);
    ck_assert(!memcmp(q, q2, sizeof q));
    /* scales: a by 2^40, b by 2^-70, w by 2^300 give the same rotation bitwise */
    for (i = 0; i < 12; ++i) a[i] = ldexp(a[i], 40), b[i] = ldexp(b[i], -70);
    for (i = 0; i < 4; ++i) w[i] = ldexp(w[i], 300);
    ck_assert_int_eq(qc_align_vectors(4, a, b, w, q2, NULL, NULL, NULL, NULL, NULL), QC_OK);
    ck_assert(!memcmp(q, q2, sizeof q));
    /* bad elements and too few pairs */
    w[2] = -1.0;
    tk_fill(q, 4);
    ck_assert_int_eq(qc_align_vectors(4, a, b, w, q, NULL, NULL, NULL, &fb, &nb),
                     QC_ERR_INVALID_ARGUMENT);
    ck_assert(fb == 2 && nb == 1 && tk_untouched(q, 4));
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "qc_align_vectors: element 2"));
    w[0] = w[1] = w[2] = w[3] = 0.0;
    ck_assert_int_eq(qc_align_vectors(4, a, b, w, q, NULL, NULL, NULL, &fb, &nb),
                     QC_ERR_TOO_FEW_SAMPLES);
    ck_assert(fb == 4 && nb == 0);
    ck_assert_int_eq(qc_align_vectors(0, a, b, w, q, NULL, NULL, NULL, &fb, &nb),
                     QC_ERR_TOO_FEW_SAMPLES);
    ck_assert(tk_untouched(q, 4));
}
END_TEST

START_TEST(test_arc_batch) {
    enum { N = 13 };
    tk_rng r = {45};
    double a[3 * N], b[3 * N], q[4 * N], one[4];
    size_t fb, nb, i;
    for (i = 0; i < 3 * N; ++i) a[i] = tk_normal(&r), b[i] = tk_normal(&r);
    ck_assert_int_eq(qc_rotation_between_vectors_n(N, a, b, q, &fb, &nb), QC_OK);
    for (i = 0; i < N; ++i) {
        qc_rotation_between_vectors(a + 3 * i, b + 3 * i, one);
        ck_assert(!memcmp(one, q + 4 * i, 32));
    }
}
END_TEST

/* Many pairs on every dispatch path: the kernels' blocks and the core's give the same result
 * bitwise (q, loss, cov), within 4 u of the quad reference for a nearly collinear set; pairs that
 * do not count (zero weight, zero vector) and pairs with tiny components (left to the core) in
 * the middle of blocks; bad elements reported alike with nothing written. */
START_TEST(test_wahba_every_path) {
    static const char *const paths[3] = {"portable", "avx2", "avx512"};
    enum { N = 1003 };
    static double a[3 * N], b[3 * N], w[N];
    const char *saved = qc_batch_dispatch_name();
    double qt[4], q[4], loss, cov[9], ref_q[4], ref_loss = 0, ref_cov[9];
    tk_rng r = {44};
    size_t fb, nb, i;
    int p, n_run = 0;
    tk_unit_quat(&r, qt);
    make_set(&r, N, 1e-4, 1e-3, qt, a, b, w);
    for (i = 5; i < N; i += 37) w[i] = 0.0;
    a[3 * 100] = a[3 * 100 + 1] = a[3 * 100 + 2] = 0.0;
    b[3 * 201 + 1] = 1e-200;
    a[3 * 333 + 2] *= 0x1p-700;
    for (p = 0; p < 3; ++p) {
        int32_t ok = 0, unique = -1;
        ck_assert_int_eq(qc_batch_dispatch_supported(paths[p], &ok), QC_OK);
        if (!ok) continue;
        ck_assert_int_eq(qc_batch_set_dispatch(paths[p]), QC_OK);
        fb = nb = 1;
        ck_assert_int_eq(qc_align_vectors(N, a, b, w, q, &loss, cov, &unique, &fb, &nb), QC_OK);
        ck_assert(fb == N && nb == 0 && unique == 1);
        if (n_run == 0) {
            r128 Q[4];
            double e;
            ref_wahba(N, a, b, w, q, Q);
            e = r128_err_rel_sign(q, Q);
            printf("Wahba, %d nearly collinear pairs: %.3f u from the quad reference\n", N, e);
            ck_assert_double_le(e, 4.0);
            memcpy(ref_q, q, sizeof q), memcpy(ref_cov, cov, sizeof cov), ref_loss = loss;
        }
        ck_assert_msg(memcmp(q, ref_q, sizeof q) == 0 && memcmp(cov, ref_cov, sizeof cov) == 0 &&
                          memcmp(&loss, &ref_loss, sizeof loss) == 0,
                      "Wahba differs on %s", paths[p]);
        {
            const double a500 = a[3 * 500], w700 = w[700];
            a[3 * 500] = NAN;
            w[700] = -1.0;
            tk_fill(q, 4);
            ck_assert_int_eq(qc_align_vectors(N, a, b, w, q, NULL, NULL, NULL, &fb, &nb),
                             QC_ERR_NOT_FINITE);
            ck_assert(fb == 500 && nb == 2 && tk_untouched(q, 4));
            a[3 * 500] = a500, w[700] = w700;
        }
        ++n_run;
    }
    ck_assert_int_eq(qc_batch_set_dispatch(saved), QC_OK);
    ck_assert_int_ge(n_run, 1);
    /* tiny data (scaled up by 2^~1000) beside a pair of weight 0 with huge vectors: that pair
     * takes no part (it is not scaled), the result is that of the set without it */
    {
        enum { M = 20 };
        double ta[3 * (M + 1)], tb[3 * (M + 1)], tw[M + 1], q1[4], q2[4];
        int j;
        make_set(&r, M, 1.0, 1e-3, qt, ta, tb, tw);
        for (j = 0; j < 3 * M; ++j) ta[j] *= 1e-300, tb[j] *= 1e-300;
        ck_assert_int_eq(qc_align_vectors(M, ta, tb, tw, q1, NULL, NULL, NULL, NULL, NULL),
                         QC_OK);
        memmove(ta + 3 * 10, ta + 3 * 9, sizeof(double) * 3 * (M - 9));
        memmove(tb + 3 * 10, tb + 3 * 9, sizeof(double) * 3 * (M - 9));
        memmove(tw + 10, tw + 9, sizeof(double) * (M - 9));
        ta[27] = ta[28] = ta[29] = 1e300, tb[27] = tb[28] = tb[29] = -1e300, tw[9] = 0.0;
        ck_assert_int_eq(qc_align_vectors(M + 1, ta, tb, tw, q2, NULL, NULL, NULL, NULL, NULL),
                         QC_OK);
        ck_assert(tk_dist(q1, q2, 4) < 1e-15);
    }
}
END_TEST

int main(void) {
    Suite *s = suite_create("alignment");
    TCase *tc = tcase_create("alignment");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_shortest_arc);
    tcase_add_test(tc, test_wahba_accuracy);
    tcase_add_test(tc, test_wahba_covariance);
    tcase_add_test(tc, test_wahba_degenerate_and_rules);
    tcase_add_test(tc, test_arc_batch);
    tcase_add_test(tc, test_wahba_every_path);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
