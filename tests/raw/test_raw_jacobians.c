/* SPDX-License-Identifier: MIT */
/* Raw-coordinate Jacobians (qc_plus_jacobian_raw, qc_minus_jacobian_raw, qc_jacobian_*_raw)
 * against central finite differences taken on the raw components (the right reference here:
 * these are ordinary derivatives with respect to w, x, y, z), at random general quaternions,
 * near qv = 0, near the branch cut of log (theta near pi, q0 < 0), at unit q near identity,
 * near pi and with w close to -1; plus identities (chain rule exp(log q) = q, pow(q, 1) = q,
 * J_minus J_plus = I), the exact limits at qv = 0, and the error contract.
 *
 * Finite differences: central with one Richardson step, D(h) = (f(x + h e_j) - f(x - h e_j)) /
 * (2h) (with the step actually taken, (x + h) - (x - h)) and R = (4 D(h/2) - D(h)) / 3, whose
 * truncation error is O(h^4). With r the distance over which f varies (|q| for log and pow;
 * near log's branch cut (q0 < 0) the vector part theta qv/s turns by pi/s per unit of qv, so
 * r = min(|q|, s/pi) with s = |qv|; 1/|t| of that for pow in q,
 * 1/|log q| for pow in t, 1 for exp and for the unit-quaternion bridges) and h = 1e-3 r:
 * truncation (h/r)^4 C5 / 480 ~ 2e-15 C5, rounding ~3 u / (h/r) C' ~ 3e-13 C', where C5 and C'
 * are ratios of the fifth derivative and of the evaluation's rounding error to the first
 * derivative's size (max|J|); C5 < 1e3 here: the truncation and ordinary rounding stay below
 * ~1e-10, FD_TOL = 1e-9. For pow, max|J| can be far below |q^t| / r (near the cut with
 * sin(t theta) ~ 0 the big across-axis terms cancel; checked against a 60-digit mpmath
 * reference, the library stays at 5e-13 there while double FD does not), so the rounding term
 * is bounded per point instead: q^t = exp(t log q) is evaluated with an error of at most
 * eps_f = 16 u |q^t| (1 + |t| |log q|) (the argument of exp, sin and cos is t log q), and the
 * Richardson combination turns it into 3 eps_f / h, added to FD_TOL relative to max|J|.
 * Prints one table: the worst relative error per function and regime. */
#include <check.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "testkit.h"

#ifndef M_PI /* not in strict ISO C */
#define M_PI 3.14159265358979323846
#endif

#define FD_TOL 1e-9
#define NPTS 400 /* points per regime: 4-16 function evaluations each, well under a second */

/* ---------------------------------------------------------------- finite differences */

typedef int (*vfun)(void *ctx, const double *x, double *y);

/* D(h) into J (m x n, row-major). Returns 0 on success. */
static int fd_central(vfun f, void *ctx, const double *x, int n, int m, double h, double *J) {
    double xp[4], xm[4], yp[4], ym[4];
    int i, j;
    for (j = 0; j < n; ++j) {
        double step;
        for (i = 0; i < n; ++i) xp[i] = xm[i] = x[i];
        xp[j] = x[j] + h;
        xm[j] = x[j] - h;
        step = xp[j] - xm[j];
        if (f(ctx, xp, yp) != QC_OK || f(ctx, xm, ym) != QC_OK) return -1;
        for (i = 0; i < m; ++i) J[i * n + j] = (yp[i] - ym[i]) / step;
    }
    return 0;
}
/* R = (4 D(h/2) - D(h)) / 3 */
static int fd_jacobian(vfun f, void *ctx, const double *x, int n, int m, double h, double *J) {
    double D1[16], D2[16];
    int i;
    if (fd_central(f, ctx, x, n, m, h, D1) != 0 || fd_central(f, ctx, x, n, m, 0.5 * h, D2) != 0) return -1;
    for (i = 0; i < n * m; ++i) J[i] = (4.0 * D2[i] - D1[i]) / 3.0;
    return 0;
}

static double max_abs(const double *a, int n) {
    double m = 0.0; int i;
    for (i = 0; i < n; ++i) m = fmax(m, fabs(a[i]));
    return m;
}
/* max |a - b| / max |a|: normwise relative error in the max norm */
static double rel_err(const double *a, const double *b, int n) {
    double e = 0.0; int i;
    for (i = 0; i < n; ++i) e = fmax(e, fabs(a[i] - b[i]));
    return e / fmax(max_abs(a, n), DBL_MIN);
}
static double qnorm(const double *q) { return tk_len(q, 4); }

/* ---------------------------------------------------------------- the functions differenced */

typedef struct { const double *q, *p; double t; } ctx_t;

static int f_log(void *c, const double *x, double *y) { (void)c; return qc_log(x, y); }
static int f_exp(void *c, const double *x, double *y) { (void)c; return qc_exp(x, y); }
static int f_pow_q(void *c, const double *x, double *y) { return qc_pow(x, ((ctx_t *)c)->t, y); }
static int f_pow_t(void *c, const double *x, double *y) { return qc_pow(((ctx_t *)c)->q, x[0], y); }
static int f_compose_q(void *c, const double *x, double *y) { return qc_compose(x, ((ctx_t *)c)->p, y); }
static int f_compose_p(void *c, const double *x, double *y) { return qc_compose(((ctx_t *)c)->q, x, y); }
/* q (+) d = q Exp(d) from the algebra and rotation functions */
static int f_plus(void *c, const double *d, double *y) {
    double e[4];
    int s = qc_expmap(d, e);
    return s != QC_OK ? s : qc_compose(((ctx_t *)c)->q, e, y);
}
/* x (-) q = Log(q^-1 x), q unit so q^-1 = q* */
static int f_minus(void *c, const double *x, double *y) {
    double qc[4], r[4];
    int s = qc_conjugate(((ctx_t *)c)->q, qc);
    if (s == QC_OK) s = qc_compose(qc, x, r);
    return s != QC_OK ? s : qc_logmap(r, y);
}

/* ---------------------------------------------------------------- sampling and the table */

enum { R_RANDOM, R_NEAR_REAL, R_NEAR_CUT, R_NEAR_ID, R_NEAR_PI, R_W_MINUS1, R_COUNT };
static const char *regime_name[R_COUNT] = {"random", "qv->0 (q0>0)", "near cut (theta->pi)",
                                           "unit, near identity", "unit, near pi", "unit, w ~ -1"};
enum { F_LOG, F_EXP, F_POW_Q, F_POW_T, F_COMPOSE, F_PLUS, F_MINUS, F_COUNT };
static const char *fun_name[F_COUNT] = {"jacobian_log_raw", "jacobian_exp_raw", "jacobian_pow_raw J_q",
                                        "jacobian_pow_raw d_t", "jacobian_compose_raw", "plus_jacobian_raw",
                                        "minus_jacobian_raw"};
static double worst[F_COUNT][R_COUNT];
static int count[F_COUNT][R_COUNT];
static void record(int f, int r, double e) {
    if (e > worst[f][r]) worst[f][r] = e;
    count[f][r]++;
}

/* a general quaternion in a regime; returns the scale r over which log/pow vary */
static double general_quat(tk_rng *g, int regime, double q[4]) {
    double u[3], n, s;
    int i;
    switch (regime) {
        case R_NEAR_REAL: /* q0 > 0, |qv| / q0 from 1e-12 to 1e-2, or exactly 0 */
            q[0] = pow(10.0, tk_range(g, -2, 2));
            tk_unit_vector(g, u);
            s = tk_uniform(g) < 0.05 ? 0.0 : q[0] * pow(10.0, tk_range(g, -12, -2));
            for (i = 0; i < 3; ++i) q[i + 1] = s * u[i];
            return qnorm(q);
        case R_NEAR_CUT: /* q0 < 0, |qv| / |q0| from 1e-8 to 1e-2: theta = pi - 1e-8 .. pi - 1e-2 */
            q[0] = -pow(10.0, tk_range(g, -2, 2));
            tk_unit_vector(g, u);
            s = -q[0] * pow(10.0, tk_range(g, -8, -2));
            for (i = 0; i < 3; ++i) q[i + 1] = s * u[i];
            return s / M_PI; /* the vector part of log varies as theta/s <= pi/s across qv */
        default: /* components N(0, 1) times a scale from 1e-3 to 1e3 */
            tk_quat(g, q, pow(10.0, tk_range(g, -3, 3)));
            n = qnorm(q);
            s = tk_len(q + 1, 3);
            return q[0] < 0.0 ? fmin(n, s / M_PI) : n;
    }
}

/* a unit quaternion in a regime */
static void unit_quat(tk_rng *g, int regime, double q[4]) {
    double v[3];
    int i;
    switch (regime) {
        case R_NEAR_ID:
            tk_rotvec(g, v, pow(10.0, tk_range(g, -9, -5)));
            qc_expmap(v, q);
            return;
        case R_NEAR_PI:
            tk_rotvec(g, v, M_PI - pow(10.0, tk_range(g, -8, -3)));
            qc_expmap(v, q);
            return;
        case R_W_MINUS1:
            tk_rotvec(g, v, pow(10.0, tk_range(g, -9, -3)));
            qc_expmap(v, q);
            for (i = 0; i < 4; ++i) q[i] = -q[i];
            return;
        default:
            tk_unit_quat(g, q);
    }
}

/* ---------------------------------------------------------------- tests */

START_TEST(test_log_exp_pow_vs_fd) {
    static const int regimes[3] = {R_RANDOM, R_NEAR_REAL, R_NEAR_CUT};
    tk_rng g = {0x5eed0301};
    int k, n;
    for (k = 0; k < 3; ++k) {
        const int reg = regimes[k];
        for (n = 0; n < NPTS; ++n) {
            double q[4], J[16], Jfd[16], dt[4], dtfd[4], l[4], y[4], r, t, h, e, eps_f, tol;
            ctx_t c = {q, NULL, 0.0};
            r = general_quat(&g, reg, q);

            /* log: step 1e-3 of the scale r (the header comment's analysis) */
            ck_assert_int_eq(qc_jacobian_log_raw(q, J), QC_OK);
            ck_assert_int_eq(fd_jacobian(f_log, &c, q, 4, 4, 1e-3 * r, Jfd), 0);
            e = rel_err(J, Jfd, 16);
            record(F_LOG, reg, e);
            ck_assert_msg(e <= FD_TOL, "log raw J rel err %g at [%g %g %g %g]", e, q[0], q[1], q[2], q[3]);

            /* pow: t in [-3, 3]; q^t varies over r/|t| in q and over 1/|log q| in t */
            t = tk_range(&g, -3.0, 3.0);
            c.t = t;
            ck_assert_int_eq(qc_jacobian_pow_raw(q, t, J, dt), QC_OK);
            ck_assert_int_eq(qc_log(q, l), QC_OK);
            ck_assert_int_eq(qc_pow(q, t, y), QC_OK);
            eps_f = 16 * TK_U * tk_len(y, 4) * (1.0 + fabs(t) * tk_len(l, 4));
            h = 1e-3 * r / fmax(1.0, fabs(t));
            ck_assert_int_eq(fd_jacobian(f_pow_q, &c, q, 4, 4, h, Jfd), 0);
            e = rel_err(J, Jfd, 16);
            record(F_POW_Q, reg, e);
            tol = FD_TOL + 3 * eps_f / (h * max_abs(J, 16));
            ck_assert_msg(e <= tol, "pow raw J_q rel err %g > %g (t = %g)", e, tol, t);
            h = 1e-3 / fmax(tk_len(l, 4), 1e-300); /* exp(t l) varies over 1/|l| in t */
            ck_assert_int_eq(fd_jacobian(f_pow_t, &c, &t, 1, 4, h, dtfd), 0);
            e = rel_err(dt, dtfd, 4);
            record(F_POW_T, reg, e);
            tol = FD_TOL + 3 * eps_f / (h * max_abs(dt, 4));
            ck_assert_msg(e <= tol, "pow raw d_t rel err %g > %g (t = %g)", e, tol, t);
        }
    }
    /* exp: entire; q0 in [-3, 3], |qv| from 1e-12 to 30 (crossing qv = 0 in the near-real set) */
    for (k = 0; k < 2; ++k) {
        const int reg = k == 0 ? R_RANDOM : R_NEAR_REAL;
        for (n = 0; n < NPTS; ++n) {
            double q[4], J[16], Jfd[16], u[3], s, e;
            int i;
            q[0] = tk_range(&g, -3.0, 3.0);
            tk_unit_vector(&g, u);
            s = reg == R_RANDOM ? pow(10.0, tk_range(&g, -2, 1.5)) : pow(10.0, tk_range(&g, -12, -2));
            for (i = 0; i < 3; ++i) q[i + 1] = s * u[i];
            ck_assert_int_eq(qc_jacobian_exp_raw(q, J), QC_OK);
            ck_assert_int_eq(fd_jacobian(f_exp, NULL, q, 4, 4, 1e-3, Jfd), 0);
            e = rel_err(J, Jfd, 16);
            record(F_EXP, reg, e);
            ck_assert_msg(e <= FD_TOL, "exp raw J rel err %g at [%g %g %g %g]", e, q[0], q[1], q[2], q[3]);
        }
    }
}
END_TEST

START_TEST(test_compose_vs_fd) {
    /* bilinear: the central difference is exact up to rounding, ~3 u / (h/|q|) = 3e-13 at
     * h = 1e-3 |x|; a tolerance of 1e-11 */
    tk_rng g = {0x5eed0302};
    int n;
    for (n = 0; n < NPTS; ++n) {
        double q[4], p[4], Jq[16], Jp[16], Jfd[16], qp[4], a[4], e;
        int i, j;
        ctx_t c = {q, p, 0.0};
        tk_quat(&g, q, pow(10.0, tk_range(&g, -3, 3)));
        tk_quat(&g, p, pow(10.0, tk_range(&g, -3, 3)));
        ck_assert_int_eq(qc_jacobian_compose_raw(q, p, Jq, Jp), QC_OK);
        ck_assert_int_eq(fd_jacobian(f_compose_q, &c, q, 4, 4, 1e-3 * qnorm(q), Jfd), 0);
        e = rel_err(Jq, Jfd, 16);
        record(F_COMPOSE, R_RANDOM, e);
        ck_assert_msg(e <= 1e-11, "compose J_q rel err %g", e);
        ck_assert_int_eq(fd_jacobian(f_compose_p, &c, p, 4, 4, 1e-3 * qnorm(p), Jfd), 0);
        e = rel_err(Jp, Jfd, 16);
        record(F_COMPOSE, R_RANDOM, e);
        ck_assert_msg(e <= 1e-11, "compose J_p rel err %g", e);
        /* Euler: J_q q = J_p p = q p (bilinear); 8 roundings per entry */
        ck_assert_int_eq(qc_compose(q, p, qp), QC_OK);
        for (i = 0; i < 4; ++i) {
            double s1 = 0.0, s2 = 0.0;
            for (j = 0; j < 4; ++j) {
                s1 += Jq[4 * i + j] * q[j];
                s2 += Jp[4 * i + j] * p[j];
            }
            a[i] = s1;
            ck_assert(fabs(s1 - qp[i]) <= 16 * TK_U * qnorm(q) * qnorm(p));
            ck_assert(fabs(s2 - qp[i]) <= 16 * TK_U * qnorm(q) * qnorm(p));
        }
        (void)a;
    }
    {   /* only one Jacobian requested: the other pointer is NULL */
        const double q[4] = {1, 2, 3, 4}, p[4] = {-1, 0.5, 2, 0};
        double J[16];
        ck_assert_int_eq(qc_jacobian_compose_raw(q, p, NULL, J), QC_OK);
        ck_assert(J[0] == 1 && J[1] == -2 && J[4] == 2 && J[5] == 1); /* L(q) */
        ck_assert_int_eq(qc_jacobian_compose_raw(q, p, J, NULL), QC_OK);
        ck_assert(J[0] == -1 && J[1] == -0.5 && J[4] == 0.5 && J[5] == -1); /* Rm(p) */
    }
}
END_TEST

START_TEST(test_plus_minus_vs_fd) {
    static const int regimes[4] = {R_RANDOM, R_NEAR_ID, R_NEAR_PI, R_W_MINUS1};
    tk_rng g = {0x5eed0303};
    int k, n;
    for (k = 0; k < 4; ++k) {
        const int reg = regimes[k];
        for (n = 0; n < NPTS; ++n) {
            double q[4], P[12], M[12], Pfd[12], Mfd[12], zero[3] = {0, 0, 0}, e;
            int i, j, l;
            ctx_t c = {q, NULL, 0.0};
            unit_quat(&g, reg, q);
            ck_assert_int_eq(qc_plus_jacobian_raw(q, P), QC_OK);
            ck_assert_int_eq(qc_minus_jacobian_raw(q, M), QC_OK);
            /* plus: q Exp(d) is analytic in d, varying over |d| ~ 1; h = 1e-3 */
            ck_assert_int_eq(fd_jacobian(f_plus, &c, zero, 3, 4, 1e-3, Pfd), 0);
            e = rel_err(P, Pfd, 12);
            record(F_PLUS, reg, e);
            ck_assert_msg(e <= FD_TOL, "plus raw rel err %g", e);
            /* minus: h = 1e-6 keeps | |q +- h e_j| - 1 | <= 1e-6 inside the unit tolerance; the
             * rounding of q* x (absolute u) over 2h gives ~3e-10, truncation (1e-6)^4 */
            ck_assert_int_eq(fd_jacobian(f_minus, &c, q, 4, 3, 1e-6, Mfd), 0);
            e = rel_err(M, Mfd, 12);
            record(F_MINUS, reg, e);
            ck_assert_msg(e <= FD_TOL, "minus raw rel err %g", e);
            /* identities: M P = I (3x3), M q = 0, P^T P = I/4; entries are 4-term sums of
             * products of numbers <= 1: a few u */
            for (i = 0; i < 3; ++i) {
                double mq = 0.0;
                for (j = 0; j < 4; ++j) mq += M[4 * i + j] * q[j];
                ck_assert(fabs(mq) <= 16 * TK_U);
                for (j = 0; j < 3; ++j) {
                    double mp = 0.0, pp = 0.0;
                    for (l = 0; l < 4; ++l) {
                        mp += M[4 * i + l] * P[3 * l + j];
                        pp += P[3 * l + i] * P[3 * l + j];
                    }
                    ck_assert(fabs(mp - (i == j ? 1.0 : 0.0)) <= 16 * TK_U);
                    ck_assert(fabs(pp - (i == j ? 0.25 : 0.0)) <= 16 * TK_U);
                }
            }
        }
    }
}
END_TEST

START_TEST(test_near_unit_is_normalised) {
    /* the rotation functions take q within the unit tolerance as q/|q|: a q scaled by 1 + 5e-6
     * gives the matrices of q itself up to the rounding of the normalisation (a few u) */
    tk_rng g = {0x5eed0305};
    int n, i;
    for (n = 0; n < 50; ++n) {
        double q[4], qs[4], A[12], B[12];
        tk_unit_quat(&g, q);
        for (i = 0; i < 4; ++i) qs[i] = q[i] * (1.0 + 5e-6);
        ck_assert_int_eq(qc_plus_jacobian_raw(q, A), QC_OK);
        ck_assert_int_eq(qc_plus_jacobian_raw(qs, B), QC_OK);
        ck_assert(tk_dist(A, B, 12) <= 8 * TK_U);
        ck_assert_int_eq(qc_minus_jacobian_raw(q, A), QC_OK);
        ck_assert_int_eq(qc_minus_jacobian_raw(qs, B), QC_OK);
        ck_assert(tk_dist(A, B, 12) <= 32 * TK_U);
    }
}
END_TEST

/* sum_k A[i][k] B[k][j], 4x4 */
static void mul4(const double *A, const double *B, double *C) {
    int i, j, k;
    for (i = 0; i < 4; ++i)
        for (j = 0; j < 4; ++j) {
            double s = 0.0;
            for (k = 0; k < 4; ++k) s += A[4 * i + k] * B[4 * k + j];
            C[4 * i + j] = s;
        }
}

START_TEST(test_chain_rule_identities) {
    /* exp(log q) = q, so J_exp(log q) J_log(q) = I and J_pow(q, 1) = I; log(exp p) = p for
     * |pv| < pi, so J_log(exp p) J_exp(p) = I. Each entry of J_exp and J_log carries a few u of
     * relative error and the product adds 4 u: |E| <= ~20 u |J_exp| |J_log| (max norms times 4);
     * bound used: 100 u |J_exp| |J_log| * 4. */
    tk_rng g = {0x5eed0304};
    int n, i;
    for (n = 0; n < NPTS; ++n) {
        double q[4], l[4], Je[16], Jl[16], P[16], Jp[16], tol;
        general_quat(&g, n % 2 == 0 ? R_RANDOM : R_NEAR_REAL, q);
        if (q[0] < 0.0 && tk_len(q + 1, 3) < 1e-3 * fabs(q[0])) continue; /* ill-conditioned */
        ck_assert_int_eq(qc_log(q, l), QC_OK);
        ck_assert_int_eq(qc_jacobian_log_raw(q, Jl), QC_OK);
        ck_assert_int_eq(qc_jacobian_exp_raw(l, Je), QC_OK);
        mul4(Je, Jl, P);
        tol = 400 * TK_U * max_abs(Je, 16) * max_abs(Jl, 16);
        for (i = 0; i < 16; ++i) ck_assert_msg(fabs(P[i] - (i % 5 == 0 ? 1.0 : 0.0)) <= tol,
                                               "J_exp J_log != I: entry %d off by %g (tol %g)", i,
                                               P[i] - (i % 5 == 0), tol);
        ck_assert_int_eq(qc_jacobian_pow_raw(q, 1.0, Jp, NULL), QC_OK);
        for (i = 0; i < 16; ++i) ck_assert(fabs(Jp[i] - (i % 5 == 0 ? 1.0 : 0.0)) <= tol);
        /* reverse: p with |pv| < pi */
        {
            double p[4], ep[4], u[3];
            p[0] = tk_range(&g, -3.0, 3.0);
            tk_rotvec(&g, u, tk_range(&g, 0.0, 3.0));
            p[1] = u[0]; p[2] = u[1]; p[3] = u[2];
            ck_assert_int_eq(qc_exp(p, ep), QC_OK);
            ck_assert_int_eq(qc_jacobian_exp_raw(p, Je), QC_OK);
            ck_assert_int_eq(qc_jacobian_log_raw(ep, Jl), QC_OK);
            mul4(Jl, Je, P);
            tol = 400 * TK_U * max_abs(Je, 16) * max_abs(Jl, 16);
            for (i = 0; i < 16; ++i) ck_assert(fabs(P[i] - (i % 5 == 0 ? 1.0 : 0.0)) <= tol);
        }
        /* t = 0: q^0 = 1 for all q, so J_q = 0 exactly and d_t = J_exp(0) log q = log q */
        {
            double dt[4];
            ck_assert_int_eq(qc_jacobian_pow_raw(q, 0.0, Jp, dt), QC_OK);
            for (i = 0; i < 16; ++i) ck_assert(Jp[i] == 0.0);
            for (i = 0; i < 4; ++i) ck_assert(fabs(dt[i] - l[i]) <= 2 * TK_U * tk_len(l, 4));
        }
    }
}
END_TEST

START_TEST(test_limits_at_real_axis) {
    /* qv = 0, q0 > 0: J_log = I / q0 and J_exp = e^q0 I exactly in the limit (derived in the
     * header); only the rounding of 1/q0 and exp(q0), 1 u each */
    const double q0s[5] = {1e-200, 0.3, 1.0, 7.5, 1e200};
    int k, i;
    for (k = 0; k < 5; ++k) {
        const double q[4] = {q0s[k], 0.0, 0.0, 0.0};
        double J[16];
        ck_assert_int_eq(qc_jacobian_log_raw(q, J), QC_OK);
        for (i = 0; i < 16; ++i) {
            const double want = i % 5 == 0 ? 1.0 / q0s[k] : 0.0;
            ck_assert_msg(fabs(J[i] - want) <= 2 * TK_U * fabs(1.0 / q0s[k]), "J_log(%g)[%d] = %g", q0s[k], i, J[i]);
        }
    }
    for (k = 0; k < 4; ++k) {
        const double x0 = k - 1.5;
        const double q[4] = {x0, 0.0, 0.0, 0.0};
        double J[16];
        ck_assert_int_eq(qc_jacobian_exp_raw(q, J), QC_OK);
        for (i = 0; i < 16; ++i) {
            const double want = i % 5 == 0 ? exp(x0) : 0.0;
            ck_assert(fabs(J[i] - want) <= 2 * TK_U * exp(x0));
        }
    }
    {   /* continuity across qv = 0 for q0 > 0: |qv| = 1e-300 (subnormal-range quotients) and
         * 1e-10 give the limit to a few u (the deviation is O(|qv|^2 / q0^2)) */
        const double qa[4] = {2.0, 1e-300, -2e-300, 0.0}, qb[4] = {2.0, 1e-10, 0.0, -1e-10};
        double Ja[16], Jb[16];
        ck_assert_int_eq(qc_jacobian_log_raw(qa, Ja), QC_OK);
        ck_assert_int_eq(qc_jacobian_log_raw(qb, Jb), QC_OK);
        for (i = 0; i < 16; ++i) {
            const double want = i % 5 == 0 ? 0.5 : 0.0;
            ck_assert(fabs(Ja[i] - want) <= 4 * TK_U);
            ck_assert(fabs(Jb[i] - want) <= 1e-10); /* the -qv/n^2 column: 2.5e-11 */
        }
    }
}
END_TEST

/* ---------------------------------------------------------------- error contract */

#define EXPECT_FAIL(call, code, out, n, fname)                                      \
    do {                                                                            \
        tk_fill(out, n);                                                            \
        ck_assert_int_eq(call, code);                                               \
        ck_assert_msg(tk_untouched(out, n), "%s wrote its output on failure", fname); \
        ck_assert_ptr_nonnull(strstr(qc_last_error_message(), fname));              \
    } while (0)

START_TEST(test_bad_input) {
    const double id[4] = {1, 0, 0, 0}, nonunit[4] = {1.1, 0, 0, 0}, zero[4] = {0, 0, 0, 0};
    const double negreal[4] = {-2, 0, 0, 0}, big[4] = {800, 0.1, 0, 0};
    double nanq[4] = {1, 0, 0, 0}, infq[4] = {1, 0, 0, 0};
    double J[16], J2[16], d[4];
    nanq[1] = nan("");
    infq[3] = INFINITY;

    EXPECT_FAIL(qc_plus_jacobian_raw(NULL, J), QC_ERR_NULL_POINTER, J, 12, "qc_plus_jacobian_raw");
    ck_assert_int_eq(qc_plus_jacobian_raw(id, NULL), QC_ERR_NULL_POINTER);
    EXPECT_FAIL(qc_plus_jacobian_raw(nanq, J), QC_ERR_NOT_FINITE, J, 12, "qc_plus_jacobian_raw");
    EXPECT_FAIL(qc_plus_jacobian_raw(nonunit, J), QC_ERR_NOT_UNIT, J, 12, "qc_plus_jacobian_raw");
    EXPECT_FAIL(qc_minus_jacobian_raw(NULL, J), QC_ERR_NULL_POINTER, J, 12, "qc_minus_jacobian_raw");
    EXPECT_FAIL(qc_minus_jacobian_raw(infq, J), QC_ERR_NOT_FINITE, J, 12, "qc_minus_jacobian_raw");
    EXPECT_FAIL(qc_minus_jacobian_raw(zero, J), QC_ERR_NOT_UNIT, J, 12, "qc_minus_jacobian_raw");

    EXPECT_FAIL(qc_jacobian_compose_raw(NULL, id, J, J2), QC_ERR_NULL_POINTER, J, 16, "qc_jacobian_compose_raw");
    EXPECT_FAIL(qc_jacobian_compose_raw(id, nanq, J, NULL), QC_ERR_NOT_FINITE, J, 16, "qc_jacobian_compose_raw");
    ck_assert_int_eq(qc_jacobian_compose_raw(id, id, NULL, NULL), QC_ERR_INVALID_ARGUMENT);

    EXPECT_FAIL(qc_jacobian_log_raw(NULL, J), QC_ERR_NULL_POINTER, J, 16, "qc_jacobian_log_raw");
    EXPECT_FAIL(qc_jacobian_log_raw(nanq, J), QC_ERR_NOT_FINITE, J, 16, "qc_jacobian_log_raw");
    EXPECT_FAIL(qc_jacobian_log_raw(zero, J), QC_ERR_ZERO_QUATERNION, J, 16, "qc_jacobian_log_raw");
    EXPECT_FAIL(qc_jacobian_log_raw(negreal, J), QC_ERR_DOMAIN, J, 16, "qc_jacobian_log_raw");
    {   /* next to the cut: g = atan2(s, q0)/s ~ pi/s overflows for s = 1e-320 */
        const double q[4] = {-1.0, 1e-320, 0, 0};
        EXPECT_FAIL(qc_jacobian_log_raw(q, J), QC_ERR_OVERFLOW, J, 16, "qc_jacobian_log_raw");
    }

    EXPECT_FAIL(qc_jacobian_exp_raw(NULL, J), QC_ERR_NULL_POINTER, J, 16, "qc_jacobian_exp_raw");
    EXPECT_FAIL(qc_jacobian_exp_raw(infq, J), QC_ERR_NOT_FINITE, J, 16, "qc_jacobian_exp_raw");
    EXPECT_FAIL(qc_jacobian_exp_raw(big, J), QC_ERR_OVERFLOW, J, 16, "qc_jacobian_exp_raw");

    tk_fill(d, 4);
    EXPECT_FAIL(qc_jacobian_pow_raw(NULL, 2.0, J, d), QC_ERR_NULL_POINTER, J, 16, "qc_jacobian_pow_raw");
    ck_assert(tk_untouched(d, 4));
    EXPECT_FAIL(qc_jacobian_pow_raw(id, nan(""), J, d), QC_ERR_NOT_FINITE, J, 16, "qc_jacobian_pow_raw");
    EXPECT_FAIL(qc_jacobian_pow_raw(id, 2.0, NULL, NULL), QC_ERR_INVALID_ARGUMENT, J, 0, "qc_jacobian_pow_raw");
    EXPECT_FAIL(qc_jacobian_pow_raw(zero, 2.0, J, d), QC_ERR_ZERO_QUATERNION, J, 16, "qc_jacobian_pow_raw");
    EXPECT_FAIL(qc_jacobian_pow_raw(negreal, 2.0, J, d), QC_ERR_DOMAIN, J, 16, "qc_jacobian_pow_raw");
    ck_assert(tk_untouched(d, 4));
    {   /* d_t = J_exp(t log q) log q overflows for t log|q| > 709 */
        const double q[4] = {1e10, 1, 0, 0};
        EXPECT_FAIL(qc_jacobian_pow_raw(q, 100.0, J, d), QC_ERR_OVERFLOW, J, 16, "qc_jacobian_pow_raw");
        ck_assert(tk_untouched(d, 4));
    }
}
END_TEST

static void print_table(void) {
    int f, r;
    printf("raw Jacobians vs central FD: max |J - J_fd| / max|J| (tolerance %.0e, pow: + FD rounding bound; compose 1e-11)\n", FD_TOL);
    printf("  %-22s %-22s %6s %10s\n", "function", "regime", "points", "max err");
    for (f = 0; f < F_COUNT; ++f)
        for (r = 0; r < R_COUNT; ++r)
            if (count[f][r] > 0)
                printf("  %-22s %-22s %6d %10.2e\n", fun_name[f], regime_name[r], count[f][r], worst[f][r]);
}

int main(void) {
    Suite *s = suite_create("raw_jacobians");
    TCase *tc = tcase_create("raw");
    SRunner *sr;
    int failed;
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_log_exp_pow_vs_fd);
    tcase_add_test(tc, test_compose_vs_fd);
    tcase_add_test(tc, test_plus_minus_vs_fd);
    tcase_add_test(tc, test_chain_rule_identities);
    tcase_add_test(tc, test_limits_at_real_axis);
    tcase_add_test(tc, test_near_unit_is_normalised);
    tcase_add_test(tc, test_bad_input);
    suite_add_tcase(s, tc);
    sr = srunner_create(s);
    /* no fork, so that the worst errors recorded by the tests reach the table */
    srunner_set_fork_status(sr, CK_NOFORK);
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    print_table();
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
