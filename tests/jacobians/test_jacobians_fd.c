/* SPDX-License-Identifier: MIT */
/* Every Jacobian of the SO(3) calculus against central finite differences taken through the
 * circle operators (eq. 67): column k of J_x is (g(h) - g(-h)) / (2h) with
 *   g(s) = f(x (+) s e_k) (-) f(x)     for a quaternion argument and a rotation result,
 *   g(s) = f(x + s e_k) - f(x)         for a vector argument / vector result (plain),
 * and for a scalar argument s: g(e) = f(s + e) (-) f(s). Fixed seeds; four point sets per
 * operation: random, near identity (angles 1e-9 .. 1e-5), near pi (pi - 1e-8 .. pi - 1e-3),
 * w close to -1. Also the chain rule of eq. 83-85: J_between from the inverse and compose
 * Jacobians, J_slerp from the boxplus and boxminus ones.
 *
 * Step and tolerance (analysis): g is smooth with g(0) = 0, so the central difference has
 * truncation error h^2/6 |g'''| and rounding error ~eps_f / h, eps_f ~ 8 u the absolute error
 * of one evaluation of g (a few roundings of O(1) numbers). h = 1e-5 balances them for
 * |g'''| = O(1): truncation ~2e-11, rounding ~9e-11. Where f involves Log near its cut
 * (angle pi - delta), the perturbation must not cross the cut: |angle change| <= h, so
 * h = min(1e-5, delta/4), and rounding grows to eps_f / h. Tolerance per point:
 *   |J_fd - J|_max <= (1e-9 + 10 * 8 u / h) (1 + |J|_max)
 * i.e. 10x the rounding estimate plus 1e-9 for truncation (|g'''| up to ~50). An actual error
 * in a Jacobian formula is O(1) or O(angle) and fails it, except for errors below ~1e-9 in the
 * near-identity set, which test_circle_accuracy judges against its 113-bit reference. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "testkit.h"
#include "check_main.h"

#define U TK_U
#define PER_SET 300 /* points per set and operation: 4 sets x 12 operations x 300 = 14400 */

enum { AQ, AV, AS };

typedef struct {
    const char *name;
    int nargs, type[3];
    int quat_out;      /* 1: rotation result compared by (-); 0: vector result */
    int log_arg;       /* -1: no Log cut; 0: cut by the angle of arg 0; 1: angle between args */
    void (*eval)(double *const *a, double *out);
    void (*jac)(double *const *a, double *J[3]);
} op_t;

#define OK(x) ck_assert_int_eq((x), QC_OK)

static void e_compose(double *const *a, double *o) { OK(qc_compose_j(a[0], a[1], o, NULL, NULL)); }
static void j_compose(double *const *a, double *J[3]) { OK(qc_jacobian_compose(a[0], a[1], J[0], J[1])); }
static void e_inverse(double *const *a, double *o) { OK(qc_inverse_j(a[0], o, NULL)); }
static void j_inverse(double *const *a, double *J[3]) { OK(qc_jacobian_inverse(a[0], J[0])); }
static void e_between(double *const *a, double *o) { OK(qc_between(a[0], a[1], o)); }
static void j_between(double *const *a, double *J[3]) { OK(qc_jacobian_between(a[0], a[1], J[0], J[1])); }
static void e_rotate(double *const *a, double *o) { OK(qc_rotate(a[0], a[1], o)); }
static void j_rotate(double *const *a, double *J[3]) { OK(qc_jacobian_rotate(a[0], a[1], J[0], J[1])); }
static void e_rotinv(double *const *a, double *o) { OK(qc_rotate_inverse(a[0], a[1], o)); }
static void j_rotinv(double *const *a, double *J[3]) { OK(qc_jacobian_rotate_inverse(a[0], a[1], J[0], J[1])); }
static void e_expmap(double *const *a, double *o) { OK(qc_expmap(a[0], o)); }
static void j_expmap(double *const *a, double *J[3]) { OK(qc_jacobian_expmap(a[0], J[0])); }
static void e_logmap(double *const *a, double *o) { OK(qc_logmap(a[0], o)); }
static void j_logmap(double *const *a, double *J[3]) { OK(qc_jacobian_logmap(a[0], J[0])); }
static void e_boxplus(double *const *a, double *o) { OK(qc_boxplus(a[0], a[1], o)); }
static void j_boxplus(double *const *a, double *J[3]) { OK(qc_jacobian_boxplus(a[0], a[1], J[0], J[1])); }
static void e_boxminus(double *const *a, double *o) { OK(qc_boxminus(a[0], a[1], o)); }
static void j_boxminus(double *const *a, double *J[3]) { OK(qc_jacobian_boxminus(a[0], a[1], J[0], J[1])); }
static void e_slerp(double *const *a, double *o) { OK(qc_slerp(a[0], a[1], a[2][0], o)); }
static void j_slerp(double *const *a, double *J[3]) { OK(qc_jacobian_slerp(a[0], a[1], a[2][0], J[0], J[1], J[2])); }
static void e_pow(double *const *a, double *o) { OK(qc_pow_unit(a[0], a[1][0], o)); }
static void j_pow(double *const *a, double *J[3]) { OK(qc_jacobian_pow_unit(a[0], a[1][0], J[0], J[1])); }
static void j_jl(double *const *a, double *J[3]) {
    /* qc_left_jacobian at -v must be J_r(v) (J_l(u) = J_r(-u)), the Jacobian of Exp at v */
    double m[3] = {-a[0][0], -a[0][1], -a[0][2]};
    OK(qc_left_jacobian(m, J[0]));
}
static void e_jl(double *const *a, double *o) { OK(qc_expmap(a[0], o)); }

static const op_t OPS[] = {
    {"compose", 2, {AQ, AQ, 0}, 1, -1, e_compose, j_compose},
    {"inverse", 1, {AQ, 0, 0}, 1, -1, e_inverse, j_inverse},
    {"between", 2, {AQ, AQ, 0}, 1, -1, e_between, j_between},
    {"rotate", 2, {AQ, AV, 0}, 0, -1, e_rotate, j_rotate},
    {"rotate_inverse", 2, {AQ, AV, 0}, 0, -1, e_rotinv, j_rotinv},
    {"expmap", 1, {AV, 0, 0}, 1, -1, e_expmap, j_expmap},
    {"logmap", 1, {AQ, 0, 0}, 0, 0, e_logmap, j_logmap},
    {"boxplus", 2, {AQ, AV, 0}, 1, -1, e_boxplus, j_boxplus},
    {"boxminus", 2, {AQ, AQ, 0}, 0, 1, e_boxminus, j_boxminus},
    {"slerp", 3, {AQ, AQ, AS}, 1, 1, e_slerp, j_slerp},
    {"pow_unit", 2, {AQ, AS, 0}, 1, 0, e_pow, j_pow},
    {"left_jacobian", 1, {AV, 0, 0}, 1, -1, e_jl, j_jl},
};
#define NOPS ((int)(sizeof OPS / sizeof OPS[0]))

static const char *SETS[4] = {"random", "near identity", "near pi", "w ~ -1"};

static double rand_angle(tk_rng *r, int set) {
    if (set == 1 || set == 3) return exp(tk_range(r, log(1e-9), log(1e-5)));
    if (set == 2) return M_PI - exp(tk_range(r, log(1e-8), log(1e-3)));
    return tk_range(r, 0.0, M_PI);
}
static void neg4(double *q) { q[0] = -q[0]; q[1] = -q[1]; q[2] = -q[2]; q[3] = -q[3]; }

/* inputs of one point: the first quaternion carries the set's angle (or the first vector
 * does), a second quaternion is the first times a rotation of the set's angle */
static void make_point(tk_rng *r, const op_t *op, int set, double a[3][4]) {
    int i, first_q = 1;
    double v[3];
    for (i = 0; i < op->nargs; ++i) {
        if (op->type[i] == AS) {
            a[i][0] = tk_range(r, -0.5, 1.5);
        } else if (op->type[i] == AV) {
            if (op->nargs == 1) tk_rotvec(r, a[i], rand_angle(r, set)); /* Exp, J_l: the angle */
            else tk_rotvec(r, a[i], tk_range(r, 0.0, 3.0));
        } else if (first_q) {
            first_q = 0;
            if (op->log_arg == 1 || (op->nargs == 2 && op->type[1] == AQ)) tk_unit_quat(r, a[i]);
            else if (set == 0) tk_unit_quat(r, a[i]);
            else {
                tk_rotvec(r, v, rand_angle(r, set));
                OK(qc_expmap(v, a[i]));
                if (set == 3) neg4(a[i]);
            }
        } else {
            double g[4];
            if (set == 0) tk_unit_quat(r, a[i]);
            else {
                tk_rotvec(r, v, rand_angle(r, set));
                OK(qc_expmap(v, g));
                OK(qc_compose(a[0], g, a[i]));
                if (set == 3) neg4(a[i]);
            }
        }
    }
    /* Boxplus with a vector near the set's angle too */
    if (op->nargs == 2 && op->type[1] == AV && set != 0 && op->eval == e_boxplus)
        tk_rotvec(r, a[1], rand_angle(r, set));
}

static void fresult(const op_t *op, const double *f0, const double *f1, double *g) {
    if (op->quat_out) OK(qc_boxminus(f1, f0, g));
    else { g[0] = f1[0] - f0[0]; g[1] = f1[1] - f0[1]; g[2] = f1[2] - f0[2]; }
}

/* max over points of |J_fd - J|_max / (1 + |J|_max) and the same relative to the tolerance */
static double worst_err[16][4], worst_ratio[16][4];
static int npoints;

static void check_point(const op_t *op, int oi, int set, double a[3][4]) {
    double *args[3] = {a[0], a[1], a[2]};
    double Jm[3][9], *Jp[3] = {Jm[0], Jm[1], Jm[2]};
    double f0[4], h = 1e-5;
    int i, k, j;
    if (op->log_arg >= 0) {
        double ang;
        static const double id[4] = {1, 0, 0, 0};
        OK(qc_angular_distance(op->log_arg == 0 ? id : a[0], op->log_arg == 0 ? a[0] : a[1], &ang));
        h = fmin(h, (M_PI - ang) / 4);
    }
    op->jac(args, Jp);
    op->eval(args, f0);
    for (i = 0; i < op->nargs; ++i) {
        int dim = op->type[i] == AS ? 1 : 3;
        double Jmax = 0, err = 0, tol;
        int rows = 3;
        for (j = 0; j < rows * dim; ++j) Jmax = fmax(Jmax, fabs(Jm[i][j]));
        for (k = 0; k < dim; ++k) {
            double gp[3], gm[3], fp[4], fm[4], save[4], pert[4];
            double *pa[3] = {a[0], a[1], a[2]};
            int sgn;
            memcpy(save, a[i], sizeof save);
            for (sgn = 0; sgn < 2; ++sgn) {
                double s = sgn == 0 ? h : -h;
                if (op->type[i] == AQ) {
                    double d[3] = {0, 0, 0};
                    d[k] = s;
                    OK(qc_boxplus(save, d, pert));
                } else {
                    memcpy(pert, save, sizeof pert);
                    pert[k] += s;
                }
                pa[i] = pert;
                op->eval(pa, sgn == 0 ? fp : fm);
            }
            fresult(op, f0, fp, gp);
            fresult(op, f0, fm, gm);
            for (j = 0; j < 3; ++j) {
                double fd = (gp[j] - gm[j]) / (2 * h);
                double an = dim == 1 ? Jm[i][j] : Jm[i][3 * j + k];
                err = fmax(err, fabs(fd - an));
            }
        }
        tol = (1e-9 + 10 * 8 * U / h) * (1 + Jmax);
        if (err / (1 + Jmax) > worst_err[oi][set]) worst_err[oi][set] = err / (1 + Jmax);
        if (err / tol > worst_ratio[oi][set]) worst_ratio[oi][set] = err / tol;
        ck_assert_msg(err <= tol, "%s (%s), argument %d: |J_fd - J| = %g > tol %g (h = %g)",
                      op->name, SETS[set], i, err, tol, h);
    }
    ++npoints;
}

START_TEST(test_fd_all) {
    int oi, set, n;
    for (oi = 0; oi < NOPS; ++oi)
        for (set = 0; set < 4; ++set) {
            tk_rng r = {(uint64_t)(1000 + 17 * oi + set)};
            for (n = 0; n < tk_samples(PER_SET); ++n) {
                double a[3][4];
                make_point(&r, &OPS[oi], set, a);
                check_point(&OPS[oi], oi, set, a);
            }
        }
    printf("finite differences: %d points; max |J_fd - J| / (1 + |J|) [max ratio to tol]\n", npoints);
    printf("%-15s %20s %20s %20s %20s\n", "Jacobian", SETS[0], SETS[1], SETS[2], SETS[3]);
    for (oi = 0; oi < NOPS; ++oi) {
        printf("%-15s", OPS[oi].name);
        for (set = 0; set < 4; ++set) printf("  %9.1e [%6.1e]", worst_err[oi][set], worst_ratio[oi][set]);
        printf("\n");
    }
    fflush(stdout);
}
END_TEST

static void matmul(const double *A, const double *B, double *C) {
    double t[9]; int i, j, k;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            t[3 * i + j] = 0;
            for (k = 0; k < 3; ++k) t[3 * i + j] += A[3 * i + k] * B[3 * k + j];
        }
    memcpy(C, t, sizeof t);
}
static double maxdiff(const double *a, const double *b, int n) {
    double m = 0; int i;
    for (i = 0; i < n; ++i) m = fmax(m, fabs(a[i] - b[i]));
    return m;
}

/* eq. 83-85: h(q1, q2) = f(g(q1), q2), g = inverse, f = compose */
START_TEST(test_chain_rule_between) {
    tk_rng r = {77};
    int n;
    for (n = 0; n < tk_samples(2000); ++n) {
        double q1[4], q2[4], qi[4], Jb1[9], Jb2[9], Jc1[9], Jc2[9], Ji[9], P[9];
        tk_unit_quat(&r, q1);
        tk_unit_quat(&r, q2);
        if (n % 4 == 3) neg4(q1);
        OK(qc_jacobian_between(q1, q2, Jb1, Jb2));
        OK(qc_inverse_j(q1, qi, Ji));
        OK(qc_jacobian_compose(qi, q2, Jc1, Jc2));
        matmul(Jc1, Ji, P);
        /* products of rotation matrices: a few u */
        ck_assert_msg(maxdiff(P, Jb1, 9) < 16 * U, "%g", maxdiff(P, Jb1, 9));
        ck_assert(maxdiff(Jc2, Jb2, 9) == 0);
    }
}
END_TEST

/* slerp(q1, q2, eta) = q1 (+) eta (q2 (-) q1) */
START_TEST(test_chain_rule_slerp) {
    tk_rng r = {78};
    int n, i;
    for (n = 0; n < tk_samples(2000); ++n) {
        double q1[4], q2[4], g[4], v[3], eta = tk_range(&r, -0.5, 1.5), d[3], w[3];
        double Js1[9], Js2[9], de[3], Jpq[9], Jpv[9], Jmq[9], Jmp[9], A[9], B[9], C[9], dd[3];
        double scale;
        tk_unit_quat(&r, q1);
        tk_rotvec(&r, v, rand_angle(&r, n % 4));
        OK(qc_expmap(v, g));
        OK(qc_compose(q1, g, q2));
        OK(qc_jacobian_slerp(q1, q2, eta, Js1, Js2, de));
        OK(qc_boxminus_j(q2, q1, d, Jmq, Jmp));
        for (i = 0; i < 3; ++i) w[i] = eta * d[i];
        OK(qc_jacobian_boxplus(q1, w, Jpq, Jpv));
        /* J_q1 = Jpq + eta Jpv Jmp, J_q2 = eta Jpv Jmq, d_eta = Jpv d */
        matmul(Jpv, Jmp, A);
        matmul(Jpv, Jmq, B);
        for (i = 0; i < 9; ++i) { C[i] = Jpq[i] + eta * A[i]; B[i] *= eta; }
        for (i = 0; i < 3; ++i) dd[i] = Jpv[3 * i] * d[0] + Jpv[3 * i + 1] * d[1] + Jpv[3 * i + 2] * d[2];
        /* J_l^-1 near pi is O(1/(pi - angle)) ~ up to 1e8 in the near-pi set: relative to it */
        scale = 1;
        for (i = 0; i < 9; ++i) scale = fmax(scale, fabs(Jmp[i]));
        ck_assert_msg(maxdiff(C, Js1, 9) < 64 * U * scale, "J_q1: %g", maxdiff(C, Js1, 9));
        ck_assert_msg(maxdiff(B, Js2, 9) < 64 * U * scale, "J_q2: %g", maxdiff(B, Js2, 9));
        ck_assert(tk_dist(dd, de, 3) < 16 * U * (1 + tk_len(d, 3)));
    }
}
END_TEST

int main(void) {
    Suite *s = suite_create("jacobians_fd");
    TCase *tc = tcase_create("fd");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_fd_all);
    tcase_add_test(tc, test_chain_rule_between);
    tcase_add_test(tc, test_chain_rule_slerp);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
