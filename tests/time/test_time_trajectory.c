/* SPDX-License-Identifier: MIT */
/* Trajectory handles: SLERP, SQUAD (against an independent Shoemake implementation written
 * here with quaternion log/exp/pow), the C2 cubic rotation spline (interpolation, omega and
 * alpha continuous at the knots by one-sided evaluation), the cumulative B-spline (derivatives
 * and control Jacobians against finite differences through (+) and (-)), range policies,
 * batch evaluation, errors, allocation failure, and concurrent evaluation from threads. */
#include <check.h>
#include <float.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>

#include "testkit.h"
#include "timekit.h"
#include "check_main.h"

#define NK 9
static double g_t[NK], g_q[4 * NK];

/* keyframes: non-uniform times, rotations 0.2..0.7 rad apart, random signs */
static void make_keyframes(int uniform, uint64_t seed) {
    tk_rng r = {seed};
    int i, k;
    double q[4];
    tk_unit_quat(&r, q);
    for (i = 0; i < NK; ++i) {
        double v[3], s;
        g_t[i] = uniform ? 0.5 + 0.4 * i : (i == 0 ? 0.5 : g_t[i - 1] + tk_range(&r, 0.25, 0.6));
        if (i > 0) { tk_rotvec(&r, v, tk_range(&r, 0.2, 0.7)); tq_plus(q, v, q); }
        s = tk_uniform(&r) < 0.3 ? -1.0 : 1.0;
        for (k = 0; k < 4; ++k) g_q[4 * i + k] = s * q[k];
    }
}

static qc_trajectory *make(int kind, int policy) {
    qc_trajectory *tr = NULL;
    ck_assert_int_eq(qc_trajectory_create_ex(g_t, g_q, NK, kind, policy, &tr), QC_OK);
    ck_assert_ptr_nonnull(tr);
    return tr;
}

static void eval_q(const qc_trajectory *tr, double t, double q[4]) {
    ck_assert_int_eq(qc_trajectory_eval(tr, t, q, NULL, NULL), QC_OK);
}

/* omega and alpha against central differences of q(t) through (-):
 * x(+-h) = q(t +- h) (-) q(t); omega ~ (x(h) - x(-h))/2h, alpha ~ (x(h) + x(-h))/h^2 */
static void check_derivatives_fd(const qc_trajectory *tr, double t, double tol_w, double tol_a) {
    double q[4], w[3], a[3], qp[4], qm[4], xp[3], xm[3], fw[3], fa[3];
    const double h1 = 1e-5, h2 = 2e-4;
    int i;
    ck_assert_int_eq(qc_trajectory_eval(tr, t, q, w, a), QC_OK);
    eval_q(tr, t + h1, qp); eval_q(tr, t - h1, qm);
    tq_minus(qp, q, xp); tq_minus(qm, q, xm);
    for (i = 0; i < 3; ++i) fw[i] = (xp[i] - xm[i]) / (2 * h1);
    eval_q(tr, t + h2, qp); eval_q(tr, t - h2, qm);
    tq_minus(qp, q, xp); tq_minus(qm, q, xm);
    for (i = 0; i < 3; ++i) fa[i] = (xp[i] + xm[i]) / (h2 * h2);
    ck_assert_double_le(tq_dist3(w, fw), tol_w * (1 + tq_norm3(w)));
    ck_assert_double_le(tq_dist3(a, fa), tol_a * (1 + tq_norm3(a)));
}

/* a time strictly inside an interval, away from the knots by more than the FD steps */
static double inner_time(int i, double frac) { return g_t[i] + frac * (g_t[i + 1] - g_t[i]); }

START_TEST(test_slerp) {
    qc_trajectory *tr;
    int i;
    make_keyframes(0, 3);
    tr = make(QC_TRAJ_SLERP, QC_RANGE_ERROR);
    for (i = 0; i < NK; ++i) {
        double q[4];
        eval_q(tr, g_t[i], q);
        ck_assert_double_le(tq_angle(q, g_q + 4 * i), 1e-15);
    }
    for (i = 0; i + 1 < NK; ++i) {
        const double eta = 0.37, t = inner_time(i, eta);
        double d[3], v[3], ref[4], q[4], w[3], a[3], h = g_t[i + 1] - g_t[i];
        tq_minus(g_q + 4 * (i + 1), g_q + 4 * i, d); /* eq. 35 */
        v[0] = eta * d[0]; v[1] = eta * d[1]; v[2] = eta * d[2];
        tq_plus(g_q + 4 * i, v, ref);
        ck_assert_int_eq(qc_trajectory_eval(tr, t, q, w, a), QC_OK);
        ck_assert_double_le(tq_angle(q, ref), 1e-15);
        v[0] = d[0] / h; v[1] = d[1] / h; v[2] = d[2] / h;
        ck_assert_double_le(tq_dist3(w, v), 1e-14);
        ck_assert(a[0] == 0 && a[1] == 0 && a[2] == 0);
        check_derivatives_fd(tr, t, 1e-8, 1e-5);
    }
    qc_trajectory_destroy(tr);
}
END_TEST

/* Independent SQUAD (Shoemake 1987) with the quaternion log/exp/pow of eq. 5-7: unit q,
 * log q = [0, phi u]; slerp(a, b, s) = a (a^-1 b)^s with b's sign chosen nearest a. */
static void ref_qlog(const double *q, double *l) { /* pure quaternion, unit q */
    double n = tq_norm3(q + 1), phi = atan2(n, q[0]);
    l[0] = 0;
    l[1] = n > 0 ? q[1] * phi / n : 0; l[2] = n > 0 ? q[2] * phi / n : 0; l[3] = n > 0 ? q[3] * phi / n : 0;
}
static void ref_qexp(const double *l, double *q) {
    double n = tq_norm3(l + 1), s = n > 0 ? sin(n) / n : 1.0;
    q[0] = cos(n); q[1] = s * l[1]; q[2] = s * l[2]; q[3] = s * l[3];
}
static void ref_slerp(const double *a, const double *b_in, double s, double *o) {
    double b[4], c[4], d[4], l[4];
    int k;
    double dt = a[0] * b_in[0] + a[1] * b_in[1] + a[2] * b_in[2] + a[3] * b_in[3];
    for (k = 0; k < 4; ++k) b[k] = dt < 0 ? -b_in[k] : b_in[k];
    tq_conj(a, c); tq_mul(c, b, d); ref_qlog(d, l);
    for (k = 1; k < 4; ++k) l[k] *= s;
    ref_qexp(l, d); tq_mul(a, d, o);
}
static void ref_squad(const double *t, const double *q_in, int n, double tt, double *out) {
    double q[4 * NK], s[4 * NK];
    int i, k;
    memcpy(q, q_in, 4 * n * sizeof(double));
    for (i = 1; i < n; ++i) { /* hemisphere alignment */
        double dt = 0;
        for (k = 0; k < 4; ++k) dt += q[4 * (i - 1) + k] * q[4 * i + k];
        if (dt < 0) for (k = 0; k < 4; ++k) q[4 * i + k] = -q[4 * i + k];
    }
    for (i = 0; i < n; ++i) {
        double c[4], a[4], b[4], la[4], lb[4], l[4], e[4];
        if (i == 0 || i == n - 1) { memcpy(s + 4 * i, q + 4 * i, 4 * sizeof(double)); continue; }
        tq_conj(q + 4 * i, c);
        tq_mul(c, q + 4 * (i + 1), a); tq_mul(c, q + 4 * (i - 1), b);
        ref_qlog(a, la); ref_qlog(b, lb);
        for (k = 0; k < 4; ++k) l[k] = -(la[k] + lb[k]) / 4;
        ref_qexp(l, e); tq_mul(q + 4 * i, e, s + 4 * i);
    }
    for (i = 0; i + 2 < n && tt >= t[i + 1]; ++i) {}
    {
        double u = (tt - t[i]) / (t[i + 1] - t[i]), a[4], b[4];
        ref_slerp(q + 4 * i, q + 4 * (i + 1), u, a);
        ref_slerp(s + 4 * i, s + 4 * (i + 1), u, b);
        ref_slerp(a, b, 2 * u * (1 - u), out);
    }
}

START_TEST(test_squad_reference) {
    qc_trajectory *tr;
    int i, j;
    make_keyframes(0, 5);
    tr = make(QC_TRAJ_SQUAD, QC_RANGE_ERROR);
    for (i = 0; i + 1 < NK; ++i)
        for (j = 0; j <= 10; ++j) {
            double t = inner_time(i, j / 10.0), q[4], ref[4];
            if (j == 10 && i + 2 < NK) continue;
            eval_q(tr, t, q);
            ref_squad(g_t, g_q, NK, t, ref);
            ck_assert_double_le(tq_angle(q, ref), 1e-14);
            if (j > 0 && j < 10) check_derivatives_fd(tr, t, 1e-8, 1e-5);
        }
    qc_trajectory_destroy(tr);
}
END_TEST

START_TEST(test_c2_spline) {
    qc_trajectory *tr;
    int i, j;
    double a0[3], a1[3];
    make_keyframes(0, 7);
    tr = make(QC_TRAJ_CUBIC_C2, QC_RANGE_ERROR);
    for (i = 0; i < NK; ++i) {
        double q[4];
        eval_q(tr, g_t[i], q);
        ck_assert_double_le(tq_angle(q, g_q + 4 * i), 1e-14);
    }
    /* continuity at interior knots: the left interval evaluated at the largest double below
     * t_k against the right interval at t_k */
    for (i = 1; i + 1 < NK; ++i) {
        double ql[4], wl[3], al[3], qr[4], wr[3], ar[3];
        ck_assert_int_eq(qc_trajectory_eval(tr, nextafter(g_t[i], -INFINITY), ql, wl, al), QC_OK);
        ck_assert_int_eq(qc_trajectory_eval(tr, g_t[i], qr, wr, ar), QC_OK);
        ck_assert_double_le(tk_dist(ql, qr, 4), 1e-14);
        ck_assert_double_le(tq_dist3(wl, wr), 1e-12);
        ck_assert_double_le(tq_dist3(al, ar), 1e-12);
        /* and the jump is not trivially zero: alpha is not constant across knots */
        ck_assert_double_gt(tq_norm3(ar), 1e-3);
    }
    /* natural ends */
    ck_assert_int_eq(qc_trajectory_eval(tr, g_t[0], NULL, NULL, a0), QC_OK);
    ck_assert_int_eq(qc_trajectory_eval(tr, g_t[NK - 1], NULL, NULL, a1), QC_OK);
    ck_assert_double_le(tq_norm3(a0), 1e-12);
    ck_assert_double_le(tq_norm3(a1), 1e-12);
    for (i = 0; i + 1 < NK; ++i)
        for (j = 1; j < 4; ++j) check_derivatives_fd(tr, inner_time(i, j / 4.0), 1e-8, 1e-5);
    qc_trajectory_destroy(tr);
}
END_TEST

START_TEST(test_c2_spline_reproduces_constant_rate) {
    /* keyframes of a constant-rate motion: the natural C2 spline through them is that motion
     * (r_i linear solves every equation), so omega is the rate and alpha zero everywhere */
    const double w[3] = {0.3, -0.8, 0.5}, q0[4] = {0.5, -0.5, 0.5, 0.5};
    double t[6] = {0, 0.3, 0.5, 1.1, 1.4, 2.0}, q[24];
    qc_trajectory *tr = NULL;
    int i;
    for (i = 0; i < 6; ++i) { double v[3] = {w[0] * t[i], w[1] * t[i], w[2] * t[i]}; tq_plus(q0, v, q + 4 * i); }
    ck_assert_int_eq(qc_trajectory_create(t, q, 6, QC_TRAJ_CUBIC_C2, &tr), QC_OK);
    for (i = 0; i < 20; ++i) {
        double tt = 2.0 * i / 19.0, qq[4], ww[3], aa[3], v[3] = {w[0] * tt, w[1] * tt, w[2] * tt}, ref[4];
        ck_assert_int_eq(qc_trajectory_eval(tr, tt, qq, ww, aa), QC_OK);
        tq_plus(q0, v, ref);
        ck_assert_double_le(tq_angle(qq, ref), 1e-14);
        ck_assert_double_le(tq_dist3(ww, w), 1e-13);
        ck_assert_double_le(tq_norm3(aa), 1e-12);
    }
    qc_trajectory_destroy(tr);
}
END_TEST

START_TEST(test_c2_spline_large_steps) {
    /* 2.3 rad to pi (1 - 2^-20) between keyframes: still interpolating and C2 (relative to
     * |alpha|); none of these 40 is refused (test_c2_solvable counts refusals) */
    int trial, i, refused = 0;
    for (trial = 0; trial < 40; ++trial) {
        tk_rng r = {200 + trial};
        double t[10], q[40], cur[4];
        qc_trajectory *tr = NULL;
        tk_unit_quat(&r, cur);
        for (i = 0; i < 10; ++i) {
            double v[3];
            t[i] = i == 0 ? 0 : t[i - 1] + tk_range(&r, 0.2, 1.0);
            if (i) { tk_rotvec(&r, v, tk_range(&r, 2.3, M_PI * (1.0 - 0x1p-20))); tq_plus(cur, v, cur); }
            memcpy(q + 4 * i, cur, sizeof cur);
        }
        {
            const int s = qc_trajectory_create(t, q, 10, QC_TRAJ_CUBIC_C2, &tr);
            if (s == QC_ERR_NOT_CONVERGED) { ++refused; continue; }
            ck_assert_int_eq(s, QC_OK);
        }
        for (i = 1; i < 9; ++i) {
            double wl[3], al[3], wr[3], ar[3], qq[4];
            ck_assert_int_eq(qc_trajectory_eval(tr, nextafter(t[i], -INFINITY), NULL, wl, al), QC_OK);
            ck_assert_int_eq(qc_trajectory_eval(tr, t[i], qq, wr, ar), QC_OK);
            ck_assert_double_le(tq_angle(qq, q + 4 * i), 1e-13);
            ck_assert_double_le(tq_dist3(wl, wr), 1e-13 * (1 + tq_norm3(wr)));
            ck_assert_double_le(tq_dist3(al, ar), 1e-13 * (1 + tq_norm3(ar)));
        }
        qc_trajectory_destroy(tr);
    }
    ck_assert_int_eq(refused, 0);
}
END_TEST


/* Continuity for keyframes up to pi apart: random keyframe sets whose neighbours are 0.05 rad
 * to pi (1 - 2^-20) apart (a quarter of the steps above 3 rad), on uniform, random and clustered
 * spacing (BSPLINE: uniform only), every kind. Each interval is sampled densely (2000 steps,
 * and the left limit at each knot); between consecutive samples the attitude may move at most
 * 1.5 max |omega| dt + 1e-12 + e (omega as reported at both samples), so a jump of the attitude
 * (SQUAD's inner slerp switching branch) or an omega that does not describe the motion fails;
 * e = 32 u (|omega(t_i)| + |omega(t_i+1)|) h_i is the rounding of a chart value that a cubic
 * with those end rates reaches (CUBIC_C2 next to keyframes nanoseconds apart starts intervals
 * of a second at 1e8 rad/s: its terms cancel from 1e8 rad down to the step).
 * CUBIC_C2 may refuse with QC_ERR_NOT_CONVERGED (its natural spline need not exist when
 * rotations of radians lie between keyframes nanoseconds apart), never on uniform spacing. */
static void make_wide_keyframes(tk_rng *r, int n, int spacing, double *t, double *q) {
    double cur[4];
    int i, k;
    tk_unit_quat(r, cur);
    for (i = 0; i < n; ++i) {
        double v[3], s;
        if (i == 0) t[0] = tk_range(r, -2.0, 2.0);
        else if (spacing == 0) t[i] = t[0] + 0.7 * i;
        else if (spacing == 1) t[i] = t[i - 1] + tk_range(r, 0.05, 2.0);
        else t[i] = t[i - 1] + (tk_uniform(r) < 0.4 ? tk_range(r, 0.3e-9, 3e-9) : tk_range(r, 0.2, 1.0));
        if (i > 0) {
            const double a = tk_uniform(r) < 0.25 ? tk_range(r, 3.0, M_PI * (1.0 - 0x1p-20))
                                                  : tk_range(r, 0.05, M_PI * (1.0 - 0x1p-20));
            tk_rotvec(r, v, a);
            tq_plus(cur, v, cur);
        }
        s = tk_uniform(r) < 0.3 ? -1.0 : 1.0;
        for (k = 0; k < 4; ++k) q[4 * i + k] = s * cur[k];
    }
}

START_TEST(test_continuity_wide_keyframes) {
    const long nstep = tk_samples(2000); /* evaluations per interval */
    tk_rng r = {31};
    int kind, spacing, trial, created = 0, refused[3] = {0, 0, 0};
    double worst = 0.0;
    for (kind = 0; kind < 4; ++kind)
        for (spacing = 0; spacing < 3; ++spacing) {
            if (kind == QC_TRAJ_BSPLINE && spacing > 0) continue;
            for (trial = 0; trial < 12; ++trial) {
                const int n = 7;
                double t[7], q[28], tb, te;
                qc_trajectory *tr = NULL;
                int i, j;
                make_wide_keyframes(&r, n, spacing, t, q);
                {
                    const int s = qc_trajectory_create(t, q, n, kind, &tr);
                    if (s == QC_ERR_NOT_CONVERGED && kind == QC_TRAJ_CUBIC_C2 && spacing > 0) {
                        ck_assert_ptr_null(tr);
                        ++refused[spacing];
                        continue;
                    }
                    ck_assert_int_eq(s, QC_OK);
                }
                ++created;
                ck_assert_int_eq(qc_trajectory_range(tr, &tb, &te), QC_OK);
                for (i = 0; i + 1 < n; ++i) {
                    const double a = fmax(t[i], tb), b = fmin(t[i + 1], te);
                    double qp[4], wp[3], tp = a, wa[3], wb[3], e, e_left = 0.0;
                    if (!(a < b)) continue;
                    ck_assert_int_eq(qc_trajectory_eval(tr, a, qp, wa, NULL), QC_OK);
                    ck_assert_int_eq(qc_trajectory_eval(tr, nextafter(b, -INFINITY), NULL, wb, NULL), QC_OK);
                    memcpy(wp, wa, sizeof wa);
                    e = 32.0 * 0x1p-53 * (tq_norm3(wa) + tq_norm3(wb)) * (b - a);
                    if (i > 0 && a > tb) {
                        /* the left limit at the knot, with the rounding of the interval before */
                        double ql[4], wl[3], tl = nextafter(a, -INFINITY), w0[3], d, allowed;
                        ck_assert_int_eq(qc_trajectory_eval(tr, fmax(t[i - 1], tb), NULL, w0, NULL), QC_OK);
                        ck_assert_int_eq(qc_trajectory_eval(tr, tl, ql, wl, NULL), QC_OK);
                        e_left = 32.0 * 0x1p-53 * (tq_norm3(w0) + tq_norm3(wl)) * (a - fmax(t[i - 1], tb));
                        d = tq_angle(ql, qp);
                        allowed = 1.5 * fmax(tq_norm3(wl), tq_norm3(wp)) * (a - tl) + 1e-12 + e + e_left;
                        if (d / allowed > worst) worst = d / allowed;
                        if (d > allowed)
                            ck_abort_msg("kind %d, spacing %d, trial %d: jump of %g rad at knot %d (allowed %g)", kind,
                                         spacing, trial, d, i, allowed);
                    }
                    for (j = 1; j <= nstep; ++j) {
                        const double tt = j == nstep ? nextafter(b, -INFINITY) : a + (b - a) * j / (double)nstep;
                        double qq[4], ww[3], d, allowed;
                        if (!(tt > tp)) continue;
                        ck_assert_int_eq(qc_trajectory_eval(tr, tt, qq, ww, NULL), QC_OK);
                        d = tq_angle(qq, qp);
                        allowed = 1.5 * fmax(tq_norm3(ww), tq_norm3(wp)) * (tt - tp) + 1e-12 + e;
                        if (d / allowed > worst) worst = d / allowed;
                        if (d > allowed)
                            ck_abort_msg("kind %d, spacing %d, trial %d: the attitude moves %g rad in %g at t = %.17g "
                                         "(interval %d, eta %.4f); omega allows %g", kind, spacing, trial, d,
                                         tt - tp, tt, i, (tt - t[i]) / (t[i + 1] - t[i]), allowed);
                        memcpy(qp, qq, sizeof qq);
                        memcpy(wp, ww, sizeof ww);
                        tp = tt;
                    }
                }
                qc_trajectory_destroy(tr);
            }
        }
    printf("continuity, keyframes up to pi apart: %d trajectories, largest step / allowed %.3g; CUBIC_C2 "
           "refused %d of 12 (random spacing), %d of 12 (clustered)\n", created, worst, refused[1], refused[2]);
    ck_assert_int_le(refused[1], 1);
}
END_TEST

START_TEST(test_squad_c1_wide_keyframes) {
    /* on uniform spacing SQUAD is C1 at the knots, also with keyframes up to pi apart (the
     * inner slerps follow the stored quaternions, and at the knots their logarithm is the
     * shortest one) */
    tk_rng r = {37};
    int trial, i;
    for (trial = 0; trial < 30; ++trial) {
        double t[8], q[32], qp[4], wl[3], wr[3], ql[4];
        qc_trajectory *tr = NULL;
        make_wide_keyframes(&r, 8, 0, t, q);
        ck_assert_int_eq(qc_trajectory_create(t, q, 8, QC_TRAJ_SQUAD, &tr), QC_OK);
        for (i = 1; i < 7; ++i) {
            ck_assert_int_eq(qc_trajectory_eval(tr, nextafter(t[i], -INFINITY), ql, wl, NULL), QC_OK);
            ck_assert_int_eq(qc_trajectory_eval(tr, t[i], qp, wr, NULL), QC_OK);
            ck_assert_double_le(tq_angle(qp, q + 4 * i), 1e-14);
            ck_assert_double_le(tq_dist3(wl, wr), 1e-12 * (1 + tq_norm3(wr)));
        }
        qc_trajectory_destroy(tr);
    }
}
END_TEST

/* How often CUBIC_C2 finds its spline (QC_ERR_NOT_CONVERGED otherwise): 300 random sets of 7
 * keyframes per band of step angles and spacing pattern (even 0.7; random 0.05-2; clustered:
 * 40 % of the gaps 3e-10 to 3e-9, the others 0.2-1). Printed as a table; asserted: every set on
 * even spacing, all but 1 % on random spacing. */
START_TEST(test_c2_solvable) {
    static const double lo[7] = {0.0, 0.5, 1.0, 1.5, 2.0, 0.05, 2.5};
    static const double hi[7] = {0.5, 1.0, 1.5, 2.0, 2.5, M_PI * (1 - 0x1p-20), M_PI * (1 - 0x1p-20)};
    const long nsets = tk_samples(300);
    tk_rng r = {5};
    int sp, band, fails[3] = {0, 0, 0};
    printf("CUBIC_C2 not converged, of %ld sets: steps  0-0.5 0.5-1  1-1.5 1.5-2  2-2.5 0.05-pi 2.5-pi\n", nsets);
    for (sp = 0; sp < 3; ++sp) {
        printf("  %-40s", sp == 0 ? "even spacing" : (sp == 1 ? "random spacing" : "clustered (ns pairs)"));
        for (band = 0; band < 7; ++band) {
            int trial, fail = 0;
            for (trial = 0; trial < nsets; ++trial) {
                double t[7], q[28], cur[4];
                qc_trajectory *tr = NULL;
                int i, s;
                tk_unit_quat(&r, cur);
                for (i = 0; i < 7; ++i) {
                    double v[3];
                    if (i == 0) t[0] = 0;
                    else if (sp == 0) t[i] = 0.7 * i;
                    else if (sp == 1) t[i] = t[i - 1] + tk_range(&r, 0.05, 2.0);
                    else t[i] = t[i - 1] + (tk_uniform(&r) < 0.4 ? tk_range(&r, 0.3e-9, 3e-9) : tk_range(&r, 0.2, 1.0));
                    if (i) { tk_rotvec(&r, v, tk_range(&r, lo[band], hi[band])); tq_plus(cur, v, cur); }
                    memcpy(q + 4 * i, cur, sizeof cur);
                }
                s = qc_trajectory_create(t, q, 7, QC_TRAJ_CUBIC_C2, &tr);
                if (s == QC_ERR_NOT_CONVERGED) ++fail;
                else ck_assert_int_eq(s, QC_OK);
                qc_trajectory_destroy(tr);
            }
            printf(" %5d", fail);
            fflush(stdout);
            fails[sp] += fail;
        }
        printf("\n");
    }
    ck_assert_int_eq(fails[0], 0);
    ck_assert_int_le(fails[1], 7 * nsets / 100); /* 1 % of the 7 bands' sets */
}
END_TEST

START_TEST(test_bspline) {
    qc_trajectory *tr, *tp;
    double tb, te;
    int i, j, k, c;
    make_keyframes(1, 9);
    tr = make(QC_TRAJ_BSPLINE, QC_RANGE_ERROR);
    ck_assert_int_eq(qc_trajectory_range(tr, &tb, &te), QC_OK);
    ck_assert(tb == g_t[1] && te == g_t[NK - 2]);
    for (i = 1; i + 2 < NK; ++i)
        for (j = 1; j < 4; ++j) check_derivatives_fd(tr, inner_time(i, j / 4.0), 1e-8, 1e-5);
    /* C2 at the knots */
    for (i = 2; i + 2 < NK; ++i) {
        double wl[3], al[3], wr[3], ar[3];
        ck_assert_int_eq(qc_trajectory_eval(tr, nextafter(g_t[i], -INFINITY), NULL, wl, al), QC_OK);
        ck_assert_int_eq(qc_trajectory_eval(tr, g_t[i], NULL, wr, ar), QC_OK);
        ck_assert_double_le(tq_dist3(wl, wr), 1e-12);
        ck_assert_double_le(tq_dist3(al, ar), 1e-12);
    }
    /* control Jacobians against central differences through (+) and (-) */
    for (i = 1; i + 2 < NK; ++i)
        for (j = 0; j < 3; ++j) {
            const double t = inner_time(i, j / 3.0), d = 1e-6;
            double J[36], q[4];
            size_t first = 99;
            ck_assert_int_eq(qc_trajectory_control_jacobians(tr, t, &first, J), QC_OK);
            ck_assert_uint_eq(first, (size_t)(i - 1));
            eval_q(tr, t, q);
            for (c = 0; c < 4; ++c)
                for (k = 0; k < 3; ++k) {
                    double qs[4 * NK], e[3] = {0, 0, 0}, qa[4], qb[4], va[3], vb[3];
                    int r;
                    memcpy(qs, g_q, sizeof qs);
                    e[k] = d; tq_plus(g_q + 4 * (first + c), e, qs + 4 * (first + c));
                    tp = NULL;
                    ck_assert_int_eq(qc_trajectory_create(g_t, qs, NK, QC_TRAJ_BSPLINE, &tp), QC_OK);
                    eval_q(tp, t, qa); qc_trajectory_destroy(tp);
                    e[k] = -d; tq_plus(g_q + 4 * (first + c), e, qs + 4 * (first + c));
                    ck_assert_int_eq(qc_trajectory_create(g_t, qs, NK, QC_TRAJ_BSPLINE, &tp), QC_OK);
                    eval_q(tp, t, qb); qc_trajectory_destroy(tp);
                    tq_minus(qa, q, va); tq_minus(qb, q, vb);
                    for (r = 0; r < 3; ++r)
                        ck_assert_double_le(fabs((va[r] - vb[r]) / (2 * d) - J[9 * c + 3 * r + k]), 1e-8);
                }
        }
    qc_trajectory_destroy(tr);
    {
        /* extrapolating to 1e308 at 10 rad/s: the rotation vector overflows */
        const double tt[2] = {0, 0.1}, qq[8] = {1, 0, 0, 0, 0.87758256189037276, 0.47942553860420301, 0, 0};
        double q[4];
        tr = NULL;
        ck_assert_int_eq(qc_trajectory_create_ex(tt, qq, 2, QC_TRAJ_SLERP, QC_RANGE_EXTRAPOLATE, &tr), QC_OK);
        tk_fill(q, 4);
        ck_assert_int_eq(qc_trajectory_eval(tr, 1e308, q, NULL, NULL), QC_ERR_OVERFLOW);
        ck_assert(tk_untouched(q, 4));
        ck_assert_int_eq(qc_trajectory_eval(tr, 1e3, q, NULL, NULL), QC_OK);
        qc_trajectory_destroy(tr);
    }
    /* non-uniform times are refused */
    make_keyframes(0, 9);
    tp = NULL;
    ck_assert_int_eq(qc_trajectory_create(g_t, g_q, NK, QC_TRAJ_BSPLINE, &tp), QC_ERR_INVALID_ARGUMENT);
    ck_assert_ptr_null(tp);
}
END_TEST

START_TEST(test_sign_of_keyframes_irrelevant) {
    double qf[4 * NK];
    int kind, i, k;
    make_keyframes(1, 13);
    for (i = 0; i < NK; ++i)
        for (k = 0; k < 4; ++k) qf[4 * i + k] = (i % 2) ? -g_q[4 * i + k] : g_q[4 * i + k];
    for (kind = 0; kind < 4; ++kind) {
        qc_trajectory *a = make(kind, QC_RANGE_ERROR), *b = NULL;
        double tb, te;
        ck_assert_int_eq(qc_trajectory_create(g_t, qf, NK, kind, &b), QC_OK);
        ck_assert_int_eq(qc_trajectory_range(a, &tb, &te), QC_OK);
        for (i = 0; i <= 20; ++i) {
            double t = tb + (te - tb) * i / 20.0, qa[4], wa[3], aa[3], qb[4], wb[3], ab[3];
            ck_assert_int_eq(qc_trajectory_eval(a, t, qa, wa, aa), QC_OK);
            ck_assert_int_eq(qc_trajectory_eval(b, t, qb, wb, ab), QC_OK);
            ck_assert_double_le(tq_angle(qa, qb), 1e-14);
            ck_assert_double_le(tq_dist3(wa, wb), 1e-12);
            ck_assert_double_le(tq_dist3(aa, ab), 1e-10);
        }
        qc_trajectory_destroy(a);
        qc_trajectory_destroy(b);
    }
}
END_TEST

START_TEST(test_policies_and_queries) {
    int kind;
    make_keyframes(1, 17);
    for (kind = 0; kind < 4; ++kind) {
        qc_trajectory *e = make(kind, QC_RANGE_ERROR), *c = make(kind, QC_RANGE_CLAMP),
                      *x = make(kind, QC_RANGE_EXTRAPOLATE);
        double tb, te, q[4], w[3], a[3], qe[4], we[3], ref[4], v[3];
        size_t n = 0;
        int32_t k = -1, p = -1;
        ck_assert_int_eq(qc_trajectory_range(e, &tb, &te), QC_OK);
        ck_assert_int_eq(qc_trajectory_sample_count(e, &n), QC_OK);
        ck_assert_uint_eq(n, NK);
        ck_assert_int_eq(qc_trajectory_info(x, &k, &p), QC_OK);
        ck_assert_int_eq(k, kind);
        ck_assert_int_eq(p, QC_RANGE_EXTRAPOLATE);
        ck_assert_int_eq(qc_trajectory_info(x, NULL, NULL), QC_ERR_INVALID_ARGUMENT);
        tk_fill(q, 4);
        ck_assert_int_eq(qc_trajectory_eval(e, te + 0.1, q, NULL, NULL), QC_ERR_OUT_OF_RANGE);
        ck_assert_int_eq(qc_trajectory_eval(e, tb - 1e-9, q, NULL, NULL), QC_ERR_OUT_OF_RANGE);
        ck_assert(tk_untouched(q, 4));
        ck_assert_int_eq(qc_trajectory_eval(e, te, q, NULL, NULL), QC_OK);
        /* clamp: the end's attitude, at rest */
        ck_assert_int_eq(qc_trajectory_eval(e, te, qe, we, NULL), QC_OK);
        ck_assert_int_eq(qc_trajectory_eval(c, te + 3.0, q, w, a), QC_OK);
        ck_assert_double_le(tk_dist(q, qe, 4), 0.0);
        ck_assert(tq_norm3(w) == 0.0 && tq_norm3(a) == 0.0);
        /* extrapolate: q_e (+) (t - t_e) omega_e */
        ck_assert_int_eq(qc_trajectory_eval(x, te + 0.7, q, w, a), QC_OK);
        v[0] = 0.7 * we[0]; v[1] = 0.7 * we[1]; v[2] = 0.7 * we[2];
        tq_plus(qe, v, ref);
        ck_assert_double_le(tq_angle(q, ref), 1e-14);
        ck_assert_double_le(tq_dist3(w, we), 0.0);
        ck_assert(tq_norm3(a) == 0.0);
        ck_assert_int_eq(qc_trajectory_eval(x, tb - 0.5, qe, we, NULL), QC_OK);
        ck_assert_int_eq(qc_trajectory_eval(e, tb, q, w, NULL), QC_OK);
        v[0] = -0.5 * w[0]; v[1] = -0.5 * w[1]; v[2] = -0.5 * w[2];
        tq_plus(q, v, ref);
        ck_assert_double_le(tq_angle(qe, ref), 1e-14);
        if (kind == QC_TRAJ_BSPLINE) {
            double J[36];
            size_t f;
            ck_assert_int_eq(qc_trajectory_control_jacobians(e, te + 1, &f, J), QC_ERR_OUT_OF_RANGE);
            ck_assert_int_eq(qc_trajectory_control_jacobians(x, te + 1, &f, J), QC_ERR_OUT_OF_RANGE);
            ck_assert_int_eq(qc_trajectory_control_jacobians(c, te + 1, &f, J), QC_OK);
            ck_assert_uint_eq(f, NK - 4);
        } else {
            double J[36];
            size_t f;
            ck_assert_int_eq(qc_trajectory_control_jacobians(e, tb, &f, J), QC_ERR_INVALID_ARGUMENT);
        }
        qc_trajectory_destroy(e);
        qc_trajectory_destroy(c);
        qc_trajectory_destroy(x);
    }
}
END_TEST

START_TEST(test_eval_many) {
    qc_trajectory *tr;
    double t[40], q[160], w[120], a[120], buf[160];
    int j;
    make_keyframes(0, 19);
    tr = make(QC_TRAJ_CUBIC_C2, QC_RANGE_ERROR);
    for (j = 0; j < 40; ++j) t[j] = g_t[0] + (g_t[NK - 1] - g_t[0]) * j / 39.0;
    ck_assert_int_eq(qc_trajectory_eval_many(tr, t, 40, q, w, a), QC_OK);
    for (j = 0; j < 40; ++j) {
        double qq[4], ww[3], aa[3];
        ck_assert_int_eq(qc_trajectory_eval(tr, t[j], qq, ww, aa), QC_OK);
        ck_assert(memcmp(qq, q + 4 * j, sizeof qq) == 0);
        ck_assert(memcmp(ww, w + 3 * j, sizeof ww) == 0);
        ck_assert(memcmp(aa, a + 3 * j, sizeof aa) == 0);
    }
    /* in place: q written over the times */
    memcpy(buf, t, sizeof t);
    ck_assert_int_eq(qc_trajectory_eval_many(tr, buf, 40, buf, NULL, NULL), QC_OK);
    ck_assert(memcmp(buf, q, sizeof q) == 0);
    /* one bad time: nothing written */
    tk_fill(q, 160);
    t[17] = g_t[NK - 1] + 1.0;
    ck_assert_int_eq(qc_trajectory_eval_many(tr, t, 40, q, NULL, NULL), QC_ERR_OUT_OF_RANGE);
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "t[17]"));
    t[17] = NAN;
    ck_assert_int_eq(qc_trajectory_eval_many(tr, t, 40, q, NULL, NULL), QC_ERR_NOT_FINITE);
    ck_assert(tk_untouched(q, 160));
    ck_assert_int_eq(qc_trajectory_eval_many(tr, t, 0, q, NULL, NULL), QC_OK);
    ck_assert_int_eq(qc_trajectory_eval_many(tr, NULL, 3, q, NULL, NULL), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_trajectory_eval_many(NULL, t, 3, q, NULL, NULL), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_trajectory_eval_many(tr, t, 3, NULL, NULL, NULL), QC_ERR_INVALID_ARGUMENT);
    qc_trajectory_destroy(tr);
}
END_TEST

START_TEST(test_create_errors) {
    qc_trajectory *tr = (qc_trajectory *)&tr; /* a sentinel: must stay untouched */
    qc_trajectory *const sentinel = tr;
    double t[NK], q[4 * NK], dummy = 0, x, x4[4];
    size_t n;
    make_keyframes(1, 23);
    memcpy(t, g_t, sizeof t);
    memcpy(q, g_q, sizeof q);
    ck_assert_int_eq(qc_trajectory_create(NULL, q, NK, 0, &tr), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_trajectory_create(t, NULL, NK, 0, &tr), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_trajectory_create(t, q, NK, 0, NULL), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_trajectory_create(t, q, NK, 4, &tr), QC_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(qc_trajectory_create(t, q, NK, -1, &tr), QC_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(qc_trajectory_create_ex(t, q, NK, 0, 3, &tr), QC_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(qc_trajectory_create(t, q, 0, QC_TRAJ_SLERP, &tr), QC_ERR_TOO_FEW_SAMPLES);
    ck_assert_int_eq(qc_trajectory_create(t, q, 1, QC_TRAJ_SQUAD, &tr), QC_ERR_TOO_FEW_SAMPLES);
    ck_assert_int_eq(qc_trajectory_create(t, q, 1, QC_TRAJ_CUBIC_C2, &tr), QC_ERR_TOO_FEW_SAMPLES);
    ck_assert_int_eq(qc_trajectory_create(t, q, 3, QC_TRAJ_BSPLINE, &tr), QC_ERR_TOO_FEW_SAMPLES);
    t[4] = NAN;
    ck_assert_int_eq(qc_trajectory_create(t, q, NK, 0, &tr), QC_ERR_NOT_FINITE);
    t[4] = g_t[4];
    q[13] = NAN;
    ck_assert_int_eq(qc_trajectory_create(t, q, NK, 1, &tr), QC_ERR_NOT_FINITE);
    q[13] = g_q[13];
    t[4] = t[3];
    ck_assert_int_eq(qc_trajectory_create(t, q, NK, 2, &tr), QC_ERR_UNSORTED);
    t[4] = t[3] - 0.1;
    ck_assert_int_eq(qc_trajectory_create(t, q, NK, 2, &tr), QC_ERR_UNSORTED);
    t[4] = g_t[4];
    q[8] *= 1.01;
    ck_assert_int_eq(qc_trajectory_create(t, q, NK, 3, &tr), QC_ERR_NOT_UNIT);
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "sample 2"));
    /* allocation failure, before the (tiny) arrays would be read past their end (2^44 samples:
     * 2^49 bytes of copies, more than any address space) */
    ck_assert_int_eq(qc_trajectory_create(&dummy, &dummy, (size_t)1 << 44, 0, &tr), QC_ERR_NOMEM);
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "out of memory"));
    ck_assert_int_eq(qc_trajectory_create(&dummy, &dummy, SIZE_MAX / 2, 0, &tr), QC_ERR_NOMEM);
    /* intervals of 1e-310 s: omega = angle / 1e-310 is not representable */
    {
        const double tt[3] = {0, 1e-310, 2e-310}, qq[12] = {1, 0, 0, 0, 0.99875026039496628, 0.049979169270678331, 0, 0,
                                                           0.99500416527802582, 0.099833416646828155, 0, 0};
        ck_assert_int_eq(qc_trajectory_create(tt, qq, 3, QC_TRAJ_SLERP, &tr), QC_ERR_OVERFLOW);
    }
    ck_assert_ptr_eq(tr, sentinel);
    /* queries on NULL */
    qc_trajectory_destroy(NULL);
    ck_assert_int_eq(qc_trajectory_eval(NULL, 0, x4, NULL, NULL), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_trajectory_range(NULL, &x, &x), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_trajectory_sample_count(NULL, &n), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_trajectory_info(NULL, NULL, NULL), QC_ERR_NULL_POINTER);
    {
        double J[36];
        size_t f;
        ck_assert_int_eq(qc_trajectory_control_jacobians(NULL, 0, &f, J), QC_ERR_NULL_POINTER);
    }
    /* the caller's arrays are copied: changing them after creation changes nothing */
    q[8] = g_q[8];
    tr = NULL;
    ck_assert_int_eq(qc_trajectory_create(t, q, NK, QC_TRAJ_CUBIC_C2, &tr), QC_OK);
    {
        double a[4], b[4], tm = 0.5 * (g_t[2] + g_t[3]);
        eval_q(tr, tm, a);
        memset(q, 0, sizeof q);
        t[3] = 1e9;
        eval_q(tr, tm, b);
        ck_assert(memcmp(a, b, sizeof a) == 0);
        ck_assert_int_eq(qc_trajectory_eval(tr, tm, NULL, NULL, NULL), QC_ERR_INVALID_ARGUMENT);
        ck_assert_int_eq(qc_trajectory_eval(tr, NAN, a, NULL, NULL), QC_ERR_NOT_FINITE);
        ck_assert_int_eq(qc_trajectory_range(tr, NULL, &x), QC_ERR_NULL_POINTER);
        ck_assert_int_eq(qc_trajectory_sample_count(tr, NULL), QC_ERR_NULL_POINTER);
    }
    qc_trajectory_destroy(tr);
}
END_TEST

/* concurrent evaluation of shared handles: every thread must see exactly the single-threaded
 * results */
#define NT 4
#define NE 3000
static qc_trajectory *g_tr[4];
static double g_ref[4][NE][10], g_times[4][NE];
static void *eval_worker(void *arg) {
    long id = (long)arg, bad = 0;
    int rep, kind, j;
    for (rep = 0; rep < 3; ++rep)
        for (kind = 0; kind < 4; ++kind)
            for (j = 0; j < NE; ++j) {
                const int jj = (int)((j * 7 + id * 131) % NE);
                double r[10];
                if (qc_trajectory_eval(g_tr[kind], g_times[kind][jj], r, r + 4, r + 7) != QC_OK ||
                    memcmp(r, g_ref[kind][jj], sizeof r) != 0)
                    ++bad;
            }
    return (void *)bad;
}

START_TEST(test_threads) {
    pthread_t th[NT];
    int kind, j;
    long i;
    make_keyframes(1, 29);
    for (kind = 0; kind < 4; ++kind) {
        double tb, te;
        g_tr[kind] = make(kind, QC_RANGE_EXTRAPOLATE);
        ck_assert_int_eq(qc_trajectory_range(g_tr[kind], &tb, &te), QC_OK);
        for (j = 0; j < NE; ++j) {
            g_times[kind][j] = tb - 0.2 + (te - tb + 0.4) * j / (NE - 1.0);
            ck_assert_int_eq(qc_trajectory_eval(g_tr[kind], g_times[kind][j], g_ref[kind][j],
                                                g_ref[kind][j] + 4, g_ref[kind][j] + 7), QC_OK);
        }
    }
    for (i = 0; i < NT; ++i) ck_assert_int_eq(pthread_create(&th[i], NULL, eval_worker, (void *)i), 0);
    for (i = 0; i < NT; ++i) {
        void *bad;
        ck_assert_int_eq(pthread_join(th[i], &bad), 0);
        ck_assert_int_eq((long)bad, 0);
    }
    for (kind = 0; kind < 4; ++kind) qc_trajectory_destroy(g_tr[kind]);
}
END_TEST

int main(void) {
    Suite *s = suite_create("time_trajectory");
    TCase *tc = tcase_create("trajectory");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_slerp);
    tcase_add_test(tc, test_squad_reference);
    tcase_add_test(tc, test_c2_spline);
    tcase_add_test(tc, test_c2_spline_reproduces_constant_rate);
    tcase_add_test(tc, test_c2_spline_large_steps);
    tcase_add_test(tc, test_c2_solvable);
    tcase_add_test(tc, test_continuity_wide_keyframes);
    tcase_add_test(tc, test_squad_c1_wide_keyframes);
    tcase_add_test(tc, test_bspline);
    tcase_add_test(tc, test_sign_of_keyframes_irrelevant);
    tcase_add_test(tc, test_policies_and_queries);
    tcase_add_test(tc, test_eval_many);
    tcase_add_test(tc, test_create_errors);
    tcase_add_test(tc, test_threads);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
