/* SPDX-License-Identifier: MIT */
/* Calculus with Jacobians: one Gauss-Newton step of an attitude fit, the SO(3) way.
 * Given body-frame reference directions r_k and their measurements m_k = R(q_true) r_k, find q
 * by minimising sum |R(q) r_k - m_k|^2 over the right perturbation q (+) d (eq. 32):
 *   residual e_k = R(q) r_k - m_k,  Jacobian de_k/dd = -R(q) [r_k x]  (qc_rotate_j's J_q),
 *   normal equations (sum J^T J) d = -sum J^T e, update q <- q (+) d (qc_boxplus).
 * Also shows the chain rule (eq. 83-85): the Jacobian of q1^-1 q2 equals the product of the
 * inverse and compose Jacobians. Run: build/examples/calculus_jacobians */
#include <math.h>
#include <stdio.h>

#include "quatcalc.h"

static int fail(const char *what) {
    fprintf(stderr, "%s: %s\n", what, qc_last_error_message());
    return 1;
}

/* x = A^-1 b for a symmetric positive definite 3x3 A (Cramer's rule; small and clear) */
static void solve3(const double A[9], const double b[3], double x[3]) {
    double det = A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) +
                 A[2] * (A[3] * A[7] - A[4] * A[6]);
    int i;
    for (i = 0; i < 3; ++i) {
        double M[9];
        int r;
        for (r = 0; r < 9; ++r) M[r] = A[r];
        for (r = 0; r < 3; ++r) M[3 * r + i] = b[r];
        x[i] = (M[0] * (M[4] * M[8] - M[5] * M[7]) - M[1] * (M[3] * M[8] - M[5] * M[6]) +
                M[2] * (M[3] * M[7] - M[4] * M[6])) / det;
    }
}

int main(void) {
    const double refs[3][3] = {{1, 0, 0}, {0, 1, 0}, {0.6, 0, 0.8}};
    const double v_true[3] = {0.3, -0.2, 0.5};
    double q_true[4], q[4] = {1, 0, 0, 0}, meas[3][3], angle;
    int it, k, i, j;

    if (qc_expmap(v_true, q_true) != QC_OK) return fail("qc_expmap");
    for (k = 0; k < 3; ++k)
        if (qc_rotate(q_true, refs[k], meas[k]) != QC_OK) return fail("qc_rotate");

    for (it = 0; it < 5; ++it) {
        double H[9] = {0}, g[3] = {0}, d[3];
        for (k = 0; k < 3; ++k) {
            double e[3], Jq[9];
            /* value and Jacobian in one call */
            if (qc_rotate_j(q, refs[k], e, Jq, NULL) != QC_OK) return fail("qc_rotate_j");
            for (i = 0; i < 3; ++i) e[i] -= meas[k][i];
            for (i = 0; i < 3; ++i)
                for (j = 0; j < 3; ++j) {
                    H[3 * i + j] += Jq[0 + i] * Jq[0 + j] + Jq[3 + i] * Jq[3 + j] + Jq[6 + i] * Jq[6 + j];
                }
            for (i = 0; i < 3; ++i) g[i] -= Jq[i] * e[0] + Jq[3 + i] * e[1] + Jq[6 + i] * e[2];
        }
        solve3(H, g, d);
        if (qc_boxplus(q, d, q) != QC_OK) return fail("qc_boxplus"); /* in place */
        if (qc_angular_distance(q, q_true, &angle) != QC_OK) return fail("qc_angular_distance");
        printf("iteration %d: |d| = %.3e rad, error to the truth = %.3e rad\n", it + 1,
               sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), angle);
    }

    { /* chain rule: J(q1^-1 q2, q1) = J(a q2, a) J(q1^-1, q1) with a = q1^-1 */
        double q2[4], a[4], Jb1[9], Jinv[9], Jc1[9], prod[9] = {0}, worst = 0;
        const double v2[3] = {-0.4, 0.1, 0.9};
        qc_expmap(v2, q2);
        qc_inverse(q, a);
        if (qc_jacobian_between(q, q2, Jb1, NULL) != QC_OK) return fail("qc_jacobian_between");
        qc_jacobian_inverse(q, Jinv);
        qc_jacobian_compose(a, q2, Jc1, NULL);
        for (i = 0; i < 3; ++i)
            for (j = 0; j < 3; ++j)
                for (k = 0; k < 3; ++k) prod[3 * i + j] += Jc1[3 * i + k] * Jinv[3 * k + j];
        for (i = 0; i < 9; ++i) worst = fmax(worst, fabs(prod[i] - Jb1[i]));
        printf("chain rule (eq. 83-85): max |J_between - J_compose J_inverse| = %.1e\n", worst);
    }
    return 0;
}
