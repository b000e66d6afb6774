/* SPDX-License-Identifier: MIT */
/* Independent quaternion helpers for the time tests: written from the notes' formulas (eq. 3,
 * 13, 15, 32-33) in plain C, not from the library, so that tests compare the library against
 * a separate implementation. Also a least-squares slope for convergence orders. */
#ifndef QC_TIMEKIT_H
#define QC_TIMEKIT_H

#include <math.h>
#include <stddef.h>

/* eq. 3, Hamilton product */
static inline void tq_mul(const double *a, const double *b, double *o) {
    double r[4];
    r[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    r[1] = a[0] * b[1] + b[0] * a[1] + a[2] * b[3] - a[3] * b[2];
    r[2] = a[0] * b[2] + b[0] * a[2] + a[3] * b[1] - a[1] * b[3];
    r[3] = a[0] * b[3] + b[0] * a[3] + a[1] * b[2] - a[2] * b[1];
    o[0] = r[0]; o[1] = r[1]; o[2] = r[2]; o[3] = r[3];
}
static inline void tq_conj(const double *a, double *o) { o[0] = a[0]; o[1] = -a[1]; o[2] = -a[2]; o[3] = -a[3]; }
/* Exp(v) = [cos(|v|/2), sin(|v|/2) v/|v|] */
static inline void tq_exp(const double *v, double *q) {
    double th = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    double s = th < 1e-8 ? 0.5 - th * th / 48.0 : sin(0.5 * th) / th;
    q[0] = cos(0.5 * th); q[1] = s * v[0]; q[2] = s * v[1]; q[3] = s * v[2];
}
/* Log on the shortest branch */
static inline void tq_log(const double *q, double *v) {
    double w = q[0], x = q[1], y = q[2], z = q[3], n, th, f;
    if (w < 0) { w = -w; x = -x; y = -y; z = -z; }
    n = sqrt(x * x + y * y + z * z);
    if (n == 0.0) { v[0] = v[1] = v[2] = 0.0; return; }
    th = 2.0 * atan2(n, w);
    f = th / n;
    v[0] = f * x; v[1] = f * y; v[2] = f * z;
}
/* q (+) v and q (-) p (eq. 32-33) */
static inline void tq_plus(const double *q, const double *v, double *o) { double e[4]; tq_exp(v, e); tq_mul(q, e, o); }
static inline void tq_minus(const double *q, const double *p, double *v) {
    double c[4], d[4];
    tq_conj(p, c); tq_mul(c, q, d); tq_log(d, v);
}
/* rotation angle between two rotations, sign-insensitive */
static inline double tq_angle(const double *q, const double *p) {
    double v[3];
    tq_minus(q, p, v);
    return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}
/* R(q)^T v = q^-1 v q */
static inline void tq_rotate_inv(const double *q, const double *v, double *o) {
    double c[4], p[4] = {0, v[0], v[1], v[2]}, t[4];
    tq_conj(q, c); tq_mul(c, p, t); tq_mul(t, q, t);
    o[0] = t[1]; o[1] = t[2]; o[2] = t[3];
}
static inline void tq_rotate(const double *q, const double *v, double *o) {
    double c[4];
    tq_conj(q, c); tq_rotate_inv(c, v, o);
}
static inline void tq_cross(const double *a, const double *b, double *o) {
    double r[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    o[0] = r[0]; o[1] = r[1]; o[2] = r[2];
}
static inline double tq_norm3(const double *a) { return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
static inline double tq_dist3(const double *a, const double *b) {
    double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return tq_norm3(d);
}

/* least-squares slope of log(err) against log(h), over the points with err > floor; the
 * number of points used goes to *used */
static inline double tk_fit_order(const double *h, const double *err, int m, double floor, int *used) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int k = 0, i;
    for (i = 0; i < m; ++i) {
        double x, y;
        if (!(err[i] > floor)) continue;
        x = log(h[i]); y = log(err[i]);
        sx += x; sy += y; sxx += x * x; sxy += x * y; ++k;
    }
    *used = k;
    if (k < 2) return NAN;
    return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

#endif
