/* SPDX-License-Identifier: MIT */
/* Rodrigues parameters (header section RODRIGUES): MRP and Gibbs vectors against their
 * axis-angle definitions and a quad reference, the shadow set, Jacobians and MRP kinematics
 * against finite differences and against each other, extreme magnitudes, batches. */
#include <check.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check_main.h"
#include "ref128.h"
#include "testkit.h"

START_TEST(test_mrp_definition_and_sets) {
    tk_rng r = {21};
    int k, i;
    for (k = 0; k < 2000; ++k) {
        double q[4], m[4], s[3], sg[3], sm[3], sh[3], axis[3], angle, back[4];
        tk_unit_quat(&r, q);
        for (i = 0; i < 4; ++i) m[i] = -q[i];
        ck_assert_int_eq(qc_to_mrp(q, QC_MRP_SHORTEST, s), QC_OK);
        ck_assert_int_eq(qc_to_mrp(m, QC_MRP_SHORTEST, sm), QC_OK);
        ck_assert(memcmp(s, sm, sizeof s) == 0);
        ck_assert(tk_len(s, 3) <= 1.0 + 1e-15);
        /* sigma = u tan(theta/4), theta in [0, pi] */
        qc_to_axis_angle(q, axis, &angle);
        for (i = 0; i < 3; ++i) ck_assert(fabs(s[i] - axis[i] * tan(angle / 4)) < 1e-15);
        /* as given: the shadow set for q0 < 0 */
        ck_assert_int_eq(qc_to_mrp(q[0] < 0 ? q : m, QC_MRP_AS_GIVEN, sg), QC_OK);
        ck_assert_int_eq(qc_mrp_shadow(s, sh), QC_OK);
        ck_assert(tk_dist(sg, sh, 3) <= 8e-16 * tk_len(sh, 3)); /* two roundings of ~2 u each */
        ck_assert(tk_len(sg, 3) >= 1.0 - 1e-15);
        /* both sets give the rotation back */
        ck_assert_int_eq(qc_from_mrp(s, back), QC_OK);
        ck_assert(tk_qdist_sign(back, q) < 5e-16);
        ck_assert(back[0] >= 0.0);
        ck_assert_int_eq(qc_from_mrp(sg, back), QC_OK);
        ck_assert(tk_qdist_sign(back, q) < 5e-16);
        ck_assert(back[0] <= 0.0);
        ck_assert_int_eq(qc_mrp_shadow(sh, back), QC_OK);
        ck_assert(tk_dist(back, s, 3) <= 8e-16 * tk_len(s, 3));
    }
}
END_TEST

/* normwise relative errors against the quad formulas from the exact double inputs */
START_TEST(test_accuracy) {
    tk_rng r = {22};
    double emax[4] = {0, 0, 0, 0};
    int k, i;
    for (k = 0; k < 20000; ++k) {
        double q[4], s[3], g[3], back[4], v[3];
        r128 Q[4], S[3], G[3], B[4], n2;
        /* angles from 1e-300 to pi, log-uniform */
        tk_rotvec(&r, v, pow(10.0, tk_range(&r, -300, 0.5)));
        qc_expmap(v, q);
        r128_load(Q, q, 4);
        r128_normalize4(Q, Q);
        qc_to_mrp(q, QC_MRP_SHORTEST, s);
        for (i = 0; i < 3; ++i) S[i] = Q[1 + i] / (1 + Q[0]);
        emax[0] = fmax(emax[0], r128_err_rel(s, S, 3));
        qc_from_mrp(s, back);
        r128_load(S, s, 3);
        n2 = r128_dot(S, S, 3);
        B[0] = (1 - n2) / (1 + n2);
        for (i = 0; i < 3; ++i) B[1 + i] = 2 * S[i] / (1 + n2);
        emax[1] = fmax(emax[1], r128_err_rel_sign(back, B));
        qc_to_gibbs(q, g);
        for (i = 0; i < 3; ++i) G[i] = Q[1 + i] / Q[0];
        emax[2] = fmax(emax[2], r128_err_rel(g, G, 3));
        qc_from_gibbs(g, back);
        r128_load(G, g, 3);
        n2 = sqrtq(1 + r128_dot(G, G, 3));
        B[0] = 1 / n2;
        for (i = 0; i < 3; ++i) B[1 + i] = G[i] / n2;
        emax[3] = fmax(emax[3], r128_err_rel_sign(back, B));
    }
    printf(
        "MRP / Gibbs accuracy (max normwise relative error, u; angles 1e-300 .. pi): "
        "to_mrp %.3f, from_mrp %.3f, to_gibbs %.3f, from_gibbs %.3f\n",
        emax[0], emax[1], emax[2], emax[3]);
    fflush(stdout);
    ck_assert(emax[0] <= 2.0 && emax[1] <= 2.0 && emax[2] <= 2.0 && emax[3] <= 2.0);
}
END_TEST

START_TEST(test_extremes_and_domain) {
    double s[3], q[4], g[3];
    const double minus_one[4] = {-1, 0, 0, 0}, half_turn[4] = {0, 0, 1, 0};
    /* huge sigma: the rotation near -1 (as given), nothing overflows */
    ck_assert_int_eq(qc_from_mrp((const double[3]){1e300, 0, 0}, q), QC_OK);
    ck_assert(q[0] == -1.0 && q[1] > 0 && q[1] < 3e-300);
    ck_assert_int_eq(qc_from_mrp((const double[3]){1e-300, 0, 0}, q), QC_OK);
    ck_assert(q[0] == 1.0 && q[1] == 2e-300);
    tk_fill(s, 3);
    ck_assert_int_eq(qc_to_mrp(minus_one, QC_MRP_AS_GIVEN, s), QC_ERR_DOMAIN);
    ck_assert(tk_untouched(s, 3));
    ck_assert_int_eq(qc_to_mrp(minus_one, QC_MRP_SHORTEST, s), QC_OK);
    ck_assert(tk_len(s, 3) == 0.0);
    ck_assert_int_eq(qc_to_mrp(half_turn, QC_MRP_SHORTEST, s), QC_OK); /* |sigma| = 1 */
    ck_assert(s[0] == 0.0 && s[1] == 1.0 && s[2] == 0.0);
    ck_assert_int_eq(qc_to_mrp(half_turn, 2, s), QC_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(qc_mrp_shadow((const double[3]){0, 0, 0}, s), QC_ERR_DOMAIN);
    ck_assert_int_eq(qc_mrp_shadow((const double[3]){1e-310, 0, 0}, s), QC_ERR_OVERFLOW);
    ck_assert_int_eq(qc_to_mrp((const double[4]){-1, 1e-320, 0, 0}, QC_MRP_AS_GIVEN, s),
                     QC_ERR_OVERFLOW);
    /* Gibbs: QC_ERR_DOMAIN exactly at 180 degrees, finite (huge) just before */
    tk_fill(g, 3);
    ck_assert_int_eq(qc_to_gibbs(half_turn, g), QC_ERR_DOMAIN);
    ck_assert(tk_untouched(g, 3));
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "qc_to_gibbs"));
    ck_assert_int_eq(qc_to_gibbs((const double[4]){1e-300, 0, 1, 0}, g), QC_OK);
    ck_assert(fabs(g[1] / 1e300 - 1.0) < 1e-15);
    ck_assert_int_eq(qc_from_gibbs((const double[3]){0, 1e300, 0}, q), QC_OK);
    ck_assert(fabs(q[0] / 1e-300 - 1.0) < 1e-15 && q[2] == 1.0);
    /* |g| beyond DBL_MAX (every component finite): the half turn about g's direction */
    ck_assert_int_eq(qc_from_gibbs((const double[3]){-DBL_MAX, -DBL_MAX, 1.0}, q), QC_OK);
    ck_assert(q[0] == 0.0 && fabs(q[3]) < 1e-300);
    ck_assert(fabs(q[1] + sqrt(0.5)) < 0x1p-52 && fabs(q[2] + sqrt(0.5)) < 0x1p-52); /* 2 u */
}
END_TEST

START_TEST(test_jacobians_and_kinematics) {
    tk_rng r = {23};
    const double h = 1e-6;
    int k, col, i, mode;
    for (k = 0; k < 300; ++k) {
        double q[4], s[3], J[9], Jf[9], sp[3], sm[3], qp[4], qm[4], d[3], v[3], omega[3], sd[3],
            w2[3];
        tk_unit_quat(&r, q);
        mode = k & 1;
        if (mode == QC_MRP_AS_GIVEN && q[0] > -0.2)
            q[0] = -q[0], q[1] = -q[1], q[2] = -q[2], q[3] = -q[3];
        if (mode == QC_MRP_SHORTEST && q[0] < 0.2)
            q[0] = -q[0], q[1] = -q[1], q[2] = -q[2], q[3] = -q[3];
        if (fabs(q[0]) < 0.2) continue; /* away from the set switch at 180 degrees */
        qc_to_mrp(q, mode, s);
        ck_assert_int_eq(qc_jacobian_to_mrp(q, mode, J), QC_OK);
        for (col = 0; col < 3; ++col) {
            double e[3] = {0, 0, 0};
            e[col] = h;
            qc_boxplus(q, e, qp);
            e[col] = -h;
            qc_boxplus(q, e, qm);
            qc_to_mrp(qp, mode, sp);
            qc_to_mrp(qm, mode, sm);
            for (i = 0; i < 3; ++i)
                ck_assert_msg(fabs((sp[i] - sm[i]) / (2 * h) - J[3 * i + col]) <
                                  1e-8 * (1 + tk_len(s, 3) * tk_len(s, 3)),
                              "to_mrp J");
        }
        ck_assert_int_eq(qc_jacobian_from_mrp(s, Jf), QC_OK);
        for (col = 0; col < 3; ++col) {
            memcpy(sp, s, sizeof s);
            memcpy(sm, s, sizeof s);
            sp[col] += h;
            sm[col] -= h;
            qc_from_mrp(sp, qp);
            qc_from_mrp(sm, qm);
            qc_boxminus(qp, qm, d);
            for (i = 0; i < 3; ++i)
                ck_assert_msg(fabs(d[i] / (2 * h) - Jf[3 * i + col]) < 1e-8, "from_mrp J");
        }
        /* kinematics: sigma_dot = B omega / 4 = J_to omega; omega back */
        tk_rotvec(&r, v, 1.0);
        memcpy(omega, v, sizeof v);
        ck_assert_int_eq(qc_mrp_rate_from_body_rate(s, omega, sd), QC_OK);
        for (i = 0; i < 3; ++i)
            ck_assert(fabs(sd[i] - (J[3 * i] * omega[0] + J[3 * i + 1] * omega[1] +
                                    J[3 * i + 2] * omega[2])) <
                      1e-14 * (1 + tk_len(s, 3) * tk_len(s, 3)));
        ck_assert_int_eq(qc_body_rate_from_mrp_rate(s, sd, w2), QC_OK);
        ck_assert(tk_dist(w2, omega, 3) < 1e-13);
    }
}
END_TEST

START_TEST(test_batches) {
    enum { N = 29 };
    tk_rng r = {24};
    double q[4 * N], s[3 * N], o3[3 * N], o4[4 * N], one[4];
    size_t fb = 77, nb = 77, i;
    for (i = 0; i < N; ++i) {
        tk_unit_quat(&r, q + 4 * i);
        s[3 * i] = tk_range(&r, -2, 2), s[3 * i + 1] = tk_range(&r, -2, 2),
              s[3 * i + 2] = tk_range(&r, -2, 2);
    }
    ck_assert_int_eq(qc_to_mrp_n(N, q, QC_MRP_AS_GIVEN, o3, &fb, &nb), QC_OK);
    ck_assert(fb == N && nb == 0);
    for (i = 0; i < N; ++i) {
        qc_to_mrp(q + 4 * i, QC_MRP_AS_GIVEN, one);
        ck_assert(!memcmp(one, o3 + 3 * i, 24));
    }
    ck_assert_int_eq(qc_from_mrp_n(N, s, o4, &fb, &nb), QC_OK);
    for (i = 0; i < N; ++i) {
        qc_from_mrp(s + 3 * i, one);
        ck_assert(!memcmp(one, o4 + 4 * i, 32));
    }
    ck_assert_int_eq(qc_mrp_shadow_n(N, s, o3, &fb, &nb), QC_OK);
    for (i = 0; i < N; ++i) {
        qc_mrp_shadow(s + 3 * i, one);
        ck_assert(!memcmp(one, o3 + 3 * i, 24));
    }
    ck_assert_int_eq(qc_to_gibbs_n(N, q, o3, &fb, &nb), QC_OK);
    for (i = 0; i < N; ++i) {
        qc_to_gibbs(q + 4 * i, one);
        ck_assert(!memcmp(one, o3 + 3 * i, 24));
    }
    ck_assert_int_eq(qc_from_gibbs_n(N, s, o4, &fb, &nb), QC_OK);
    for (i = 0; i < N; ++i) {
        qc_from_gibbs(s + 3 * i, one);
        ck_assert(!memcmp(one, o4 + 4 * i, 32));
    }
    /* a half turn among rotations: that element fails with QC_ERR_DOMAIN, the others are done */
    q[4 * 3] = 0.0, q[4 * 3 + 1] = 0.0, q[4 * 3 + 2] = 1.0, q[4 * 3 + 3] = 0.0;
    tk_fill(o3, 3 * N);
    ck_assert_int_eq(qc_to_gibbs_n(N, q, o3, &fb, &nb), QC_ERR_DOMAIN);
    ck_assert(fb == 3 && nb == 1 && tk_untouched(o3 + 9, 3) && !tk_untouched(o3 + 12, 3));
}
END_TEST

/* ---- batch forms on every dispatch path ------------------------------------------------------
 * Inputs: a run of plain draws (whole blocks for the kernels), then plain draws with the hard
 * and bad cases interleaved (so that they fall in the middle of blocks, at several offsets).
 * Each batch call, on every path the CPU supports, must equal the single calls element by
 * element, bitwise, leave the outputs of failing elements untouched and count them exactly. */
enum { NB = 600 };
static double bq[4 * NB], bs[3 * NB];

static void make_batch_inputs(void) {
    static const double hq[][4] = {
        {-1, 0, 0, 0},           {-1, 1e-320, 0, 0},        {-1, 0x1p-451, 0, 0},
        {0, 0, 1, 0},            {-0.0, 0, -1, 0},          {1e-300, 0, 1, 0},
        {0x1p-401, 1, 0, 0},     {1.000008, 0, 0, 0},       {0.6, 0.8 * 1.000004, 0, 0},
        {1.1, 0, 0, 0},          {NAN, 0, 0, 1},            {INFINITY, 0, 0, 0},
        {-0.6, 0, 0.8, 0},       {-0.6, 1e-200, 0.8, 0},    {-0.0, 0, 0, 0x1p-460},
        {1, 0, 0, 0},            {-1e-310, 0, 1, 0},        {0.5, -0.5, 0.5, -0.5},
        {0.6, 0, NAN, 0.8}};
    static const double hs[][3] = {
        {0, 0, 0},       {1e-300, 0, 0},     {0x1p-400, 0, 0},  {0x1p-401, 1, 0},
        {1e300, 0, 0},   {0x1p400, 0, 0},    {0x1p399, 1, -1},  {1e-310, 0, 0},
        {NAN, 0, 0},     {0, -INFINITY, 0},  {-0.0, 0, 0},      {0x1p-451, 0x1p-451, 0},
        {0x1p449, 0, 0}, {0x1p-449, 0, 0},   {1, 1, 1},         {-DBL_MAX, 1, 0},
        {0, NAN, 1},     {0.5, 1, -NAN}};
    const int nhq = (int)(sizeof hq / sizeof hq[0]), nhs = (int)(sizeof hs / sizeof hs[0]);
    tk_rng r = {25};
    int i, k = 0, j = 0;
    for (i = 0; i < NB; ++i) {
        tk_unit_quat(&r, bq + 4 * i);
        if (tk_uniform(&r) < 0.5)
            for (int c = 0; c < 4; ++c) bq[4 * i + c] = -bq[4 * i + c];
        for (int c = 0; c < 3; ++c)
            bs[3 * i + c] = tk_range(&r, -3, 3) * (tk_uniform(&r) < 0.2 ? 1e-3 : 1.0);
        if (i >= 200 && i % 7 == 3) memcpy(bq + 4 * i, hq[k++ % nhq], sizeof hq[0]);
        if (i >= 200 && i % 5 == 2) memcpy(bs + 3 * i, hs[j++ % nhs], sizeof hs[0]);
    }
}

typedef qc_status (*one_fn)(const double *, double *);
typedef qc_status (*batch_fn)(size_t, const double *, double *, size_t *, size_t *);
static int32_t g_mode;
static qc_status to_mrp_mode(const double *q, double *s) { return qc_to_mrp(q, g_mode, s); }
static qc_status to_mrp_mode_n(size_t n, const double *q, double *s, size_t *fb, size_t *nb) {
    return qc_to_mrp_n(n, q, g_mode, s, fb, nb);
}

/* Returns the number of paths run. */
static int check_batch(const char *name, one_fn one, batch_fn batch, const double *in, int kin,
                       int kout) {
    static const char *const paths[3] = {"portable", "avx2", "avx512"};
    const char *saved = qc_batch_dispatch_name();
    static double ref[4 * NB], out[4 * NB];
    static qc_status st[NB];
    size_t n_fail = 0, first = NB;
    int i, p, n_run = 0;
    tk_fill(ref, 4 * NB);
    for (i = 0; i < NB; ++i) {
        st[i] = one(in + kin * i, ref + kout * i);
        if (st[i] != QC_OK && n_fail++ == 0) first = (size_t)i;
    }
    ck_assert_msg(n_fail > 0 && n_fail < NB / 4, "%s: %zu failing draws", name, n_fail);
    for (p = 0; p < 3; ++p) {
        int32_t ok = 0;
        size_t fb = 1, nb = 1;
        ck_assert_int_eq(qc_batch_dispatch_supported(paths[p], &ok), QC_OK);
        if (!ok) continue;
        ck_assert_int_eq(qc_batch_set_dispatch(paths[p]), QC_OK);
        tk_fill(out, 4 * NB);
        ck_assert_int_eq(batch(NB, in, out, &fb, &nb), st[first]);
        ck_assert_msg(fb == first && nb == n_fail, "%s on %s: first_bad %zu n_bad %zu", name,
                      paths[p], fb, nb);
        for (i = 0; i < NB; ++i)
            ck_assert_msg(memcmp(out + kout * i, ref + kout * i, sizeof(double) * kout) == 0,
                          "%s on %s: element %d (%a %a %a ...) differs from the single call",
                          name, paths[p], i, in[kin * i], in[kin * i + 1], in[kin * i + 2]);
        ++n_run;
    }
    ck_assert_int_eq(qc_batch_set_dispatch(saved), QC_OK);
    return n_run;
}

START_TEST(test_batches_every_path) {
    int n_run;
    make_batch_inputs();
    g_mode = QC_MRP_SHORTEST;
    n_run = check_batch("to_mrp_n shortest", to_mrp_mode, to_mrp_mode_n, bq, 4, 3);
    g_mode = QC_MRP_AS_GIVEN;
    check_batch("to_mrp_n as given", to_mrp_mode, to_mrp_mode_n, bq, 4, 3);
    g_mode = 7; /* every element fails alike */
    {
        double o[3 * 20];
        size_t fb = 1, nb = 1;
        tk_fill(o, 60);
        ck_assert_int_eq(qc_to_mrp_n(20, bq, 7, o, &fb, &nb), QC_ERR_INVALID_ARGUMENT);
        ck_assert(fb == 0 && nb == 20 && tk_untouched(o, 60));
    }
    check_batch("from_mrp_n", qc_from_mrp, qc_from_mrp_n, bs, 3, 4);
    check_batch("mrp_shadow_n", qc_mrp_shadow, qc_mrp_shadow_n, bs, 3, 3);
    check_batch("to_gibbs_n", qc_to_gibbs, qc_to_gibbs_n, bq, 4, 3);
    check_batch("from_gibbs_n", qc_from_gibbs, qc_from_gibbs_n, bs, 3, 4);
    printf("rodrigues batches: equal to the single calls bitwise on %d inputs, %d dispatch "
           "paths\n",
           NB, n_run);
    ck_assert_int_ge(n_run, 1);
}
END_TEST

int main(void) {
    Suite *s = suite_create("rodrigues");
    TCase *tc = tcase_create("rodrigues");
    tcase_add_test(tc, test_mrp_definition_and_sets);
    tcase_add_test(tc, test_accuracy);
    tcase_add_test(tc, test_extremes_and_domain);
    tcase_add_test(tc, test_jacobians_and_kinematics);
    tcase_add_test(tc, test_batches);
    tcase_add_test(tc, test_batches_every_path);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
