/* SPDX-License-Identifier: MIT */
/* Differentiation of sampled rotations (qc_angular_velocity, qc_angular_acceleration):
 * exactness on constant rate, fitted convergence orders on analytic motions (coning, tumbling
 * body) with non-uniform sampling, frames, sign flips, and every error path. The truth is the
 * closed-form angular velocity and acceleration of each motion (computed here from the
 * notes' derivative rules, eq. 52), not the library. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "testkit.h"
#include "timekit.h"
#include "check_main.h"

/* A motion with closed-form q(t), body omega(t), body alpha(t). */
typedef void (*motion_fn)(double t, double q[4], double w[3], double a[3]);

/* constant rate: q = q0 Exp(w t) */
static const double kW[3] = {0.7, -1.1, 0.4};
static void constant_rate(double t, double q[4], double w[3], double a[3]) {
    const double q0[4] = {0.5, 0.5, -0.5, 0.5};
    double v[3] = {kW[0] * t, kW[1] * t, kW[2] * t};
    tq_plus(q0, v, q);
    w[0] = kW[0]; w[1] = kW[1]; w[2] = kW[2];
    a[0] = a[1] = a[2] = 0.0;
}

/* coning: q = Exp(beta [cos Wt, sin Wt, 0]); omega = J_r(v) v' worked out by hand:
 * W [-sin b sin Wt, sin b cos Wt, -(1 - cos b)], alpha its derivative. */
static const double kBeta = 0.5, kOm = 2.0 * M_PI * 0.7;
static void coning(double t, double q[4], double w[3], double a[3]) {
    const double c = cos(kOm * t), s = sin(kOm * t);
    q[0] = cos(0.5 * kBeta); q[1] = sin(0.5 * kBeta) * c; q[2] = sin(0.5 * kBeta) * s; q[3] = 0.0;
    w[0] = -kOm * sin(kBeta) * s; w[1] = kOm * sin(kBeta) * c; w[2] = -kOm * (1.0 - cos(kBeta));
    a[0] = -kOm * kOm * sin(kBeta) * c; a[1] = -kOm * kOm * sin(kBeta) * s; a[2] = 0.0;
}

/* tumbling: q = Exp(A t) Exp(B t) (two spins about different axes). By eq. 52
 * omega = R(Exp(Bt))^T A + B, and alpha = -B x (R(Exp(Bt))^T A). */
static const double kA[3] = {1.3, 0.2, -0.4}, kB[3] = {-0.3, 2.1, 0.9};
static void tumbling(double t, double q[4], double w[3], double a[3]) {
    double va[3] = {kA[0] * t, kA[1] * t, kA[2] * t}, vb[3] = {kB[0] * t, kB[1] * t, kB[2] * t};
    double ea[4], eb[4], ra[3];
    tq_exp(va, ea); tq_exp(vb, eb); tq_mul(ea, eb, q);
    tq_rotate_inv(eb, kA, ra);
    w[0] = ra[0] + kB[0]; w[1] = ra[1] + kB[1]; w[2] = ra[2] + kB[2];
    tq_cross(kB, ra, a);
    a[0] = -a[0]; a[1] = -a[1]; a[2] = -a[2];
}

/* smooth non-uniform times on [0, T]: spacing varies by +-15% */
static void sample_times(double *t, int n, double T) {
    int i;
    for (i = 0; i < n; ++i) {
        double s = (double)i / (n - 1);
        t[i] = T * (s + 0.15 * sin(2.0 * M_PI * s) / (2.0 * M_PI));
    }
}

/* max error over all samples of qc_angular_velocity (order 1) or _acceleration (order 2) */
static double diff_error(motion_fn f, int n, int method, int order, int frame, double *h_out) {
    double *t = malloc(n * sizeof *t), *q = malloc(4 * n * sizeof *q), *r = malloc(3 * n * sizeof *r);
    double err = 0.0;
    int i;
    sample_times(t, n, 2.0);
    for (i = 0; i < n; ++i) {
        double w[3], a[3];
        f(t[i], q + 4 * i, w, a);
    }
    ck_assert_int_eq(order == 1 ? qc_angular_velocity(t, q, n, method, frame, r)
                                : qc_angular_acceleration(t, q, n, method, frame, r), QC_OK);
    for (i = 0; i < n; ++i) {
        double qq[4], w[3], a[3], truth[3];
        f(t[i], qq, w, a);
        if (frame == QC_FRAME_WORLD) tq_rotate(qq, order == 1 ? w : a, truth);
        else memcpy(truth, order == 1 ? w : a, sizeof truth);
        err = fmax(err, tq_dist3(r + 3 * i, truth));
    }
    *h_out = 2.0 / (n - 1);
    free(t); free(q); free(r);
    return err;
}

static const char *kMethodName[4] = {"forward", "backward", "central", "fourth"};
static const double kNominal[4] = {1, 1, 2, 4};

/* fits the order of every method on N = 41..641 samples over 2 s and asserts it within 0.2 of
 * nominal; prints one row of the table per motion and quantity */
static void check_orders(motion_fn f, const char *name, int frame) {
    static const int ns[5] = {41, 81, 161, 321, 641};
    int method, order, k;
    for (order = 1; order <= 2; ++order) {
        double p[4];
        int used[4];
        for (method = 0; method < 4; ++method) {
            double h[5], e[5];
            for (k = 0; k < 5; ++k) e[k] = diff_error(f, ns[k], method, order, frame, &h[k]);
            p[method] = tk_fit_order(h, e, 5, 1e-10, &used[method]);
        }
        printf("%-16s %-5s %8.3f %8.3f %8.3f %8.3f\n", name, order == 1 ? "omega" : "alpha", p[0], p[1], p[2], p[3]);
        for (method = 0; method < 4; ++method) {
            ck_assert_int_ge(used[method], 3);
            ck_assert_double_le(fabs(p[method] - kNominal[method]), 0.2);
        }
    }
}

START_TEST(test_constant_rate_exact) {
    /* x(t) = (t - t_i) w is linear: every stencil is exact up to rounding, on any spacing */
    tk_rng r = {7};
    double t[12], q[48], om[36], al[36];
    int i, m;
    t[0] = 0.3;
    for (i = 1; i < 12; ++i) t[i] = t[i - 1] + tk_range(&r, 0.01, 0.2);
    for (i = 0; i < 12; ++i) { double w[3], a[3]; constant_rate(t[i], q + 4 * i, w, a); }
    for (m = 0; m < 4; ++m) {
        ck_assert_int_eq(qc_angular_velocity(t, q, 12, m, QC_FRAME_BODY, om), QC_OK);
        ck_assert_int_eq(qc_angular_acceleration(t, q, 12, m, QC_FRAME_BODY, al), QC_OK);
        for (i = 0; i < 12; ++i) {
            ck_assert_double_le(tq_dist3(om + 3 * i, kW), 1e-12);
            ck_assert_double_le(tq_norm3(al + 3 * i), 1e-9);
        }
    }
}
END_TEST

/* Constant rates up to just below pi per sample: a spin about a random axis u at rate w,
 * sampled at random spacings whose largest step is up to pi (1 - 2^-30). x(t) = (t - t_i) w u
 * in the tangent space of every sample, so every stencil is exact: omega = w u (body;
 * R(q_i) w u world), alpha = 0, at the ends and inside, for every method and frame, once the
 * stencil unwraps the samples (a stencil spans up to 5 steps, i.e. up to 5 pi). The error
 * allowed is rounding: 2^-30 of the rate, and of w / h_min for alpha. */
START_TEST(test_fast_rates_unwrapped) {
    tk_rng r = {41};
    int trial, worst_method = -1;
    double worst = 0.0;
    for (trial = 0; trial < 400; ++trial) {
        const int n = 6 + (int)(tk_uniform(&r) * 9);
        /* every 4th trial the largest step just below pi; trials 1..4 even spacing of a whole
         * turn in 3, 4, 5, 6 steps (the stencil then meets 2 pi exactly, where Log(q_i^-1 q_j)
         * has no direction) */
        const int whole = trial >= 1 && trial <= 4 ? trial + 2 : 0;
        const double top = whole ? 2.0 * M_PI / whole
                                 : (trial % 4 == 0 ? M_PI * (1.0 - 0x1p-30) : tk_range(&r, 0.5, M_PI * (1.0 - 0x1p-30)));
        const double rate = tk_range(&r, 0.1, 50.0), hmax = top / rate;
        double t[16], q[64], u[3], q0[4], om[48], h_min = INFINITY;
        int i, m, frame, order;
        tk_unit_vector(&r, u);
        tk_unit_quat(&r, q0);
        t[0] = tk_range(&r, -3.0, 3.0);
        for (i = 1; i < n; ++i) {
            const double h = whole || i == 1 + trial % (n - 1) ? hmax : hmax * tk_range(&r, 0.25, 1.0);
            t[i] = t[i - 1] + h;
            h_min = fmin(h_min, t[i] - t[i - 1]);
        }
        for (i = 0; i < n; ++i) {
            const double s = rate * (t[i] - t[0]), v[3] = {s * u[0], s * u[1], s * u[2]};
            tq_plus(q0, v, q + 4 * i);
        }
        for (m = 0; m < 4; ++m)
            for (frame = 0; frame < 2; ++frame)
                for (order = 1; order <= 2; ++order) {
                    const int s = order == 1 ? qc_angular_velocity(t, q, n, m, frame, om)
                                             : qc_angular_acceleration(t, q, n, m, frame, om);
                    ck_assert_int_eq(s, QC_OK);
                    for (i = 0; i < n; ++i) {
                        double body[3] = {rate * u[0], rate * u[1], rate * u[2]}, truth[3], e;
                        if (order == 2) body[0] = body[1] = body[2] = 0.0;
                        if (frame == QC_FRAME_WORLD) tq_rotate(q + 4 * i, body, truth);
                        else memcpy(truth, body, sizeof truth);
                        e = tq_dist3(om + 3 * i, truth) / (order == 1 ? rate : rate / h_min);
                        if (e > worst) { worst = e; worst_method = m; }
                        if (e > 0x1p-30)
                            ck_abort_msg("trial %d, method %d, frame %d, order %d, sample %d of %d: error %g "
                                         "(relative), largest step %.17g rad", trial, m, frame, order, i, n, e, top);
                    }
                }
    }
    printf("fast rates up to pi (1 - 2^-30) per sample: largest relative error %.3g (method %d)\n", worst,
           worst_method);
}
END_TEST

/* Clustered stamps: series at a base spacing h (jittered +-20%) in which a fifth of the samples
 * start a burst of 2-5 samples 3e-10 to 3e-9 apart in t (duplicate stamps nudged apart). The bound the
 * header states: rounding reaches a derivative of order d as at most 8 u (1 + X) S, X the
 * largest |x_k| of the stencil, S = sum |w_k| <= 1024 / (l_1 ... l_d) (l_1 <= l_2 the distances
 * from t_i to its two nearest samples), except a one-sided second difference on 3 samples,
 * which is used as it is (S_1 below). The truncation error adds, at most H^p M / p! for the
 * order p >= 1 of the formula used, H the span of the method's own stencil (order 1: the
 * lowest-order fallback). Linear motions (truncation 0) test the rounding bound alone; the
 * tumbling motion both. */
static double one_sided_second_sum(const double *t, int i, int j, int k) {
    /* sum |w| of f''(t_i) from t_i, t_j, t_k (3-point Lagrange) */
    const double a = t[j] - t[i], b = t[k] - t[i], c = t[k] - t[j];
    return fabs(2.0 / (a * b)) + fabs(2.0 / (a * c)) + fabs(2.0 / (b * c));
}
static void clustered_series(tk_rng *r, double *t, int n, double h) {
    int i = 0;
    double tt = tk_range(r, 0.0, 10.0);
    while (i < n) {
        const int b = tk_uniform(r) < 0.2 ? 2 + (int)(tk_uniform(r) * 4) : 1;
        int k;
        for (k = 0; k < b && i < n; ++k, ++i) t[i] = k == 0 ? tt : t[i - 1] + tk_range(r, 0.3e-9, 3e-9);
        tt = t[i - 1] + h * tk_range(r, 0.8, 1.2);
    }
}
/* the header's bound factor S at sample i for derivative order d */
static double stencil_sum_bound(const double *t, int n, int i, int d) {
    double l1 = INFINITY, l2 = INFINITY, s = 0.0;
    int k;
    for (k = i - 3; k <= i + 3; ++k) {
        double l;
        if (k < 0 || k >= n || k == i) continue;
        l = fabs(t[k] - t[i]);
        if (l < l1) { l2 = l1; l1 = l; } else if (l < l2) l2 = l;
    }
    if (d == 1) return 1024.0 / l1;
    if (i + 2 < n) s = fmax(s, one_sided_second_sum(t, i, i + 1, i + 2));
    if (i >= 2) s = fmax(s, one_sided_second_sum(t, i, i - 1, i - 2));
    return fmax(1024.0 / (l1 * l2), s);
}
static double stencil_span(const double *t, int n, int i) {
    const int lo = i - 5 < 0 ? 0 : i - 5, hi = i + 5 >= n ? n - 1 : i + 5;
    return t[hi] - t[lo];
}

START_TEST(test_clustered_stamps) {
    static const double hs[3] = {1e-3, 1e-2, 0.1};
    tk_rng r = {43};
    int trial;
    double worst[2] = {0.0, 0.0}, largest[2] = {0.0, 0.0};
    for (trial = 0; trial < 120; ++trial) {
        const int n = 40, smooth = trial % 2;
        const double h = hs[trial % 3];
        double t[40], q[160], out[120], w[3], q0[4];
        int i, m, frame, order;
        clustered_series(&r, t, n, h);
        tk_unit_quat(&r, q0);
        tk_rotvec(&r, w, tk_range(&r, 0.1, 5.0));
        for (i = 0; i < n; ++i) {
            double wt[3], at[3];
            if (smooth) tumbling(t[i] - t[0], q + 4 * i, wt, at);
            else {
                const double s = t[i] - t[0], v[3] = {s * w[0], s * w[1], s * w[2]};
                tq_plus(q0, v, q + 4 * i);
            }
        }
        for (m = 0; m < 4; ++m)
            for (frame = 0; frame < 2; ++frame)
                for (order = 1; order <= 2; ++order) {
                    ck_assert_int_eq(order == 1 ? qc_angular_velocity(t, q, n, m, frame, out)
                                                : qc_angular_acceleration(t, q, n, m, frame, out), QC_OK);
                    for (i = 0; i < n; ++i) {
                        double qq[4], wt[3], at[3], body[3], truth[3], e, bound, rate;
                        if (smooth) {
                            tumbling(t[i] - t[0], qq, wt, at);
                            memcpy(body, order == 1 ? wt : at, sizeof body);
                            rate = tq_norm3(kA) + tq_norm3(kB);
                        } else {
                            memcpy(body, w, sizeof body);
                            if (order == 2) body[0] = body[1] = body[2] = 0.0;
                            rate = tq_norm3(w);
                        }
                        if (frame == QC_FRAME_WORLD) tq_rotate(q + 4 * i, body, truth);
                        else memcpy(truth, body, sizeof truth);
                        e = tq_dist3(out + 3 * i, truth);
                        {
                            const double H = stencil_span(t, n, i), X = rate * H;
                            const double trunc = smooth ? H * pow(rate, order + 1) : 0.0;
                            bound = 8.0 * 0x1p-53 * (1.0 + X) * stencil_sum_bound(t, n, i, order) + trunc;
                        }
                        if (e / bound > worst[smooth]) worst[smooth] = e / bound;
                        if (e > largest[smooth] && order == 1) largest[smooth] = e;
                        if (e > bound)
                            ck_abort_msg("trial %d (%s), method %d, frame %d, order %d, sample %d: error %g > bound "
                                         "%g", trial, smooth ? "smooth" : "linear", m, frame, order, i, e, bound);
                    }
                }
    }
    printf("clustered stamps: error / bound at most %.3g (linear), %.3g (smooth); largest omega error %.3g "
           "(linear), %.3g (smooth)\n", worst[0], worst[1], largest[0], largest[1]);
}
END_TEST

START_TEST(test_step_at_pi_is_domain) {
    /* consecutive samples pi apart: the direction of the step is undetermined; refused. One
     * 2^-39 short of pi is still a step with a direction. */
    const double t[6] = {0, 1, 2, 3, 4, 5}, ax[3] = {0.48, -0.6, 0.64};
    double q[24], out[18];
    int i, m, pass;
    for (pass = 0; pass < 3; ++pass) {
        const double step = pass == 0 ? M_PI : (pass == 1 ? M_PI - 0x1p-41 : M_PI - 0x1p-39);
        for (i = 0; i < 6; ++i) {
            const double s = step * i, v[3] = {s * ax[0], s * ax[1], s * ax[2]}, q0[4] = {1, 0, 0, 0};
            tq_plus(q0, v, q + 4 * i);
        }
        for (m = 0; m < 4; ++m) {
            const int expect = pass < 2 ? QC_ERR_DOMAIN : QC_OK;
            tk_fill(out, 18);
            ck_assert_int_eq(qc_angular_velocity(t, q, 6, m, QC_FRAME_BODY, out), expect);
            if (expect != QC_OK) {
                ck_assert(tk_untouched(out, 18));
                ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "samples 0 and 1"));
            } else {
                for (i = 0; i < 6; ++i) ck_assert_double_le(fabs(tq_norm3(out + 3 * i) - step), 1e-9);
            }
            ck_assert_int_eq(qc_angular_acceleration(t, q, 6, m, QC_FRAME_WORLD, out), expect);
        }
    }
}
END_TEST

START_TEST(test_orders_coning) {
    printf("fitted orders (non-uniform spacing) %8s %8s %8s %8s\n", kMethodName[0], kMethodName[1], kMethodName[2],
           kMethodName[3]);
    check_orders(coning, "coning", QC_FRAME_BODY);
}
END_TEST
START_TEST(test_orders_tumbling) { check_orders(tumbling, "tumbling", QC_FRAME_BODY); }
END_TEST
START_TEST(test_orders_world_frame) { check_orders(tumbling, "tumbling/world", QC_FRAME_WORLD); }
END_TEST

START_TEST(test_sign_flips_do_not_matter) {
    double t[30], q[120], qf[120], a[90], b[90];
    int i, m, k;
    sample_times(t, 30, 2.0);
    for (i = 0; i < 30; ++i) {
        double w[3], al[3];
        tumbling(t[i], q + 4 * i, w, al);
        for (k = 0; k < 4; ++k) qf[4 * i + k] = (i % 3 == 1 || i % 7 == 0) ? -q[4 * i + k] : q[4 * i + k];
    }
    for (m = 0; m < 4; ++m) {
        ck_assert_int_eq(qc_angular_velocity(t, q, 30, m, QC_FRAME_WORLD, a), QC_OK);
        ck_assert_int_eq(qc_angular_velocity(t, qf, 30, m, QC_FRAME_WORLD, b), QC_OK);
        ck_assert_double_le(tk_dist(a, b, 90), 1e-14);
        ck_assert_int_eq(qc_angular_acceleration(t, q, 30, m, QC_FRAME_BODY, a), QC_OK);
        ck_assert_int_eq(qc_angular_acceleration(t, qf, 30, m, QC_FRAME_BODY, b), QC_OK);
        ck_assert_double_le(tk_dist(a, b, 90), 1e-11);
    }
}
END_TEST

START_TEST(test_in_place) {
    /* the output may overlap the input quaternions */
    double t[8], q[32], ref[24], buf[32];
    int i;
    sample_times(t, 8, 1.0);
    for (i = 0; i < 8; ++i) { double w[3], a[3]; coning(t[i], q + 4 * i, w, a); }
    memcpy(buf, q, sizeof q);
    ck_assert_int_eq(qc_angular_velocity(t, q, 8, QC_DIFF_FOURTH, QC_FRAME_BODY, ref), QC_OK);
    ck_assert_int_eq(qc_angular_velocity(t, buf, 8, QC_DIFF_FOURTH, QC_FRAME_BODY, buf), QC_OK);
    ck_assert_double_le(tk_dist(ref, buf, 24), 0.0);
}
END_TEST

START_TEST(test_errors) {
    double t[6] = {0, 0.1, 0.2, 0.3, 0.4, 0.5}, q[24], out[18];
    int i;
    for (i = 0; i < 6; ++i) { q[4 * i] = 1; q[4 * i + 1] = q[4 * i + 2] = q[4 * i + 3] = 0; }
    tk_fill(out, 18);
    ck_assert_int_eq(qc_angular_velocity(NULL, q, 6, 0, 0, out), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_angular_velocity(t, NULL, 6, 0, 0, out), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_angular_velocity(t, q, 6, 0, 0, NULL), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_angular_acceleration(t, q, 6, 0, 0, NULL), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_angular_velocity(t, q, 6, 4, 0, out), QC_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(qc_angular_velocity(t, q, 6, -1, 0, out), QC_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(qc_angular_velocity(t, q, 6, 0, 2, out), QC_ERR_INVALID_ARGUMENT);
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "frame"));
    /* minimum sample counts: omega 2, 2, 3, 5; alpha 3, 3, 4, 6 */
    ck_assert_int_eq(qc_angular_velocity(t, q, 0, QC_DIFF_FORWARD, 0, out), QC_ERR_TOO_FEW_SAMPLES);
    ck_assert_int_eq(qc_angular_velocity(t, q, 1, QC_DIFF_BACKWARD, 0, out), QC_ERR_TOO_FEW_SAMPLES);
    ck_assert_int_eq(qc_angular_velocity(t, q, 2, QC_DIFF_BACKWARD, 0, out), QC_OK);
    ck_assert_int_eq(qc_angular_velocity(t, q, 2, QC_DIFF_CENTRAL, 0, out), QC_ERR_TOO_FEW_SAMPLES);
    ck_assert_int_eq(qc_angular_velocity(t, q, 4, QC_DIFF_FOURTH, 0, out), QC_ERR_TOO_FEW_SAMPLES);
    ck_assert_int_eq(qc_angular_velocity(t, q, 5, QC_DIFF_FOURTH, 0, out), QC_OK);
    ck_assert_int_eq(qc_angular_acceleration(t, q, 2, QC_DIFF_FORWARD, 0, out), QC_ERR_TOO_FEW_SAMPLES);
    ck_assert_int_eq(qc_angular_acceleration(t, q, 3, QC_DIFF_CENTRAL, 0, out), QC_ERR_TOO_FEW_SAMPLES);
    ck_assert_int_eq(qc_angular_acceleration(t, q, 5, QC_DIFF_FOURTH, 0, out), QC_ERR_TOO_FEW_SAMPLES);
    ck_assert_int_eq(qc_angular_acceleration(t, q, 6, QC_DIFF_FOURTH, 0, out), QC_OK);
    tk_fill(out, 18);
    t[3] = NAN;
    ck_assert_int_eq(qc_angular_velocity(t, q, 6, 0, 0, out), QC_ERR_NOT_FINITE);
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "t[3]"));
    t[3] = 0.3;
    q[9] = INFINITY;
    ck_assert_int_eq(qc_angular_acceleration(t, q, 6, 0, 0, out), QC_ERR_NOT_FINITE);
    q[9] = 0.0;
    t[2] = 0.1; /* repeated */
    ck_assert_int_eq(qc_angular_velocity(t, q, 6, 0, 0, out), QC_ERR_UNSORTED);
    t[2] = 0.05; /* decreasing */
    ck_assert_int_eq(qc_angular_velocity(t, q, 6, 0, 0, out), QC_ERR_UNSORTED);
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "qc_angular_velocity"));
    t[2] = 0.2;
    q[20] = 1.001;
    ck_assert_int_eq(qc_angular_velocity(t, q, 6, 0, 1, out), QC_ERR_NOT_UNIT);
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "sample 5"));
    ck_assert(tk_untouched(out, 18));
    {
        /* spacing 1e-310: omega not representable */
        const double tt[3] = {0, 1e-310, 2e-310}, qq[12] = {1, 0, 0, 0, 0.99875026039496628, 0.049979169270678331, 0, 0,
                                                           0.99500416527802582, 0.099833416646828155, 0, 0};
        ck_assert_int_eq(qc_angular_velocity(tt, qq, 3, QC_DIFF_CENTRAL, 0, out), QC_ERR_OVERFLOW);
        ck_assert_int_eq(qc_angular_acceleration(tt, qq, 3, QC_DIFF_FORWARD, 0, out), QC_ERR_OVERFLOW);
        ck_assert(tk_untouched(out, 18));
    }
    /* a huge n fails with QC_ERR_NOMEM before the arrays are read */
    ck_assert_int_eq(qc_angular_velocity(t, q, (size_t)1 << 44, 0, 0, out), QC_ERR_NOMEM);
    ck_assert_int_eq(qc_integrate_samples(t, q, (size_t)1 << 44, q, 0, out), QC_ERR_NOMEM);
    ck_assert(tk_untouched(out, 18));
    q[20] = 1.0 + 1e-7; /* within the unit tolerance */
    ck_assert_int_eq(qc_angular_velocity(t, q, 6, 0, 1, out), QC_OK);
}
END_TEST

int main(void) {
    Suite *s = suite_create("time_differentiation");
    TCase *tc = tcase_create("diff");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_constant_rate_exact);
    tcase_add_test(tc, test_fast_rates_unwrapped);
    tcase_add_test(tc, test_step_at_pi_is_domain);
    tcase_add_test(tc, test_clustered_stamps);
    tcase_add_test(tc, test_orders_coning);
    tcase_add_test(tc, test_orders_tumbling);
    tcase_add_test(tc, test_orders_world_frame);
    tcase_add_test(tc, test_sign_flips_do_not_matter);
    tcase_add_test(tc, test_in_place);
    tcase_add_test(tc, test_errors);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
