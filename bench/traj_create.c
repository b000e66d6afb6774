/* SPDX-License-Identifier: MIT */
/* Cost of creating a trajectory: qc_trajectory_create for n keyframes of one kind, in one
 * process (peak memory is per process). Prints one line:
 *   kind n seconds bytes_per_keyframe
 * bytes_per_keyframe = (peak RSS after creation - peak RSS before it) / n: the library's own
 * peak (the caller's t and q arrays, 40 bytes per keyframe, are already resident before).
 *   traj_create KIND N        KIND 0..3 (QC_TRAJ_*), N keyframes
 * Keyframes: a tumbling body, q(t) = Exp(a t) Exp(b t), sampled every 0.01 s (0.02-0.04 rad
 * apart, uniform, so that every kind accepts them). bench/traj_create.sh runs it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <time.h>

#include "quatcalc.h"

static long peak_rss_kib(void) {
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss;
}

int main(int argc, char **argv) {
    const double a[3] = {1.3, 0.2, -0.4}, b[3] = {-0.3, 2.1, 0.9};
    struct timespec t0, t1;
    qc_trajectory *tr = NULL;
    double *t, *q, secs;
    long before, after;
    size_t n, i;
    int kind, s;
    if (argc != 3) {
        fprintf(stderr, "usage: traj_create KIND N\n");
        return 2;
    }
    kind = atoi(argv[1]);
    n = (size_t)strtod(argv[2], NULL);
    t = malloc(n * sizeof *t);
    q = malloc(4 * n * sizeof *q);
    if (!t || !q) return 1;
    for (i = 0; i < n; ++i) {
        const double ti = 0.01 * (double)i;
        const double va[3] = {a[0] * ti, a[1] * ti, a[2] * ti}, vb[3] = {b[0] * ti, b[1] * ti, b[2] * ti};
        double ea[4], eb[4];
        t[i] = ti;
        if (qc_expmap(va, ea) || qc_expmap(vb, eb) || qc_compose(ea, eb, q + 4 * i)) return 1;
    }
    before = peak_rss_kib();
    clock_gettime(CLOCK_MONOTONIC, &t0);
    s = qc_trajectory_create(t, q, n, kind, &tr);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    after = peak_rss_kib();
    if (s != QC_OK) {
        fprintf(stderr, "qc_trajectory_create: %s\n", qc_last_error_message());
        return 1;
    }
    secs = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    printf("%d %zu %.4f %.1f\n", kind, n, secs, 1024.0 * (double)(after - before) / (double)n);
    qc_trajectory_destroy(tr);
    free(t);
    free(q);
    return 0;
}
