/* SPDX-License-Identifier: MIT */
/* The fast tier's value-and-Jacobian forms (qc_fast_compose_j, qc_fast_rotate_j,
 * qc_fast_boxplus_j, qc_fast_boxminus_j and their _n forms). Accuracy of the Jacobians against a __float128 reference (ref128.h) over the angle
 * regimes (regimes128.h), the convention of eq. 67 against a central difference in quad, the
 * values bitwise those of qc_fast_compose / qc_fast_rotate / qc_fast_boxplus / qc_fast_boxminus
 * (and rotate's J_v those of qc_fast_to_matrix), the batch forms bitwise the single calls on every dispatch path with
 * either Jacobian omitted, and the bad-input contract (statuses, untouched outputs). */
#include <check.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "ref128.h"
#include "regimes128.h"
#include "testkit.h"
#include "check_main.h"

#define N_SAMPLES 2000
#define NMAX 37

/* The bounds the header documents, in u: normwise relative (matrices: Frobenius norm), rotate's
 * value relative to |v|, boxminus's relative to max(|d|, 1 rad) as qc_fast_boxminus's. The
 * (+) and (-) rows: |v| and |d| the regime's angle; one more row (HUGE_ROW) has |v| in
 * [4, 2^24] for (+). */
enum { E_CVAL, E_CJ1, E_RVAL, E_RJQ, E_RJV, E_PVAL, E_PJQ, E_PJV, E_MVAL, E_MJQ, E_MJP, N_E };
static const char *const e_name[N_E] = {"cmp",    "cmp J_q1", "rot",    "rot J_q",
                                        "rot J_v", "bxp",      "bxp J_q", "bxp J_v",
                                        "bxm",    "bxm J_q",  "bxm J_p"};
static const double k_bound[N_E] = {2.5, 3.0, 4.0, 4.0, 3.0, 4.0, 4.0, 4.0, 4.0, 4.0, 4.0};
#define HUGE_ROW N_REG
static double err_max[N_REG + 1][N_E];
static int n_failures, n_bits_differ;

static double maxd(double a, double b) { return a > b ? a : b; }

/* -R [v x] in quad */
static void r128_minus_r_hat(const r128 *R, const r128 *v, r128 *J) {
    int i;
    for (i = 0; i < 3; ++i) {
        const r128 *r = R + 3 * i;
        J[3 * i] = r[2] * v[1] - r[1] * v[2];
        J[3 * i + 1] = r[0] * v[2] - r[2] * v[0];
        J[3 * i + 2] = r[1] * v[0] - r[0] * v[1];
    }
}

/* J_r(v) (inverse = 0) or J_r^-1(v) in quad: I - a [v x] + b [v x]^2, I + [v x]/2 + c [v x]^2
 * with a = 2 sin^2(t/2)/t^2, b = (t - sin t)/t^3, c = 1/t^2 - cot(t/2)/(2t) (series below
 * t = 1e-3, where the closed forms lose up to 6/t^2 of quad's 113 bits) */
static void r128_jr(const r128 *v, int inverse, r128 *J) {
    r128 t2 = r128_dot(v, v, 3), t = r128_sqrt(t2), a, b, c, H[9], H2[9];
    int i, j, k;
    H[0] = 0; H[1] = -v[2]; H[2] = v[1];
    H[3] = v[2]; H[4] = 0; H[5] = -v[0];
    H[6] = -v[1]; H[7] = v[0]; H[8] = 0;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j)
            for (H2[3 * i + j] = 0, k = 0; k < 3; ++k) H2[3 * i + j] += H[3 * i + k] * H[3 * k + j];
    if (t < 1e-3Q) {
        a = 0.5Q - t2 / 24 + t2 * t2 / 720;
        b = 1.0Q / 6 - t2 / 120 + t2 * t2 / 5040;
        c = 1.0Q / 12 + t2 / 720 + t2 * t2 / 30240;
    } else {
        r128 s = sinq(t / 2);
        a = 2 * s * s / t2;
        b = (t - sinq(t)) / (t2 * t);
        c = 1 / t2 - cosq(t / 2) / (2 * t * s);
    }
    for (i = 0; i < 9; ++i)
        J[i] = (i % 4 == 0 ? 1 : 0) + (inverse ? 0.5Q * H[i] + c * H2[i] : -a * H[i] + b * H2[i]);
}

/* q (+) v and q (-) p with their Jacobians against quad at angle th (|v|, |d|) */
static void measure_box(tk_rng *g, int row, r128 th, int k) {
    double q[4], p[4], v[3], u[3], out[4], J1[9], J2[9], val[4];
    r128 Q[4], Qn[4], P[4], V[3], E[4], ref[9], M[9], t[4], D[4], dr[3];
    int i;
    rand_rotation(g, th, k & 1, Q, q);
    r128_load(Q, q, 4);
    r128_normalize4(Q, Qn);
    rand_axis(g, u);
    for (i = 0; i < 3; ++i) v[i] = (double)(th * u[i]);
    r128_load(V, v, 3);
    if (qc_fast_boxplus_j(q, v, out, J1, J2) != QC_OK) ++n_failures;
    r128_expmap(V, E);
    r128_compose(Qn, E, ref);
    err_max[row][E_PVAL] = maxd(err_max[row][E_PVAL], r128_err_rel(out, ref, 4));
    if (qc_fast_boxplus(q, v, val) != QC_OK || memcmp(out, val, 32) != 0) ++n_bits_differ;
    r128_to_matrix(E, M);
    for (i = 0; i < 9; ++i) ref[i] = M[3 * (i % 3) + i / 3]; /* R(Exp v)^T */
    err_max[row][E_PJQ] = maxd(err_max[row][E_PJQ], r128_err_rel(J1, ref, 9));
    r128_jr(V, 0, ref);
    err_max[row][E_PJV] = maxd(err_max[row][E_PJV], r128_err_rel(J2, ref, 9));
    if (row == HUGE_ROW) return;

    /* q = p Exp(d) rounded, d of angle th; the reference d from the rounded q and p */
    rand_rotation(g, (r128)tk_range(g, 0.0, 3.0), !(k & 1), P, p);
    r128_load(P, p, 4);
    rand_axis(g, u);
    for (i = 0; i < 3; ++i) dr[i] = th * u[i];
    r128_expmap(dr, E);
    r128_compose(P, E, t);
    r128_store(q, t, 4);
    r128_load(Q, q, 4);
    if (qc_fast_boxminus_j(q, p, out, J1, J2) != QC_OK) ++n_failures;
    r128_conjugate(P, t);
    r128_compose(t, Q, D);
    r128_logmap(D, dr);
    /* within rounding of pi, d and -d are the same rotation: the sign is the rounding's */
    if (r128_dot(dr, dr, 3) > 9.8Q && out[0] * dr[0] + out[1] * dr[1] + out[2] * dr[2] < 0)
        for (i = 0; i < 3; ++i) dr[i] = -dr[i];
    {
        r128 nr = r128_norm(dr, 3);
        err_max[row][E_MVAL] = maxd(err_max[row][E_MVAL], r128_err(out, dr, 3, nr > 1 ? nr : 1));
    }
    if (qc_fast_boxminus(q, p, val) != QC_OK || memcmp(out, val, 24) != 0) ++n_bits_differ;
    r128_jr(dr, 1, ref);
    err_max[row][E_MJQ] = maxd(err_max[row][E_MJQ], r128_err_rel(J1, ref, 9));
    for (i = 0; i < 9; ++i) M[i] = -ref[3 * (i % 3) + i / 3]; /* -J_r^-1(d)^T */
    err_max[row][E_MJP] = maxd(err_max[row][E_MJP], r128_err_rel(J2, M, 9));
}

static void measure(void) {
    tk_rng g = {20261218}, gb = {20261219};
    int r, k, i;
    for (r = 0; r < N_REG; ++r) {
        r128 th = reg_angle(r);
        for (k = 0; k < N_SAMPLES; ++k) {
            double q[4], p[4], v[3], out[4], J1[9], J2[9], ref_val[4], R[9];
            r128 qr[4], pr[4], Q[4], P[4], ref[9], M[9], vr[3];
            rand_rotation(&g, th, k & 1, qr, q);
            rand_rotation(&g, th, !(k & 1), pr, p);
            r128_load(Q, q, 4);
            r128_load(P, p, 4);

            if (qc_fast_compose_j(q, p, out, J1, J2) != QC_OK) ++n_failures;
            r128_compose(Q, P, ref);
            err_max[r][E_CVAL] = maxd(err_max[r][E_CVAL], r128_err_rel(out, ref, 4));
            if (qc_fast_compose(q, p, ref_val) != QC_OK || memcmp(out, ref_val, 32) != 0)
                ++n_bits_differ;
            r128_to_matrix(P, M);
            for (i = 0; i < 9; ++i) ref[i] = M[3 * (i % 3) + i / 3]; /* R(p)^T */
            err_max[r][E_CJ1] = maxd(err_max[r][E_CJ1], r128_err_rel(J1, ref, 9));
            for (i = 0; i < 9; ++i)
                if (J2[i] != (i % 4 == 0 ? 1.0 : 0.0)) ++n_bits_differ;

            for (i = 0; i < 3; ++i) v[i] = tk_normal(&g) * 4.0;
            r128_load(vr, v, 3);
            if (qc_fast_rotate_j(q, v, out, J1, J2) != QC_OK) ++n_failures;
            r128_rotate(Q, vr, ref);
            err_max[r][E_RVAL] = maxd(err_max[r][E_RVAL], r128_err(out, ref, 3, r128_norm(vr, 3)));
            if (qc_fast_rotate(q, v, ref_val) != QC_OK || memcmp(out, ref_val, 24) != 0)
                ++n_bits_differ;
            if (qc_fast_to_matrix(q, R) != QC_OK || memcmp(J2, R, 72) != 0) ++n_bits_differ;
            r128_to_matrix(Q, M);
            err_max[r][E_RJV] = maxd(err_max[r][E_RJV], r128_err_rel(J2, M, 9));
            r128_minus_r_hat(M, vr, ref);
            err_max[r][E_RJQ] = maxd(err_max[r][E_RJQ], r128_err_rel(J1, ref, 9));

            /* (+) and (-): their own draws, half the samples (for the valgrind stage) */
            if (k % 2) continue;
            measure_box(&gb, r, th, k / 2);
            if (r == 0)
                measure_box(&gb, HUGE_ROW, (r128)exp(tk_range(&gb, log(4.0), log(0x1p24))),
                            k / 2);
        }
    }
}

START_TEST(test_accuracy) {
    int r, e;
    measure();
    printf("fast Jacobians: max error in u (%d samples per regime, %d for bxp and bxm)\n%-9s",
           N_SAMPLES, N_SAMPLES / 2, "angle");
    for (e = 0; e < N_E; ++e) printf(" %9s", e_name[e]);
    printf("\n");
    for (r = 0; r <= HUGE_ROW; ++r) {
        printf("%-9s", r == HUGE_ROW ? "|v|>=4" : reg_name[r]);
        for (e = 0; e < N_E; ++e) printf(" %9.3f", err_max[r][e]);
        printf("\n");
    }
    fflush(stdout);
    ck_assert_int_eq(n_failures, 0);
    ck_assert_int_eq(n_bits_differ, 0);
    for (e = 0; e < N_E; ++e)
        for (r = 0; r <= HUGE_ROW; ++r)
            ck_assert_msg(err_max[r][e] <= k_bound[e], "%s at %s: %.3f u > %.1f u", e_name[e],
                          r == HUGE_ROW ? "|v|>=4" : reg_name[r], err_max[r][e], k_bound[e]);
}
END_TEST

/* Eq. 67 by a central difference in quad: f(q Exp(h e_k)) (-) f(q) for a rotation result
 * (Log of f(q)^-1 f(q Exp(h e_k))), a plain difference for a vector result, over 2h. */
START_TEST(test_finite_difference) {
    tk_rng g = {77};
    const r128 h = 1e-12Q;
    int s, k, i;
    for (s = 0; s < 50; ++s) {
        double q[4], p[4], v[3], out[4], J1[9], J2[9];
        r128 Q[4], P[4], V[3];
        tk_unit_quat(&g, q);
        tk_unit_quat(&g, p);
        for (i = 0; i < 3; ++i) v[i] = tk_normal(&g);
        r128_load(Q, q, 4);
        r128_load(P, p, 4);
        r128_load(V, v, 3);
        ck_assert_int_eq(qc_fast_compose_j(q, p, out, J1, J2), QC_OK);
        for (k = 0; k < 3; ++k) {
            r128 d[3] = {0, 0, 0}, E[4], A[4], B[4], f[4], fi[4], t[4], lp[3], lm[3];
            d[k] = h;
            r128_expmap(d, E);
            /* d/dq1 and d/dq2 of q1 q2 at +h and -h */
            for (i = 0; i < 2; ++i) {
                r128 *one = i == 0 ? Q : P, other[4], x[4];
                r128_compose(one, E, x);
                if (i == 0) r128_compose(x, P, A); else r128_compose(Q, x, A);
                d[k] = -h;
                r128_expmap(d, t);
                r128_compose(one, t, x);
                if (i == 0) r128_compose(x, P, B); else r128_compose(Q, x, B);
                d[k] = h;
                r128_compose(Q, P, f);
                r128_conjugate(f, fi);
                r128_compose(fi, A, other);
                r128_logmap(other, lp);
                r128_compose(fi, B, other);
                r128_logmap(other, lm);
                {
                    int j;
                    const double *J = i == 0 ? J1 : J2;
                    for (j = 0; j < 3; ++j) {
                        double fd = (double)((lp[j] - lm[j]) / (2 * h));
                        ck_assert_msg(fabs(fd - J[3 * j + k]) < 1e-9,
                                      "compose J_q%d[%d][%d] = %g, difference %g", i + 1, j, k,
                                      J[3 * j + k], fd);
                    }
                }
            }
        }
        ck_assert_int_eq(qc_fast_rotate_j(q, v, out, J1, J2), QC_OK);
        for (k = 0; k < 3; ++k) {
            r128 d[3] = {0, 0, 0}, E[4], x[4], a[3], b[3], vp[3], vm[3];
            int j;
            d[k] = h;
            r128_expmap(d, E);
            r128_compose(Q, E, x);
            r128_rotate(x, V, a);
            d[k] = -h;
            r128_expmap(d, E);
            r128_compose(Q, E, x);
            r128_rotate(x, V, b);
            for (j = 0; j < 3; ++j) {
                double fd = (double)((a[j] - b[j]) / (2 * h));
                ck_assert_msg(fabs(fd - J1[3 * j + k]) < 1e-9 * (1 + fabs(fd)), "rotate J_q");
            }
            for (j = 0; j < 3; ++j) vp[j] = vm[j] = V[j];
            vp[k] += h;
            vm[k] -= h;
            r128_rotate(Q, vp, a);
            r128_rotate(Q, vm, b);
            for (j = 0; j < 3; ++j) {
                double fd = (double)((a[j] - b[j]) / (2 * h));
                ck_assert_msg(fabs(fd - J2[3 * j + k]) < 1e-9, "rotate J_v");
            }
        }
    }
}
END_TEST

/* Eq. 67 for (+) and (-) by central differences in quad, at angles up to 3 (J_r, J_r^-1 away
 * from their series): (+): J_q from Log(f^-1 f(q Exp(h e_k))), J_v from Log(f^-1 f(q, v + h
 * e_k)); (-): vector results, plain differences of (q Exp(h e_k)) (-) p and q (-) (p Exp(h e_k)). */
static void fd_log(const r128 *F, const r128 *A, r128 *l) {
    r128 fi[4], x[4];
    r128_conjugate(F, fi);
    r128_compose(fi, A, x);
    r128_logmap(x, l);
}
static void box_minus128(const r128 *Q, const r128 *P, r128 *d) {
    r128 pc[4], x[4];
    r128_conjugate(P, pc);
    r128_compose(pc, Q, x);
    r128_logmap(x, d);
}
START_TEST(test_finite_difference_box) {
    tk_rng g = {78};
    const r128 h = 1e-12Q;
    int s, k, i, j, sg;
    for (s = 0; s < 60; ++s) {
        double q[4], p[4], v[3], u[3], out[4], J1[9], J2[9];
        r128 Q[4], P[4], V[3], F[4], E[4], x[4], A[2][4], B[2][3], C[2][3], l[2][3];
        const double ang = 3.0 * s / 59.0;
        tk_unit_quat(&g, q);
        tk_unit_quat(&g, p);
        tk_unit_vector(&g, u);
        for (i = 0; i < 3; ++i) v[i] = ang * u[i];
        /* p at the angle ang from q: the (-) row covers [0, 3] too */
        {
            r128 qq[4], d[3];
            r128_load(qq, q, 4);
            for (i = 0; i < 3; ++i) d[i] = (r128)v[i];
            r128_expmap(d, E);
            r128_compose(qq, E, x);
            r128_store(p, x, 4);
        }
        r128_load(Q, q, 4);
        r128_load(P, p, 4);
        r128_load(V, v, 3);
        ck_assert_int_eq(qc_fast_boxplus_j(q, v, out, J1, J2), QC_OK);
        r128_expmap(V, E);
        r128_compose(Q, E, F);
        for (k = 0; k < 3; ++k) {
            for (sg = 0; sg < 2; ++sg) {
                r128 d[3] = {0, 0, 0}, W[3], T[4];
                d[k] = sg ? -h : h;
                r128_expmap(d, T);
                r128_compose(Q, T, x);
                r128_compose(x, E, A[sg]);
                fd_log(F, A[sg], l[sg]);
                for (i = 0; i < 3; ++i) W[i] = V[i] + d[i];
                r128_expmap(W, T);
                r128_compose(Q, T, x);
                fd_log(F, x, B[sg]);
            }
            for (j = 0; j < 3; ++j) {
                double fq = (double)((l[0][j] - l[1][j]) / (2 * h));
                double fv = (double)((B[0][j] - B[1][j]) / (2 * h));
                ck_assert_msg(fabs(fq - J1[3 * j + k]) < 1e-9, "boxplus J_q[%d][%d] = %g, diff %g",
                              j, k, J1[3 * j + k], fq);
                ck_assert_msg(fabs(fv - J2[3 * j + k]) < 1e-9, "boxplus J_v[%d][%d] = %g, diff %g",
                              j, k, J2[3 * j + k], fv);
            }
        }
        ck_assert_int_eq(qc_fast_boxminus_j(p, q, out, J1, J2), QC_OK);
        for (k = 0; k < 3; ++k) {
            for (sg = 0; sg < 2; ++sg) {
                r128 d[3] = {0, 0, 0}, T[4];
                d[k] = sg ? -h : h;
                r128_expmap(d, T);
                r128_compose(P, T, x);
                box_minus128(x, Q, B[sg]);
                r128_compose(Q, T, x);
                box_minus128(P, x, C[sg]);
            }
            for (j = 0; j < 3; ++j) {
                double fq = (double)((B[0][j] - B[1][j]) / (2 * h));
                double fp = (double)((C[0][j] - C[1][j]) / (2 * h));
                ck_assert_msg(fabs(fq - J1[3 * j + k]) < 1e-9, "boxminus J_q[%d][%d] = %g, diff %g",
                              j, k, J1[3 * j + k], fq);
                ck_assert_msg(fabs(fp - J2[3 * j + k]) < 1e-9, "boxminus J_p[%d][%d] = %g, diff %g",
                              j, k, J2[3 * j + k], fp);
            }
        }
    }
}
END_TEST

/* Inputs for the batch test: mostly rotations, some bad ones by kind. */
static void draw(tk_rng *g, double q[4], double v[3]) {
    uint64_t r = tk_next(g) % 24;
    int i;
    tk_unit_quat(g, q);
    for (i = 0; i < 3; ++i) v[i] = tk_normal(g) * 2.0;
    if (r == 0) q[3] = NAN;
    else if (r == 1) v[1] = INFINITY;
    else if (r == 2) for (i = 0; i < 4; ++i) q[i] *= 1.25;       /* not unit */
    else if (r == 3) for (i = 0; i < 4; ++i) q[i] *= 1.0 + 9e-6; /* inside the tolerance */
    else if (r == 4) for (i = 0; i < 4; ++i) q[i] *= 1.0 + 1e-9; /* used as q/|q| */
    else if (r == 5) for (i = 0; i < 3; ++i) v[i] = (i ? -1 : 1) * 1.5e308; /* overflows */
}

typedef qc_status (*j1_fn)(const double *, const double *, double *, double *, double *);
typedef qc_status (*jn_fn)(size_t, const double *, const double *, double *, double *,
                           double *, size_t *, size_t *);

/* f_n against f per element, with the Jacobians wanted as mask says (bit 0: J1, bit 1: J2). */
static void run_j(const char *name, const char *path, jn_fn f_n, j1_fn f, size_t n,
                  const double *a, const double *b, int kb, int ko, int mask) {
    static double got[NMAX * 4], want[NMAX * 4], G1[NMAX * 9], G2[NMAX * 9], W1[NMAX * 9],
        W2[NMAX * 9];
    static qc_status est[NMAX];
    size_t i, fb = 777, nb = 777, first = n, bad = 0;
    qc_status st;
    tk_fill(want, NMAX * 4);
    tk_fill(W1, NMAX * 9);
    tk_fill(W2, NMAX * 9);
    for (i = 0; i < n; ++i)
        est[i] = f(a + 4 * i, b + kb * i, want + ko * i, mask & 1 ? W1 + 9 * i : NULL,
                   mask & 2 ? W2 + 9 * i : NULL);
    tk_fill(got, NMAX * 4);
    tk_fill(G1, NMAX * 9);
    tk_fill(G2, NMAX * 9);
    st = f_n(n, a, b, got, mask & 1 ? G1 : NULL, mask & 2 ? G2 : NULL, &fb, &nb);
    for (i = 0; i < n; ++i) {
        if (est[i] != QC_OK && first == n) first = i;
        bad += est[i] != QC_OK;
    }
    ck_assert_msg(memcmp(got, want, sizeof got) == 0 && memcmp(G1, W1, sizeof G1) == 0 &&
                      memcmp(G2, W2, sizeof G2) == 0,
                  "%s (%s, n = %zu, mask %d): differs from the single calls", name, path, n, mask);
    ck_assert_int_eq(st, first == n ? QC_OK : est[first]);
    ck_assert_uint_eq(fb, first);
    ck_assert_uint_eq(nb, bad);
}

START_TEST(test_batch_equals_single_on_every_path) {
    static const char *const paths[] = {"portable", "avx2", "avx512"};
    char saved[32];
    size_t p, n;
    int ran = 0;
    snprintf(saved, sizeof saved, "%s", qc_batch_dispatch_name());
    for (p = 0; p < 3; ++p) {
        int32_t ok = 0;
        tk_rng g = {31};
        ck_assert_int_eq(qc_batch_dispatch_supported(paths[p], &ok), QC_OK);
        if (!ok) continue;
        ck_assert_int_eq(qc_batch_set_dispatch(paths[p]), QC_OK);
        ++ran;
        for (n = 0; n <= NMAX; ++n) {
            static double q[NMAX * 4], q2[NMAX * 4], v[NMAX * 3];
            size_t i;
            int mask;
            for (i = 0; i < n; ++i) draw(&g, q + 4 * i, v + 3 * i);
            for (i = 0; i < n; ++i) draw(&g, q2 + 4 * i, v + 3 * i);
            for (mask = 0; mask < 4; ++mask) {
                run_j("compose_j_n", paths[p], qc_fast_compose_j_n, qc_fast_compose_j, n, q, q2,
                      4, 4, mask);
                run_j("rotate_j_n", paths[p], qc_fast_rotate_j_n, qc_fast_rotate_j, n, q, v, 3,
                      3, mask);
                run_j("boxplus_j_n", paths[p], qc_fast_boxplus_j_n, qc_fast_boxplus_j, n, q, v,
                      3, 4, mask);
                run_j("boxminus_j_n", paths[p], qc_fast_boxminus_j_n, qc_fast_boxminus_j, n, q,
                      q2, 4, 3, mask);
            }
        }
    }
    ck_assert_int_eq(qc_batch_set_dispatch(saved), QC_OK);
    ck_assert_int_ge(ran, 1);
}
END_TEST

START_TEST(test_single_contract) {
    double q[4] = {1, 0, 0, 0}, bad[4] = {2, 0, 0, 0}, nan4[4] = {0, NAN, 0, 0};
    double v[3] = {1, 2, 3}, huge[3] = {1.7e308, 1.7e308, 0}, out[4], J1[9], J2[9];
    const double q45[4] = {0.92387953251128674, 0, 0, 0.38268343236508978};
    /* (45 degrees about z: R huge has 2.4e308 in y) */
    tk_fill(out, 4);
    tk_fill(J1, 9);
    tk_fill(J2, 9);
    ck_assert_int_eq(qc_fast_compose_j(NULL, q, out, J1, J2), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_fast_compose_j(q, q, NULL, J1, J2), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_fast_compose_j(q, nan4, out, J1, J2), QC_ERR_NOT_FINITE);
    ck_assert_int_eq(qc_fast_compose_j(q, bad, out, J1, J2), QC_ERR_NOT_UNIT);
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "qc_fast_compose_j"));
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "q2"));
    ck_assert_int_eq(qc_fast_rotate_j(q, NULL, out, J1, J2), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_fast_rotate_j(nan4, v, out, J1, J2), QC_ERR_NOT_FINITE);
    ck_assert_int_eq(qc_fast_rotate_j(bad, v, out, J1, J2), QC_ERR_NOT_UNIT);
    ck_assert_int_eq(qc_fast_rotate_j(q45, huge, out, J1, J2), QC_ERR_OVERFLOW);
    ck_assert(tk_untouched(out, 4) && tk_untouched(J1, 9) && tk_untouched(J2, 9));
    ck_assert_int_eq(qc_fast_rotate_j(q45, huge, out, NULL, NULL), QC_ERR_OVERFLOW);
    ck_assert(tk_untouched(out, 4) && tk_untouched(J1, 9) && tk_untouched(J2, 9));
    /* the Jacobians are optional; the value alone is qc_fast_compose's */
    {
        double a[4] = {0.5, 0.5, 0.5, 0.5}, ref[4];
        ck_assert_int_eq(qc_fast_compose_j(a, a, out, NULL, NULL), QC_OK);
        ck_assert_int_eq(qc_fast_compose(a, a, ref), QC_OK);
        ck_assert_mem_eq(out, ref, sizeof ref);
        ck_assert_int_eq(qc_fast_rotate_j(a, v, out, NULL, J2), QC_OK);
        ck_assert(tk_untouched(J1, 9));
        /* R of the 120-degree turn about (1,1,1) permutes the axes: J_v = R exactly */
        ck_assert(J2[2] == 1 && J2[3] == 1 && J2[7] == 1 && J2[0] == 0 && J2[4] == 0);
    }
    /* the batch forms: NULL arrays, overlapping outputs */
    {
        size_t fb = 9, nb = 9;
        double o[8];
        ck_assert_int_eq(qc_fast_rotate_j_n(1, q, NULL, o, NULL, NULL, &fb, &nb),
                         QC_ERR_NULL_POINTER);
        ck_assert_uint_eq(fb, 0);
        ck_assert_uint_eq(nb, 1);
        ck_assert_int_eq(qc_fast_compose_j_n(2, o, o, o + 1, NULL, NULL, &fb, &nb),
                         QC_ERR_INVALID_ARGUMENT);
        ck_assert_int_eq(qc_fast_compose_j_n(0, NULL, NULL, NULL, NULL, NULL, &fb, &nb), QC_OK);
    }
}
END_TEST

/* (+) and (-): statuses, untouched outputs, optional Jacobians; the value alone is the plain
 * function's, and beyond 2^24 (+) is qc_fast_boxplus's value with qc_boxplus_j's Jacobians. */
START_TEST(test_single_contract_box) {
    double q[4] = {1, 0, 0, 0}, bad[4] = {2, 0, 0, 0}, nan4[4] = {0, NAN, 0, 0};
    double v[3] = {1, 2, 3}, vnan[3] = {0, INFINITY, 0}, huge[3] = {1.5e308, -1.5e308, 1.5e308};
    double big[3] = {3e7, -1e8, 5e7}, out[4], J1[9], J2[9], r[4], A[9], B[9];
    const double h[4] = {0.5, 0.5, 0.5, 0.5};
    tk_fill(out, 4);
    tk_fill(J1, 9);
    tk_fill(J2, 9);
    ck_assert_int_eq(qc_fast_boxplus_j(NULL, v, out, J1, J2), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_fast_boxplus_j(q, v, NULL, J1, J2), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_fast_boxplus_j(nan4, v, out, J1, J2), QC_ERR_NOT_FINITE);
    ck_assert_int_eq(qc_fast_boxplus_j(q, vnan, out, J1, J2), QC_ERR_NOT_FINITE);
    ck_assert_int_eq(qc_fast_boxplus_j(bad, v, out, J1, J2), QC_ERR_NOT_UNIT);
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "qc_fast_boxplus_j"));
    ck_assert_int_eq(qc_fast_boxplus_j(q, huge, out, J1, J2), QC_ERR_OVERFLOW);
    ck_assert_int_eq(qc_fast_boxminus_j(q, NULL, out, J1, J2), QC_ERR_NULL_POINTER);
    ck_assert_int_eq(qc_fast_boxminus_j(nan4, q, out, J1, J2), QC_ERR_NOT_FINITE);
    ck_assert_int_eq(qc_fast_boxminus_j(q, bad, out, J1, J2), QC_ERR_NOT_UNIT);
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "'p'"));
    ck_assert(tk_untouched(out, 4) && tk_untouched(J1, 9) && tk_untouched(J2, 9));
    /* optional Jacobians: the others untouched, the value the plain function's */
    ck_assert_int_eq(qc_fast_boxplus_j(h, v, out, NULL, NULL), QC_OK);
    ck_assert_int_eq(qc_fast_boxplus(h, v, r), QC_OK);
    ck_assert_mem_eq(out, r, sizeof r);
    ck_assert_int_eq(qc_fast_boxminus_j(h, q, out, NULL, J2), QC_OK);
    ck_assert_int_eq(qc_fast_boxminus(h, q, r), QC_OK);
    ck_assert_mem_eq(out, r, 3 * sizeof(double));
    ck_assert(tk_untouched(J1, 9));
    /* beyond the fast range */
    ck_assert_int_eq(qc_fast_boxplus_j(h, big, out, J1, J2), QC_OK);
    ck_assert_int_eq(qc_fast_boxplus(h, big, r), QC_OK);
    ck_assert_mem_eq(out, r, sizeof r);
    ck_assert_int_eq(qc_boxplus_j(h, big, r, A, B), QC_OK);
    ck_assert_mem_eq(J1, A, sizeof A);
    ck_assert_mem_eq(J2, B, sizeof B);
    /* the batch forms: NULL arrays, a bad element's index, overlapping outputs */
    {
        size_t fb = 9, nb = 9;
        double qs[12] = {1, 0, 0, 0, 2, 0, 0, 0, 1, 0, 0, 0}, vs[9] = {0}, o[12], JJ[27];
        ck_assert_int_eq(qc_fast_boxplus_j_n(1, q, NULL, o, NULL, NULL, &fb, &nb),
                         QC_ERR_NULL_POINTER);
        ck_assert_uint_eq(fb, 0);
        ck_assert_uint_eq(nb, 1);
        tk_fill(o, 12);
        tk_fill(JJ, 27);
        ck_assert_int_eq(qc_fast_boxplus_j_n(3, qs, vs, o, JJ, NULL, &fb, &nb), QC_ERR_NOT_UNIT);
        ck_assert_uint_eq(fb, 1);
        ck_assert_uint_eq(nb, 1);
        ck_assert(tk_untouched(o + 4, 4) && tk_untouched(JJ + 9, 9));
        ck_assert(o[0] == 1 && o[8] == 1 && JJ[0] == 1 && JJ[18] == 1);
        ck_assert_int_eq(qc_fast_boxminus_j_n(3, qs, qs, o, NULL, JJ, &fb, &nb), QC_ERR_NOT_UNIT);
        ck_assert_uint_eq(fb, 1);
        ck_assert_int_eq(qc_fast_boxminus_j_n(2, qs, qs, o, o + 1, NULL, &fb, &nb),
                         QC_ERR_INVALID_ARGUMENT);
        ck_assert_int_eq(qc_fast_boxminus_j_n(0, NULL, NULL, NULL, NULL, NULL, &fb, &nb), QC_OK);
    }
}
END_TEST

int main(void) {
    Suite *s = suite_create("fast_jacobians");
    TCase *tc = tcase_create("jacobians");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_accuracy);
    tcase_add_test(tc, test_finite_difference);
    tcase_add_test(tc, test_finite_difference_box);
    tcase_add_test(tc, test_single_contract_box);
    tcase_add_test(tc, test_batch_equals_single_on_every_path);
    tcase_add_test(tc, test_single_contract);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
