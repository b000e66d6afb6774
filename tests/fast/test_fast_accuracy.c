/* SPDX-License-Identifier: MIT */
/* Accuracy of the fast tier (qc_fast_*) against a __float128 reference (ref128.h) from the exact
 * double inputs, over the angle regimes of the accurate tier's test (regimes128.h). Error
 * measures in u = 2^-53: normwise relative |x - ref| / |ref| (matrices: Frobenius norm);
 * rotate: |r - ref| / |v|. Rotations are quad rotations rounded to double (not exactly unit),
 * the reference that of q/|q|; half the quaternions have their sign flipped. Also measured:
 * the unit-norm defect of the outputs, and the relative error of the vector part of
 * compose(q, ~q^-1), which the fast tier does not promise (header: Fast tier). The circle
 * functions: expmap of theta u (and a row of huge |v|), logmap of q, q (+) theta u, q (-) p
 * (error relative to max(|ref|, 1): absolute below 1 rad; "bxm rel" is the plain relative
 * error, not promised), slerp(p, q, eta) for eta in [-0.25, 1.25]. Prints the table and
 * asserts the bounds the header documents. */
#include <check.h>
#include <stdio.h>

#include "ref128.h"
#include "regimes128.h"
#include "testkit.h"
#include "check_main.h"

#define N_SAMPLES 4000

enum { F_COMPOSE, F_BETWEEN, F_TOMAT, F_ROTATE, F_ROTINV, F_NORMALIZE, D_COMPOSE, D_BETWEEN,
       D_NORMALIZE, D_TOMAT, C_VEC, F_EXPMAP, F_LOGMAP, F_BOXPLUS, F_BOXMINUS, D_EXPMAP,
       D_BOXPLUS, C_BOXMINUS, F_SLERP, D_SLERP, N_F };
static const char *const f_name[N_F] = {"compose", "between", "to_mat", "rotate", "rot_inv",
                                        "normlz", "|cmp|-1", "|btw|-1", "|nrm|-1", "RtR-I",
                                        "cancel", "expmap", "logmap", "boxplus", "boxminus",
                                        "|exp|-1", "|bxp|-1", "bxm rel", "slerp",
                                        "|slp|-1"};
/* The bounds the header documents (u; defects: u of | |out| - 1 |, u per entry of R^T R - I). */
static const double k_bound[N_F] = {2.5, 3.5, 3.0, 4.0, 4.0, 3.5, 4.5, 3.5, 3.5, 7.5, 0.0,
                                    3.0, 3.0, 4.0, 4.0, 2.5, 4.0, 0.0, 3.0, 2.5};

/* The cancellation regimes: angles 1e-12 to 1e-2 (below, p rounds to q^-1 itself). */
static int reg_cancel(int r) { return r >= 2 && reg_small(r); }

/* The huge-|v| row of Exp and (+): |v| log-uniform in [4, 2^24] (the fast formulas' range;
 * beyond, a component of 2^24 or more takes the accurate formula: test_huge_accurate). */
#define HUGE_ROW N_REG
static double err_max[N_REG + 1][N_F];
static int n_call_failures;

static double maxd(double a, double b) { return a > b ? a : b; }

/* | |x| - 1 | in u, in quad */
static double unit_defect(const double *x) {
    r128 X[4];
    r128_load(X, x, 4);
    return (double)(fabsq(r128_norm(X, 4) - 1) / R128_U);
}
/* max |R^T R - I| over the entries, in u */
static double orth_defect(const double *R) {
    r128 M[9];
    double m = 0.0;
    int i, j, k;
    r128_load(M, R, 9);
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            r128 s = i == j ? -1 : 0;
            for (k = 0; k < 3; ++k) s += M[3 * k + i] * M[3 * k + j];
            m = maxd(m, (double)(fabsq(s) / R128_U));
        }
    return m;
}

static void measure(void) {
    tk_rng g = {20261217}, g2 = {20261218};
    int r, k, i;
    for (r = 0; r < N_REG; ++r) {
        r128 th = reg_angle(r);
        for (k = 0; k < tk_samples(N_SAMPLES); ++k) {
            int flip = k & 1;
            double q[4], p[4], v[3], out[4], R[9], a[4];
            r128 qr[4], pr[4], Q[4], P[4], Qn[4], Pn[4], ref[9], vr[3], t[4], dr[4];
            double sc;

            rand_rotation(&g, th, flip, qr, q);
            rand_rotation(&g, th, !flip, pr, p);
            r128_load(Q, q, 4);
            r128_load(P, p, 4);
            r128_normalize4(Q, Qn);
            r128_normalize4(P, Pn);

            /* compose: the general product of the double inputs */
            r128_compose(Q, P, ref);
            if (qc_fast_compose(q, p, out) != QC_OK) ++n_call_failures;
            err_max[r][F_COMPOSE] = maxd(err_max[r][F_COMPOSE], r128_err_rel(out, ref, 4));
            err_max[r][D_COMPOSE] = maxd(err_max[r][D_COMPOSE], unit_defect(out));

            /* between: of the rotations q/|q| and p/|p| */
            r128_conjugate(Qn, t);
            r128_compose(t, Pn, ref);
            if (qc_fast_between(q, p, out) != QC_OK) ++n_call_failures;
            err_max[r][F_BETWEEN] = maxd(err_max[r][F_BETWEEN], r128_err_rel(out, ref, 4));
            err_max[r][D_BETWEEN] = maxd(err_max[r][D_BETWEEN], unit_defect(out));

            r128_to_matrix(Q, ref);
            if (qc_fast_to_matrix(q, R) != QC_OK) ++n_call_failures;
            err_max[r][F_TOMAT] = maxd(err_max[r][F_TOMAT], r128_err_rel(R, ref, 9));
            err_max[r][D_TOMAT] = maxd(err_max[r][D_TOMAT], orth_defect(R));

            for (i = 0; i < 3; ++i) v[i] = tk_normal(&g) * 4.0;
            r128_load(vr, v, 3);
            r128_rotate(Q, vr, ref);
            if (qc_fast_rotate(q, v, out) != QC_OK) ++n_call_failures;
            err_max[r][F_ROTATE] =
                maxd(err_max[r][F_ROTATE], r128_err(out, ref, 3, r128_norm(vr, 3)));
            r128_rotate_inverse(Q, vr, ref);
            if (qc_fast_rotate_inverse(q, v, out) != QC_OK) ++n_call_failures;
            err_max[r][F_ROTINV] =
                maxd(err_max[r][F_ROTINV], r128_err(out, ref, 3, r128_norm(vr, 3)));

            /* normalize: q scaled by a factor in [1/4, 4] */
            sc = exp2(tk_range(&g, -2.0, 2.0));
            for (i = 0; i < 4; ++i) a[i] = q[i] * sc;
            r128_load(t, a, 4);
            r128_normalize4(t, ref);
            if (qc_fast_normalize(a, out) != QC_OK) ++n_call_failures;
            err_max[r][F_NORMALIZE] = maxd(err_max[r][F_NORMALIZE], r128_err_rel(out, ref, 4));
            err_max[r][D_NORMALIZE] = maxd(err_max[r][D_NORMALIZE], unit_defect(out));

            /* expmap of v = theta u (rounded), reference from that exact v */
            rand_axis(&g2, a);
            for (i = 0; i < 3; ++i) v[i] = (double)(th * a[i]);
            r128_load(vr, v, 3);
            r128_expmap(vr, ref);
            if (qc_fast_expmap(v, out) != QC_OK) ++n_call_failures;
            err_max[r][F_EXPMAP] = maxd(err_max[r][F_EXPMAP], r128_err_rel(out, ref, 4));
            err_max[r][D_EXPMAP] = maxd(err_max[r][D_EXPMAP], unit_defect(out));

            /* logmap of q (either sign; scale-invariant, so of the double q itself) */
            r128_logmap(Q, ref);
            if (qc_fast_logmap(q, out) != QC_OK) ++n_call_failures;
            err_max[r][F_LOGMAP] = maxd(err_max[r][F_LOGMAP], r128_err_rel(out, ref, 3));

            /* q (+) v: q/|q| Exp(v) */
            r128_expmap(vr, t);
            r128_compose(Qn, t, ref);
            if (qc_fast_boxplus(q, v, out) != QC_OK) ++n_call_failures;
            err_max[r][F_BOXPLUS] = maxd(err_max[r][F_BOXPLUS], r128_err_rel(out, ref, 4));
            err_max[r][D_BOXPLUS] = maxd(err_max[r][D_BOXPLUS], unit_defect(out));

            /* q (-) p = Log(p^* q) (scale-invariant) */
            r128_conjugate(P, t);
            r128_compose(t, Q, dr);
            r128_logmap(dr, ref);
            if (qc_fast_boxminus(q, p, out) != QC_OK) ++n_call_failures;
            {
                r128 nr = r128_norm(ref, 3);
                err_max[r][F_BOXMINUS] =
                    maxd(err_max[r][F_BOXMINUS], r128_err(out, ref, 3, nr > 1 ? nr : 1));
                err_max[r][C_BOXMINUS] = maxd(err_max[r][C_BOXMINUS], r128_err(out, ref, 3, nr));
            }

            /* slerp(p, q, eta), eta in [-0.25, 1.25]: p/|p| Exp(eta Log(p^* q)) */
            {
                double eta = tk_range(&g2, -0.25, 1.25);
                r128 w[4], d[3];
                r128_conjugate(Pn, t);
                r128_compose(t, Qn, w);
                r128_logmap(w, d);
                for (i = 0; i < 3; ++i) d[i] *= eta;
                r128_expmap(d, w);
                r128_compose(Pn, w, ref);
                if (qc_fast_slerp(p, q, eta, out) != QC_OK) ++n_call_failures;
                err_max[r][F_SLERP] = maxd(err_max[r][F_SLERP], r128_err_rel_sign(out, ref));
                err_max[r][D_SLERP] = maxd(err_max[r][D_SLERP], unit_defect(out));
            }

            /* the huge-|v| row, once per sample of the first regime */
            if (r == 0) {
                r128 w[4];
                double m = exp(tk_range(&g2, log(4.0), log(0x1p24)));
                rand_axis(&g2, a);
                for (i = 0; i < 3; ++i) v[i] = m * a[i];
                r128_load(vr, v, 3);
                r128_expmap(vr, ref);
                if (qc_fast_expmap(v, out) != QC_OK) ++n_call_failures;
                err_max[HUGE_ROW][F_EXPMAP] =
                    maxd(err_max[HUGE_ROW][F_EXPMAP], r128_err_rel(out, ref, 4));
                err_max[HUGE_ROW][D_EXPMAP] = maxd(err_max[HUGE_ROW][D_EXPMAP], unit_defect(out));
                r128_compose(Qn, ref, w);
                if (qc_fast_boxplus(q, v, out) != QC_OK) ++n_call_failures;
                err_max[HUGE_ROW][F_BOXPLUS] =
                    maxd(err_max[HUGE_ROW][F_BOXPLUS], r128_err_rel(out, w, 4));
                err_max[HUGE_ROW][D_BOXPLUS] =
                    maxd(err_max[HUGE_ROW][D_BOXPLUS], unit_defect(out));
            }

            /* cancellation: q composed with p ~ q^-1 d, d a rotation by the regime's angle; the
             * product's vector part (size ~ theta / 2) measured on its own; q turns by 2 radians */
            if (reg_cancel(r)) {
                rand_rotation(&g, th, 0, dr, a);
                rand_rotation(&g, 2.0Q, flip, qr, q);
                r128_load(Q, q, 4);
                r128_conjugate(qr, t);
                r128_compose(t, dr, pr);
                r128_store(p, pr, 4);
                r128_load(P, p, 4);
                r128_compose(Q, P, ref);
                if (qc_fast_compose(q, p, out) != QC_OK) ++n_call_failures;
                err_max[r][C_VEC] = maxd(err_max[r][C_VEC], r128_err_rel(out + 1, ref + 1, 3));
            }
        }
    }
}

static void print_table(void) {
    int r, i;
    printf("fast tier: max error in u = 2^-53 (%ld samples per regime, half with q -> -q)\n",
           tk_samples(N_SAMPLES));
    printf("%-9s", "angle");
    for (i = 0; i < N_F; ++i) printf(" %8s", f_name[i]);
    printf("\n");
    for (r = 0; r <= HUGE_ROW; ++r) {
        printf("%-9s", r == HUGE_ROW ? "huge |v|" : reg_name[r]);
        for (i = 0; i < N_F; ++i) {
            if (r == HUGE_ROW && i != F_EXPMAP && i != D_EXPMAP && i != F_BOXPLUS && i != D_BOXPLUS)
                printf(" %8s", "-");
            else if (i == C_VEC && !reg_cancel(r)) printf(" %8s", "-");
            else if (i == C_BOXMINUS) printf(" %8.2g", err_max[r][i]);
            else if (i == C_VEC) printf(" %8.2g", err_max[r][i]);
            else printf(" %8.3f", err_max[r][i]);
        }
        printf("\n");
    }
    fflush(stdout);
}

static double worst(int f) {
    double m = 0.0;
    int r;
    for (r = 0; r <= HUGE_ROW; ++r) m = maxd(m, err_max[r][f]);
    return m;
}

START_TEST(test_all_calls_ok) { ck_assert_int_eq(n_call_failures, 0); }
END_TEST
START_TEST(test_bounds) {
    int f;
    for (f = 0; f < N_F; ++f)
        if (f != C_VEC && f != C_BOXMINUS) ck_assert_msg(worst(f) <= k_bound[f], "%s: %.3f u > the documented %.1f u", f_name[f],
                      worst(f), k_bound[f]);
}
END_TEST
/* What the header states about cancellation: the vector part's error stays absolute (within
 * the compose bound times |out| = 1), so relative to a vector part of size theta/2 it is at
 * most 2 k_bound / theta: documented, not hidden, and large (the accurate tier keeps 2 u). */
START_TEST(test_cancellation_absolute) {
    int r;
    for (r = 0; r < N_REG; ++r) {
        double half = (double)(reg_angle(r) / 2);
        if (!reg_cancel(r)) continue;
        ck_assert_msg(err_max[r][C_VEC] * half <= k_bound[F_COMPOSE], "regime %s: %g u",
                      reg_name[r], err_max[r][C_VEC]);
    }
    /* the loss is real: at theta = 1e-6 over 1e5 u, the header's figure (1e-10 relative) */
    ck_assert_double_gt(err_max[4][C_VEC], 1e5);
    ck_assert_double_le(err_max[4][C_VEC] * 0x1p-53, 1e-9);
}
END_TEST

/* Beyond the fast formulas' range (a component of v of 2^24 or more) Exp and (+) are the
 * accurate functions' results, bit for bit. */
START_TEST(test_huge_accurate) {
    tk_rng g = {77};
    int k, i;
    for (k = 0; k < 200; ++k) {
        double v[3], q[4], a[4], b[4];
        tk_unit_vector(&g, v);
        for (i = 0; i < 3; ++i) v[i] *= exp(tk_range(&g, log(0x1p25), log(1e300)));
        tk_unit_quat(&g, q);
        ck_assert_int_eq(qc_fast_expmap(v, a), QC_OK);
        ck_assert_int_eq(qc_expmap(v, b), QC_OK);
        ck_assert_mem_eq(a, b, sizeof a);
        ck_assert_int_eq(qc_fast_boxplus(q, v, a), QC_OK);
        ck_assert_int_eq(qc_boxplus(q, v, b), QC_OK);
        ck_assert_mem_eq(a, b, sizeof a);
    }
}
END_TEST

/* from_matrix (fast): matrices rounded from exact rotations of every regime, moved entrywise by
 * up to d (both sides of the first-order test, up to the tolerance), against the quaternion of
 * the nearest rotation; with the unit-norm defect of the result. */
#define FM_BOUND 4.0
#define FM_DEFECT_BOUND 3.5
static double fm_err, fm_defect;
static void measure_from_matrix(void) {
    static const double pert[] = {0.0, 2e-16, 1e-12, 1e-10, 3e-9, 1e-7, 3e-6};
    tk_rng g = {4711};
    int r, k, p, i;
    for (p = 0; p < (int)(sizeof pert / sizeof pert[0]); ++p)
        for (r = 0; r < N_REG; ++r)
            for (k = 0; k < 400; ++k) {
                double q[4], R[9], out[4];
                r128 qr[4], Rr[9], ref[4];
                rand_rotation(&g, reg_angle(r), k & 1, qr, q);
                r128_to_matrix(qr, Rr);
                r128_store(R, Rr, 9);
                for (i = 0; i < 9; ++i) R[i] += pert[p] * tk_range(&g, -1.0, 1.0);
                if (orth_defect(R) * 0x1p-53 > 0.9 * qc_rotation_matrix_tolerance()) continue;
                r128_load(Rr, R, 9);
                r128_from_matrix(Rr, ref);
                if (qc_fast_from_matrix(R, out) != QC_OK) { ++n_call_failures; continue; }
                fm_err = maxd(fm_err, r128_err_rel_sign(out, ref));
                fm_defect = maxd(fm_defect, unit_defect(out));
            }
    printf("from_matrix (fast, rounded and perturbed matrices): max %.3f u, | |q| - 1 | %.3f u\n",
           fm_err, fm_defect);
}
START_TEST(test_from_matrix_bound) {
    ck_assert_double_le(fm_err, FM_BOUND);
    ck_assert_double_le(fm_defect, FM_DEFECT_BOUND);
}
END_TEST

int main(void) {
    Suite *s = suite_create("fast_accuracy");
    TCase *tc = tcase_create("bounds");
    measure();
    print_table();
    measure_from_matrix();
    tcase_add_test(tc, test_all_calls_ok);
    tcase_add_test(tc, test_bounds);
    tcase_add_test(tc, test_cancellation_absolute);
    tcase_add_test(tc, test_huge_accurate);
    tcase_add_test(tc, test_from_matrix_bound);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
