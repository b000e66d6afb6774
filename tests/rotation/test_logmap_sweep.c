/* SPDX-License-Identifier: MIT */
/* Sweep of qc_logmap over the angle range [0, pi], dense where its arctangent changes regime
 * (src/lanes/atan.hpp): near the reduction boundaries of atan_ratio (ratios y/x = 2^-j / sqrt 2,
 * where T = 2^-j switches, j = 0..8, and the exact powers 2^-j, where the reduced argument is
 * 0), for y/x = |qv|/w (theta < pi/2) and w/|qv| (theta > pi/2), near pi/2 (the branch
 * between the two), near pi, at the small-angle series' threshold |qv|/w = 2^-7, and at tiny
 * angles. Every component is checked against a __float128 reference (ref128.h) computed from
 * the exact double input: |v_i - ref_i| / |ref| <= 1.5 u (logmap's accuracy goal, docs/rotation.md); the
 * maximum per group is printed. Then qc_logmap_n must equal qc_logmap bitwise on the same
 * inputs, on every dispatch path the CPU supports, from two block offsets. */
#include <check.h>
#include <float.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ref128.h"
#include "testkit.h"
#include "check_main.h"

enum { G_UNIFORM, G_BOUNDARY, G_EXACT_POW, G_PIO2, G_PI, G_SERIES, G_TINY, G_NONUNIT, N_G };
static const char *const g_name[N_G] = {"uniform [0, pi]", "ratio 2^-j/sqrt2 (j 0..8)",
                                        "ratio 2^-j (j 0..8)", "near pi/2", "near pi",
                                        "series threshold", "tiny (1e-300..1e-2)",
                                        "non-unit within tol"};

#define N_MAX 120000
static double g_q[4 * N_MAX];
static int g_group[N_MAX];
static int g_n;
static double g_err[N_G];
static double g_excess; /* max (|v_i - ref_i| - |rn(ref_i) - ref_i|) / |ref|: beyond rounding */
static int g_count[N_G];
static int g_calls_failed;

static double maxd(double a, double b) { return a > b ? a : b; }

/* the rotation by angle about a random axis (one in 8 along a coordinate axis, one in 8 in a
 * coordinate plane), in quad, scaled by s, rounded to double; half with q -> -q */
static void add_rotation(tk_rng *g, r128 angle, r128 s, int group) {
    double u[3];
    r128 c = cosq(angle / 2) * s, h = sinq(angle / 2) * s, n;
    uint64_t r = tk_next(g);
    int i, j = (int)((r >> 8) % 3);
    double *q;
    if (g_n >= N_MAX) return;
    tk_unit_vector(g, u);
    if ((r & 7) == 0) {
        for (i = 0; i < 3; ++i) u[i] = i == j ? 1.0 : 0.0;
    } else if ((r & 7) == 1) {
        u[j] = 0.0;
    }
    n = sqrtq((r128)u[0] * u[0] + (r128)u[1] * u[1] + (r128)u[2] * u[2]);
    q = g_q + 4 * g_n;
    q[0] = (double)c;
    for (i = 0; i < 3; ++i) q[1 + i] = (double)(h * u[i] / n);
    if ((r >> 16) & 1)
        for (i = 0; i < 4; ++i) q[i] = -q[i];
    g_group[g_n++] = group;
}

/* angles whose half-angle tangent (theta < pi/2) or cotangent (theta > pi/2) is t (1 + d), d
 * over a few ulps and a few relative scales on either side */
static void add_ratio(tk_rng *g, r128 t, int group) {
    static const double rel[] = {0.0, 0x1p-53, 0x1p-52, 0x1p-50, 1e-14, 1e-12, 1e-9, 1e-6, 1e-3};
    int k, s, side;
    for (k = 0; k < (int)(sizeof rel / sizeof rel[0]); ++k)
        for (s = -1; s <= 1; s += 2)
            for (side = 0; side < 2; ++side) {
                int rep;
                for (rep = 0; rep < 6; ++rep) {
                    r128 tt = t * (1 + s * rel[k] * (1 + tk_uniform(g)));
                    r128 half = atanq(tt);
                    add_rotation(g, side ? R128_PI - 2 * half : 2 * half, 1, group);
                }
            }
}

static void build_inputs(void) {
    tk_rng g = {20261214};
    int k, j;
    g_n = 0;
    for (k = 0; k < tk_samples(20000); ++k) add_rotation(&g, R128_PI * tk_uniform(&g), 1, G_UNIFORM);
    for (j = 0; j <= 8; ++j) {
        add_ratio(&g, ldexpq(M_SQRT1_2q, -j), G_BOUNDARY);
        add_ratio(&g, ldexpq(1, -j), G_EXACT_POW);
    }
    for (k = 0; k < tk_samples(4000); ++k) {
        r128 d = powq(10, -16 + 14 * tk_uniform(&g)) * (k & 1 ? 1 : -1);
        add_rotation(&g, R128_PI / 2 + d, 1, G_PIO2);
    }
    add_rotation(&g, R128_PI / 2, 1, G_PIO2);
    for (k = 0; k < tk_samples(4000); ++k)
        add_rotation(&g, R128_PI - powq(10, -17 + 16 * tk_uniform(&g)), 1, G_PI);
    for (k = 0; k < 64; ++k) {
        /* exactly w = +-0, and pi rounded (w ~ 6e-17) */
        double *q = g_q + 4 * g_n;
        add_rotation(&g, k & 1 ? R128_PI : (r128)M_PI, 1, G_PI);
        if (k & 1) q[0] = k & 2 ? -0.0 : 0.0;
    }
    add_ratio(&g, 0x1p-7Q, G_SERIES);
    for (k = 0; k < tk_samples(6000); ++k)
        add_rotation(&g, powq(10, -300 + 298 * tk_uniform(&g)), 1, G_TINY);
    add_rotation(&g, 0, 1, G_TINY);
    for (k = 0; k < tk_samples(4000); ++k) {
        /* | |q| - 1 | up to 9e-6: the batch kernel takes | |q|^2 - 1 | <= 1e-5 itself and
         * leaves the rest to the scalar core */
        r128 s = 1 + 9e-6Q * (2 * tk_uniform(&g) - 1);
        add_rotation(&g, R128_PI * tk_uniform(&g), s, G_NONUNIT);
    }
}

static void measure(void) {
    int e, i;
    for (i = 0; i < N_G; ++i) g_err[i] = 0.0, g_count[i] = 0;
    g_excess = 0.0;
    g_calls_failed = 0;
    for (e = 0; e < g_n; ++e) {
        double v[3];
        r128 Q[4], ref[3], nr;
        r128_load(Q, g_q + 4 * e, 4);
        r128_logmap(Q, ref);
        if (qc_logmap(g_q + 4 * e, v) != QC_OK) {
            ++g_calls_failed;
            continue;
        }
        ++g_count[g_group[e]];
        nr = r128_norm(ref, 3);
        if (nr == 0) {
            /* the identity: exactly 0 */
            if (v[0] != 0.0 || v[1] != 0.0 || v[2] != 0.0) g_err[g_group[e]] = 1e300;
            continue;
        }
        for (i = 0; i < 3; ++i) {
            r128 d = fabsq((r128)v[i] - ref[i]), c = fabsq((r128)(double)ref[i] - ref[i]);
            g_err[g_group[e]] = maxd(g_err[g_group[e]], (double)(d / nr / R128_U));
            g_excess = maxd(g_excess, (double)((d - c) / nr / R128_U));
        }
    }
}

START_TEST(test_accuracy_sweep) {
    int i;
    double worst = 0.0;
    build_inputs();
    measure();
    printf("logmap sweep, max component error |v_i - ref_i| / |ref| in u = 2^-53:\n");
    for (i = 0; i < N_G; ++i) {
        printf("  %-28s %6d inputs  %.3f\n", g_name[i], g_count[i], g_err[i]);
        worst = maxd(worst, g_err[i]);
    }
    printf("  %-28s %6d inputs  %.3f\n", "all", g_n, worst);
    printf("  beyond the correctly rounded result: %.4f u\n", g_excess);
    fflush(stdout);
    ck_assert_int_eq(g_calls_failed, 0);
    for (i = 0; i < N_G; ++i) ck_assert_int_gt(g_count[i], 0);
    ck_assert_double_le(worst, 1.5);
}
END_TEST

START_TEST(test_batch_bitwise) {
    static const char *const paths[3] = {"portable", "avx2", "avx512"};
    static double single[3 * N_MAX], batch[3 * N_MAX];
    const char *saved = qc_batch_dispatch_name();
    int p, e, n_run = 0;
    build_inputs();
    for (e = 0; e < g_n; ++e)
        ck_assert_int_eq(qc_logmap(g_q + 4 * e, single + 3 * e), QC_OK);
    for (p = 0; p < 3; ++p) {
        int32_t ok = 0;
        int off;
        ck_assert_int_eq(qc_batch_dispatch_supported(paths[p], &ok), QC_OK);
        if (!ok) continue;
        ck_assert_int_eq(qc_batch_set_dispatch(paths[p]), QC_OK);
        for (off = 0; off < 2; ++off) {
            /* offset 3 shifts every element to another lane of its block */
            const int o = off ? 3 : 0;
            size_t first_bad = 7, n_bad = 7;
            tk_fill(batch, 3 * g_n);
            ck_assert_int_eq(qc_logmap_n((size_t)(g_n - o), g_q + 4 * o, batch + 3 * o,
                                         &first_bad, &n_bad), QC_OK);
            ck_assert_uint_eq(n_bad, 0);
            for (e = o; e < g_n; ++e)
                ck_assert_msg(memcmp(single + 3 * e, batch + 3 * e, 3 * sizeof(double)) == 0,
                              "%s: element %d (q = [%.17g, %.17g, %.17g, %.17g]) differs",
                              paths[p], e, g_q[4 * e], g_q[4 * e + 1], g_q[4 * e + 2],
                              g_q[4 * e + 3]);
        }
        ++n_run;
    }
    ck_assert_int_eq(qc_batch_set_dispatch(saved), QC_OK);
    printf("logmap sweep: batch == single bitwise on %d dispatch path(s), %d inputs\n", n_run,
           g_n);
    ck_assert_int_ge(n_run, 1);
}
END_TEST

int main(void) {
    Suite *s = suite_create("logmap_sweep");
    TCase *tc = tcase_create("sweep");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_accuracy_sweep);
    tcase_add_test(tc, test_batch_bitwise);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
