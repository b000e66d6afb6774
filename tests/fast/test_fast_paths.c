/* SPDX-License-Identifier: MIT */
/* The fast tier's batch forms against its single-element functions, on every dispatch path the
 * CPU has: per element the same status, and the same result bit for bit where it succeeds
 * (outputs of failing elements untouched); the returned status, first_bad and n_bad those of
 * the first failing element. Inputs: random rotations, rotations off the unit sphere by more
 * than rounding (used as q/|q|) and up to the tolerance, and sprinkled bad elements (NaN, inf,
 * non-unit, zero, overflowing), at every length around the block widths. */
#include <check.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "quatcalc.h"
#include "testkit.h"
#include "check_main.h"

#define NMAX 41

static const char *const k_paths[] = {"portable", "avx2", "avx512"};

/* An element of the input: a rotation, mostly valid; bad ones by kind. */
static void draw_q(tk_rng *g, double q[4]) {
    uint64_t r = tk_next(g) % 32;
    int i;
    tk_unit_quat(g, q);
    if (r == 0) q[1] = NAN;
    else if (r == 1) q[2] = INFINITY;
    else if (r == 2) for (i = 0; i < 4; ++i) q[i] *= 1.5; /* not unit */
    else if (r == 3) for (i = 0; i < 4; ++i) q[i] = 0.0;
    else if (r == 4) for (i = 0; i < 4; ++i) q[i] *= 1.0 + 0.9e-5; /* inside the tolerance */
    else if (r == 5) for (i = 0; i < 4; ++i) q[i] *= 1.0 + 1e-9;   /* used as q/|q| */
    else if (r == 6) for (i = 0; i < 4; ++i) q[i] *= 1e300;        /* compose overflows */
    else if (r == 7) for (i = 0; i < 4; ++i) q[i] *= 1e-300;       /* normalize: scaled */
}
static void draw_v(tk_rng *g, double v[3]) {
    uint64_t r = tk_next(g) % 32;
    int i;
    for (i = 0; i < 3; ++i) v[i] = tk_normal(g) * 3.0;
    if (r == 0) v[0] = NAN;
    else if (r == 1) for (i = 0; i < 3; ++i) v[i] = (i & 1 ? -1 : 1) * 1.7e308; /* overflows */
    else if (r == 2) v[1] = 0x1p24;               /* Exp: the accurate formula */
    else if (r == 3) for (i = 0; i < 3; ++i) v[i] *= 1e-160; /* squares underflow */
    else if (r == 4) v[2] = 1e-300;                /* one tiny component */
    else if (r == 5) for (i = 0; i < 3; ++i) v[i] = 0.0;
}

/* A matrix: a rounded rotation, moved entrywise (both sides of from_matrix's first-order test,
 * up to and beyond the tolerance), a reflection, or non-finite. */
static void draw_m(tk_rng *g, double R[9]) {
    static const double pert[] = {0.0, 0.0, 1e-15, 1e-10, 1e-7, 3e-6, 2e-5, 0.0};
    double q[4], d;
    uint64_t r = tk_next(g) % 32;
    int i;
    tk_unit_quat(g, q);
    ck_assert_int_eq(qc_to_matrix(q, R), QC_OK);
    d = pert[tk_next(g) % 8];
    for (i = 0; i < 9; ++i) R[i] += d * tk_range(g, -1.0, 1.0);
    if (r == 0) R[4] = NAN;
    else if (r == 1) R[8] = -INFINITY;
    else if (r == 2) for (i = 0; i < 3; ++i) R[i] = -R[i];
    else if (r == 3) R[2] = 1e300;
}

static int n_paths_run;

/* One batch call checked against the expected per-element results. */
static void check_batch(const char *fn, const char *path, size_t n, qc_status st,
                        size_t first_bad, size_t n_bad, const double *got, const double *want,
                        const qc_status *est, int k) {
    size_t i, first = n, nb = 0;
    for (i = 0; i < n; ++i) {
        if (est[i] != QC_OK) {
            if (first == n) first = i;
            ++nb;
            ck_assert_msg(tk_untouched(got + k * i, k), "%s (%s): element %zu written", fn, path,
                          i);
        } else {
            ck_assert_msg(memcmp(got + k * i, want + k * i, sizeof(double) * (size_t)k) == 0,
                          "%s (%s, n = %zu): element %zu differs from the single call", fn, path,
                          n, i);
        }
    }
    ck_assert_int_eq(st, first == n ? QC_OK : est[first]);
    ck_assert_uint_eq(first_bad, first);
    ck_assert_uint_eq(n_bad, nb);
}

typedef qc_status (*bin_n)(size_t, const double *, const double *, double *, size_t *,
                           size_t *);
typedef qc_status (*bin_1)(const double *, const double *, double *);
typedef qc_status (*un_n)(size_t, const double *, double *, size_t *, size_t *);
typedef qc_status (*un_1)(const double *, double *);

/* f_n(n, a, b, out) against f(a_i, b_i, out_i); a broadcast when a1, b when b1. */
static void run_binary(const char *fn, const char *path, bin_n f_n, bin_1 f, size_t n,
                       const double *a, int ka, int a1, const double *b, int kb, int b1, int ko) {
    static double got[NMAX * 9], want[NMAX * 9];
    static qc_status est[NMAX];
    size_t i, fb = 12345, nb = 12345;
    qc_status st;
    tk_fill(want, NMAX * 9);
    for (i = 0; i < n; ++i)
        est[i] = f(a + (a1 ? 0 : ka * i), b + (b1 ? 0 : kb * i), want + ko * i);
    tk_fill(got, NMAX * 9);
    st = f_n(n, a, b, got, &fb, &nb);
    check_batch(fn, path, n, st, fb, nb, got, want, est, ko);
}
static void run_unary(const char *fn, const char *path, un_n f_n, un_1 f, size_t n,
                      const double *a, int ka, int ko) {
    static double got[NMAX * 9], want[NMAX * 9];
    static qc_status est[NMAX];
    size_t i, fb = 12345, nb = 12345;
    qc_status st;
    tk_fill(want, NMAX * 9);
    for (i = 0; i < n; ++i) est[i] = f(a + ka * i, want + ko * i);
    tk_fill(got, NMAX * 9);
    st = f_n(n, a, got, &fb, &nb);
    check_batch(fn, path, n, st, fb, nb, got, want, est, ko);
}

/* slerp_n (eta_i) and slerp_n_scalar (one eta) against slerp */
static void run_slerp(const char *path, size_t n, const double *a, const double *b,
                      const double *eta, double eta1) {
    static double got[NMAX * 4], want[NMAX * 4];
    static qc_status est[NMAX];
    size_t i, fb = 12345, nb = 12345;
    qc_status st;
    tk_fill(want, NMAX * 4);
    for (i = 0; i < n; ++i)
        est[i] = qc_fast_slerp(a + 4 * i, b + 4 * i, eta ? eta[i] : eta1, want + 4 * i);
    tk_fill(got, NMAX * 4);
    st = eta ? qc_fast_slerp_n(n, a, b, eta, got, &fb, &nb)
             : qc_fast_slerp_n_scalar(n, a, b, eta1, got, &fb, &nb);
    check_batch(eta ? "slerp_n" : "slerp_n_scalar", path, n, st, fb, nb, got, want, est, 4);
}

START_TEST(test_batch_equals_single_on_every_path) {
    char saved[32];
    size_t p;
    snprintf(saved, sizeof saved, "%s", qc_batch_dispatch_name());
    for (p = 0; p < sizeof k_paths / sizeof *k_paths; ++p) {
        int32_t ok = 0;
        size_t n;
        tk_rng g = {99};
        ck_assert_int_eq(qc_batch_dispatch_supported(k_paths[p], &ok), QC_OK);
        if (!ok) {
            printf("test_fast_paths: path %s not supported here, skipped\n", k_paths[p]);
            continue;
        }
        ck_assert_int_eq(qc_batch_set_dispatch(k_paths[p]), QC_OK);
        ++n_paths_run;
        for (n = 0; n <= NMAX; ++n) {
            static double q[NMAX * 4], q2[NMAX * 4], v[NMAX * 3], m[NMAX * 9];
            double q1[4];
            const char *P = k_paths[p];
            size_t i, rep;
            for (rep = 0; rep < 3; ++rep) {
                for (i = 0; i < n; ++i) {
                    draw_q(&g, q + 4 * i);
                    draw_q(&g, q2 + 4 * i);
                    draw_v(&g, v + 3 * i);
                    draw_m(&g, m + 9 * i);
                }
                draw_q(&g, q1);
                run_binary("compose_n", P, qc_fast_compose_n, qc_fast_compose, n, q, 4, 0, q2,
                           4, 0, 4);
                run_binary("compose_1n", P, qc_fast_compose_1n, qc_fast_compose, n, q1, 4, 1,
                           q2, 4, 0, 4);
                run_binary("compose_n1", P, qc_fast_compose_n1, qc_fast_compose, n, q, 4, 0, q1,
                           4, 1, 4);
                run_binary("between_n", P, qc_fast_between_n, qc_fast_between, n, q, 4, 0, q2,
                           4, 0, 4);
                run_binary("rotate_n", P, qc_fast_rotate_n, qc_fast_rotate, n, q, 4, 0, v, 3,
                           0, 3);
                run_binary("rotate_1n", P, qc_fast_rotate_1n, qc_fast_rotate, n, q1, 4, 1, v,
                           3, 0, 3);
                run_binary("rotate_inverse_n", P, qc_fast_rotate_inverse_n,
                           qc_fast_rotate_inverse, n, q, 4, 0, v, 3, 0, 3);
                run_binary("rotate_inverse_1n", P, qc_fast_rotate_inverse_1n,
                           qc_fast_rotate_inverse, n, q1, 4, 1, v, 3, 0, 3);
                run_unary("to_matrix_n", P, qc_fast_to_matrix_n, qc_fast_to_matrix, n, q, 4, 9);
                run_unary("normalize_n", P, qc_fast_normalize_n, qc_fast_normalize, n, q, 4, 4);
                run_unary("expmap_n", P, qc_fast_expmap_n, qc_fast_expmap, n, v, 3, 4);
                run_unary("logmap_n", P, qc_fast_logmap_n, qc_fast_logmap, n, q, 4, 3);
                run_binary("boxplus_n", P, qc_fast_boxplus_n, qc_fast_boxplus, n, q, 4, 0, v, 3,
                           0, 4);
                run_binary("boxminus_n", P, qc_fast_boxminus_n, qc_fast_boxminus, n, q, 4, 0, q2,
                           4, 0, 3);
                {
                    static double eta[NMAX];
                    static const double special[] = {0.0, 1.0, -0.5, 2.5, 0x1p21, NAN, 1e6};
                    for (i = 0; i < n; ++i) {
                        uint64_t k = tk_next(&g) % 16;
                        eta[i] = k < 7 ? special[k] : tk_range(&g, -0.5, 1.5);
                    }
                    run_slerp(P, n, q, q2, eta, 0.0);
                    run_slerp(P, n, q, q2, NULL, eta[0]);
                    run_slerp(P, n, q, q2, NULL, 0.3);
                }
                run_unary("from_matrix_n", P, qc_fast_from_matrix_n, qc_fast_from_matrix, n, m, 9,
                          4);
            }
        }
    }
    ck_assert_int_eq(qc_batch_set_dispatch(saved), QC_OK);
    ck_assert_int_ge(n_paths_run, 1);
}
END_TEST

/* A single call gives the same status and bits on every path (qc_fast_compose has a
 * one-vector form on the SIMD paths): each path's results against the portable path's. */
START_TEST(test_single_same_on_every_path) {
    enum { M = 2000 };
    static double q[M][4], p[M][4], want[M][4], got[M][4];
    static qc_status st[M];
    char saved[32];
    size_t k, i;
    tk_rng g = {123};
    snprintf(saved, sizeof saved, "%s", qc_batch_dispatch_name());
    for (i = 0; i < M; ++i) {
        draw_q(&g, q[i]);
        draw_q(&g, p[i]);
        if (i % 7 == 0) p[i][i % 4] = -0.0; /* signed zeros */
    }
    for (k = 0; k < sizeof k_paths / sizeof *k_paths; ++k) {
        int32_t ok = 0;
        ck_assert_int_eq(qc_batch_dispatch_supported(k_paths[k], &ok), QC_OK);
        if (!ok) continue;
        ck_assert_int_eq(qc_batch_set_dispatch(k_paths[k]), QC_OK);
        tk_fill(&got[0][0], 4 * M);
        for (i = 0; i < M; ++i) {
            qc_status s = qc_fast_compose(q[i], p[i], k == 0 ? want[i] : got[i]);
            if (k == 0) st[i] = s;
            else ck_assert_int_eq(s, st[i]);
        }
        if (k > 0)
            for (i = 0; i < M; ++i)
                ck_assert_msg(st[i] != QC_OK ? tk_untouched(got[i], 4)
                                             : memcmp(got[i], want[i], sizeof want[i]) == 0,
                              "compose (%s): element %zu differs from the portable path's",
                              k_paths[k], i);
    }
    ck_assert_int_eq(qc_batch_set_dispatch(saved), QC_OK);
}
END_TEST

/* In-place use (out the same array as an input of the same shape) gives the same results. */
START_TEST(test_in_place) {
    tk_rng g = {5};
    double q[4 * 9], p[4 * 9], w[4 * 9];
    size_t i;
    for (i = 0; i < 9; ++i) {
        tk_unit_quat(&g, q + 4 * i);
        tk_unit_quat(&g, p + 4 * i);
    }
    ck_assert_int_eq(qc_fast_compose_n(9, q, p, w, NULL, NULL), QC_OK);
    ck_assert_int_eq(qc_fast_compose_n(9, q, p, q, NULL, NULL), QC_OK);
    ck_assert_mem_eq(q, w, sizeof w);
}
END_TEST

/* The single-element checks: statuses, untouched outputs, and a result that is a rotation. */
START_TEST(test_single_contract) {
    double q[4] = {1, 0, 0, 0}, bad[4] = {2, 0, 0, 0}, v[3] = {1, 2, 3}, out[9];
    double nan4[4] = {NAN, 0, 0, 0};
    tk_fill(out, 9);
    ck_assert_int_eq(qc_fast_compose(NULL, q, out), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_fast_compose(nan4, q, out), QC_ERR_NOT_FINITE);
    ck_assert_int_eq(qc_fast_rotate(bad, v, out), QC_ERR_NOT_UNIT);
    ck_assert_int_eq(qc_fast_rotate_inverse(q, v, NULL), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_fast_to_matrix(bad, out), QC_ERR_NOT_UNIT);
    ck_assert_int_eq(qc_fast_between(q, bad, out), QC_ERR_NOT_UNIT);
    ck_assert_int_eq(qc_fast_normalize((double[4]){0, 0, 0, 0}, out), QC_ERR_ZERO_QUATERNION);
    {
        double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        R[4] = NAN;
        ck_assert_int_eq(qc_fast_from_matrix(R, out), QC_ERR_NOT_FINITE);
        R[4] = -1; /* a reflection */
        ck_assert_int_eq(qc_fast_from_matrix(R, out), QC_ERR_NOT_ROTATION);
        R[4] = 1.001;
        ck_assert_int_eq(qc_fast_from_matrix(R, out), QC_ERR_NOT_ROTATION);
        ck_assert_int_eq(qc_fast_from_matrix(R, NULL), QC_ERR_NULL_POINTER);
    }
    ck_assert(tk_untouched(out, 9));
    {
        double big[4] = {1e300, 1e300, 0, 0};
        ck_assert_int_eq(qc_fast_compose(big, big, out), QC_ERR_OVERFLOW);
        ck_assert(tk_untouched(out, 9));
    }
    /* the identity rotates exactly; a quarter turn about z maps x to y */
    ck_assert_int_eq(qc_fast_rotate(q, v, out), QC_OK);
    ck_assert(out[0] == 1 && out[1] == 2 && out[2] == 3);
    {
        const double s = sqrt(0.5), qz[4] = {s, 0, 0, s}, x[3] = {1, 0, 0};
        ck_assert_int_eq(qc_fast_rotate(qz, x, out), QC_OK);
        ck_assert(fabs(out[0]) < 4 * TK_U && fabs(out[1] - 1) < 4 * TK_U && out[2] == 0);
    }
}
END_TEST

/* SLERP's conventions: eta = 0 gives q1 and eta = 1 the nearer sign of q2, bit for bit; at
 * exactly 180 degrees apart the accurate function's geodesic. */
START_TEST(test_slerp_contract) {
    tk_rng g = {11};
    int k, i;
    for (k = 0; k < 100; ++k) {
        double a[4], b[4], o[4], r[4], nb[4];
        tk_unit_quat(&g, a);
        tk_unit_quat(&g, b);
        ck_assert_int_eq(qc_fast_slerp(a, b, 0.0, o), QC_OK);
        ck_assert_mem_eq(o, a, sizeof o);
        ck_assert_int_eq(qc_fast_slerp(a, b, 1.0, o), QC_OK);
        ck_assert_int_eq(qc_slerp(a, b, 1.0, r), QC_OK);
        ck_assert_mem_eq(o, r, sizeof o);
        for (i = 0; i < 4; ++i) nb[i] = -b[i];
        ck_assert_int_eq(qc_fast_slerp(a, nb, 1.0, o), QC_OK);
        ck_assert_mem_eq(o, r, sizeof o);
    }
    {
        const double one[4] = {1, 0, 0, 0}, y[4] = {0, 0, -1, 0}, z[4] = {0, 0, 0, 1};
        double o[4], r[4];
        ck_assert_int_eq(qc_fast_slerp(one, y, 0.5, o), QC_OK);
        ck_assert_int_eq(qc_slerp(one, y, 0.5, r), QC_OK);
        for (i = 0; i < 4; ++i) ck_assert(fabs(o[i] - r[i]) <= 4 * TK_U);
        ck_assert_int_eq(qc_fast_slerp(z, y, 0.25, o), QC_OK);
        ck_assert_int_eq(qc_slerp(z, y, 0.25, r), QC_OK);
        for (i = 0; i < 4; ++i) ck_assert(fabs(o[i] - r[i]) <= 4 * TK_U);
        ck_assert_int_eq(qc_fast_slerp(one, y, NAN, o), QC_ERR_NOT_FINITE);
        ck_assert_int_eq(qc_fast_slerp_n(2, one, one, NULL, o, NULL, NULL), QC_ERR_NULL_POINTER);
    }
}
END_TEST

int main(void) {
    Suite *s = suite_create("fast_paths");
    TCase *tc = tcase_create("paths");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_batch_equals_single_on_every_path);
    tcase_add_test(tc, test_single_same_on_every_path);
    tcase_add_test(tc, test_in_place);
    tcase_add_test(tc, test_single_contract);
    tcase_add_test(tc, test_slerp_contract);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
