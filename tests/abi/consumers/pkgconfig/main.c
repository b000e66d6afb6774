/* SPDX-License-Identifier: MIT */
/* Consumer (1): a plain C program built by a Makefile through pkg-config. */
#include <math.h>
#include <stdio.h>

#include <quatcalc.h>

int main(void) {
    const double v[3] = {0.0, 0.0, 1.5707963267948966}; /* 90 degrees about z */
    const double x[3] = {1.0, 0.0, 0.0};
    double q[4], r[3];
    if (qc_version_number() != QC_VERSION_NUMBER) {
        fprintf(stderr, "header %u, library %u\n", (unsigned)QC_VERSION_NUMBER, (unsigned)qc_version_number());
        return 1;
    }
    if (qc_expmap(v, q) != QC_OK || qc_rotate(q, x, r) != QC_OK) return 1;
    /* R_z(90 deg) x = y */
    if (fabs(r[0]) > 1e-15 || fabs(r[1] - 1.0) > 1e-15 || fabs(r[2]) > 1e-15) return 1;
    if (qc_rotate(NULL, x, r) != QC_ERR_NULL_POINTER || qc_last_error_message()[0] == '\0') return 1;
    printf("pkgconfig consumer: quatcalc %s OK\n", qc_version_string());
    return 0;
}
