/* SPDX-License-Identifier: MIT */
/* qc_expmap over the double-double regime of exp_pure (half angle h = |v|/2 in [1/16, 2^24],
 * where sin and cos come from src/lanes/trig.hpp), against a __float128 reference (ref128.h)
 * from the exact double input: every component within 1.5 u of the exact Exp(v) (relative
 * to |Exp(v)| = 1). The sweep takes |v| log-uniform over the regime and |v| next to multiples
 * of pi/2 (h next to multiples of pi/4: the points where the reduction's quadrant changes and,
 * at the even ones, where sin h or cos h nearly vanishes and the reduced argument is a small
 * difference), both along a coordinate axis (|v| exact) and along random axes, and the regime
 * boundaries h = 1/16 and h = 2^24. Prints the max error. Then qc_expmap_n on the same inputs,
 * interleaved with other regimes (zero, series, tiny, beyond 2^24), must equal qc_expmap
 * bitwise on every dispatch path this CPU supports. */
#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ref128.h"
#include "testkit.h"
#include "check_main.h"

#define MAX_IN 200000

static double in_v[MAX_IN][3];
static int n_in; /* inputs of the accuracy sweep: the first n_in of in_v */
static int n_all; /* with the extra regimes for the batch check */
static double worst_err, worst_v[3];
static int n_fail_calls;

static void add(const double v[3]) {
    if (n_all >= MAX_IN) return;
    memcpy(in_v[n_all++], v, sizeof in_v[0]);
}
static void add_len(tk_rng *g, double len, int on_axis) {
    double v[3] = {0.0, 0.0, 0.0};
    if (on_axis) {
        v[tk_next(g) % 3] = (tk_next(g) & 1) ? -len : len;
    } else {
        tk_rotvec(g, v, len);
    }
    add(v);
}

static void make_inputs(void) {
    tk_rng g = {20261213};
    int i, d;
    double k;
    /* log-uniform |v| in [1/8, 2^25], i.e. h in [1/16, 2^24] */
    for (i = 0; i < tk_samples(60000); ++i) add_len(&g, exp2(tk_range(&g, -3.0, 25.0)), (i & 7) == 0);
    /* |v| next to k pi/2: every k up to 4000, then geometric up to |v| = 2^25 */
    for (k = 1; k * M_PI_2 < 0x1p25; k = k < 4000 ? k + 1 : floor(k * 1.01)) {
        const double t = (double)((r128)k * (R128_PI / 2));
        for (d = -3; d <= 3; ++d) {
            double s = t;
            int j;
            for (j = 0; j < abs(d); ++j) s = nextafter(s, d > 0 ? INFINITY : 0.0);
            add_len(&g, s, 1);
            add_len(&g, s, 0);
        }
        add_len(&g, t * (1.0 + 1e-9), 0);
        add_len(&g, t * (1.0 - 1e-12), 0);
    }
    /* the regime boundaries: h = 1/16 and h = 2^24 (|v| = 2^25 is still the dd regime) */
    for (d = 0; d < 64; ++d) {
        double lo = 0.125, hi = 0x1p25;
        int j;
        for (j = 0; j < d; ++j) {
            lo = nextafter(lo, INFINITY);
            hi = nextafter(hi, 0.0);
        }
        add_len(&g, lo, d & 1);
        add_len(&g, hi, d & 1);
    }
    n_in = n_all;
}

/* the rest of the batch set: zero, the series regime, tiny and huge vectors, sprinkled in so
 * that blocks mix regimes (the kernel selects per lane or leaves the block to the core) */
static void add_extra_regimes(void) {
    tk_rng g = {77};
    int i;
    for (i = 0; i < tk_samples(4000); ++i) {
        const uint64_t r = tk_next(&g) % 8;
        double v[3] = {0.0, 0.0, 0.0};
        if (r == 0) {
            v[0] = (tk_next(&g) & 1) ? -0.0 : 0.0;
            add(v);
        } else if (r <= 3) {
            add_len(&g, exp2(tk_range(&g, -30.0, -3.0)), r == 1);
        } else if (r == 4) {
            add_len(&g, exp2(tk_range(&g, -1074.0, -400.0)), 0);
        } else if (r == 5) {
            add_len(&g, exp2(tk_range(&g, 25.0, 1000.0)), 0);
        } else if (r == 6) { /* a tiny component next to a normal one */
            v[0] = tk_range(&g, 0.2, 3.0);
            v[1] = 1e-300;
            add(v);
        } else {
            add_len(&g, tk_range(&g, 0.1, 0.15), 0);
        }
    }
}

static void measure(void) {
    int i, c;
    for (i = 0; i < n_in; ++i) {
        double q[4];
        r128 vr[3], ref[4];
        if (qc_expmap(in_v[i], q) != QC_OK) {
            ++n_fail_calls;
            continue;
        }
        r128_load(vr, in_v[i], 3);
        r128_expmap(vr, ref);
        for (c = 0; c < 4; ++c) {
            /* |ref| = 1 to quad precision */
            const double e = (double)(fabsq((r128)q[c] - ref[c]) / R128_U);
            if (e > worst_err) {
                worst_err = e;
                memcpy(worst_v, in_v[i], sizeof worst_v);
            }
        }
    }
}

START_TEST(test_sweep_accuracy) {
    ck_assert_int_eq(n_fail_calls, 0);
    ck_assert_int_gt(n_in, 50000);
    ck_assert_double_le(worst_err, 1.5);
}
END_TEST

START_TEST(test_batch_bitwise_every_path) {
    static const char *const paths[3] = {"portable", "avx2", "avx512"};
    const char *saved = qc_batch_dispatch_name();
    double *single = malloc(sizeof(double) * 4 * (size_t)n_all);
    double *batch = malloc(sizeof(double) * 4 * (size_t)n_all);
    int p, i, n_run = 0;
    ck_assert(single != NULL && batch != NULL);
    for (i = 0; i < n_all; ++i) ck_assert_int_eq(qc_expmap(in_v[i], single + 4 * i), QC_OK);
    for (p = 0; p < 3; ++p) {
        int32_t ok = 0;
        size_t first_bad = 1, n_bad = 1;
        ck_assert_int_eq(qc_batch_dispatch_supported(paths[p], &ok), QC_OK);
        if (!ok) continue;
        ck_assert_int_eq(qc_batch_set_dispatch(paths[p]), QC_OK);
        tk_fill(batch, 4 * n_all);
        ck_assert_int_eq(qc_expmap_n((size_t)n_all, &in_v[0][0], batch, &first_bad, &n_bad), QC_OK);
        ck_assert_uint_eq(n_bad, 0);
        for (i = 0; i < n_all; ++i)
            ck_assert_msg(memcmp(batch + 4 * i, single + 4 * i, 4 * sizeof(double)) == 0,
                          "%s: element %d (v = %a %a %a) differs from qc_expmap", paths[p], i,
                          in_v[i][0], in_v[i][1], in_v[i][2]);
        ++n_run;
    }
    ck_assert_int_eq(qc_batch_set_dispatch(saved), QC_OK);
    printf("expmap sweep: batch equal to qc_expmap bitwise on %d inputs, %d dispatch paths\n",
           n_all, n_run);
    ck_assert_int_ge(n_run, 1);
    free(single);
    free(batch);
}
END_TEST

int main(void) {
    Suite *s = suite_create("expmap_sweep");
    TCase *tc = tcase_create("sweep");
    make_inputs();
    measure();
    printf("expmap sweep over h = |v|/2 in [1/16, 2^24]: %d inputs, max component error %.3f u "
           "(at v = %a %a %a)\n",
           n_in, worst_err, worst_v[0], worst_v[1], worst_v[2]);
    add_extra_regimes();
    tcase_add_test(tc, test_sweep_accuracy);
    tcase_add_test(tc, test_batch_bitwise_every_path);
    tcase_set_timeout(tc, 120);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
