/* SPDX-License-Identifier: MIT */
/* Integration of body angular velocity (qc_integrate_samples, qc_integrate_step,
 * qc_integrate_rate_fn). The classic strapdown coning benchmark (half-angle 10 degrees, 1 Hz,
 * 10 s) against its closed-form attitude q(t) = Exp(beta [cos Wt, sin Wt, 0]): the error after
 * 10 s per method at 50..800 Hz is printed as a table and the fitted orders asserted. The body
 * rate is worked out by hand: omega = W [-sin b sin Wt, sin b cos Wt, -(1 - cos b)]. */
#include <check.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "testkit.h"
#include "timekit.h"
#include "check_main.h"

static const double kBeta = 10.0 * M_PI / 180.0, kOm = 2.0 * M_PI * 1.0, kT = 10.0;

static void coning_q(double t, double q[4]) {
    q[0] = cos(0.5 * kBeta); q[1] = sin(0.5 * kBeta) * cos(kOm * t);
    q[2] = sin(0.5 * kBeta) * sin(kOm * t); q[3] = 0.0;
}
static void coning_w(double t, double w[3]) {
    w[0] = -kOm * sin(kBeta) * sin(kOm * t);
    w[1] = kOm * sin(kBeta) * cos(kOm * t);
    w[2] = -kOm * (1.0 - cos(kBeta));
}
static int32_t coning_cb(double t, void *user, double w[3]) {
    if (user) ++*(long *)user;
    coning_w(t, w);
    return 0;
}

/* attitude error in radians after kT seconds of sampled integration at `rate` Hz; *max_err the
 * largest error over all samples, *norm_dev the final | |q| - 1 | */
static double sampled_error(int method, int rate, double *max_err, double *norm_dev) {
    const size_t n = (size_t)(rate * kT) + 1;
    double *t = malloc(n * sizeof *t), *w = malloc(3 * n * sizeof *w), *q = malloc(4 * n * sizeof *q);
    double q0[4], qt[4], e;
    size_t i;
    for (i = 0; i < n; ++i) { t[i] = (double)i / rate; coning_w(t[i], w + 3 * i); }
    coning_q(0.0, q0);
    ck_assert_int_eq(qc_integrate_samples(t, w, n, q0, method, q), QC_OK);
    *max_err = 0.0;
    for (i = 0; i < n; ++i) {
        coning_q(t[i], qt);
        *max_err = fmax(*max_err, tq_angle(q + 4 * i, qt));
    }
    coning_q(t[n - 1], qt);
    e = tq_angle(q + 4 * (n - 1), qt);
    *norm_dev = fabs(tk_len(q + 4 * (n - 1), 4) - 1.0);
    free(t); free(w); free(q);
    return e;
}

static double callback_error(int rate, size_t *steps) {
    double q0[4], q1[4], qt[4];
    coning_q(0.0, q0);
    ck_assert_int_eq(qc_integrate_rate_fn(coning_cb, NULL, q0, 0.0, kT, (size_t)(rate * kT), 0.0, q1, steps), QC_OK);
    coning_q(kT, qt);
    return tq_angle(q1, qt);
}

/* Nominal orders: ZOH 1, trapezoid 2, coning-corrected 2, Magnus-4 4. The error at exactly 10 s
 * (a whole number of coning periods) is asserted with these, except ZOH: its O(h) error comes
 * from the per-step defects h^2/2 omega'(t_k), whose sum telescopes to about
 * h/2 (omega(t) - omega(0)) on this motion and so vanishes after whole periods (see
 * docs/coning_error.png): the 10 s error of ZOH is O(h^2). Its order 1 shows in the largest
 * error over the run, which is asserted for every method. */
START_TEST(test_coning_table_and_orders) {
    static const int rates[5] = {50, 100, 200, 400, 800};
    static const char *names[5] = {"ZOH (eq. 45)", "trapezoid", "coning-corrected", "Magnus-4 (samples)",
                                   "Magnus-4 (callback)"};
    static const double nominal[5] = {1, 2, 2, 4, 4}, nominal_at_10s[5] = {2, 2, 2, 4, 4};
    double e[5][5], emax[5][5], h[5];
    int m, k;
    for (k = 0; k < 5; ++k) {
        h[k] = 1.0 / rates[k];
        for (m = 0; m < 4; ++m) {
            double nd;
            e[m][k] = sampled_error(m, rates[k], &emax[m][k], &nd);
            /* composition with Exp keeps |q| = 1 to rounding (no renormalisation): at most an
             * ulp of drift per step */
            ck_assert_double_le(nd, rates[k] * kT * 0x1p-52);
        }
        {
            size_t steps = 0;
            e[4][k] = emax[4][k] = callback_error(rates[k], &steps);
            ck_assert_uint_eq(steps, (size_t)(rates[k] * kT));
        }
    }
    printf("coning 10 deg, 1 Hz, 10 s: attitude error [rad] after 10 s; fitted orders at 10 s and of the max over t\n");
    printf("%-20s %9s %9s %9s %9s %9s  p(10s) p(max)\n", "method", "50 Hz", "100 Hz", "200 Hz", "400 Hz", "800 Hz");
    for (m = 0; m < 5; ++m) {
        int used, used_max;
        /* round-off floor: ~ sqrt(steps) * 1e-16, far below 1e-12 for 8000 steps */
        const double p = tk_fit_order(h, e[m], 5, 1e-12, &used);
        const double pm = tk_fit_order(h, emax[m], 5, 1e-12, &used_max);
        printf("%-20s", names[m]);
        for (k = 0; k < 5; ++k) printf(" %9.3e", e[m][k]);
        printf("  %6.3f %6.3f\n", p, pm);
        ck_assert_int_ge(used, 3);
        ck_assert_int_ge(used_max, 3);
        ck_assert_double_le(fabs(p - nominal_at_10s[m]), 0.2);
        ck_assert_double_le(fabs(pm - nominal[m]), 0.2);
    }
}
END_TEST

START_TEST(test_step_formulas) {
    /* q1 = q0 (+) Phi with Phi written out here for each method */
    const double q0[4] = {0.9, 0.3, -0.1, 0.3}, w0[3] = {0.4, -1.2, 2.0}, w1[3] = {1.1, 0.3, 1.7}, dt = 0.05;
    double qn[4], q1[4], c[3], phi[3], ref[4];
    int m, i;
    double n = tk_len(q0, 4);
    for (i = 0; i < 4; ++i) qn[i] = q0[i] / n;
    for (m = 0; m < 3; ++m) {
        double q0u[4];
        memcpy(q0u, qn, sizeof qn);
        tq_cross(w0, w1, c);
        for (i = 0; i < 3; ++i) {
            if (m == QC_INTEGRATE_ZOH) phi[i] = dt * w0[i];
            else phi[i] = 0.5 * dt * (w0[i] + w1[i]) + (m == QC_INTEGRATE_CONING ? dt * dt / 12.0 * c[i] : 0.0);
        }
        tq_plus(q0u, phi, ref);
        ck_assert_int_eq(qc_integrate_step(q0u, w0, w1, dt, m, q1, NULL, NULL, NULL), QC_OK);
        ck_assert_double_le(tk_dist(q1, ref, 4), 1e-15);
    }
}
END_TEST

START_TEST(test_step_jacobians_fd) {
    /* J_q0, J_w0, J_w1 against central differences through (+) and (-) */
    tk_rng r = {11};
    int trial, m, k, i;
    for (trial = 0; trial < 20; ++trial)
        for (m = 0; m < 3; ++m) {
            double q0[4], w0[3], w1[3], dt = tk_range(&r, -0.2, 0.3), q1[4], J[3][9];
            const double d = 1e-6;
            tk_unit_quat(&r, q0);
            for (i = 0; i < 3; ++i) { w0[i] = tk_range(&r, -3, 3); w1[i] = tk_range(&r, -3, 3); }
            ck_assert_int_eq(qc_integrate_step(q0, w0, w1, dt, m, q1, J[0], J[1], J[2]), QC_OK);
            for (k = 0; k < 3; ++k) {
                double qp[4], qm[4], a[4], b[4], vp[3], vm[3], e[3] = {0, 0, 0};
                int which;
                for (which = 0; which < 3; ++which) {
                    double wp0[3], wm0[3], wp1[3], wm1[3];
                    memcpy(wp0, w0, sizeof wp0); memcpy(wm0, w0, sizeof wm0);
                    memcpy(wp1, w1, sizeof wp1); memcpy(wm1, w1, sizeof wm1);
                    memcpy(qp, q0, sizeof qp); memcpy(qm, q0, sizeof qm);
                    e[0] = e[1] = e[2] = 0; e[k] = d;
                    if (which == 0) {
                        tq_plus(q0, e, qp); e[k] = -d; tq_plus(q0, e, qm);
                    } else if (which == 1) {
                        wp0[k] += d; wm0[k] -= d;
                    } else {
                        wp1[k] += d; wm1[k] -= d;
                    }
                    ck_assert_int_eq(qc_integrate_step(qp, wp0, wp1, dt, m, a, NULL, NULL, NULL), QC_OK);
                    ck_assert_int_eq(qc_integrate_step(qm, wm0, wm1, dt, m, b, NULL, NULL, NULL), QC_OK);
                    tq_minus(a, q1, vp); tq_minus(b, q1, vm);
                    for (i = 0; i < 3; ++i)
                        ck_assert_double_le(fabs((vp[i] - vm[i]) / (2 * d) - J[which][3 * i + k]), 1e-8);
                }
            }
        }
}
END_TEST

START_TEST(test_callback_adaptive) {
    double q0[4], q1[4], qt[4], e1, e2;
    size_t s1 = 0, s2 = 0;
    long calls = 0;
    coning_q(0.0, q0);
    coning_q(kT, qt);
    ck_assert_int_eq(qc_integrate_rate_fn(coning_cb, &calls, q0, 0.0, kT, 0, 1e-7, q1, &s1), QC_OK);
    e1 = tq_angle(q1, qt);
    ck_assert_double_le(e1, 1e-6);
    ck_assert_uint_gt(s1, 0);
    ck_assert_int_ge(calls, (long)(6 * s1)); /* rejected steps also call */
    ck_assert_int_eq(qc_integrate_rate_fn(coning_cb, NULL, q0, 0.0, kT, 0, 1e-11, q1, &s2), QC_OK);
    e2 = tq_angle(q1, qt);
    ck_assert_double_le(e2, 1e-10);
    ck_assert_uint_gt(s2, 3 * s1); /* order 4: 10^4 in tolerance is ~10 in steps */
    /* backward: from q(10) back to q(0) */
    ck_assert_int_eq(qc_integrate_rate_fn(coning_cb, NULL, qt, kT, 0.0, 0, 1e-11, q1, &s2), QC_OK);
    ck_assert_double_le(tq_angle(q1, q0), 1e-10);
    /* zero interval: q0 itself, no step */
    ck_assert_int_eq(qc_integrate_rate_fn(coning_cb, NULL, q0, 1.0, 1.0, 5, 0.0, q1, &s2), QC_OK);
    ck_assert_uint_eq(s2, 0);
    ck_assert_double_le(tk_dist(q1, q0, 4), 1e-16);
}
END_TEST

static int32_t failing_cb(double t, void *user, double w[3]) {
    (void)user;
    w[0] = w[1] = w[2] = 1.0;
    return t > 0.5 ? 42 : 0;
}
static int32_t lazy_cb(double t, void *user, double w[3]) {
    (void)t; (void)user;
    w[0] = w[2] = 1.0;
    return 0;
}
static int32_t huge_cb(double t, void *user, double w[3]) {
    (void)t; (void)user;
    w[0] = 1e308; w[1] = -1e308; w[2] = 1e308;
    return 0;
}
static int32_t nan_cb(double t, void *user, double w[3]) {
    (void)user;
    w[0] = 0; w[1] = t > 0.3 ? NAN : 0; w[2] = 0;
    return 0;
}

START_TEST(test_callback_errors) {
    const double q0[4] = {1, 0, 0, 0}, bad[4] = {1.1, 0, 0, 0};
    double q1[4];
    size_t steps = 999;
    tk_fill(q1, 4);
    ck_assert_int_eq(qc_integrate_rate_fn(NULL, NULL, q0, 0, 1, 10, 0, q1, NULL), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_integrate_rate_fn(coning_cb, NULL, NULL, 0, 1, 10, 0, q1, NULL), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_integrate_rate_fn(coning_cb, NULL, q0, 0, 1, 10, 0, NULL, NULL), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_integrate_rate_fn(coning_cb, NULL, q0, NAN, 1, 10, 0, q1, NULL), QC_ERR_NOT_FINITE);
    ck_assert_int_eq(qc_integrate_rate_fn(coning_cb, NULL, q0, 0, INFINITY, 10, 0, q1, NULL), QC_ERR_NOT_FINITE);
    ck_assert_int_eq(qc_integrate_rate_fn(coning_cb, NULL, bad, 0, 1, 10, 0, q1, NULL), QC_ERR_NOT_UNIT);
    ck_assert_int_eq(qc_integrate_rate_fn(coning_cb, NULL, q0, 0, 1, 10, 1e-6, q1, NULL), QC_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(qc_integrate_rate_fn(coning_cb, NULL, q0, 0, 1, 0, 0.0, q1, NULL), QC_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(qc_integrate_rate_fn(coning_cb, NULL, q0, 0, 1, 0, -1.0, q1, NULL), QC_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(qc_integrate_rate_fn(failing_cb, NULL, q0, 0, 1, 10, 0, q1, &steps), QC_ERR_CALLBACK);
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "returned 42"));
    ck_assert_uint_eq(steps, 5); /* steps [0, 0.5] done, the 6th calls at t > 0.5 */
    ck_assert_int_eq(qc_integrate_rate_fn(failing_cb, NULL, q0, 0, 1, 0, 1e-6, q1, &steps), QC_ERR_CALLBACK);
    /* a callback that leaves a component unwritten: not taken as 0 */
    ck_assert_int_eq(qc_integrate_rate_fn(lazy_cb, NULL, q0, 0, 1, 10, 0, q1, NULL), QC_ERR_NOT_FINITE);
    ck_assert_int_eq(qc_integrate_rate_fn(nan_cb, NULL, q0, 0, 1, 10, 0, q1, NULL), QC_ERR_NOT_FINITE);
    /* a tolerance no double arithmetic can meet: the step shrinks until it underflows */
    ck_assert_int_eq(qc_integrate_rate_fn(coning_cb, NULL, q0, 0, 1, 0, 1e-300, q1, NULL), QC_ERR_NOT_CONVERGED);
    /* rates whose increments overflow */
    ck_assert_int_eq(qc_integrate_rate_fn(huge_cb, NULL, q0, 0, 1e10, 3, 0.0, q1, NULL), QC_ERR_OVERFLOW);
    ck_assert_int_eq(qc_integrate_rate_fn(huge_cb, NULL, q0, 0, 1e10, 0, 1e-6, q1, NULL), QC_ERR_OVERFLOW);
    ck_assert(tk_untouched(q1, 4));
}
END_TEST

/* Adaptive and fixed steps under hard time arithmetic. (1) Spans far below ulp(t0) (t0 = 1e16,
 * span 2; t0 = 1.7e9, span 1e-6; and a sweep of t0 = +-10^k against spans down to 4 ulp):
 * a constant rate integrates exactly, adaptively as with fixed steps. (2) Any finite t0, t1
 * (up to +-1.7e308): every t passed to the callback is finite and inside [t0, t1]. (3) A rate
 * step no Gauss point samples (omega = 25 z after t = 0.95 on [0, 1]): the answer is within
 * 10 tol of Exp(25 (1 - 0.95) z) or the call reports QC_ERR_NOT_CONVERGED, never a wrong
 * QC_OK; and the class: steps at 200 random places. */
static const double kConstW[3] = {0.3, -0.2, 0.5};
static int32_t const_cb(double t, void *user, double w[3]) {
    (void)t; (void)user;
    memcpy(w, kConstW, sizeof kConstW);
    return 0;
}
typedef struct { double lo, hi; long bad; } t_box;
static int32_t boxed_cb(double t, void *user, double w[3]) {
    t_box *b = (t_box *)user;
    if (!(t >= b->lo && t <= b->hi)) ++b->bad;
    w[0] = 1e-300; w[1] = 0; w[2] = 0;
    return 0;
}
static double g_step_at;
static int32_t step_cb(double t, void *user, double w[3]) {
    (void)user;
    w[0] = w[1] = 0; w[2] = t > g_step_at ? 25.0 : 0.0;
    return 0;
}

START_TEST(test_adaptive_time_arithmetic) {
    const double q0[4] = {1, 0, 0, 0};
    double q1[4], ref[4];
    size_t steps;
    int k, j;
    /* (1) */
    for (k = 0; k <= 36; ++k) {
        const double t0 = (k % 2 ? -1.0 : 1.0) * pow(10.0, k / 2), spans[3] = {2.0, 1e-6, 4.0 * (nextafter(fabs(t0), INFINITY) - fabs(t0))};
        for (j = 0; j < 3; ++j) {
            const double t1 = t0 + spans[j], d = t1 - t0, v[3] = {kConstW[0] * d, kConstW[1] * d, kConstW[2] * d};
            if (!(d > 0)) continue;
            tq_exp(v, ref);
            ck_assert_int_eq(qc_integrate_rate_fn(const_cb, NULL, q0, t0, t1, 0, 1e-10, q1, &steps), QC_OK);
            ck_assert_double_le(tq_angle(q1, ref), 1e-15 + 1e-12 * tq_norm3(v));
            ck_assert_uint_ge(steps, 16);
        }
    }
    ck_assert_int_eq(qc_integrate_rate_fn(const_cb, NULL, q0, 1e16, 1e16 + 2, 0, 1e-10, q1, &steps), QC_OK);
    ck_assert_int_eq(qc_integrate_rate_fn(const_cb, NULL, q0, 1.7e9, 1.7e9 + 1e-6, 0, 1e-10, q1, &steps), QC_OK);
    /* (2) */
    {
        static const double ends[][2] = {{-1.7e308, 1.7e308}, {1.7e308, -1.7e308}, {-DBL_MAX, DBL_MAX},
                                         {DBL_MAX, 0x1p1023}, {-5e-324, 5e-324}, {0, 1e308}};
        for (k = 0; k < 6; ++k)
            for (j = 0; j < 3; ++j) {
                const size_t n = j == 0 ? 1 : (j == 1 ? 7 : 0);
                t_box b;
                int s;
                b.lo = fmin(ends[k][0], ends[k][1]); b.hi = fmax(ends[k][0], ends[k][1]); b.bad = 0;
                s = qc_integrate_rate_fn(boxed_cb, &b, q0, ends[k][0], ends[k][1], n, n ? 0.0 : 1e-6, q1, NULL);
                ck_assert_int_eq(b.bad, 0);
                ck_assert(s == QC_OK || s == QC_ERR_OVERFLOW || s == QC_ERR_NOT_CONVERGED);
            }
    }
    /* (3) */
    for (k = 0; k <= 200; ++k) {
        tk_rng r = {900 + (uint64_t)k};
        const double tol = 1e-12;
        int s;
        g_step_at = k == 0 ? 0.95 : tk_range(&r, 0.0, 1.0);
        {
            const double v[3] = {0, 0, 25.0 * (1.0 - g_step_at)};
            tq_exp(v, ref);
        }
        s = qc_integrate_rate_fn(step_cb, NULL, q0, 0.0, 1.0, 0, tol, q1, &steps);
        if (s == QC_OK) ck_assert_double_le(tq_angle(q1, ref), 10 * tol + 1e-14);
        else ck_assert_int_eq(s, QC_ERR_NOT_CONVERGED);
    }
}
END_TEST

START_TEST(test_samples_and_step_errors) {
    double t[5] = {0, 0.1, 0.2, 0.3, 0.4}, w[15] = {0}, q0[4] = {1, 0, 0, 0}, q[20], J[9];
    tk_fill(q, 20);
    ck_assert_int_eq(qc_integrate_samples(NULL, w, 5, q0, 0, q), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_integrate_samples(t, NULL, 5, q0, 0, q), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_integrate_samples(t, w, 5, NULL, 0, q), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_integrate_samples(t, w, 5, q0, 0, NULL), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_integrate_samples(t, w, 5, q0, 4, q), QC_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(qc_integrate_samples(t, w, 0, q0, 0, q), QC_ERR_TOO_FEW_SAMPLES);
    ck_assert_int_eq(qc_integrate_samples(t, w, 3, q0, QC_INTEGRATE_MAGNUS4, q), QC_ERR_TOO_FEW_SAMPLES);
    w[7] = NAN;
    ck_assert_int_eq(qc_integrate_samples(t, w, 5, q0, 0, q), QC_ERR_NOT_FINITE);
    w[7] = 0;
    t[3] = 0.2;
    ck_assert_int_eq(qc_integrate_samples(t, w, 5, q0, 0, q), QC_ERR_UNSORTED);
    t[3] = 0.3;
    {
        const double tt[2] = {0, 1e10}, ww[6] = {1e308, 1e308, 0, 1e308, 1e308, 0};
        ck_assert_int_eq(qc_integrate_samples(tt, ww, 2, q0, QC_INTEGRATE_TRAPEZOID, q), QC_ERR_OVERFLOW);
    }
    q0[0] = 0.5;
    ck_assert_int_eq(qc_integrate_samples(t, w, 5, q0, 0, q), QC_ERR_NOT_UNIT);
    ck_assert(tk_untouched(q, 20));
    /* one sample: just q0 */
    q0[0] = 1.0;
    ck_assert_int_eq(qc_integrate_samples(t, w, 1, q0, QC_INTEGRATE_ZOH, q), QC_OK);
    ck_assert(q[0] == 1.0 && q[1] == 0.0 && tk_untouched(q + 4, 16));
    /* in place: omega and q share memory (3n doubles inside 4n) */
    {
        double buf[20], ref[20];
        int i;
        for (i = 0; i < 15; ++i) buf[i] = 0.1 * (i % 4) - 0.1;
        ck_assert_int_eq(qc_integrate_samples(t, buf, 5, q0, QC_INTEGRATE_MAGNUS4, ref), QC_OK);
        ck_assert_int_eq(qc_integrate_samples(t, buf, 5, q0, QC_INTEGRATE_MAGNUS4, buf), QC_OK);
        ck_assert_double_le(tk_dist(buf, ref, 20), 0.0);
    }
    tk_fill(J, 9);
    ck_assert_int_eq(qc_integrate_step(q0, w, w, 0.1, QC_INTEGRATE_MAGNUS4, NULL, J, NULL, NULL),
                     QC_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(qc_integrate_step(q0, w, w, 0.1, 0, NULL, NULL, NULL, NULL), QC_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(qc_integrate_step(NULL, w, w, 0.1, 0, NULL, J, NULL, NULL), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_integrate_step(q0, w, w, NAN, 0, NULL, J, NULL, NULL), QC_ERR_NOT_FINITE);
    ck_assert_int_eq(qc_integrate_step(q0, w, w, 0.1, -1, NULL, J, NULL, NULL), QC_ERR_INVALID_ARGUMENT);
    q0[0] = 2.0;
    ck_assert_int_eq(qc_integrate_step(q0, w, w, 0.1, 0, NULL, J, NULL, NULL), QC_ERR_NOT_UNIT);
    ck_assert(tk_untouched(J, 9));
    q0[0] = 1.0;
    ck_assert_int_eq(qc_integrate_step(q0, w, w, 0.1, 0, NULL, J, NULL, NULL), QC_OK);
    {
        const double big[3] = {1e308, 1e308, 0};
        tk_fill(J, 9);
        ck_assert_int_eq(qc_integrate_step(q0, big, big, 10.0, QC_INTEGRATE_TRAPEZOID, NULL, J, NULL, NULL),
                         QC_ERR_OVERFLOW);
        ck_assert(tk_untouched(J, 9));
    }
}
END_TEST

int main(void) {
    Suite *s = suite_create("time_integration");
    TCase *tc = tcase_create("integration");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_coning_table_and_orders);
    tcase_add_test(tc, test_step_formulas);
    tcase_add_test(tc, test_step_jacobians_fd);
    tcase_add_test(tc, test_callback_adaptive);
    tcase_add_test(tc, test_callback_errors);
    tcase_add_test(tc, test_adaptive_time_arithmetic);
    tcase_add_test(tc, test_samples_and_step_errors);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
