/* SPDX-License-Identifier: MIT */
/* Accuracy of the Euler-angle conversions against MPFR (tests/euler/mp_euler.h), per regime of
 * the distance d of the middle angle from its singular value, for all 24 conventions:
 *   from_euler   |q - q_ref| / |q_ref|, up to sign                            <= 1.5 u
 *   to_euler     |angles - angles_ref| / max(|angles_ref|, 1) (first and third
 *                modulo 2 pi), the reference being the exact angles of the double
 *                input q (at d < 2^-60 with the header's convention: third angle 0)  <= 2 u for d
 * >= 1e-6 round trip   |from_euler(to_euler(q)) -+ q/|q|| (quad)                     <= 2 u at
 * every d Inputs: q = round(from_euler(a, s + -d, c)) built in MPFR (s the singular value, d exact,
 * a and c random), binned by the distance d of the double q itself (a Tait-Bryan q cannot be
 * nearer than ~1e-17 to the singularity without being on it: its near-equal component pairs
 * are rounded). The table is printed (docs/euler.md quotes it). */
#include <check.h>
#include <stdio.h>

#include "check_main.h"
#include "mp_euler.h"
#include "ref128.h"
#include "testkit.h"

#define NBINS 10
static const char *bin_name[NBINS] = {
    "0 (exact)",     "(0, 1e-200]",  "(1e-200, 1e-100]", "(1e-100, 1e-30]", "(1e-30, 1e-15]",
    "(1e-15, 1e-9]", "(1e-9, 1e-6)", "[1e-6, 1e-3)",     "[1e-3, 0.1)",     "[0.1, pi/2]"};
static int bin_of(double d) {
    if (d == 0.0) return 0;
    if (d <= 1e-200) return 1;
    if (d <= 1e-100) return 2;
    if (d <= 1e-30) return 3;
    if (d <= 1e-15) return 4;
    if (d <= 1e-9) return 5;
    if (d < 1e-6) return 6;
    if (d < 1e-3) return 7;
    if (d < 0.1) return 8;
    return 9;
}

typedef struct {
    long count;
    double from, to, trip;
} stats;

static double maxd(double a, double b) {
    return a > b ? a : b;
}

/* |x - (hi + lo)| modulo 2 pi in quad, for angles */
static __float128 angle_diff(double x, double hi, double lo, int wrap) {
    __float128 d = (__float128)x - ((__float128)hi + (__float128)lo);
    if (wrap) {
        while (d > M_PIq) d -= 2 * M_PIq;
        while (d < -M_PIq) d += 2 * M_PIq;
    }
    return d;
}

START_TEST(test_accuracy_by_regime) {
    static const double nominal[] = {
        0.0,   1e-300, 1e-250, 1e-150, 1e-60, 1e-25, 1e-16,
        1e-12, 3e-8,   2e-6,   1e-4,   1e-2,  -1.0 /* random middle angle */};
    const int nnom = (int)(sizeof nominal / sizeof nominal[0]);
    const int per = 40;
    stats st[2][NBINS]; /* [Tait-Bryan, proper][bin] */
    long skipped = 0, fails = 0;
    int code, k, s, b, kind;
    tk_rng r = {4242};
    mpfr_t mid, pi, q[4];
    memset(st, 0, sizeof st);
    for (code = 0; code < 24; ++code) {
        const int prop = mpe_proper(code);
        for (k = 0; k < nnom; ++k) {
            const double dn = nominal[k];
            mpe_prec = 256 + (dn > 0 ? (mpfr_prec_t)(-log2(dn)) + 64 : 0);
            mpfr_inits2(mpe_prec, mid, pi, q[0], q[1], q[2], q[3], (mpfr_ptr)0);
            mpfr_const_pi(pi, MPFR_RNDN);
            for (s = 0; s < per; ++s) {
                const double a = tk_range(&r, -3.14159265358979, 3.14159265358979);
                const double c = tk_range(&r, -3.14159265358979, 3.14159265358979);
                double qd[4], ang[3], back[4], ref_hi[3], ref_lo[3], qref[4], dist, e;
                r128 qe[4], qn[4];
                int32_t gimbal = -1, i, side = (int)(tk_next(&r) & 1);
                /* middle: proper 0 + d or pi - d; Tait-Bryan +-(pi/2 - d) */
                if (dn < 0) {
                    if (prop)
                        mpfr_set_d(mid, tk_range(&r, 0.0, 3.14159265358979), MPFR_RNDN);
                    else
                        mpfr_set_d(mid, tk_range(&r, -1.5707963267948, 1.5707963267948), MPFR_RNDN);
                } else if (prop) {
                    if (side) {
                        mpfr_set_d(mid, dn, MPFR_RNDN);
                    } else {
                        mpfr_sub_d(mid, pi, dn, MPFR_RNDN);
                    }
                } else {
                    mpfr_div_2ui(mid, pi, 1, MPFR_RNDN);
                    mpfr_sub_d(mid, mid, dn, MPFR_RNDN);
                    if (side) mpfr_neg(mid, mid, MPFR_RNDN);
                }
                mpe_from_angles(code, a, mid, c, q);
                for (i = 0; i < 4; ++i) qd[i] = mpfr_get_d(q[i], MPFR_RNDN);
                /* the exact angles of the double q, and its own distance */
                mpe_to_angles(code, qd, 0, ref_hi, ref_lo, &dist);
                if (dist > 0x1p-62 && dist < 0x1p-58) {
                    ++skipped;
                    continue;
                } /* at the 2^-60 switch */
                if (dist <= 0x1p-60) mpe_to_angles(code, qd, 1, ref_hi, ref_lo, &dist);
                b = bin_of(dist);
                kind = prop;
                ck_assert_int_eq(qc_to_euler(code, qd, ang, &gimbal), QC_OK);
                ck_assert_int_eq(gimbal,
                                 dist <= 0.999999e-6 ? 1 : (dist >= 1.000001e-6 ? 0 : gimbal));
                /* to_euler against the exact angles of qd */
                {
                    __float128 s2 = 0, n2 = 0;
                    for (i = 0; i < 3; ++i) {
                        const __float128 d = angle_diff(ang[i], ref_hi[i], ref_lo[i], i != 1);
                        const __float128 v = (__float128)ref_hi[i] + ref_lo[i];
                        s2 += d * d;
                        n2 += v * v;
                    }
                    e = (double)(sqrtq(s2) / (n2 > 1 ? sqrtq(n2) : 1) / R128_U);
                    st[kind][b].to = maxd(st[kind][b].to, e);
                    if (dist >= 1e-6 && e > 2.0) {
                        if (fails++ < 5)
                            printf(
                                "  to_euler code %d d %.3g: error %.3f u, got %.17g %.17g %.17g\n",
                                code, dist, e, ang[0], ang[1], ang[2]);
                    }
                }
                /* from_euler of the returned angles, and the round trip to qd/|qd| */
                ck_assert_int_eq(qc_from_euler(code, ang, back), QC_OK);
                r128_load(qn, qd, 4);
                r128_normalize4(qn, qn);
                e = r128_err_rel_sign(back, qn);
                st[kind][b].trip = maxd(st[kind][b].trip, e);
                if (e > 2.0 && fails++ < 10)
                    printf("  round trip code %d d %.3g: error %.3f u\n", code, dist, e);
                /* from_euler against MPFR at the same (double) angles */
                {
                    mpfr_t m1;
                    mpfr_init2(m1, mpe_prec);
                    mpfr_set_d(m1, ang[1], MPFR_RNDN);
                    mpe_from_angles(code, ang[0], m1, ang[2], q);
                    for (i = 0; i < 4; ++i) {
                        qref[i] = mpfr_get_d(q[i], MPFR_RNDN);
                        mpfr_sub_d(m1, q[i], qref[i], MPFR_RNDN);
                        qe[i] = (r128)qref[i] + (r128)mpfr_get_d(m1, MPFR_RNDN);
                    }
                    mpfr_clear(m1);
                    e = r128_err_rel_sign(back, qe);
                    st[kind][b].from = maxd(st[kind][b].from, e);
                    if (e > 1.5 && fails++ < 15)
                        printf("  from_euler code %d: error %.3f u\n", code, e);
                }
                ++st[kind][b].count;
            }
            mpfr_clears(mid, pi, q[0], q[1], q[2], q[3], (mpfr_ptr)0);
        }
    }
    printf(
        "\nEuler angles: max error per regime of the distance d of the middle angle from its\n"
        "singular value, in u = 2^-53 (24 conventions; MPFR reference of the exact double "
        "input)\n");
    printf("  %-18s | %28s | %28s\n", "", "Tait-Bryan (12)", "proper Euler (12)");
    printf("  %-18s | %6s %6s %6s %6s | %6s %6s %6s %6s\n", "d", "n", "from", "to", "trip", "n",
           "from", "to", "trip");
    for (b = 0; b < NBINS; ++b) {
        printf("  %-18s |", bin_name[b]);
        for (kind = 0; kind < 2; ++kind) {
            const stats *x = &st[kind][b];
            if (x->count)
                printf(" %6ld %6.3f %6.3f %6.3f |", x->count, x->from, x->to, x->trip);
            else
                printf(" %6s %6s %6s %6s |", "0", "-", "-", "-");
        }
        printf("\n");
    }
    printf(
        "  (bounds: from 1.5, to 2 for d >= 1e-6, trip 2 everywhere; %ld samples at the 2^-60\n"
        "  convention switch not compared)\n",
        skipped);
    fflush(stdout);
    ck_assert_msg(fails == 0, "%ld accuracy failures", fails);
}
END_TEST

int main(void) {
    Suite *s = suite_create("euler_accuracy");
    TCase *tc = tcase_create("accuracy");
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, test_accuracy_by_regime);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
