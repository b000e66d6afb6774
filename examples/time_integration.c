/* SPDX-License-Identifier: MIT */
/* Calculus over time with quatcalc: integrate the body rates of a coning motion (the classic
 * strapdown benchmark: half-angle 10 degrees, 1 Hz, 10 s, sampled at 100 Hz) with every
 * integration method, differentiate the attitude back into angular velocity, and write a CSV:
 *   t, the attitude error [rad] of ZOH, trapezoid, coning-corrected and Magnus-4,
 *   the true body rate (wx, wy, wz) and the rate differentiated back from the Magnus-4 attitude.
 * Usage: time_integration [out.csv]   (stdout without an argument).
 * Plot: gnuplot -e "csv='out.csv'; png='coning_error.png'" examples/plot_coning_error.gp */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "quatcalc.h"

#define RATE 100
#define SECONDS 10
#define N (RATE * SECONDS + 1)

static const double kPi = 3.14159265358979323846;

int main(int argc, char **argv) {
    const double beta = 10.0 * kPi / 180.0, om = 2.0 * kPi;
    static double t[N], w[3 * N], truth[4 * N], q[4][4 * N], wd[3 * N];
    FILE *out = stdout;
    int i, m;
    qc_status s;

    /* closed form: q(t) = Exp(beta [cos Wt, sin Wt, 0]), body rate worked out by hand */
    for (i = 0; i < N; ++i) {
        t[i] = (double)i / RATE;
        truth[4 * i] = cos(0.5 * beta);
        truth[4 * i + 1] = sin(0.5 * beta) * cos(om * t[i]);
        truth[4 * i + 2] = sin(0.5 * beta) * sin(om * t[i]);
        truth[4 * i + 3] = 0.0;
        w[3 * i] = -om * sin(beta) * sin(om * t[i]);
        w[3 * i + 1] = om * sin(beta) * cos(om * t[i]);
        w[3 * i + 2] = -om * (1.0 - cos(beta));
    }
    for (m = 0; m < 4; ++m) {
        s = qc_integrate_samples(t, w, N, truth, m, q[m]);
        if (s != QC_OK) {
            fprintf(stderr, "qc_integrate_samples: %s\n", qc_last_error_message());
            return EXIT_FAILURE;
        }
    }
    s = qc_angular_velocity(t, q[QC_INTEGRATE_MAGNUS4], N, QC_DIFF_FOURTH, QC_FRAME_BODY, wd);
    if (s != QC_OK) {
        fprintf(stderr, "qc_angular_velocity: %s\n", qc_last_error_message());
        return EXIT_FAILURE;
    }
    if (argc > 1 && (out = fopen(argv[1], "w")) == NULL) {
        perror(argv[1]);
        return EXIT_FAILURE;
    }
    fprintf(out, "t,err_zoh,err_trapezoid,err_coning,err_magnus4,wx,wy,wz,wx_diff,wy_diff,wz_diff\n");
    for (i = 0; i < N; ++i) {
        double e[4];
        for (m = 0; m < 4; ++m) qc_angular_distance(q[m] + 4 * i, truth + 4 * i, &e[m]);
        fprintf(out, "%.4f,%.6e,%.6e,%.6e,%.6e,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f\n", t[i], e[0], e[1], e[2], e[3],
                w[3 * i], w[3 * i + 1], w[3 * i + 2], wd[3 * i], wd[3 * i + 1], wd[3 * i + 2]);
    }
    if (out != stdout) fclose(out);
    return EXIT_SUCCESS;
}
