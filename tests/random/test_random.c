/* SPDX-License-Identifier: MIT */
/* Random rotations (header section RANDOM).
 * Statistics of 1e6 samples (fewer under QC_TEST_SCALE) at a fixed seed, each against its
 * theoretical law with the statistic and p-value printed: the rotation angle ((theta - sin theta)/pi uniform:
 * Kolmogorov-Smirnov), the axis direction (uniform on the sphere: chi-square over 120
 * equal-area cells), the chordal mean (the mean rotation matrix, 0 for the uniform law:
 * 3 n sum M_ij^2 ~ chi-square(9)); the concentrated variant's error angle (|q (-) mean|/sigma
 * ~ chi(3): Kolmogorov-Smirnov) and mean error (~ chi-square(3)); Shoemake's map of the
 * caller's uniforms (Kolmogorov-Smirnov on 1e5).
 * Reproducibility: the stream is Philox4x32-10 as documented (an independent implementation
 * here, checked against the published known-answer vector) fed to qc_uniform_rotation, bit for
 * bit; element i does not depend on n or on how the stream is split, nor on the thread or the
 * dispatch path. */
#include <check.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>

#include "check_main.h"
#include "testkit.h"

#define PI 3.14159265358979323846

/* ---- an independent Philox4x32-10 (Salmon et al. 2011) ------------------------------------ */
static void philox(uint32_t c[4], uint32_t k0, uint32_t k1) {
    int r;
    for (r = 0; r < 10; ++r) {
        uint64_t p0 = (uint64_t)0xD2511F53u * c[0], p1 = (uint64_t)0xCD9E8D57u * c[2];
        uint32_t n0 = (uint32_t)(p1 >> 32) ^ c[1] ^ k0, n1 = (uint32_t)p1,
                 n2 = (uint32_t)(p0 >> 32) ^ c[3] ^ k1, n3 = (uint32_t)p0;
        c[0] = n0, c[1] = n1, c[2] = n2, c[3] = n3;
        k0 += 0x9E3779B9u;
        k1 += 0xBB67AE85u;
    }
}
static void words(uint64_t seed, uint64_t index, uint32_t block, uint64_t w[2]) {
    uint32_t c[4] = {(uint32_t)index, (uint32_t)(index >> 32), block, 0};
    philox(c, (uint32_t)seed, (uint32_t)(seed >> 32));
    w[0] = c[0] | (uint64_t)c[1] << 32;
    w[1] = c[2] | (uint64_t)c[3] << 32;
}

START_TEST(test_stream_definition) {
    uint32_t c[4] = {0, 0, 0, 0};
    uint64_t i;
    /* Random123's known-answer vector for Philox4x32-10, counter 0 and key 0 */
    philox(c, 0, 0);
    ck_assert(c[0] == 0x6627e8d5u && c[1] == 0xe169c58du && c[2] == 0xbc57ac4cu &&
              c[3] == 0x9b00dbd8u);
    for (i = 0; i < 2000; ++i) {
        const uint64_t seed = 0x243f6a8885a308d3ull ^ (i * 7919u),
                       index = i * 0x9e3779b97f4a7c15ull;
        uint64_t w0[2], w1[2];
        double u[3], q[4], p[4];
        words(seed, index, 0, w0);
        words(seed, index, 1, w1);
        u[0] = (double)(w0[0] >> 11) * 0x1p-53;
        u[1] = (double)(w0[1] >> 11) * 0x1p-53;
        u[2] = (double)(w1[0] >> 11) * 0x1p-53;
        ck_assert_int_eq(qc_uniform_rotation(u, q), QC_OK);
        ck_assert_int_eq(qc_random_rotation(seed, index, p), QC_OK);
        ck_assert_msg(!memcmp(p, q, sizeof q), "element %llu is not Philox + Shoemake",
                      (unsigned long long)i);
        ck_assert(fabs(tk_len(p, 4) - 1.0) < 3e-16);
    }
}
END_TEST

/* ---- reproducibility ----------------------------------------------------------------------- */
enum { NR = 4000 };
typedef struct {
    double *q;
    size_t first, n;
} part;
static void *fill_part(void *arg) {
    part *p = (part *)arg;
    qc_random_rotation_n(p->n, 99, 1000000 + p->first, p->q + 4 * p->first);
    return NULL;
}

START_TEST(test_reproducible) {
    static double whole[4 * NR], split[4 * NR], threaded[4 * NR], path[4 * NR], near[4 * NR],
        one[4];
    const double mean[4] = {0.5, 0.5, -0.5, 0.5};
    pthread_t th[4];
    part parts[4];
    size_t i;
    int t;
    static const char *paths[3] = {"portable", "avx2", "avx512"};
    ck_assert_int_eq(qc_random_rotation_n(NR, 99, 1000000, whole), QC_OK);
    for (i = 0; i < NR; i += 997) {
        qc_random_rotation(99, 1000000 + i, one);
        ck_assert(!memcmp(one, whole + 4 * i, sizeof one));
    }
    /* split into uneven calls */
    qc_random_rotation_n(1, 99, 1000000, split);
    qc_random_rotation_n(1234, 99, 1000001, split + 4);
    qc_random_rotation_n(NR - 1235, 99, 1001235, split + 4 * 1235);
    ck_assert(!memcmp(whole, split, sizeof whole));
    /* four threads filling quarters */
    for (t = 0; t < 4; ++t) {
        parts[t].q = threaded, parts[t].first = (size_t)t * NR / 4, parts[t].n = NR / 4;
        pthread_create(&th[t], NULL, fill_part, &parts[t]);
    }
    for (t = 0; t < 4; ++t) pthread_join(th[t], NULL);
    ck_assert(!memcmp(whole, threaded, sizeof whole));
    /* every dispatch path of this CPU */
    for (t = 0; t < 3; ++t) {
        int32_t ok = 0;
        qc_batch_dispatch_supported(paths[t], &ok);
        if (!ok) continue;
        ck_assert_int_eq(qc_batch_set_dispatch(paths[t]), QC_OK);
        qc_random_rotation_n(NR, 99, 1000000, path);
        ck_assert_msg(!memcmp(whole, path, sizeof whole), "path %s", paths[t]);
    }
    qc_batch_set_dispatch("auto");
    /* the concentrated stream likewise; sigma = 0 gives the mean itself */
    ck_assert_int_eq(qc_random_rotation_near_n(NR, 5, 7, mean, 0.3, near), QC_OK);
    for (i = 0; i < NR; i += 501) {
        qc_random_rotation_near(5, 7 + i, mean, 0.3, one);
        ck_assert(!memcmp(one, near + 4 * i, sizeof one));
    }
    qc_random_rotation_near(5, 7, mean, 0.0, one);
    ck_assert(!memcmp(one, mean, sizeof one));
    /* the index wraps modulo 2^64 */
    qc_random_rotation_n(3, 99, UINT64_MAX, split);
    qc_random_rotation(99, 1, one);
    ck_assert(!memcmp(one, split + 8, sizeof one));
    /* Element 0 of seed 1, pinned: the stream is part of the interface (users keep seeds to
     * reproduce runs), so these bits may never change on any platform or in any release. */
    qc_random_rotation(1, 0, one);
    printf("stream check: qc_random_rotation(1, 0) = [%.17g, %.17g, %.17g, %.17g]\n", one[0],
           one[1], one[2], one[3]);
    fflush(stdout);
    ck_assert(one[0] == -0.058218555498060293 && one[1] == -0.3149607147100027 &&
              one[2] == -0.078198669133636267 && one[3] == 0.94408437977270421);
}
END_TEST

/* ---- statistics ---------------------------------------------------------------------------- */
static int cmp(const void *a, const void *b) {
    const double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}
/* Kolmogorov-Smirnov: D = sup |F_n - F| over sorted values x of F(sample); returns the p-value */
static double ks(double *x, size_t n, double *D) {
    double d = 0, lam, p = 0;
    size_t i;
    int k;
    qsort(x, n, sizeof *x, cmp);
    for (i = 0; i < n; ++i) {
        const double a = (double)(i + 1) / (double)n - x[i], b = x[i] - (double)i / (double)n;
        d = fmax(d, fmax(a, b));
    }
    *D = d;
    lam = (sqrt((double)n) + 0.12 + 0.11 / sqrt((double)n)) * d;
    for (k = 1; k < 100; ++k) p += 2 * (k % 2 ? 1 : -1) * exp(-2.0 * k * k * lam * lam);
    return fmin(1.0, fmax(0.0, p));
}
/* upper tail of chi-square(k) at x: Q(k/2, x/2), the regularised incomplete gamma function by
 * its series (x < a + 1) or continued fraction (Numerical Recipes' forms, written out here) */
static double chi2_p(double x, double k) {
    const double a = k / 2, z = x / 2, lg = lgamma(a);
    int n;
    if (z < a + 1) {
        double s = 1 / a, t = s;
        for (n = 1; n < 10000; ++n) {
            t *= z / (a + n);
            s += t;
            if (t < s * 1e-17) break;
        }
        return 1 - s * exp(-z + a * log(z) - lg);
    } else {
        double b = z + 1 - a, c = 1e300, d = 1 / b, h = d;
        for (n = 1; n < 10000; ++n) {
            const double an = -n * (n - a);
            b += 2;
            d = an * d + b;
            if (fabs(d) < 1e-300) d = 1e-300;
            c = b + an / c;
            if (fabs(c) < 1e-300) c = 1e-300;
            d = 1 / d;
            h *= d * c;
            if (fabs(d * c - 1) < 1e-17) break;
        }
        return exp(-z + a * log(z) - lg) * h;
    }
}

START_TEST(test_uniform_statistics) {
    enum { NZ = 10, NPHI = 12 };
    const size_t N = (size_t)tk_samples(1000000);
    double *q = (double *)malloc(sizeof(double) * 4 * N), *x = (double *)malloc(sizeof(double) * N);
    double D, p, chi = 0, T = 0, M[9] = {0};
    long cells[NZ * NPHI] = {0};
    size_t i;
    int c;
    ck_assert_int_eq(qc_random_rotation_n(N, 20261213u, 0, q), QC_OK);
    for (i = 0; i < N; ++i) {
        const double *e = q + 4 * i;
        const double s = sqrt(e[1] * e[1] + e[2] * e[2] + e[3] * e[3]),
                     th = 2 * atan2(s, fabs(e[0]));
        const double sg = e[0] < 0 ? -1 : 1, uz = sg * e[3] / s, phi = atan2(sg * e[2], sg * e[1]);
        double R[9];
        x[i] = (th - sin(th)) / PI;
        {
            int iz = (int)((uz + 1) / 2 * NZ), ip = (int)((phi + PI) / (2 * PI) * NPHI);
            if (iz == NZ) iz = NZ - 1;
            if (ip == NPHI) ip = NPHI - 1;
            ++cells[iz * NPHI + ip];
        }
        qc_to_matrix(e, R);
        for (c = 0; c < 9; ++c) M[c] += R[c];
    }
    p = ks(x, N, &D);
    printf("uniform rotations, %zu samples, seed 20261213:\n", N);
    printf(
        "  angle law (theta - sin theta)/pi ~ U(0, 1): Kolmogorov-Smirnov D = %.3e, sqrt(n) D = "
        "%.4f, p = %.4f\n",
        D, sqrt((double)N) * D, p);
    ck_assert_msg(p > 0.001, "angle law rejected");
    for (c = 0; c < NZ * NPHI; ++c) {
        const double ex = (double)N / (NZ * NPHI);
        chi += (cells[c] - ex) * (cells[c] - ex) / ex;
    }
    p = chi2_p(chi, NZ * NPHI - 1);
    printf("  axis directions, %d equal-area cells: chi-square = %.2f (%d dof), p = %.4f\n",
           NZ * NPHI, chi, NZ * NPHI - 1, p);
    ck_assert_msg(p > 0.001, "axis law rejected");
    for (c = 0; c < 9; ++c) T += 3.0 * N * (M[c] / N) * (M[c] / N);
    p = chi2_p(T, 9);
    printf(
        "  chordal mean (mean rotation matrix = 0): 3 n sum M_ij^2 = %.3f ~ chi-square(9), p = "
        "%.4f\n",
        T, p);
    ck_assert_msg(p > 0.001, "mean rejected");
    /* Shoemake's map of the caller's uniforms */
    {
        const size_t NU = (size_t)tk_samples(100000);
        tk_rng r = {61};
        double *u = (double *)malloc(sizeof(double) * 3 * NU);
        size_t fb, nb;
        for (i = 0; i < 3 * NU; ++i) u[i] = tk_uniform(&r);
        ck_assert_int_eq(qc_uniform_rotation_n(NU, u, q, &fb, &nb), QC_OK);
        for (i = 0; i < NU; ++i) {
            const double *e = q + 4 * i, s = sqrt(e[1] * e[1] + e[2] * e[2] + e[3] * e[3]),
                         th = 2 * atan2(s, fabs(e[0]));
            x[i] = (th - sin(th)) / PI;
        }
        p = ks(x, NU, &D);
        printf("  qc_uniform_rotation of %zu caller uniforms: angle law D = %.3e, p = %.4f\n", NU,
               D, p);
        ck_assert(p > 0.001);
        u[3] = 1.5;
        ck_assert_int_eq(qc_uniform_rotation_n(NU, u, q, &fb, &nb), QC_ERR_DOMAIN);
        ck_assert(fb == 1 && nb == 1);
        free(u);
    }
    fflush(stdout);
    free(q);
    free(x);
}
END_TEST

START_TEST(test_concentrated_statistics) {
    const size_t N = (size_t)tk_samples(1000000);
    const double sigma = 0.1;
    double mean[4], *q = (double *)malloc(sizeof(double) * 4 * N),
                    *x = (double *)malloc(sizeof(double) * N);
    double m[3] = {0, 0, 0}, D, p, T;
    size_t i;
    tk_rng r = {62};
    tk_unit_quat(&r, mean);
    ck_assert_int_eq(qc_random_rotation_near_n(N, 7, 0, mean, sigma, q), QC_OK);
    for (i = 0; i < N; ++i) {
        double d[3], s;
        qc_boxminus(q + 4 * i, mean, d);
        m[0] += d[0], m[1] += d[1], m[2] += d[2];
        s = tk_len(d, 3) / sigma;
        x[i] = erf(s / sqrt(2.0)) - sqrt(2.0 / PI) * s * exp(-s * s / 2); /* chi(3) CDF */
    }
    p = ks(x, N, &D);
    printf("concentrated rotations mean (+) N(0, sigma^2 I), sigma = %g, %zu samples:\n", sigma, N);
    printf("  |q (-) mean| / sigma ~ chi(3): Kolmogorov-Smirnov D = %.3e, p = %.4f\n", D, p);
    ck_assert(p > 0.001);
    T = (double)N * (m[0] / N * m[0] / N + m[1] / N * m[1] / N + m[2] / N * m[2] / N) /
        (sigma * sigma);
    p = chi2_p(T, 3);
    printf("  mean error: n |mean(q (-) mean)|^2 / sigma^2 = %.3f ~ chi-square(3), p = %.4f\n", T,
           p);
    ck_assert(p > 0.001);
    fflush(stdout);
    {
        double o[4];
        ck_assert_int_eq(qc_random_rotation_near(1, 2, mean, -1.0, o), QC_ERR_INVALID_ARGUMENT);
        ck_assert_int_eq(qc_random_rotation_near(1, 2, (const double[4]){2, 0, 0, 0}, 0.1, o),
                         QC_ERR_NOT_UNIT);
        ck_assert_int_eq(qc_random_rotation_n(1, 1, 2, NULL), QC_ERR_NULL_POINTER);
        ck_assert_int_eq(qc_random_rotation_n(0, 1, 2, NULL), QC_OK);
    }
    free(q);
    free(x);
}
END_TEST

int main(void) {
    Suite *s = suite_create("random");
    TCase *tc = tcase_create("random");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_stream_definition);
    tcase_add_test(tc, test_reproducible);
    tcase_add_test(tc, test_uniform_statistics);
    tcase_add_test(tc, test_concentrated_statistics);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
