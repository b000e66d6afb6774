/* SPDX-License-Identifier: MIT */
/* The angle regimes of the accuracy tests (tests/rotation/test_accuracy.c, tests/fast) and their
 * random rotations: a rotation by the regime's angle about a random axis, in quad and rounded
 * to double (so not exactly unit). */
#ifndef QC_REGIMES128_H
#define QC_REGIMES128_H

#include "ref128.h"
#include "testkit.h"

#define N_REG 15

static const char *const reg_name[N_REG] = {"1e-300", "1e-20", "1e-12", "1e-8", "1e-6",
                                            "1e-4", "1e-2", "0.5", "1", "2", "3", "pi-1e-4",
                                            "pi-1e-8", "pi-1e-12", "pi"};
static inline r128 reg_angle(int r) {
    static const double small[11] = {1e-300, 1e-20, 1e-12, 1e-8, 1e-6, 1e-4, 1e-2, 0.5, 1, 2, 3};
    if (r < 11) return (r128)small[r];
    if (r == 11) return R128_PI - 1e-4Q;
    if (r == 12) return R128_PI - 1e-8Q;
    if (r == 13) return R128_PI - 1e-12Q;
    return R128_PI;
}
/* the small-angle regimes (angles <= 1e-2), where vector parts are measured on their own */
static inline int reg_small(int r) { return r <= 6; }
/* a random unit axis; one in 8 in a coordinate plane and one in 8 along a coordinate axis
 * (zero components take other paths through the formulas) */
static inline void rand_axis(tk_rng *g, double u[3]) {
    uint64_t r = tk_next(g);
    int i, j = (int)((r >> 8) % 3);
    tk_unit_vector(g, u);
    if ((r & 7) == 0) {
        u[j] = 0.0;
        {
            r128 n = r128_sqrt((r128)u[0] * u[0] + (r128)u[1] * u[1] + (r128)u[2] * u[2]);
            for (i = 0; i < 3; ++i) u[i] = (double)(u[i] / n);
        }
    } else if ((r & 7) == 1) {
        for (i = 0; i < 3; ++i) u[i] = i == j ? ((r >> 12) & 1 ? -1.0 : 1.0) : 0.0;
    }
}

/* the rotation by `angle` about a random axis, in quad, and rounded to double */
static inline void rand_rotation(tk_rng *g, r128 angle, int flip, r128 *qr, double *qd) {
    double u[3];
    r128 s = sinq(angle / 2), c = cosq(angle / 2);
    int i;
    rand_axis(g, u);
    qr[0] = c; qr[1] = s * u[0]; qr[2] = s * u[1]; qr[3] = s * u[2];
    if (flip) for (i = 0; i < 4; ++i) qr[i] = -qr[i];
    r128_store(qd, qr, 4);
}

#endif
