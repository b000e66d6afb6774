/* SPDX-License-Identifier: MIT */
/* Quad-precision (__float128, 113-bit significand) reference quaternion operations for the
 * accuracy tests, computed from the exact double inputs. Independent of the library: plain
 * textbook formulas (eq. 3-17 of the notes), which are accurate enough in 113 bits to judge a
 * double result to far better than 0.01 u. Header-only C99 (GNU __float128); link with
 * -lquadmath.
 *
 * Layout as in quatcalc.h: quaternion [w, x, y, z], vector [3], matrix [9] row-major.
 * Rotation functions take any non-zero quaternion and use q/|q| (the library's contract for
 * near-unit input). */
#ifndef QC_REF128_H
#define QC_REF128_H

#include <math.h>
#include <quadmath.h>

typedef __float128 r128;

#define R128_PI M_PIq
#define R128_U 0x1p-53 /* u = 2^-53, the unit of the error measures */

static inline void r128_load(r128 *out, const double *x, int n) {
    int i;
    for (i = 0; i < n; ++i) out[i] = (r128)x[i];
}
static inline void r128_store(double *out, const r128 *x, int n) {
    int i;
    for (i = 0; i < n; ++i) out[i] = (double)x[i];
}
static inline r128 r128_dot(const r128 *a, const r128 *b, int n) {
    r128 s = 0;
    int i;
    for (i = 0; i < n; ++i) s += a[i] * b[i];
    return s;
}
/* Square root. libquadmath's sqrtq starts its Newton step from the x87 sqrtl when the argument
 * lies outside double's range, and valgrind computes x87 arithmetic in double precision (inf
 * or 0 there). Scaling by an exact power of 4 into [1, 4) keeps sqrtq on its double-start
 * path, as accurate, under valgrind too. */
static inline r128 r128_sqrt(r128 x) {
    int e;
    if (!(x > 0) || isinfq(x)) return sqrtq(x);
    (void)frexpq(x, &e);  /* x = m 2^e, m in [0.5, 1) */
    e = (e - 1) & ~1;     /* even, x 2^-e in [1, 4) */
    return ldexpq(sqrtq(ldexpq(x, -e)), e / 2);
}
/* Euclidean norm; the test inputs stay far inside quad's exponent range (|x| >= 1e-330 squares
 * to >= 1e-660, quad's minimum is ~1e-4932), so no scaling is needed. */
static inline r128 r128_norm(const r128 *a, int n) { return r128_sqrt(r128_dot(a, a, n)); }
static inline void r128_normalize4(const r128 *q, r128 *out) {
    r128 n = r128_norm(q, 4);
    int i;
    for (i = 0; i < 4; ++i) out[i] = q[i] / n;
}
static inline void r128_cross(const r128 *a, const r128 *b, r128 *out) {
    r128 c[3];
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
    out[0] = c[0]; out[1] = c[1]; out[2] = c[2];
}

/* eq. 3: q p (general quaternions) */
static inline void r128_compose(const r128 *q, const r128 *p, r128 *out) {
    r128 o[4];
    o[0] = q[0] * p[0] - q[1] * p[1] - q[2] * p[2] - q[3] * p[3];
    o[1] = q[0] * p[1] + p[0] * q[1] + q[2] * p[3] - q[3] * p[2];
    o[2] = q[0] * p[2] + p[0] * q[2] + q[3] * p[1] - q[1] * p[3];
    o[3] = q[0] * p[3] + p[0] * q[3] + q[1] * p[2] - q[2] * p[1];
    out[0] = o[0]; out[1] = o[1]; out[2] = o[2]; out[3] = o[3];
}
static inline void r128_conjugate(const r128 *q, r128 *out) {
    out[0] = q[0]; out[1] = -q[1]; out[2] = -q[2]; out[3] = -q[3];
}
/* eq. 4 */
static inline void r128_inverse(const r128 *q, r128 *out) {
    r128 n2 = r128_dot(q, q, 4);
    out[0] = q[0] / n2; out[1] = -q[1] / n2; out[2] = -q[2] / n2; out[3] = -q[3] / n2;
}
/* q with w >= 0 (at w = 0: first non-zero vector component > 0), the library's canonical sign */
static inline void r128_canonical(const r128 *q, r128 *out) {
    int flip, i;
    if (q[0] != 0) flip = q[0] < 0;
    else if (q[1] != 0) flip = q[1] < 0;
    else if (q[2] != 0) flip = q[2] < 0;
    else flip = q[3] < 0;
    for (i = 0; i < 4; ++i) out[i] = flip ? -q[i] : q[i];
}
/* eq. 6: exp of a general quaternion */
static inline void r128_exp(const r128 *q, r128 *out) {
    r128 nv = r128_norm(q + 1, 3), e = expq(q[0]);
    r128 s = nv == 0 ? e : e * sinq(nv) / nv;
    out[0] = e * cosq(nv);
    out[1] = s * q[1]; out[2] = s * q[2]; out[3] = s * q[3];
}
/* eq. 5: log of a general non-zero quaternion; at qv = 0 and q0 < 0 the x axis (library rule) */
static inline void r128_log(const r128 *q, r128 *out) {
    r128 nv = r128_norm(q + 1, 3), n = r128_norm(q, 4);
    out[0] = logq(n);
    if (nv == 0) {
        out[1] = q[0] < 0 ? R128_PI : 0; out[2] = 0; out[3] = 0;
        return;
    }
    {
        r128 k = atan2q(nv, q[0]) / nv;
        out[1] = k * q[1]; out[2] = k * q[2]; out[3] = k * q[3];
    }
}
/* Exp(v) = exp(v/2) (eq. 13, 15) */
static inline void r128_expmap(const r128 *v, r128 *q) {
    r128 th = r128_norm(v, 3);
    r128 s = th == 0 ? 0.5Q : sinq(th / 2) / th;
    q[0] = cosq(th / 2);
    q[1] = s * v[0]; q[2] = s * v[1]; q[3] = s * v[2];
}
/* Log(q): shortest rotation vector of q/|q|, with the canonical sign at theta = pi */
static inline void r128_logmap(const r128 *q_in, r128 *v) {
    r128 q[4], nv, k;
    r128_canonical(q_in, q);
    nv = r128_norm(q + 1, 3);
    if (nv == 0) { v[0] = v[1] = v[2] = 0; return; }
    k = 2 * atan2q(nv, q[0]) / nv;
    v[0] = k * q[1]; v[1] = k * q[2]; v[2] = k * q[3];
}
/* eq. 16: R(q/|q|) */
static inline void r128_to_matrix(const r128 *q_in, r128 *R) {
    r128 q[4], w, x, y, z;
    r128_normalize4(q_in, q);
    w = q[0]; x = q[1]; y = q[2]; z = q[3];
    R[0] = 1 - 2 * (y * y + z * z); R[1] = 2 * (x * y - w * z); R[2] = 2 * (x * z + w * y);
    R[3] = 2 * (x * y + w * z); R[4] = 1 - 2 * (x * x + z * z); R[5] = 2 * (y * z - w * x);
    R[6] = 2 * (x * z - w * y); R[7] = 2 * (y * z + w * x); R[8] = 1 - 2 * (x * x + y * y);
}
/* The symmetric 4x4 M(R) with M(R(q)) = 4 q q^T for unit q; linear in R. For any 3x3 R its
 * dominant eigenvector is the quaternion of the rotation nearest to R in the Frobenius norm
 * (q^T M q = tr(R(q)^T R) + 1, Davenport / Bar-Itzhack). */
static inline void r128_matrix_M(const r128 *R, r128 *M) {
    M[0] = 1 + R[0] + R[4] + R[8];
    M[5] = 1 + R[0] - R[4] - R[8];
    M[10] = 1 - R[0] + R[4] - R[8];
    M[15] = 1 - R[0] - R[4] + R[8];
    M[1] = M[4] = R[7] - R[5];
    M[2] = M[8] = R[2] - R[6];
    M[3] = M[12] = R[3] - R[1];
    M[6] = M[9] = R[1] + R[3];
    M[7] = M[13] = R[2] + R[6];
    M[11] = M[14] = R[5] + R[7];
}
/* q of the rotation nearest to R (any R close to a rotation), canonical sign, unit: power
 * iteration on M from its largest-diagonal column. M's other eigenvalues are O(d) against ~4,
 * d = |R^T R - I|, so each step multiplies the error by ~d/4: 8 steps reach quad precision for
 * d ~ 1e-16 and are still ~1e-40 accurate at d = 1e-5 (the library's tolerance). */
static inline void r128_from_matrix(const r128 *R, r128 *q_out) {
    r128 M[16], q[4], t[4];
    int i, j, k, best = 0;
    r128_matrix_M(R, M);
    for (i = 1; i < 4; ++i) if (M[5 * i] > M[5 * best]) best = i;
    for (i = 0; i < 4; ++i) q[i] = M[4 * i + best];
    r128_normalize4(q, q);
    for (k = 0; k < 8; ++k) {
        for (i = 0; i < 4; ++i) {
            t[i] = 0;
            for (j = 0; j < 4; ++j) t[i] += M[4 * i + j] * q[j];
        }
        r128_normalize4(t, q);
    }
    r128_canonical(q, q_out);
}
/* eq. 17: R(q/|q|) v, as the quaternion product q v q* / |q|^2 */
static inline void r128_rotate(const r128 *q, const r128 *v, r128 *out) {
    r128 pv[4], t[4], qc[4], n2 = r128_dot(q, q, 4);
    pv[0] = 0; pv[1] = v[0]; pv[2] = v[1]; pv[3] = v[2];
    r128_conjugate(q, qc);
    r128_compose(q, pv, t);
    r128_compose(t, qc, t);
    out[0] = t[1] / n2; out[1] = t[2] / n2; out[2] = t[3] / n2;
}
static inline void r128_rotate_inverse(const r128 *q, const r128 *v, r128 *out) {
    r128 qc[4];
    r128_conjugate(q, qc);
    r128_rotate(qc, v, out);
}

/* |x - ref| / scale in units of u, the error measure of the accuracy tests (scale = |ref| for
 * the normwise relative error). Computed in quad, so the double x enters exactly. */
static inline double r128_err(const double *x, const r128 *ref, int n, r128 scale) {
    r128 s = 0, d;
    int i;
    for (i = 0; i < n; ++i) {
        d = (r128)x[i] - ref[i];
        s += d * d;
    }
    return (double)(r128_sqrt(s) / scale / R128_U);
}
static inline double r128_err_rel(const double *x, const r128 *ref, int n) {
    return r128_err(x, ref, n, r128_norm(ref, n));
}
/* same, up to the sign of a quaternion result (rotations: q and -q) */
static inline double r128_err_rel_sign(const double *x, const r128 *ref) {
    r128 m[4];
    double a, b;
    int i;
    for (i = 0; i < 4; ++i) m[i] = -ref[i];
    a = r128_err_rel(x, ref, 4);
    b = r128_err_rel(x, m, 4);
    return a < b ? a : b;
}

#endif
