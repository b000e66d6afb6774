/* SPDX-License-Identifier: MIT */
/* quatcalc demo: compose two rotations, rotate a vector, go to the tangent space and back.
 * Build: see README.md. Run: build/examples/demo */
#include <stdio.h>

#include "quatcalc.h"

static int check(qc_status s) {
    if (s != QC_OK) fprintf(stderr, "error: %s (%s)\n", qc_status_string(s), qc_last_error_message());
    return s != QC_OK;
}

int main(void) {
    const double z[3] = {0, 0, 1}, x[3] = {1, 0, 0};
    const double pi = 3.14159265358979323846;
    double qz[4], qx[4], q[4], v[3], r[3], back[4];

    printf("quatcalc %s\n", qc_version_string());
    if (check(qc_from_axis_angle(z, pi / 2, qz)) || check(qc_from_axis_angle(x, pi / 2, qx)))
        return 1;
    /* q = qz qx: first 90 degrees about x, then 90 degrees about z */
    if (check(qc_compose(qz, qx, q))) return 1;
    printf("q = qz qx        = [% .6f, % .6f, % .6f, % .6f]\n", q[0], q[1], q[2], q[3]);
    if (check(qc_rotate(q, x, r))) return 1;
    printf("R(q) [1, 0, 0]   = [% .6f, % .6f, % .6f]\n", r[0], r[1], r[2]);
    if (check(qc_logmap(q, v))) return 1;
    printf("Log(q)           = [% .6f, % .6f, % .6f]  (angle %.6f rad)\n", v[0], v[1], v[2],
           qc_norm((double[4]){0, v[0], v[1], v[2]}, &r[0]) == QC_OK ? r[0] : 0.0);
    if (check(qc_expmap(v, back))) return 1;
    printf("Exp(Log(q))      = [% .6f, % .6f, % .6f, % .6f]\n", back[0], back[1], back[2], back[3]);
    {
        const double bad[4] = {0.5, 0, 0, 0};
        qc_status s = qc_logmap(bad, v);
        printf("qc_logmap([0.5, 0, 0, 0]) -> %s\n  message: %s\n", qc_status_string(s),
               qc_last_error_message());
    }
    return 0;
}
