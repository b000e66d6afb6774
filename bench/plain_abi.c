/* SPDX-License-Identifier: MIT */
/* The single-call baseline of the fast tier: textbook compose and rotate as plain C functions
 * without checks, in a translation unit of their own (-O3 -march=native, FMA contraction on),
 * so that the benchmark calls them through the C ABI like a qc_ function. */
int qcb_plain_compose(const double q[4], const double p[4], double o[4]) {
    o[0] = q[0] * p[0] - q[1] * p[1] - q[2] * p[2] - q[3] * p[3];
    o[1] = q[0] * p[1] + q[1] * p[0] + q[2] * p[3] - q[3] * p[2];
    o[2] = q[0] * p[2] + q[2] * p[0] + q[3] * p[1] - q[1] * p[3];
    o[3] = q[0] * p[3] + q[3] * p[0] + q[1] * p[2] - q[2] * p[1];
    return 0;
}
/* v + 2 w (u x v) + 2 u x (u x v), q = [w, u] taken as unit */
int qcb_plain_rotate(const double q[4], const double v[3], double o[3]) {
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    const double cx = 2 * (y * v[2] - z * v[1]), cy = 2 * (z * v[0] - x * v[2]),
                 cz = 2 * (x * v[1] - y * v[0]);
    o[0] = v[0] + w * cx + (y * cz - z * cy);
    o[1] = v[1] + w * cy + (z * cx - x * cz);
    o[2] = v[2] + w * cz + (x * cy - y * cx);
    return 0;
}
