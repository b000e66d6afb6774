/* SPDX-License-Identifier: MIT */
/* Consumer (2): built by CMake with find_package(quatcalc) and quatcalc::quatcalc. */
#include <math.h>
#include <stdio.h>

#include <quatcalc.h>

int main(void) {
    const double q[4] = {0.5, 0.5, 0.5, 0.5}; /* 120 degrees about (1,1,1): x -> y -> z */
    double R[9], back[4];
    if (qc_to_matrix(q, R) != QC_OK || qc_from_matrix(R, back) != QC_OK) return 1;
    if (fabs(R[3] - 1.0) > 1e-15 || fabs(R[7] - 1.0) > 1e-15 || fabs(R[2] - 1.0) > 1e-15) return 1;
    if (fabs(back[0] - 0.5) > 1e-15 || fabs(back[3] - 0.5) > 1e-15) return 1;
    printf("cmake consumer: quatcalc %s OK\n", qc_version_string());
    return 0;
}
