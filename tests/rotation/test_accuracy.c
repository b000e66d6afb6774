/* SPDX-License-Identifier: MIT */
/* Accuracy of the rotation core against a __float128 reference (ref128.h) computed from the
 * exact double inputs, over the angle regimes below. Error measures, in u = 2^-53:
 *   normwise relative |x - ref| / |ref| (matrices: Frobenius norm), up to sign for quaternions
 *   that are rotations; rotate: |r - ref| / |v|; "vec" columns: relative error of the vector
 *   part alone, for the small-angle regimes (where it is ~ theta and a normwise measure would
 *   hide a total loss of its digits).
 * Inputs near the unit sphere are the quad rotation rounded to double (so not exactly unit);
 * the reference is that of q/|q| computed in quad. Half the quaternions have their sign
 * flipped. Prints one table (max error per regime) and asserts the accuracy goals. */
#include <check.h>
#include <float.h>
#include <stdio.h>
#include <stdlib.h>

#include "ref128.h"
#include "regimes128.h"
#include "testkit.h"
#include "check_main.h"

#define N_SAMPLES 4000

enum { F_EXPMAP, F_LOGMAP, F_COMPOSE, F_TOMAT, F_FROMMAT, F_ROTATE, F_ROTINV,
       F_EXPMAP_V, F_COMPOSE_V, F_FROMMAT_V, N_F };
static const char *const f_name[N_F] = {"expmap", "logmap", "compose", "to_mat", "from_mat",
                                        "rotate", "rot_inv", "exp.vec", "cmp.vec", "fm.vec"};

static double err_max[N_REG][N_F];
static int n_call_failures; /* calls in measure() that did not return QC_OK */

static double maxd(double a, double b) { return a > b ? a : b; }

static void measure(void) {
    tk_rng g = {20261213};
    int r, k, i;
    for (r = 0; r < N_REG; ++r) {
        r128 th = reg_angle(r);
        for (i = 0; i < N_F; ++i) err_max[r][i] = 0.0;
        for (k = 0; k < tk_samples(N_SAMPLES); ++k) {
            int flip = k & 1;
            double q[4], p[4], v[3], out[4], R[9], w[3];
            r128 qr[4], pr[4], Q[4], P[4], ref[9], vr[3], Rr[9];

            /* expmap: v = theta u rounded to double; reference from that exact v */
            rand_axis(&g, v);
            for (i = 0; i < 3; ++i) v[i] = (double)(th * v[i]);
            r128_load(vr, v, 3);
            r128_expmap(vr, ref);
            if (qc_expmap(v, out) != QC_OK) ++n_call_failures;
            err_max[r][F_EXPMAP] = maxd(err_max[r][F_EXPMAP], r128_err_rel(out, ref, 4));
            if (reg_small(r))
                err_max[r][F_EXPMAP_V] =
                    maxd(err_max[r][F_EXPMAP_V], r128_err_rel(out + 1, ref + 1, 3));

            /* logmap of a near-unit q (either sign) */
            rand_rotation(&g, th, flip, qr, q);
            r128_load(Q, q, 4);
            r128_logmap(Q, ref);
            if (qc_logmap(q, out) != QC_OK) ++n_call_failures;
            err_max[r][F_LOGMAP] = maxd(err_max[r][F_LOGMAP], r128_err_rel(out, ref, 3));

            /* compose of two rotations of the regime's angle (general product, no
             * normalisation in the reference) */
            rand_rotation(&g, th, !flip, pr, p);
            r128_load(P, p, 4);
            r128_compose(Q, P, ref);
            if (qc_compose(q, p, out) != QC_OK) ++n_call_failures;
            err_max[r][F_COMPOSE] = maxd(err_max[r][F_COMPOSE], r128_err_rel(out, ref, 4));
            if (reg_small(r))
                err_max[r][F_COMPOSE_V] =
                    maxd(err_max[r][F_COMPOSE_V], r128_err_rel(out + 1, ref + 1, 3));

            /* to_matrix */
            r128_to_matrix(Q, ref);
            if (qc_to_matrix(q, R) != QC_OK) ++n_call_failures;
            err_max[r][F_TOMAT] = maxd(err_max[r][F_TOMAT], r128_err_rel(R, ref, 9));

            /* from_matrix of the quad R(q) rounded to double; reference: the quaternion of the
             * rotation nearest to that double matrix */
            r128_to_matrix(pr, Rr);
            r128_store(R, Rr, 9);
            r128_load(Rr, R, 9);
            r128_from_matrix(Rr, ref);
            if (qc_from_matrix(R, out) != QC_OK) ++n_call_failures;
            err_max[r][F_FROMMAT] = maxd(err_max[r][F_FROMMAT], r128_err_rel_sign(out, ref));
            if (reg_small(r)) {
                /* the small-angle result has w ~ 1 > 0: no sign ambiguity */
                err_max[r][F_FROMMAT_V] =
                    maxd(err_max[r][F_FROMMAT_V], r128_err_rel(out + 1, ref + 1, 3));
            }

            /* rotate and rotate_inverse of a vector of random length and direction */
            for (i = 0; i < 3; ++i) w[i] = tk_normal(&g) * 4.0;
            r128_load(vr, w, 3);
            r128_rotate(Q, vr, ref);
            if (qc_rotate(q, w, out) != QC_OK) ++n_call_failures;
            err_max[r][F_ROTATE] =
                maxd(err_max[r][F_ROTATE], r128_err(out, ref, 3, r128_norm(vr, 3)));
            r128_rotate_inverse(Q, vr, ref);
            if (qc_rotate_inverse(q, w, out) != QC_OK) ++n_call_failures;
            err_max[r][F_ROTINV] =
                maxd(err_max[r][F_ROTINV], r128_err(out, ref, 3, r128_norm(vr, 3)));
        }
    }
}

static void print_table(void) {
    int r, i;
    printf("max error in u = 2^-53 (%ld samples per regime, half with q -> -q)\n", tk_samples(N_SAMPLES));
    printf("%-9s", "angle");
    for (i = 0; i < N_F; ++i) printf(" %8s", f_name[i]);
    printf("\n");
    for (r = 0; r < N_REG; ++r) {
        printf("%-9s", reg_name[r]);
        for (i = 0; i < N_F; ++i) {
            if (i >= F_EXPMAP_V && !reg_small(r)) printf(" %8s", "-");
            else printf(" %8.3f", err_max[r][i]);
        }
        printf("\n");
    }
    fflush(stdout);
}

/* worst regime of a column */
static double worst(int f) {
    double m = 0.0;
    int r;
    for (r = 0; r < N_REG; ++r)
        if (f < F_EXPMAP_V || reg_small(r)) m = maxd(m, err_max[r][f]);
    return m;
}

/* The accuracy goals (docs/rotation.md): 1.5 u normwise for expmap, logmap, compose, to_matrix, from_matrix; 2 u
 * for rotate; 2 u for the vector part of small-angle results. */
START_TEST(test_all_calls_ok) { ck_assert_int_eq(n_call_failures, 0); }
END_TEST
START_TEST(test_expmap_goal) { ck_assert_double_le(worst(F_EXPMAP), 1.5); }
END_TEST
START_TEST(test_logmap_goal) { ck_assert_double_le(worst(F_LOGMAP), 1.5); }
END_TEST
START_TEST(test_compose_goal) { ck_assert_double_le(worst(F_COMPOSE), 1.5); }
END_TEST
START_TEST(test_to_matrix_goal) { ck_assert_double_le(worst(F_TOMAT), 1.5); }
END_TEST
START_TEST(test_from_matrix_goal) { ck_assert_double_le(worst(F_FROMMAT), 1.5); }
END_TEST
START_TEST(test_rotate_goal) {
    ck_assert_double_le(worst(F_ROTATE), 2.0);
    ck_assert_double_le(worst(F_ROTINV), 2.0);
}
END_TEST
START_TEST(test_small_angle_vector_part) {
    ck_assert_double_le(worst(F_EXPMAP_V), 2.0);
    ck_assert_double_le(worst(F_LOGMAP), 2.0);
    ck_assert_double_le(worst(F_COMPOSE_V), 2.0);
    ck_assert_double_le(worst(F_FROMMAT_V), 2.0);
}
END_TEST


/* from_matrix on both sides of its decision (max |R^T R - I| <= 2^-30: Shepperd's estimate with
 * its first-order correction; above: power iteration): matrices rounded from exact rotations of
 * every regime, and the same with every entry moved by up to d (d from a few u to the
 * accepted tolerance), against the quaternion of the rotation nearest to the double matrix.
 * The defect is computed in quad to tell the sides apart; both must hold samples. */
#define N_PERT 9
static const double k_pert[N_PERT] = {0.0, 2e-16, 1e-14, 1e-12, 1e-10, 3e-10,
                                      3e-9, 1e-7, 3e-6};
static double fm_err[N_PERT][2];
static int fm_count[N_PERT][2];

static r128 defect128(const double *R) {
    r128 m = 0, s;
    int i, j, k;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            s = i == j ? -1 : 0;
            for (k = 0; k < 3; ++k) s += (r128)R[3 * k + i] * R[3 * k + j];
            if (fabsq(s) > m) m = fabsq(s);
        }
    return m;
}

static void measure_from_matrix(void) {
    tk_rng g = {777};
    int r, k, p, i;
    for (p = 0; p < N_PERT; ++p)
        for (r = 0; r < N_REG; ++r)
            for (k = 0; k < 400; ++k) {
                double q[4], R[9], out[4];
                r128 qr[4], Rr[9], ref[4];
                int side;
                rand_rotation(&g, reg_angle(r), k & 1, qr, q);
                r128_to_matrix(qr, Rr);
                r128_store(R, Rr, 9);
                for (i = 0; i < 9; ++i) R[i] += k_pert[p] * tk_range(&g, -1.0, 1.0);
                if ((double)defect128(R) > qc_rotation_matrix_tolerance()) continue;
                side = (double)defect128(R) > 0x1p-30;
                r128_load(Rr, R, 9);
                r128_from_matrix(Rr, ref);
                if (qc_from_matrix(R, out) != QC_OK) { ++n_call_failures; continue; }
                fm_err[p][side] = maxd(fm_err[p][side], r128_err_rel_sign(out, ref));
                ++fm_count[p][side];
            }
    printf("from_matrix of perturbed matrices: max error in u (samples) by side of the test\n");
    for (p = 0; p < N_PERT; ++p)
        printf("  entries moved <= %-7g  corrected Shepperd %.3f (%d)  iterated %.3f (%d)\n",
               k_pert[p], fm_err[p][0], fm_count[p][0], fm_err[p][1], fm_count[p][1]);
}

START_TEST(test_from_matrix_perturbed) {
    int p, n0 = 0, n1 = 0;
    for (p = 0; p < N_PERT; ++p) {
        ck_assert_double_le(fm_err[p][0], 1.5);
        ck_assert_double_le(fm_err[p][1], 1.5);
        n0 += fm_count[p][0];
        n1 += fm_count[p][1];
    }
    ck_assert_int_gt(n0, 1000);
    ck_assert_int_gt(n1, 1000);
}
END_TEST

/* Any finite input gives a finite output: |v| up to 1e300 in expmap and rotate. */
START_TEST(test_huge_inputs_finite) {
    tk_rng g = {7};
    double v[3], q[4], out[3], qq[4];
    int k, i;
    for (k = 0; k < 200; ++k) {
        double scale = pow(10.0, tk_range(&g, 0.0, 300.0));
        tk_unit_vector(&g, v);
        for (i = 0; i < 3; ++i) v[i] *= scale;
        ck_assert_int_eq(qc_expmap(v, q), QC_OK);
        for (i = 0; i < 4; ++i) ck_assert(isfinite(q[i]));
        ck_assert(fabs(tk_len(q, 4) - 1.0) < 4 * TK_U);
        tk_unit_quat(&g, qq);
        /* lengths compared after dividing by scale (the squares of 1e300 overflow) */
        ck_assert_int_eq(qc_rotate(qq, v, out), QC_OK);
        for (i = 0; i < 3; ++i) out[i] /= scale;
        ck_assert(fabs(tk_len(out, 3) - 1.0) < 1e-14);
        ck_assert_int_eq(qc_rotate_inverse(qq, v, out), QC_OK);
        for (i = 0; i < 3; ++i) out[i] /= scale;
        ck_assert(fabs(tk_len(out, 3) - 1.0) < 1e-14);
    }
    /* the largest finite components */
    v[0] = DBL_MAX; v[1] = -DBL_MAX; v[2] = DBL_MAX;
    ck_assert_int_eq(qc_expmap(v, q), QC_OK);
    for (i = 0; i < 4; ++i) ck_assert(isfinite(q[i]));
}
END_TEST

int main(void) {
    Suite *s = suite_create("accuracy");
    TCase *tc = tcase_create("goals");
    measure();
    print_table();
    measure_from_matrix();
    tcase_add_test(tc, test_all_calls_ok);
    tcase_add_test(tc, test_expmap_goal);
    tcase_add_test(tc, test_logmap_goal);
    tcase_add_test(tc, test_compose_goal);
    tcase_add_test(tc, test_to_matrix_goal);
    tcase_add_test(tc, test_from_matrix_goal);
    tcase_add_test(tc, test_from_matrix_perturbed);
    tcase_add_test(tc, test_rotate_goal);
    tcase_add_test(tc, test_small_angle_vector_part);
    tcase_add_test(tc, test_huge_inputs_finite);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
