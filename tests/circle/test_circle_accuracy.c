/* SPDX-License-Identifier: MIT */
/* Accuracy of J_r, J_r^-1, boxplus, boxminus and slerp against a 113-bit (__float128)
 * reference computed from the exact double inputs, in every angle regime from 1e-300 to pi:
 * maximum normwise relative error ||x - ref||_2 / ||ref||_2 (Frobenius for matrices), in
 * units of u = 2^-53. The bound: 2 u everywhere (docs/circle.md). Prints one table.
 *
 * The reference: J_r = I - a [v x] + b [v x]^2, J_r^-1 = I + [v x]/2 + c [v x]^2 with the
 * coefficients from their closed forms in quad above t = 1e-3 (cancellation there costs at most
 * ~1e7 of quad's 1e34: > 2^-90 relative) and from 5-term Taylor series below (truncation
 * t^10 < 2^-100); boxplus, boxminus, slerp from tests/common/ref128.h (eq. 3, 13, Log via atan2),
 * e.g. slerp = q1 Exp(eta Log(q1^-1 q2)) with eta applied exactly.
 *
 * Pairs for boxminus and slerp: p random and q = p (+) v with |v| in the regime, except below
 * 1e-9, where p is itself a rotation of the regime's size (near identity): a generic pair of
 * doubles cannot be closer than ~1e-16 apart, so only near-identity pairs reach those angles. */
#include <check.h>
#include <math.h>
#include <quadmath.h>
#include <stdio.h>
#include <stdlib.h>

#include "ref128.h"
#include "testkit.h"
#include "check_main.h"

#define NREG 10
#define PER_REGIME 3000
#define BOUND 2.0 /* units of u: the bound of every column */

static const double LO[NREG] = {1e-300, 1e-100, 1e-20, 1e-9, 1e-5, 1e-2, 0.5, 2.0, 0, 0};
static const double HI[NREG] = {1e-100, 1e-20, 1e-9, 1e-5, 1e-2, 0.5, 2.0, 0, 0, 0};
static const char *NAMES[NREG] = {"1e-300 .. 1e-100", "1e-100 .. 1e-20", "1e-20 .. 1e-9",
                                  "1e-9 .. 1e-5", "1e-5 .. 1e-2", "1e-2 .. 0.5", "0.5 .. 2",
                                  "2 .. pi-1e-3", "pi-1e-3 .. pi-1e-8", "pi-1e-8 .. pi"};

static double regime_angle(tk_rng *r, int k) {
    if (k < 6) return exp(tk_range(r, log(LO[k]), log(HI[k])));
    if (k == 6) return tk_range(r, 0.5, 2.0);
    if (k == 7) return tk_range(r, 2.0, M_PI - 1e-3);
    if (k == 8) return M_PI - exp(tk_range(r, log(1e-8), log(1e-3)));
    return fmin(M_PI - exp(tk_range(r, log(1e-16), log(1e-8))), M_PI);
}

static void ref_coefficients(r128 t, r128 *a, r128 *b, r128 *c) {
    r128 t2 = t * t;
    if (t < 1e-3Q) {
        *a = 0.5Q - t2 / 24 + t2 * t2 / 720 - t2 * t2 * t2 / 40320 + t2 * t2 * t2 * t2 / 3628800;
        *b = 1 / 6.0Q - t2 / 120 + t2 * t2 / 5040 - t2 * t2 * t2 / 362880 + t2 * t2 * t2 * t2 / 39916800;
        *c = 1 / 12.0Q + t2 / 720 + t2 * t2 / 30240 + t2 * t2 * t2 / 1209600 + t2 * t2 * t2 * t2 / 47900160;
    } else {
        *a = (1 - cosq(t)) / t2;
        *b = (t - sinq(t)) / (t2 * t);
        *c = 1 / t2 - (1 + cosq(t)) / (2 * t * sinq(t));
    }
}
/* I + p [v x] + c [v x]^2 in quad */
static void ref_matrix(const double *vd, r128 p, r128 c, r128 *J) {
    r128 x = vd[0], y = vd[1], z = vd[2];
    r128 V[9] = {0, -z, y, z, 0, -x, -y, x, 0}, V2[9];
    int i, j, k;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            V2[3 * i + j] = 0;
            for (k = 0; k < 3; ++k) V2[3 * i + j] += V[3 * i + k] * V[3 * k + j];
        }
    for (i = 0; i < 9; ++i) J[i] = (i % 4 == 0 ? 1 : 0) + p * V[i] + c * V2[i];
}

START_TEST(test_accuracy_table) {
    double worst[NREG][5] = {{0}};
    int k, n, c, fails = 0;
    for (k = 0; k < NREG; ++k) {
        tk_rng r = {(uint64_t)(9000 + k)};
        for (n = 0; n < tk_samples(PER_REGIME); ++n) {
            double ang = regime_angle(&r, k), v[3], J[9], q[4], p[4], o[4], d[3], eta;
            r128 vr[3], t, a, b, cc, Jr[9], qr[4], pr[4], er[4], ref[4], inv[4], bt[4], dr[3];
            r128 w[3];
            tk_rotvec(&r, v, ang);
            r128_load(vr, v, 3);
            t = r128_norm(vr, 3);
            ref_coefficients(t, &a, &b, &cc);
            /* J_r, J_r^-1 */
            ck_assert_int_eq(qc_right_jacobian(v, J), QC_OK);
            ref_matrix(v, -a, b, Jr);
            worst[k][0] = fmax(worst[k][0], r128_err_rel(J, Jr, 9));
            ck_assert_int_eq(qc_right_jacobian_inverse(v, J), QC_OK);
            ref_matrix(v, 0.5Q, cc, Jr);
            worst[k][1] = fmax(worst[k][1], r128_err_rel(J, Jr, 9));
            /* boxplus: q random (near identity for the tiny regimes: same reason as pairs) */
            if (k < 3) {
                double s[3];
                tk_rotvec(&r, s, ang * tk_range(&r, 0.5, 2.0));
                ck_assert_int_eq(qc_expmap(s, p), QC_OK);
            } else {
                tk_unit_quat(&r, p);
            }
            ck_assert_int_eq(qc_boxplus(p, v, q), QC_OK);
            r128_load(pr, p, 4);
            r128_expmap(vr, er);
            r128_compose(pr, er, ref);
            worst[k][2] = fmax(worst[k][2], r128_err_rel(q, ref, 4));
            /* boxminus of the pair (q, p): angle ~ ang */
            ck_assert_int_eq(qc_boxminus(q, p, d), QC_OK);
            r128_load(qr, q, 4);
            r128_conjugate(pr, inv);
            r128_compose(inv, qr, bt);
            r128_logmap(bt, dr);
            worst[k][3] = fmax(worst[k][3], r128_err_rel(d, dr, 3));
            /* slerp(p, q, eta), eta in [-0.25, 1.25] */
            eta = tk_range(&r, -0.25, 1.25);
            ck_assert_int_eq(qc_slerp(p, q, eta, o), QC_OK);
            for (c = 0; c < 3; ++c) w[c] = eta * dr[c];
            r128_expmap(w, er);
            r128_compose(pr, er, ref);
            worst[k][4] = fmax(worst[k][4], r128_err_rel(o, ref, 4));
        }
    }
    printf("max normwise relative error in u = 2^-53 (%ld points per regime; bound %.0f u)\n",
           tk_samples(PER_REGIME), BOUND);
    printf("%-20s %8s %8s %8s %8s %8s\n", "|v| or angle", "J_r", "J_r^-1", "boxplus", "boxminus",
           "slerp");
    for (k = 0; k < NREG; ++k) {
        printf("%-20s", NAMES[k]);
        for (c = 0; c < 5; ++c) {
            printf(" %7.2f%s", worst[k][c], worst[k][c] > BOUND ? "*" : " ");
            if (worst[k][c] > BOUND) ++fails;
        }
        printf("\n");
    }
    fflush(stdout);
    ck_assert_msg(fails == 0, "%d entries of the table exceed their bound", fails);
}
END_TEST

/* ---- the values and Jacobians of the operations ------------------------------------------
 * Same regimes and pairs, through the combined forms qc_<op>_j (bitwise those of the batch
 * forms qc_<op>_j_n on every dispatch path, tests/batch): each value (relative to its norm) and
 * each Jacobian. References in quad at the exact inputs: the values as in the first table
 * (compose q1 q2, logmap Log q); compose J_q1 = R(q2)^T; boxplus J_q = R(Exp v)^T, J_v = J_r(v); boxminus
 * J_q = J_r^-1(d), J_p = -J_r^-1(d)^T with d = Log(p^-1 q) in quad; logmap J = J_r^-1(Log q);
 * slerp J_q1 = R(Exp(eta d))^T - eta J_r(eta d) J_l^-1(d), J_q2 = eta J_r(eta d) J_r^-1(d).
 * Normwise relative errors (Frobenius); the slerp pair relative to the norm of both matrices
 * together, since J_q1 alone vanishes at eta = 1 (J_r(d) J_r^-1(d)^T = R(Exp d)^T) and J_q2 at
 * eta = 0. */
#define NJCOL 13
static const double JBOUND[NJCOL] = {2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 3, 3};

/* J_r (inverse = 0) or J_r^-1 (1) of a quad vector */
static void ref_jr(const r128 *v, int inverse, r128 *J) {
    r128 t = r128_norm(v, 3), a, b, c, V[9], V2[9];
    int i, j, k;
    ref_coefficients(t, &a, &b, &c);
    V[0] = 0; V[1] = -v[2]; V[2] = v[1]; V[3] = v[2]; V[4] = 0; V[5] = -v[0];
    V[6] = -v[1]; V[7] = v[0]; V[8] = 0;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            V2[3 * i + j] = 0;
            for (k = 0; k < 3; ++k) V2[3 * i + j] += V[3 * i + k] * V[3 * k + j];
        }
    for (i = 0; i < 9; ++i)
        J[i] = (i % 4 == 0 ? 1 : 0) + (inverse ? 0.5Q : -a) * V[i] + (inverse ? c : b) * V2[i];
}
static void ref_transpose(r128 *A) {
    int i, j;
    for (i = 0; i < 3; ++i)
        for (j = i + 1; j < 3; ++j) { r128 t = A[3 * i + j]; A[3 * i + j] = A[3 * j + i]; A[3 * j + i] = t; }
}
static void ref_mul(const r128 *A, const r128 *B, r128 *C) {
    int i, j, k;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            C[3 * i + j] = 0;
            for (k = 0; k < 3; ++k) C[3 * i + j] += A[3 * i + k] * B[3 * k + j];
        }
}

START_TEST(test_operation_jacobians_table) {
    /* column order: compose value, J_q1; boxplus value, J_q, J_v; boxminus value, J_q, J_p;
     * logmap value, J; slerp value, J_q1, J_q2 */
    static const char *COLS[NJCOL] = {"cmp", "cmp Jq1", "bpl", "bpl Jq", "bpl Jv",
                                      "bmi", "bmi Jq", "bmi Jp", "log", "log J",
                                      "slp", "slp Jq1", "slp Jq2"};
    double worst[NREG][NJCOL] = {{0}};
    int k, n, c, i, fails = 0;
    for (k = 0; k < NREG; ++k) {
        tk_rng r = {(uint64_t)(9000 + k)};
        for (n = 0; n < tk_samples(PER_REGIME); ++n) {
            double ang = regime_angle(&r, k), v[3], q[4], p[4], o[4], d[3], eta, J1[9], J2[9];
            r128 vr[3], qr[4], pr[4], er[4], inv[4], bt[4], dr[3], R1[9], R2[9], A[9], B[9];
            r128 w[3], s2, ref[4];
            tk_rotvec(&r, v, ang);
            r128_load(vr, v, 3);
            if (k < 3) {
                double s[3];
                tk_rotvec(&r, s, ang * tk_range(&r, 0.5, 2.0));
                ck_assert_int_eq(qc_expmap(s, p), QC_OK);
            } else {
                tk_unit_quat(&r, p);
            }
            r128_load(pr, p, 4);
            /* boxplus (p, v) and its Jacobians */
            ck_assert_int_eq(qc_boxplus_j(p, v, q, J1, J2), QC_OK);
            r128_expmap(vr, er);
            r128_compose(pr, er, ref);
            worst[k][2] = fmax(worst[k][2], r128_err_rel(q, ref, 4));
            r128_to_matrix(er, R1);
            ref_transpose(R1);
            worst[k][3] = fmax(worst[k][3], r128_err_rel(J1, R1, 9));
            ref_jr(vr, 0, R1);
            worst[k][4] = fmax(worst[k][4], r128_err_rel(J2, R1, 9));
            /* compose (v's rotation, p): J_q1 = R(p)^T */
            ck_assert_int_eq(qc_expmap(v, o), QC_OK);
            r128_load(er, o, 4);
            r128_compose(er, pr, ref);
            ck_assert_int_eq(qc_compose_j(o, p, o, J1, NULL), QC_OK);
            worst[k][0] = fmax(worst[k][0], r128_err_rel(o, ref, 4));
            r128_to_matrix(pr, R1);
            ref_transpose(R1);
            worst[k][1] = fmax(worst[k][1], r128_err_rel(J1, R1, 9));
            /* boxminus (q, p) */
            ck_assert_int_eq(qc_boxminus_j(q, p, d, J1, J2), QC_OK);
            r128_load(qr, q, 4);
            r128_conjugate(pr, inv);
            r128_compose(inv, qr, bt);
            r128_logmap(bt, dr);
            worst[k][5] = fmax(worst[k][5], r128_err_rel(d, dr, 3));
            ref_jr(dr, 1, R1);
            worst[k][6] = fmax(worst[k][6], r128_err_rel(J1, R1, 9));
            ref_transpose(R1);
            for (i = 0; i < 9; ++i) R1[i] = -R1[i];
            worst[k][7] = fmax(worst[k][7], r128_err_rel(J2, R1, 9));
            /* logmap of q = Exp(v) rounded */
            ck_assert_int_eq(qc_expmap(v, o), QC_OK);
            ck_assert_int_eq(qc_logmap_j(o, d, J1), QC_OK);
            r128_load(er, o, 4);
            r128_logmap(er, w);
            worst[k][8] = fmax(worst[k][8], r128_err_rel(d, w, 3));
            ref_jr(w, 1, R1);
            worst[k][9] = fmax(worst[k][9], r128_err_rel(J1, R1, 9));
            /* slerp(p, q, eta), eta in [-0.25, 1.25]; d = dr */
            eta = tk_range(&r, -0.25, 1.25);
            ck_assert_int_eq(qc_slerp_j(p, q, eta, o, J1, J2, NULL), QC_OK);
            for (c = 0; c < 3; ++c) w[c] = eta * dr[c];
            r128_expmap(w, er);
            r128_compose(pr, er, ref);
            worst[k][10] = fmax(worst[k][10], r128_err_rel(o, ref, 4));
            r128_to_matrix(er, R1);
            ref_transpose(R1);
            ref_jr(w, 0, A);
            for (i = 0; i < 9; ++i) A[i] *= eta;
            for (c = 0; c < 3; ++c) er[c] = -dr[c];
            ref_jr(er, 1, B); /* J_l^-1(d) = J_r^-1(-d) */
            ref_mul(A, B, R2);
            for (i = 0; i < 9; ++i) R1[i] -= R2[i];
            ref_jr(dr, 1, B);
            ref_mul(A, B, R2);
            s2 = sqrtq(r128_dot(R1, R1, 9) + r128_dot(R2, R2, 9));
            worst[k][11] = fmax(worst[k][11], r128_err(J1, R1, 9, s2));
            worst[k][12] = fmax(worst[k][12], r128_err(J2, R2, 9, s2));
        }
    }
    printf("Values and Jacobians of the operations: max normwise relative error in u = 2^-53 "
           "(%ld points "
           "per regime; slerp: relative to |(J_q1, J_q2)|)\n", tk_samples(PER_REGIME));
    printf("%-20s", "|v| or angle");
    for (c = 0; c < NJCOL; ++c) printf(" %7s", COLS[c]);
    printf("\n%-20s", "bound");
    for (c = 0; c < NJCOL; ++c) printf(" %6.0f ", JBOUND[c]);
    printf("\n");
    for (k = 0; k < NREG; ++k) {
        printf("%-20s", NAMES[k]);
        for (c = 0; c < NJCOL; ++c) {
            printf(" %6.2f%s", worst[k][c], worst[k][c] > JBOUND[c] ? "*" : " ");
            if (worst[k][c] > JBOUND[c]) ++fails;
        }
        printf("\n");
    }
    fflush(stdout);
    ck_assert_msg(fails == 0, "%d entries of the table exceed their bound", fails);
}
END_TEST

int main(void) {
    Suite *s = suite_create("circle_accuracy");
    TCase *tc = tcase_create("accuracy");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_accuracy_table);
    tcase_add_test(tc, test_operation_jacobians_table);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
