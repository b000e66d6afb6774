/* SPDX-License-Identifier: MIT */
/* Derivative rules over time (eq. 39-65): qc_rate_compose (eq. 52), qc_rate_inverse (eq. 56),
 * qc_rate_between (eq. 58), qc_rate_boxminus (d/dt of the tangent vector q (-) p),
 * qc_rate_boxminus_group (eq. 60-65), and the conversions body rate <-> qdot <-> world rate.
 *
 * References: finite differences of analytic trajectories q(t) = Exp(e t) c Exp(a t + b t^2),
 * body rates by the notes' definition (eq. 40) omega = lim Log(q(t)^-1 q(t + dt)) / dt, taken
 * centrally as D(h) = Log(q(t - h)^-1 q(t + h)) / (2h) with one Richardson step
 * (4 D(h/2) - D(h)) / 3; for q (-) p an exact reference: q(t) = p(t) Exp(d0 + d1 (t - t0)),
 * so that d/dt (q (-) p) = d1 exactly. The notes' quaternion forms of eq. 52, 56, 58 are also
 * evaluated independently with qc_compose on pure quaternions.
 *
 * Tolerances. Rates are at most |e| + |a| + 2 |b| |t| <= 5 rad/s. With h = 1e-3 the Richardson
 * truncation error is ~h^4 |omega|^5 / 120 ~ 3e-11, and the rounding of q(t +- h) (a few u) over
 * 2h, times 3 for the combination, ~2e-12: FD rates are good to ~5e-11. Rules then multiply
 * them by rotations (norm 1) and, for qc_rate_boxminus, by J_r^-1 (norm <= pi/2 on |d| <= pi):
 * errors <= ~2e-10. RATE_TOL = 1e-9 (1 + |reference|). Identities computed without differences
 * (roundtrips, the notes' quaternion forms) hold to a few u: 16 u (1 + |values|).
 * Prints one table: the worst error per rule and regime. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "testkit.h"

#ifndef M_PI /* not in strict ISO C */
#define M_PI 3.14159265358979323846
#endif

#define RATE_TOL 1e-9
#define ID_TOL (16 * TK_U)
#define NPTS 300
#define FD_H 1e-3

/* ---------------------------------------------------------------- trajectories */

typedef struct { double e[3], c[4], a[3], b[3]; } traj_t;

static void traj_random(tk_rng *g, traj_t *T) {
    int i;
    for (i = 0; i < 3; ++i) {
        T->e[i] = tk_range(g, -1, 1) / sqrt(3.0);
        T->a[i] = tk_range(g, -2, 2) / sqrt(3.0);
        T->b[i] = tk_range(g, -1, 1) / sqrt(3.0);
    }
    tk_unit_quat(g, T->c);
}
/* q(t) = Exp(e t) c Exp(a t + b t^2) */
static void traj_eval(const traj_t *T, double t, double q[4]) {
    double v[3], E1[4], E2[4], m[4];
    int i;
    for (i = 0; i < 3; ++i) v[i] = T->e[i] * t;
    ck_assert_int_eq(qc_expmap(v, E1), QC_OK);
    for (i = 0; i < 3; ++i) v[i] = T->a[i] * t + T->b[i] * t * t;
    ck_assert_int_eq(qc_expmap(v, E2), QC_OK);
    ck_assert_int_eq(qc_compose(E1, T->c, m), QC_OK);
    ck_assert_int_eq(qc_compose(m, E2, q), QC_OK);
}

/* a quaternion-valued function of time built from one or two trajectories */
enum { G_ONE, G_PRODUCT, G_INVERSE, G_BETWEEN, G_PLUS_D, G_GROUP };
typedef struct {
    int kind;
    const traj_t *T1, *T2;
    double d0[3], d1[3], t0; /* G_PLUS_D / G_GROUP: q(t) = p(t) Exp(d0 + d1 (t - t0)), p = T1 */
} qfun_t;

static void qfun_eval(const qfun_t *F, double t, double q[4]) {
    double a[4], b[4], ac[4], v[3], E[4], x[4];
    int i;
    traj_eval(F->T1, t, a);
    switch (F->kind) {
        case G_ONE: memcpy(q, a, sizeof a); return;
        case G_PRODUCT: traj_eval(F->T2, t, b); ck_assert_int_eq(qc_compose(a, b, q), QC_OK); return;
        case G_INVERSE: ck_assert_int_eq(qc_conjugate(a, q), QC_OK); return;
        case G_BETWEEN:
            traj_eval(F->T2, t, b);
            ck_assert_int_eq(qc_conjugate(a, ac), QC_OK);
            ck_assert_int_eq(qc_compose(ac, b, q), QC_OK);
            return;
        default: /* G_PLUS_D: q = p Exp(d(t)); G_GROUP: Exp(Log(p^-1 q)) = 1 (+) (q (-) p) */
            for (i = 0; i < 3; ++i) v[i] = F->d0[i] + F->d1[i] * (t - F->t0);
            ck_assert_int_eq(qc_expmap(v, E), QC_OK);
            ck_assert_int_eq(qc_compose(a, E, x), QC_OK);
            if (F->kind == G_PLUS_D) { memcpy(q, x, sizeof x); return; }
            ck_assert_int_eq(qc_conjugate(a, ac), QC_OK);
            ck_assert_int_eq(qc_compose(ac, x, b), QC_OK);
            ck_assert_int_eq(qc_logmap(b, v), QC_OK);
            ck_assert_int_eq(qc_expmap(v, q), QC_OK);
    }
}

/* body (world) rate by eq. 40: Log(q(t-h)^-1 q(t+h)) / 2h (Log(q(t+h) q(t-h)^-1) / 2h) */
static void rate_d(const qfun_t *F, double t, double h, int world, double w[3]) {
    double qm[4], qp[4], c[4], r[4];
    int i;
    qfun_eval(F, t - h, qm);
    qfun_eval(F, t + h, qp);
    ck_assert_int_eq(qc_conjugate(qm, c), QC_OK);
    if (world) ck_assert_int_eq(qc_compose(qp, c, r), QC_OK);
    else ck_assert_int_eq(qc_compose(c, qp, r), QC_OK);
    ck_assert_int_eq(qc_logmap(r, w), QC_OK);
    for (i = 0; i < 3; ++i) w[i] /= 2 * h;
}
static void fd_rate(const qfun_t *F, double t, int world, double w[3]) {
    double w1[3], w2[3];
    int i;
    rate_d(F, t, FD_H, world, w1);
    rate_d(F, t, 0.5 * FD_H, world, w2);
    for (i = 0; i < 3; ++i) w[i] = (4 * w2[i] - w1[i]) / 3;
}
/* plain derivative of the four raw components, same scheme */
static void fd_qdot(const qfun_t *F, double t, double qd[4]) {
    double a[4], b[4], c[4], d[4];
    int i;
    qfun_eval(F, t + FD_H, a);
    qfun_eval(F, t - FD_H, b);
    qfun_eval(F, t + 0.5 * FD_H, c);
    qfun_eval(F, t - 0.5 * FD_H, d);
    for (i = 0; i < 4; ++i) qd[i] = (4 * (c[i] - d[i]) / FD_H - (a[i] - b[i]) / (2 * FD_H)) / 3;
}

/* ---------------------------------------------------------------- bookkeeping */

enum { K_COMPOSE, K_INVERSE, K_BETWEEN, K_BOXMINUS, K_GROUP, K_QDOT, K_FROM_QDOT, K_WORLD, K_FROM_WORLD, K_COUNT };
static const char *kname[K_COUNT] = {"rate_compose (eq. 52)", "rate_inverse (eq. 56)", "rate_between (eq. 58)",
                                     "rate_boxminus (d/dt d)", "rate_boxminus_group", "qdot_from_body_rate",
                                     "body_rate_from_qdot", "world_rate_from_body", "body_rate_from_world"};
enum { RG_RANDOM, RG_SMALL, RG_NEAR_PI, RG_COUNT };
static const char *rname[RG_COUNT] = {"random", "|d| 1e-9..1e-5", "|d| pi-1e-2..pi-1e-3"};
static double worst[K_COUNT][RG_COUNT];
static int cnt[K_COUNT][RG_COUNT];

/* records and returns max |x - ref| / (1 + |ref|) */
static double check_vec(int k, int rg, const double *x, const double *ref, int n) {
    const double e = tk_dist(x, ref, n) / (1.0 + tk_len(ref, n));
    if (e > worst[k][rg]) worst[k][rg] = e;
    cnt[k][rg]++;
    return e;
}

/* pure-quaternion helpers for the notes' forms: vec(a [0, w] b) */
static void sandwich(const double a[4], const double w[3], const double b[4], double out[3]) {
    const double p[4] = {0, w[0], w[1], w[2]};
    double m[4], r[4];
    ck_assert_int_eq(qc_compose(a, p, m), QC_OK);
    ck_assert_int_eq(qc_compose(m, b, r), QC_OK);
    out[0] = r[1]; out[1] = r[2]; out[2] = r[3];
}

/* ---------------------------------------------------------------- tests */

START_TEST(test_compose_inverse_between_rules) {
    tk_rng g = {0x5eed0311};
    int n, i;
    for (n = 0; n < NPTS; ++n) {
        traj_t T1, T2;
        qfun_t F1 = {G_ONE, &T1, NULL, {0}, {0}, 0}, F2 = {G_ONE, &T2, NULL, {0}, {0}, 0};
        qfun_t Fp = {G_PRODUCT, &T1, &T2, {0}, {0}, 0}, Fi = {G_INVERSE, &T1, NULL, {0}, {0}, 0};
        qfun_t Fb = {G_BETWEEN, &T1, &T2, {0}, {0}, 0};
        double t, q1[4], q2[4], q1c[4], q2c[4], w1[3], w2[3], ref[3], out[3], notes[3], tmp[3], x[4], xc[4];
        traj_random(&g, &T1);
        traj_random(&g, &T2);
        t = tk_range(&g, -1, 1);
        traj_eval(&T1, t, q1);
        traj_eval(&T2, t, q2);
        qc_conjugate(q1, q1c);
        qc_conjugate(q2, q2c);
        fd_rate(&F1, t, 0, w1);
        fd_rate(&F2, t, 0, w2);

        /* eq. 52 */
        fd_rate(&Fp, t, 0, ref);
        ck_assert_int_eq(qc_rate_compose(q2, w1, w2, out), QC_OK);
        ck_assert_msg(check_vec(K_COMPOSE, RG_RANDOM, out, ref, 3) <= RATE_TOL, "eq. 52 vs FD");
        sandwich(q2c, w1, q2, notes); /* q2^-1 omega1 q2 + omega2 */
        for (i = 0; i < 3; ++i) notes[i] += w2[i];
        ck_assert(tk_dist(out, notes, 3) <= ID_TOL * (1 + tk_len(w1, 3) + tk_len(w2, 3)));

        /* eq. 56 */
        fd_rate(&Fi, t, 0, ref);
        ck_assert_int_eq(qc_rate_inverse(q1, w1, out), QC_OK);
        ck_assert_msg(check_vec(K_INVERSE, RG_RANDOM, out, ref, 3) <= RATE_TOL, "eq. 56 vs FD");
        sandwich(q1, w1, q1c, notes); /* -q omega q^-1 */
        for (i = 0; i < 3; ++i) notes[i] = -notes[i];
        ck_assert(tk_dist(out, notes, 3) <= ID_TOL * (1 + tk_len(w1, 3)));

        /* eq. 58 */
        fd_rate(&Fb, t, 0, ref);
        ck_assert_int_eq(qc_rate_between(q1, q2, w1, w2, out), QC_OK);
        ck_assert_msg(check_vec(K_BETWEEN, RG_RANDOM, out, ref, 3) <= RATE_TOL, "eq. 58 vs FD");
        qc_compose(q1c, q2, x); /* omega2 - (q1^-1 q2)^-1 omega1 (q1^-1 q2) */
        qc_conjugate(x, xc);
        sandwich(xc, w1, x, tmp);
        for (i = 0; i < 3; ++i) notes[i] = w2[i] - tmp[i];
        ck_assert(tk_dist(out, notes, 3) <= ID_TOL * (1 + tk_len(w1, 3) + tk_len(w2, 3)));

        /* in place: out aliases an input */
        memcpy(tmp, w1, sizeof tmp);
        ck_assert_int_eq(qc_rate_between(q1, q2, tmp, w2, tmp), QC_OK);
        ck_assert(memcmp(tmp, out, sizeof tmp) == 0);
    }
}
END_TEST

START_TEST(test_boxminus_rates) {
    tk_rng g = {0x5eed0312};
    int rg, n, i;
    for (rg = 0; rg < RG_COUNT; ++rg) {
        for (n = 0; n < NPTS; ++n) {
            traj_t T;
            qfun_t Fp = {G_ONE, &T, NULL, {0}, {0}, 0}, Fq, Fg;
            double t, p[4], q[4], wp[3], wq[3], out[3], grp[3], ref[3], btw[3], ang, d1max;
            traj_random(&g, &T);
            t = tk_range(&g, -1, 1);
            /* d(t0) = d0 with |d0| in the regime; |d1| small enough near pi that |d(t)| < pi
             * over the FD window t0 +- 1e-3 (|d1| 1e-3 <= 1e-4 < pi - |d0|) */
            ang = rg == RG_RANDOM ? tk_range(&g, 0.01, 3.0)
                : rg == RG_SMALL ? pow(10.0, tk_range(&g, -9, -5)) : M_PI - pow(10.0, tk_range(&g, -3, -2));
            d1max = rg == RG_NEAR_PI ? 0.1 : 1.0;
            Fq = Fp;
            Fq.kind = G_PLUS_D;
            Fq.t0 = t;
            tk_rotvec(&g, Fq.d0, ang);
            tk_rotvec(&g, Fq.d1, tk_range(&g, 0.0, d1max));
            Fg = Fq;
            Fg.kind = G_GROUP;
            qfun_eval(&Fp, t, p);
            qfun_eval(&Fq, t, q);
            fd_rate(&Fp, t, 0, wp);
            fd_rate(&Fq, t, 0, wq);

            /* the plain derivative of the tangent vector q (-) p = d(t): exactly d1 */
            ck_assert_int_eq(qc_rate_boxminus(q, p, wq, wp, out), QC_OK);
            ck_assert_msg(check_vec(K_BOXMINUS, rg, out, Fq.d1, 3) <= RATE_TOL,
                          "d/dt (q (-) p) off by %g at |d| = %.17g", tk_dist(out, Fq.d1, 3), ang);

            /* eq. 60-65: the body rate of 1 (+) (q (-) p), against FD of that quaternion, and
             * equal to eq. 58's rate of p^-1 q (the same formula, up to rounding) */
            ck_assert_int_eq(qc_rate_boxminus_group(q, p, wq, wp, grp), QC_OK);
            fd_rate(&Fg, t, 0, ref);
            ck_assert_msg(check_vec(K_GROUP, rg, grp, ref, 3) <= RATE_TOL, "eq. 65 rate vs FD");
            ck_assert_int_eq(qc_rate_between(p, q, wp, wq, btw), QC_OK);
            ck_assert(tk_dist(grp, btw, 3) <= ID_TOL * (1 + tk_len(wp, 3) + tk_len(wq, 3)));
            /* and the two are different quantities: J_r(d) d/dt d = group rate, so they differ
             * by about 1/2 d x d1 (checked where that is far above the FD error) */
            if (rg == RG_RANDOM && ang > 0.5 && tk_len(Fq.d1, 3) > 0.5) {
                double cr[3], diff = 0.0;
                cr[0] = Fq.d0[1] * Fq.d1[2] - Fq.d0[2] * Fq.d1[1];
                cr[1] = Fq.d0[2] * Fq.d1[0] - Fq.d0[0] * Fq.d1[2];
                cr[2] = Fq.d0[0] * Fq.d1[1] - Fq.d0[1] * Fq.d1[0];
                if (tk_len(cr, 3) > 0.1) {
                    for (i = 0; i < 3; ++i) diff += (grp[i] - out[i]) * (grp[i] - out[i]);
                    ck_assert(sqrt(diff) > 1e-3);
                }
            }
        }
    }
}
END_TEST

START_TEST(test_qdot_and_world_rate) {
    tk_rng g = {0x5eed0313};
    int n, i;
    for (n = 0; n < NPTS; ++n) {
        traj_t T;
        qfun_t F = {G_ONE, &T, NULL, {0}, {0}, 0};
        double t, q[4], w[3], ww[3], qd_fd[4], qd[4], out[3], wr[3], alpha, qd2[4], wpure[4], m[4];
        traj_random(&g, &T);
        t = tk_range(&g, -1, 1);
        traj_eval(&T, t, q);
        fd_rate(&F, t, 0, w);
        fd_rate(&F, t, 1, ww);
        fd_qdot(&F, t, qd_fd);

        /* qdot = 1/2 q [0, omega] against the raw derivative, and back */
        ck_assert_int_eq(qc_qdot_from_body_rate(q, w, qd), QC_OK);
        ck_assert_msg(check_vec(K_QDOT, RG_RANDOM, qd, qd_fd, 4) <= RATE_TOL, "qdot vs FD");
        ck_assert_int_eq(qc_body_rate_from_qdot(q, qd_fd, out), QC_OK);
        ck_assert_msg(check_vec(K_FROM_QDOT, RG_RANDOM, out, w, 3) <= RATE_TOL, "omega from FD qdot");
        /* roundtrip, and the radial part of qdot is ignored (projection) */
        ck_assert_int_eq(qc_body_rate_from_qdot(q, qd, out), QC_OK);
        ck_assert(tk_dist(out, w, 3) <= ID_TOL * (1 + tk_len(w, 3)));
        alpha = tk_range(&g, -10, 10);
        for (i = 0; i < 4; ++i) qd2[i] = qd[i] + alpha * q[i];
        ck_assert_int_eq(qc_body_rate_from_qdot(q, qd2, out), QC_OK);
        ck_assert(tk_dist(out, w, 3) <= ID_TOL * (1 + tk_len(w, 3) + fabs(alpha)));

        /* world rate: against Log(q(t+h) q(t-h)^-1)/2h, back, roundtrip, and
         * qdot = 1/2 [0, omega_world] q */
        ck_assert_int_eq(qc_world_rate_from_body(q, w, out), QC_OK);
        ck_assert_msg(check_vec(K_WORLD, RG_RANDOM, out, ww, 3) <= RATE_TOL, "world rate vs FD");
        wpure[0] = 0; wpure[1] = 0.5 * out[0]; wpure[2] = 0.5 * out[1]; wpure[3] = 0.5 * out[2];
        ck_assert_int_eq(qc_compose(wpure, q, m), QC_OK);
        ck_assert(tk_dist(m, qd, 4) <= ID_TOL * (1 + tk_len(w, 3)));
        ck_assert_int_eq(qc_body_rate_from_world(q, ww, wr), QC_OK);
        ck_assert_msg(check_vec(K_FROM_WORLD, RG_RANDOM, wr, w, 3) <= RATE_TOL, "body from world FD");
        ck_assert_int_eq(qc_body_rate_from_world(q, out, wr), QC_OK);
        ck_assert(tk_dist(wr, w, 3) <= ID_TOL * (1 + tk_len(w, 3)));
    }
    {   /* q within the unit tolerance is taken as q/|q| (rates of q scaled by 1 + 5e-6 equal
         * those of q up to the rounding of the normalisation) */
        const double q[4] = {0.5, -0.5, 0.5, 0.5}, s = 1.0 + 5e-6, w[3] = {0.3, -1, 2};
        const double qs[4] = {0.5 * s, -0.5 * s, 0.5 * s, 0.5 * s};
        double a[4], b[4];
        ck_assert_int_eq(qc_rate_inverse(q, w, a), QC_OK);
        ck_assert_int_eq(qc_rate_inverse(qs, w, b), QC_OK);
        ck_assert(tk_dist(a, b, 3) <= ID_TOL * 3);
        ck_assert_int_eq(qc_qdot_from_body_rate(q, w, a), QC_OK);
        ck_assert_int_eq(qc_qdot_from_body_rate(qs, w, b), QC_OK);
        ck_assert(tk_dist(a, b, 4) <= ID_TOL * 3);
        ck_assert_int_eq(qc_body_rate_from_qdot(qs, a, b), QC_OK);
        ck_assert(tk_dist(w, b, 3) <= ID_TOL * 3);
    }
    {   /* q and -q: the same rotation, the same rates; qdot changes sign with q */
        const double q[4] = {0.5, -0.5, 0.5, 0.5}, mq[4] = {-0.5, 0.5, -0.5, -0.5}, w[3] = {0.3, -1, 2};
        double a[4], b[4];
        ck_assert_int_eq(qc_rate_inverse(q, w, a), QC_OK);
        ck_assert_int_eq(qc_rate_inverse(mq, w, b), QC_OK);
        ck_assert(tk_dist(a, b, 3) <= ID_TOL * 3);
        ck_assert_int_eq(qc_qdot_from_body_rate(q, w, a), QC_OK);
        ck_assert_int_eq(qc_qdot_from_body_rate(mq, w, b), QC_OK);
        for (i = 0; i < 4; ++i) ck_assert(a[i] == -b[i]);
    }
}
END_TEST

#define EXPECT_FAIL(call, code, out, n, fname)                                        \
    do {                                                                              \
        tk_fill(out, n);                                                              \
        ck_assert_int_eq(call, code);                                                 \
        ck_assert_msg(tk_untouched(out, n), "%s wrote its output on failure", fname); \
        ck_assert_ptr_nonnull(strstr(qc_last_error_message(), fname));                \
    } while (0)

START_TEST(test_bad_input) {
    const double id[4] = {1, 0, 0, 0}, nonunit[4] = {1.001, 0, 0, 0}, w[3] = {1, 2, 3};
    double nanv[3] = {0, 0, 0}, infq[4] = {1, 0, 0, 0}, o[4];
    nanv[1] = nan("");
    infq[0] = -INFINITY;

    EXPECT_FAIL(qc_rate_compose(NULL, w, w, o), QC_ERR_NULL_POINTER, o, 3, "qc_rate_compose");
    EXPECT_FAIL(qc_rate_compose(id, w, NULL, o), QC_ERR_NULL_POINTER, o, 3, "qc_rate_compose");
    EXPECT_FAIL(qc_rate_compose(id, nanv, w, o), QC_ERR_NOT_FINITE, o, 3, "qc_rate_compose");
    EXPECT_FAIL(qc_rate_compose(nonunit, w, w, o), QC_ERR_NOT_UNIT, o, 3, "qc_rate_compose");
    ck_assert_int_eq(qc_rate_compose(id, w, w, NULL), QC_ERR_NULL_POINTER);

    EXPECT_FAIL(qc_rate_inverse(NULL, w, o), QC_ERR_NULL_POINTER, o, 3, "qc_rate_inverse");
    EXPECT_FAIL(qc_rate_inverse(infq, w, o), QC_ERR_NOT_FINITE, o, 3, "qc_rate_inverse");
    EXPECT_FAIL(qc_rate_inverse(nonunit, w, o), QC_ERR_NOT_UNIT, o, 3, "qc_rate_inverse");

    EXPECT_FAIL(qc_rate_between(id, NULL, w, w, o), QC_ERR_NULL_POINTER, o, 3, "qc_rate_between");
    EXPECT_FAIL(qc_rate_between(id, id, w, nanv, o), QC_ERR_NOT_FINITE, o, 3, "qc_rate_between");
    EXPECT_FAIL(qc_rate_between(id, nonunit, w, w, o), QC_ERR_NOT_UNIT, o, 3, "qc_rate_between");

    EXPECT_FAIL(qc_rate_boxminus(id, id, NULL, w, o), QC_ERR_NULL_POINTER, o, 3, "qc_rate_boxminus");
    EXPECT_FAIL(qc_rate_boxminus(id, infq, w, w, o), QC_ERR_NOT_FINITE, o, 3, "qc_rate_boxminus");
    EXPECT_FAIL(qc_rate_boxminus(nonunit, id, w, w, o), QC_ERR_NOT_UNIT, o, 3, "qc_rate_boxminus");

    EXPECT_FAIL(qc_rate_boxminus_group(id, id, w, w, NULL), QC_ERR_NULL_POINTER, o, 0, "qc_rate_boxminus_group");
    EXPECT_FAIL(qc_rate_boxminus_group(id, id, nanv, w, o), QC_ERR_NOT_FINITE, o, 3, "qc_rate_boxminus_group");
    EXPECT_FAIL(qc_rate_boxminus_group(id, nonunit, w, w, o), QC_ERR_NOT_UNIT, o, 3, "qc_rate_boxminus_group");

    EXPECT_FAIL(qc_qdot_from_body_rate(NULL, w, o), QC_ERR_NULL_POINTER, o, 4, "qc_qdot_from_body_rate");
    EXPECT_FAIL(qc_qdot_from_body_rate(id, nanv, o), QC_ERR_NOT_FINITE, o, 4, "qc_qdot_from_body_rate");
    EXPECT_FAIL(qc_qdot_from_body_rate(nonunit, w, o), QC_ERR_NOT_UNIT, o, 4, "qc_qdot_from_body_rate");

    EXPECT_FAIL(qc_body_rate_from_qdot(id, NULL, o), QC_ERR_NULL_POINTER, o, 3, "qc_body_rate_from_qdot");
    EXPECT_FAIL(qc_body_rate_from_qdot(id, infq, o), QC_ERR_NOT_FINITE, o, 3, "qc_body_rate_from_qdot");
    EXPECT_FAIL(qc_body_rate_from_qdot(nonunit, id, o), QC_ERR_NOT_UNIT, o, 3, "qc_body_rate_from_qdot");

    EXPECT_FAIL(qc_world_rate_from_body(NULL, w, o), QC_ERR_NULL_POINTER, o, 3, "qc_world_rate_from_body");
    EXPECT_FAIL(qc_world_rate_from_body(id, nanv, o), QC_ERR_NOT_FINITE, o, 3, "qc_world_rate_from_body");
    EXPECT_FAIL(qc_world_rate_from_body(nonunit, w, o), QC_ERR_NOT_UNIT, o, 3, "qc_world_rate_from_body");

    EXPECT_FAIL(qc_body_rate_from_world(id, NULL, o), QC_ERR_NULL_POINTER, o, 3, "qc_body_rate_from_world");
    EXPECT_FAIL(qc_body_rate_from_world(infq, w, o), QC_ERR_NOT_FINITE, o, 3, "qc_body_rate_from_world");
    EXPECT_FAIL(qc_body_rate_from_world(nonunit, w, o), QC_ERR_NOT_UNIT, o, 3, "qc_body_rate_from_world");
    {   /* huge finite rates: the result overflows */
        const double big[3] = {1e308, 1e308, 0};
        const double q45[4] = {0.9238795325112867, 0, 0, 0.3826834323650898};
        EXPECT_FAIL(qc_rate_compose(q45, big, big, o), QC_ERR_OVERFLOW, o, 3, "qc_rate_compose");
    }
}
END_TEST

static void print_table(void) {
    int k, r;
    printf("derivative rules vs FD of analytic trajectories: max |x - ref| / (1 + |ref|) (tolerance %.0e)\n", RATE_TOL);
    printf("  %-24s %-22s %6s %10s\n", "rule", "regime", "points", "max err");
    for (k = 0; k < K_COUNT; ++k)
        for (r = 0; r < RG_COUNT; ++r)
            if (cnt[k][r] > 0) printf("  %-24s %-22s %6d %10.2e\n", kname[k], rname[r], cnt[k][r], worst[k][r]);
}

int main(void) {
    Suite *s = suite_create("rates");
    TCase *tc = tcase_create("rates");
    SRunner *sr;
    int failed;
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_compose_inverse_between_rules);
    tcase_add_test(tc, test_boxminus_rates);
    tcase_add_test(tc, test_qdot_and_world_rate);
    tcase_add_test(tc, test_bad_input);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    srunner_set_fork_status(sr, CK_NOFORK); /* the recorded worst errors reach the table */
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    print_table();
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
