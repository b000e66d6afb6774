/* SPDX-License-Identifier: MIT */
/* Huge angles: every function that takes sin and cos of a user's angle, from |angle| = 4 up to
 * 1e300 (log-uniform), against MPFR at 2600 bits computed from the exact double inputs (|v|^2
 * of doubles up to 1e300 is exact at that precision, and its square root is then good to far
 * more than the 2^-60 of an angle that sin and cos need). Maximum normwise relative error in
 * units of u = 2^-53; the bounds are docs/circle.md's. The batch forms and the fast tier (which
 * takes the accurate formula beyond 2^24) must give the single accurate call's bits.
 *
 * Vectors: a random direction scaled to the magnitude; every third one with a component scaled
 * down by up to 1e-20 (it then matters to |v| only below its rounding), every fifth one along
 * a coordinate axis. */
#include <check.h>
#include <float.h>
#include <math.h>
#include <mpfr.h>
#include <stdio.h>
#include <string.h>

#include "quatcalc.h"
#include "testkit.h"
#include "check_main.h"

#define PREC 2600
#define U 0x1p-53
#define NS 400 /* samples per function (tk_samples scales them) */

static double huge_magnitude(tk_rng *r) { return exp(tk_range(r, log(4.0), log(1e300))); }

static void huge_vector(tk_rng *r, long i, double v[3]) {
    const double m = huge_magnitude(r);
    int k;
    tk_unit_vector(r, v);
    if (i % 3 == 0) v[i % 2] *= exp(tk_range(r, log(1e-20), 0.0));
    if (i % 5 == 0) {
        v[0] = v[1] = v[2] = 0.0;
        v[i % 3] = i % 2 ? -1.0 : 1.0;
    }
    for (k = 0; k < 3; ++k) v[k] *= m;
}

/* normwise relative error of x against the MPFR values ref (n components), in u */
static double err_u(const double *x, mpfr_t *ref, int n) {
    double num = 0.0, den = 0.0, d;
    int i;
    for (i = 0; i < n; ++i) {
        d = x[i] - mpfr_get_d(ref[i], MPFR_RNDN);
        num += d * d;
        den += mpfr_get_d(ref[i], MPFR_RNDN) * mpfr_get_d(ref[i], MPFR_RNDN);
    }
    return sqrt(num / den) / U;
}
/* the same, insensitive to the sign of a quaternion */
static double err_sign_u(const double *x, mpfr_t *ref) {
    double m[4];
    int i;
    for (i = 0; i < 4; ++i) m[i] = -x[i];
    return fmin(err_u(x, ref, 4), err_u(m, ref, 4));
}

/* q = [cos h, sin(h) half a/h], h = half |a| (eq. 6 for the pure quaternion half a; Exp(v) is
 * half = 1/2) */
static void mp_exp_pure(const double a[3], double half, mpfr_t q[4]) {
    mpfr_t s, t, sn;
    int i;
    mpfr_inits2(PREC, s, t, sn, (mpfr_ptr)0);
    mpfr_set_zero(s, 1);
    for (i = 0; i < 3; ++i) {
        mpfr_set_d(t, a[i], MPFR_RNDN);
        mpfr_sqr(t, t, MPFR_RNDN);
        mpfr_add(s, s, t, MPFR_RNDN);
    }
    mpfr_sqrt(s, s, MPFR_RNDN);
    mpfr_mul_d(s, s, half, MPFR_RNDN); /* the angle */
    mpfr_sin_cos(sn, q[0], s, MPFR_RNDN);
    for (i = 0; i < 3; ++i) {
        mpfr_set_d(t, a[i], MPFR_RNDN);
        mpfr_mul_d(t, t, half, MPFR_RNDN);
        mpfr_mul(t, t, sn, MPFR_RNDN);
        mpfr_div(q[i + 1], t, s, MPFR_RNDN);
    }
    mpfr_clears(s, t, sn, (mpfr_ptr)0);
}
/* r = p q (eq. 3); r must not alias p or q */
static void mp_mul(mpfr_t *p, mpfr_t *q, mpfr_t *r) {
    static const int sg[4][4] = {{1, -1, -1, -1}, {1, 1, 1, -1}, {1, 1, 1, -1}, {1, 1, 1, -1}};
    static const int ip[4][4] = {{0, 1, 2, 3}, {0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}};
    static const int iq[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 0, 1, 3}, {3, 0, 2, 1}};
    mpfr_t t;
    int i, k;
    mpfr_init2(t, PREC);
    for (i = 0; i < 4; ++i) {
        mpfr_set_zero(r[i], 1);
        for (k = 0; k < 4; ++k) {
            mpfr_mul(t, p[ip[i][k]], q[iq[i][k]], MPFR_RNDN);
            if (sg[i][k] > 0)
                mpfr_add(r[i], r[i], t, MPFR_RNDN);
            else
                mpfr_sub(r[i], r[i], t, MPFR_RNDN);
        }
    }
    mpfr_clear(t);
}
static void mp_init(mpfr_t *x, int n) {
    int i;
    for (i = 0; i < n; ++i) mpfr_init2(x[i], PREC);
}
static void mp_clear(mpfr_t *x, int n) {
    int i;
    for (i = 0; i < n; ++i) mpfr_clear(x[i]);
}
static void mp_set(mpfr_t *x, const double *d, int n) {
    int i;
    for (i = 0; i < n; ++i) mpfr_set_d(x[i], d[i], MPFR_RNDN);
}
static int bits_equal(const double *a, const double *b, int n) {
    return memcmp(a, b, (size_t)n * sizeof *a) == 0;
}

/* prints and asserts a function's maximum error */
static void report(const char *name, double worst, double bound, long n) {
    printf("huge angles: %s max %.3f u (%ld samples)\n", name, worst, n);
    ck_assert_msg(worst <= bound, "%s %.3f u > %.2f u", name, worst, bound);
}

/* Exp(v): qc_expmap within 1.25 u; qc_expmap_n, qc_fast_expmap (beyond its range) and
 * qc_fast_expmap_n bit for bit the same */
START_TEST(test_expmap_huge) {
    tk_rng r = {9101};
    const long n = tk_samples(NS);
    double worst = 0.0, v[3], q[4], b[4], f[4], fb[4];
    mpfr_t ref[4];
    long i;
    mp_init(ref, 4);
    for (i = 0; i < n; ++i) {
        huge_vector(&r, i, v);
        ck_assert_int_eq(qc_expmap(v, q), QC_OK);
        mp_exp_pure(v, 0.5, ref);
        worst = fmax(worst, err_u(q, ref, 4));
        ck_assert_int_eq(qc_expmap_n(1, v, b, NULL, NULL), QC_OK);
        ck_assert(bits_equal(q, b, 4));
        if (fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2]))) >= 0x1p24) {
            ck_assert_int_eq(qc_fast_expmap(v, f), QC_OK);
            ck_assert_int_eq(qc_fast_expmap_n(1, v, fb, NULL, NULL), QC_OK);
            ck_assert(bits_equal(q, f, 4));
            ck_assert(bits_equal(q, fb, 4));
        }
    }
    {
        /* the largest: |v|^2 far beyond the doubles */
        const double big[3] = {DBL_MAX, -DBL_MAX, 0x1.8p1023};
        ck_assert_int_eq(qc_expmap(big, q), QC_OK);
        mp_exp_pure(big, 0.5, ref);
        worst = fmax(worst, err_u(q, ref, 4));
    }
    mp_clear(ref, 4);
    report("qc_expmap", worst, 1.25, n);
}
END_TEST

/* Exp of a general quaternion (eq. 6): e^w [cos |qv|, sin |qv| qv/|qv|], within 2.5 u (libm's
 * e^w and the product with it add their roundings) */
START_TEST(test_exp_huge) {
    tk_rng r = {9102};
    const long n = tk_samples(NS);
    double worst = 0.0, q[4], o[4];
    mpfr_t ref[4], e;
    long i;
    int k;
    mp_init(ref, 4);
    mpfr_init2(e, PREC);
    for (i = 0; i < n; ++i) {
        q[0] = tk_range(&r, -2.0, 2.0);
        huge_vector(&r, i, q + 1);
        ck_assert_int_eq(qc_exp(q, o), QC_OK);
        mp_exp_pure(q + 1, 1.0, ref);
        mpfr_set_d(e, q[0], MPFR_RNDN);
        mpfr_exp(e, e, MPFR_RNDN);
        for (k = 0; k < 4; ++k) mpfr_mul(ref[k], ref[k], e, MPFR_RNDN);
        worst = fmax(worst, err_u(o, ref, 4));
    }
    mp_clear(ref, 4);
    mpfr_clear(e);
    report("qc_exp", worst, 2.5, n);
}
END_TEST

/* q (+) v = q Exp(v) (eq. 32) within 2 u for unit q (the bound docs/circle.md asserts below
 * 2^24); the batch form and the fast tier (beyond its range) bit for bit the same */
START_TEST(test_boxplus_huge) {
    tk_rng r = {9103};
    const long n = tk_samples(NS);
    double worst = 0.0, q[4], v[3], o[4], b[4], f[4], fb[4];
    mpfr_t e[4], p[4], ref[4];
    long i;
    mp_init(e, 4);
    mp_init(p, 4);
    mp_init(ref, 4);
    for (i = 0; i < n; ++i) {
        tk_unit_quat(&r, q);
        huge_vector(&r, i, v);
        ck_assert_int_eq(qc_boxplus(q, v, o), QC_OK);
        mp_exp_pure(v, 0.5, e);
        mp_set(p, q, 4);
        mp_mul(p, e, ref);
        worst = fmax(worst, err_u(o, ref, 4));
        ck_assert_int_eq(qc_boxplus_n(1, q, v, b, NULL, NULL), QC_OK);
        ck_assert(bits_equal(o, b, 4));
        if (fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2]))) >= 0x1p24) {
            ck_assert_int_eq(qc_fast_boxplus(q, v, f), QC_OK);
            ck_assert_int_eq(qc_fast_boxplus_n(1, q, v, fb, NULL, NULL), QC_OK);
            ck_assert(bits_equal(o, f, 4));
            ck_assert(bits_equal(o, fb, 4));
        }
    }
    mp_clear(e, 4);
    mp_clear(p, 4);
    mp_clear(ref, 4);
    report("qc_boxplus", worst, 2.0, n);
}
END_TEST

/* eq. 15: [cos(angle/2), sin(angle/2) axis/|axis|] within 2.5 u (the rounded unit axis times the
 * rounded sine, as below 2^24) */
START_TEST(test_axis_angle_huge) {
    tk_rng r = {9104};
    const long n = tk_samples(NS);
    double worst = 0.0, axis[3], a0[3], angle, q[4];
    mpfr_t ref[4];
    long i;
    int k;
    mp_init(ref, 4);
    for (i = 0; i < n; ++i) {
        tk_unit_vector(&r, axis);
        angle = huge_magnitude(&r) * (i % 2 ? -1.0 : 1.0);
        ck_assert_int_eq(qc_from_axis_angle(axis, angle, q), QC_OK);
        /* the reference through mp_exp_pure of the axis scaled to the angle's length */
        for (k = 0; k < 3; ++k) a0[k] = 0.0;
        a0[0] = angle;
        mp_exp_pure(a0, 0.5, ref); /* [cos, sin, 0, 0] of angle/2 */
        mpfr_set(ref[3], ref[1], MPFR_RNDN);
        {
            mpfr_t nrm, t;
            mpfr_inits2(PREC, nrm, t, (mpfr_ptr)0);
            mpfr_set_zero(nrm, 1);
            for (k = 0; k < 3; ++k) {
                mpfr_set_d(t, axis[k], MPFR_RNDN);
                mpfr_sqr(t, t, MPFR_RNDN);
                mpfr_add(nrm, nrm, t, MPFR_RNDN);
            }
            mpfr_sqrt(nrm, nrm, MPFR_RNDN);
            for (k = 0; k < 3; ++k) {
                mpfr_set_d(t, axis[k], MPFR_RNDN);
                mpfr_mul(t, t, ref[3], MPFR_RNDN);
                mpfr_div(ref[k + 1], t, nrm, MPFR_RNDN);
            }
            mpfr_clears(nrm, t, (mpfr_ptr)0);
        }
        worst = fmax(worst, err_u(q, ref, 4));
    }
    mp_clear(ref, 4);
    report("qc_from_axis_angle", worst, 2.5, n);
}
END_TEST

/* qc_from_euler (all 24 conventions) within 2 u, sign-insensitive, with every angle huge or
 * one of them small; qc_from_euler_n bit for bit the same */
START_TEST(test_euler_huge) {
    static const int axes[12][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0},
                                    {0, 1, 0}, {0, 2, 0}, {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2}};
    tk_rng r = {9105};
    const long n = tk_samples(NS);
    double worst = 0.0, t[3], q[4], b[4], a0[3] = {0.0, 0.0, 0.0};
    mpfr_t f[3][4], acc[4], tmp[4];
    long i;
    int j, k, code, ord[3];
    for (j = 0; j < 3; ++j) mp_init(f[j], 4);
    mp_init(acc, 4);
    mp_init(tmp, 4);
    for (i = 0; i < n; ++i) {
        code = (int)(i % 24);
        for (j = 0; j < 3; ++j) t[j] = huge_magnitude(&r) * (tk_uniform(&r) < 0.5 ? -1.0 : 1.0);
        if (i % 4 == 1) t[i % 3] = tk_range(&r, -3.0, 3.0);
        ck_assert_int_eq(qc_from_euler(code, t, q), QC_OK);
        ck_assert_int_eq(qc_from_euler_n(1, code, t, b, NULL, NULL), QC_OK);
        ck_assert(bits_equal(q, b, 4));
        for (j = 0; j < 3; ++j) {
            mpfr_t c[4];
            mp_init(c, 4);
            a0[0] = t[j];
            mp_exp_pure(a0, 0.5, c); /* [cos(t/2), sin(t/2), 0, 0] */
            for (k = 0; k < 4; ++k) mpfr_set_zero(f[j][k], 1);
            mpfr_set(f[j][0], c[0], MPFR_RNDN);
            mpfr_set(f[j][1 + axes[code % 12][j]], c[1], MPFR_RNDN);
            mp_clear(c, 4);
        }
        for (j = 0; j < 3; ++j) ord[j] = code >= 12 ? 2 - j : j;
        mp_mul(f[ord[0]], f[ord[1]], tmp);
        mp_mul(tmp, f[ord[2]], acc);
        worst = fmax(worst, err_sign_u(q, acc));
    }
    for (j = 0; j < 3; ++j) mp_clear(f[j], 4);
    mp_clear(acc, 4);
    mp_clear(tmp, 4);
    report("qc_from_euler", worst, 2.0, n);
}
END_TEST

int main(void) {
    Suite *s = suite_create("huge_angles");
    TCase *tc = tcase_create("huge");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_expmap_huge);
    tcase_add_test(tc, test_exp_huge);
    tcase_add_test(tc, test_boxplus_huge);
    tcase_add_test(tc, test_axis_angle_huge);
    tcase_add_test(tc, test_euler_huge);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
