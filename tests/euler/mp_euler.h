/* SPDX-License-Identifier: MIT */
/* MPFR reference of Euler and Tait-Bryan angles for tests/euler, independent of the library:
 * quaternions from angles as the product of the three axis quaternions, angles from the exact
 * (unnormalised) rotation matrix of a double quaternion by the textbook atan2 formulas
 * (Shoemake's Graphics Gems IV table, written for all 24 conventions), at a precision that keeps
 * every entry exact however close the rotation is to gimbal lock (the entries are polynomials of
 * the double components; tiny ones need about 1100 bits at 1e-300). Header-only C99. */
#ifndef QC_TESTS_MP_EULER_H
#define QC_TESTS_MP_EULER_H

#include <math.h>
#include <mpfr.h>

#include "quatcalc.h"

/* working precision in bits: the caller raises it for inputs near gimbal lock (about
 * 200 + log2(1/distance)) */
static mpfr_prec_t mpe_prec = 256;
#define MPE_PREC mpe_prec

/* axes (0 x, 1 y, 2 z) of codes 0..11; +12 extrinsic (the header's QC_EULER_* order) */
static const int mpe_axes[12][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0},
                                    {2, 0, 1}, {2, 1, 0}, {0, 1, 0}, {0, 2, 0},
                                    {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2}};
static int mpe_proper(int code) {
    return mpe_axes[code % 12][0] == mpe_axes[code % 12][2];
}
static int mpe_extrinsic(int code) {
    return code >= 12;
}
/* +1 when (i, j, k) is a cyclic permutation of (0, 1, 2) */
static int mpe_parity(int i, int j) {
    return (j - i + 3) % 3 == 1 ? 1 : -1;
}

/* q = E_n0(t0) E_n1(t1) E_n2(t2) (intrinsic) or E_n2(t2) E_n1(t1) E_n0(t0) (extrinsic), with
 * the middle angle given as an mpfr value (so that pi/2 - 1e-300 is exact) */
static void mpe_from_angles(int code, double t0, const mpfr_t t1, double t2, mpfr_t q[4]) {
    mpfr_t f[3][4], h, r[4], tmp;
    const int *ax = mpe_axes[code % 12];
    int n, k, order[3];
    mpfr_init2(h, MPE_PREC);
    mpfr_init2(tmp, MPE_PREC);
    for (k = 0; k < 4; ++k) mpfr_init2(r[k], MPE_PREC);
    for (n = 0; n < 3; ++n) {
        for (k = 0; k < 4; ++k) mpfr_init2(f[n][k], MPE_PREC), mpfr_set_zero(f[n][k], 1);
        if (n == 1)
            mpfr_set(h, t1, MPFR_RNDN);
        else
            mpfr_set_d(h, n == 0 ? t0 : t2, MPFR_RNDN);
        mpfr_div_2ui(h, h, 1, MPFR_RNDN);
        mpfr_sin_cos(f[n][1 + ax[n]], f[n][0], h, MPFR_RNDN);
    }
    if (mpe_extrinsic(code)) {
        order[0] = 2;
        order[1] = 1;
        order[2] = 0;
    } else {
        order[0] = 0;
        order[1] = 1;
        order[2] = 2;
    }
    for (k = 0; k < 4; ++k) mpfr_set(q[k], f[order[0]][k], MPFR_RNDN);
    for (n = 1; n < 3; ++n) {
        mpfr_t *p = f[order[n]];
        /* r = q p (eq. 3) */
        mpfr_mul(r[0], q[0], p[0], MPFR_RNDN);
        mpfr_mul(tmp, q[1], p[1], MPFR_RNDN);
        mpfr_sub(r[0], r[0], tmp, MPFR_RNDN);
        mpfr_mul(tmp, q[2], p[2], MPFR_RNDN);
        mpfr_sub(r[0], r[0], tmp, MPFR_RNDN);
        mpfr_mul(tmp, q[3], p[3], MPFR_RNDN);
        mpfr_sub(r[0], r[0], tmp, MPFR_RNDN);
        mpfr_mul(r[1], q[0], p[1], MPFR_RNDN);
        mpfr_mul(tmp, q[1], p[0], MPFR_RNDN);
        mpfr_add(r[1], r[1], tmp, MPFR_RNDN);
        mpfr_mul(tmp, q[2], p[3], MPFR_RNDN);
        mpfr_add(r[1], r[1], tmp, MPFR_RNDN);
        mpfr_mul(tmp, q[3], p[2], MPFR_RNDN);
        mpfr_sub(r[1], r[1], tmp, MPFR_RNDN);
        mpfr_mul(r[2], q[0], p[2], MPFR_RNDN);
        mpfr_mul(tmp, q[2], p[0], MPFR_RNDN);
        mpfr_add(r[2], r[2], tmp, MPFR_RNDN);
        mpfr_mul(tmp, q[3], p[1], MPFR_RNDN);
        mpfr_add(r[2], r[2], tmp, MPFR_RNDN);
        mpfr_mul(tmp, q[1], p[3], MPFR_RNDN);
        mpfr_sub(r[2], r[2], tmp, MPFR_RNDN);
        mpfr_mul(r[3], q[0], p[3], MPFR_RNDN);
        mpfr_mul(tmp, q[3], p[0], MPFR_RNDN);
        mpfr_add(r[3], r[3], tmp, MPFR_RNDN);
        mpfr_mul(tmp, q[1], p[2], MPFR_RNDN);
        mpfr_add(r[3], r[3], tmp, MPFR_RNDN);
        mpfr_mul(tmp, q[2], p[1], MPFR_RNDN);
        mpfr_sub(r[3], r[3], tmp, MPFR_RNDN);
        for (k = 0; k < 4; ++k) mpfr_set(q[k], r[k], MPFR_RNDN);
    }
    for (n = 0; n < 3; ++n)
        for (k = 0; k < 4; ++k) mpfr_clear(f[n][k]);
    for (k = 0; k < 4; ++k) mpfr_clear(r[k]);
    mpfr_clear(h);
    mpfr_clear(tmp);
}

/* |q|^2 R(q/|q|) for a double q, exactly: entries are sums of products of doubles */
static void mpe_matrix(const double qd[4], mpfr_t R[3][3]) {
    mpfr_t q[4], t;
    int i, j;
    mpfr_init2(t, MPE_PREC);
    for (i = 0; i < 4; ++i) mpfr_init2(q[i], MPE_PREC), mpfr_set_d(q[i], qd[i], MPFR_RNDN);
#define MPE_SQ(d, a) mpfr_mul(d, q[a], q[a], MPFR_RNDN)
    for (i = 0; i < 3; ++i) { /* diagonal: w^2 + x_i^2 - x_j^2 - x_k^2 */
        int a = 1 + i, b = 1 + (i + 1) % 3, c = 1 + (i + 2) % 3;
        MPE_SQ(R[i][i], 0);
        MPE_SQ(t, a);
        mpfr_add(R[i][i], R[i][i], t, MPFR_RNDN);
        MPE_SQ(t, b);
        mpfr_sub(R[i][i], R[i][i], t, MPFR_RNDN);
        MPE_SQ(t, c);
        mpfr_sub(R[i][i], R[i][i], t, MPFR_RNDN);
    }
#undef MPE_SQ
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            int k = 3 - i - j, sgn;
            if (i == j) continue;
            /* R_ij = 2 (x_i x_j -+ w x_k), + when (j, i, k) ... : eq. 16 */
            sgn = mpe_parity(i, j) > 0 ? -1 : 1;
            mpfr_mul(R[i][j], q[1 + i], q[1 + j], MPFR_RNDN);
            mpfr_mul(t, q[0], q[1 + k], MPFR_RNDN);
            if (sgn > 0)
                mpfr_add(R[i][j], R[i][j], t, MPFR_RNDN);
            else
                mpfr_sub(R[i][j], R[i][j], t, MPFR_RNDN);
            mpfr_mul_2ui(R[i][j], R[i][j], 1, MPFR_RNDN);
        }
    for (i = 0; i < 4; ++i) mpfr_clear(q[i]);
    mpfr_clear(t);
}

/* atan2(s a, b) into out (s = +-1) */
static void mpe_atan2(mpfr_t out, int s, const mpfr_t a, const mpfr_t b) {
    mpfr_t t;
    mpfr_init2(t, MPE_PREC);
    mpfr_mul_si(t, a, s, MPFR_RNDN);
    mpfr_atan2(out, t, b, MPFR_RNDN);
    mpfr_clear(t);
}

/* The exact angles of the double q in sequence code (ranges of the header) as hi + lo double
 * pairs, the distance of the middle angle from its singular value, and with lock_convention
 * (distance below the library's 2^-60) the header's convention: third angle 0. */
static void mpe_to_angles(int code, const double qd[4], int lock_convention, double hi[3],
                          double lo[3], double *distance) {
    mpfr_t R[3][3], u[3], h, d;
    const int *ax = mpe_axes[code % 12];
    int i, j, k, s, n, ext = mpe_extrinsic(code), prop = mpe_proper(code);
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) mpfr_init2(R[i][j], MPE_PREC);
    for (n = 0; n < 3; ++n) mpfr_init2(u[n], MPE_PREC);
    mpfr_init2(h, MPE_PREC);
    mpfr_init2(d, MPE_PREC);
    mpe_matrix(qd, R);
    /* the intrinsic form: axes (i, j, k) = n0, n1, n2, or reversed for an extrinsic code */
    i = ext ? ax[2] : ax[0];
    j = ax[1];
    k = prop ? 3 - i - j : (ext ? ax[0] : ax[2]);
    s = mpe_parity(i, j);
    if (!prop) {
        mpfr_hypot(h, R[j][k], R[k][k], MPFR_RNDN);
        mpe_atan2(u[1], s, R[i][k], h);
        mpfr_abs(d, R[i][k], MPFR_RNDN);
        mpfr_atan2(d, h, d, MPFR_RNDN); /* from the pole */
    } else {
        mpfr_hypot(h, R[j][i], R[k][i], MPFR_RNDN);
        mpfr_atan2(u[1], h, R[i][i], MPFR_RNDN);
        mpfr_abs(d, R[i][i], MPFR_RNDN);
        mpfr_atan2(d, h, d, MPFR_RNDN);
    }
    *distance = mpfr_get_d(d, MPFR_RNDN);
    if (lock_convention) {
        if (!ext) { /* intrinsic: u2 = 0, u0 from column j */
            mpe_atan2(u[0], s, R[k][j], R[j][j]);
            mpfr_set_zero(u[2], 1);
        } else { /* extrinsic: the user's third is u0 = 0, u2 from row j */
            mpfr_set_zero(u[0], 1);
            if (!prop)
                mpe_atan2(u[2], s, R[j][i], R[j][j]);
            else
                mpe_atan2(u[2], -s, R[j][k], R[j][j]);
        }
    } else if (!prop) {
        mpe_atan2(u[0], -s, R[j][k], R[k][k]);
        mpe_atan2(u[2], -s, R[i][j], R[i][i]);
    } else {
        mpfr_mul_si(h, R[k][i], -s, MPFR_RNDN);
        mpfr_atan2(u[0], R[j][i], h, MPFR_RNDN);
        mpfr_mul_si(h, R[i][k], s, MPFR_RNDN);
        mpfr_atan2(u[2], R[i][j], h, MPFR_RNDN);
    }
    for (n = 0; n < 3; ++n) {
        const int m = ext ? 2 - n : n;
        hi[m] = mpfr_get_d(u[n], MPFR_RNDN);
        mpfr_sub_d(h, u[n], hi[m], MPFR_RNDN);
        lo[m] = mpfr_get_d(h, MPFR_RNDN);
    }
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) mpfr_clear(R[i][j]);
    for (n = 0; n < 3; ++n) mpfr_clear(u[n]);
    mpfr_clear(h);
    mpfr_clear(d);
}

#endif
