/* SPDX-License-Identifier: MIT */
/* Shared helpers of the C test suites: a seeded generator, random quaternions and vectors, and
 * error measures in units of u = 2^-53. Header-only, C99. */
#ifndef QC_TESTKIT_H
#define QC_TESTKIT_H

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "quatcalc.h"

#define TK_U 0x1p-53

typedef struct { uint64_t s; } tk_rng;

static inline uint64_t tk_next(tk_rng *r) { /* splitmix64 */
    uint64_t z = (r->s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}
/* uniform in [0, 1) */
static inline double tk_uniform(tk_rng *r) { return (double)(tk_next(r) >> 11) * 0x1p-53; }
static inline double tk_range(tk_rng *r, double a, double b) { return a + (b - a) * tk_uniform(r); }
static inline double tk_normal(tk_rng *r) {
    double u1 = tk_uniform(r), u2 = tk_uniform(r);
    if (u1 < 1e-300) u1 = 1e-300;
    return sqrt(-2.0 * log(u1)) * cos(6.283185307179586 * u2);
}
static inline void tk_unit_vector(tk_rng *r, double u[3]) {
    double n;
    do {
        u[0] = tk_normal(r); u[1] = tk_normal(r); u[2] = tk_normal(r);
        n = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    } while (n < 1e-3);
    u[0] /= n; u[1] /= n; u[2] /= n;
}
/* a general quaternion with components of magnitude ~scale */
static inline void tk_quat(tk_rng *r, double q[4], double scale) {
    int i;
    for (i = 0; i < 4; ++i) q[i] = scale * tk_normal(r);
}
/* a random unit quaternion (uniform on the sphere), normalised in double */
static inline void tk_unit_quat(tk_rng *r, double q[4]) {
    double n;
    do {
        tk_quat(r, q, 1.0);
        n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    } while (n < 1e-3);
    q[0] /= n; q[1] /= n; q[2] /= n; q[3] /= n;
}
/* rotation vector with angle exactly `angle` about a random axis */
static inline void tk_rotvec(tk_rng *r, double v[3], double angle) {
    double u[3];
    tk_unit_vector(r, u);
    v[0] = angle * u[0]; v[1] = angle * u[1]; v[2] = angle * u[2];
}

/* A unit quaternion with its angle drawn from one of four regimes: 0 random, 1 tiny,
 * 2 near pi, 3 tiny with w ~ -1. Returns qc_expmap's status. */
static inline qc_status tk_regime_quat(tk_rng *r, int regime, double q[4]) {
    double v[3];
    qc_status s;
    switch (regime) {
        case 0: tk_unit_quat(r, q); return QC_OK;
        case 1: tk_rotvec(r, v, exp(tk_range(r, log(1e-9), log(1e-5)))); break;
        case 2: tk_rotvec(r, v, 3.14159265358979323846 - exp(tk_range(r, log(1e-8), log(1e-3)))); break;
        default: tk_rotvec(r, v, exp(tk_range(r, log(1e-9), log(1e-5)))); break;
    }
    s = qc_expmap(v, q);
    if (regime == 3) { q[0] = -q[0]; q[1] = -q[1]; q[2] = -q[2]; q[3] = -q[3]; }
    return s;
}
static inline double tk_dist(const double *a, const double *b, int n) {
    double s = 0.0; int i;
    for (i = 0; i < n; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
    return sqrt(s);
}
static inline double tk_len(const double *a, int n) {
    double s = 0.0; int i;
    for (i = 0; i < n; ++i) s += a[i] * a[i];
    return sqrt(s);
}
/* distance between rotations given as quaternions, insensitive to sign */
static inline double tk_qdist_sign(const double *a, const double *b) {
    double m[4]; int i;
    for (i = 0; i < 4; ++i) m[i] = -b[i];
    return fmin(tk_dist(a, b, 4), tk_dist(a, m, 4));
}
/* The number of random samples a loop draws: n, scaled by the environment variable
 * QC_TEST_SCALE (a number in (0, 1]; unset, empty or invalid: 1). The reduced workload is for
 * checkers that slow a test down 20-100 times (valgrind in CI, docs/reliability.md): fewer
 * samples, the same assertions on each. Never below min(n, 64), so that a loop cycling through
 * regimes or families (k % 4, ...) still meets each of them many times. */
static inline long tk_samples(long n) {
    const char *s = getenv("QC_TEST_SCALE");
    char *end;
    double f = s && *s ? strtod(s, &end) : 1.0;
    const long lo = n < 64 ? n : 64;
    long m;
    if (!s || !*s || *end != '\0' || !(f > 0.0 && f <= 1.0)) f = 1.0;
    m = (long)ceil(f * (double)n);
    return m < lo ? lo : m;
}
/* fills with a recognisable canary to check that outputs are left untouched */
#define TK_CANARY (-12345.678)
static inline void tk_fill(double *p, int n) { int i; for (i = 0; i < n; ++i) p[i] = TK_CANARY; }
static inline int tk_untouched(const double *p, int n) {
    int i; for (i = 0; i < n; ++i) if (memcmp(&p[i], &(double){TK_CANARY}, sizeof(double)) != 0) return 0;
    return 1;
}

#endif
