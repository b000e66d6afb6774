/* SPDX-License-Identifier: MIT */
/* Unit tests of the algebra and rotation API (and the helpers): values worked out by hand or
 * from the quad reference (ref128.h), the limits of eq. 5-7 at qv = 0, the sign rules, and
 * every error path of the error model (status, message naming function and argument, outputs
 * untouched, output aliasing input). */
#include <check.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ref128.h"
#include "testkit.h"
#include "check_main.h"

/* ---- A table of the entry points with a uniform calling shape, for the generic error-path
 * and aliasing tests. Inputs are arrays (a scalar argument is an array of size 1 passed by
 * value: it cannot be NULL); outputs are arrays (an int32 output is written into a double
 * buffer, so the canary check still sees any write). */
typedef qc_status (*call_fn)(double *const in[3], double *const out[2]);
typedef struct {
    const char *name;
    int nin;
    int insz[3];
    int scalar[3]; /* 1: passed by value */
    const char *inname[3];
    int nout;
    int outsz[2];
    const char *outname[2];
    call_fn call;
} fdesc;

static qc_status c_compose(double *const i[3], double *const o[2]) { return qc_compose(i[0], i[1], o[0]); }
static qc_status c_inverse(double *const i[3], double *const o[2]) { return qc_inverse(i[0], o[0]); }
static qc_status c_conjugate(double *const i[3], double *const o[2]) { return qc_conjugate(i[0], o[0]); }
static qc_status c_norm(double *const i[3], double *const o[2]) { return qc_norm(i[0], o[0]); }
static qc_status c_normalize(double *const i[3], double *const o[2]) { return qc_normalize(i[0], o[0]); }
static qc_status c_log(double *const i[3], double *const o[2]) { return qc_log(i[0], o[0]); }
static qc_status c_exp(double *const i[3], double *const o[2]) { return qc_exp(i[0], o[0]); }
static qc_status c_pow(double *const i[3], double *const o[2]) { return qc_pow(i[0], i[1][0], o[0]); }
static qc_status c_dot(double *const i[3], double *const o[2]) { return qc_dot(i[0], i[1], o[0]); }
static qc_status c_expmap(double *const i[3], double *const o[2]) { return qc_expmap(i[0], o[0]); }
static qc_status c_logmap(double *const i[3], double *const o[2]) { return qc_logmap(i[0], o[0]); }
static qc_status c_from_axis_angle(double *const i[3], double *const o[2]) {
    return qc_from_axis_angle(i[0], i[1][0], o[0]);
}
static qc_status c_to_axis_angle(double *const i[3], double *const o[2]) {
    return qc_to_axis_angle(i[0], o[0], o[1]);
}
static qc_status c_to_matrix(double *const i[3], double *const o[2]) { return qc_to_matrix(i[0], o[0]); }
static qc_status c_from_matrix(double *const i[3], double *const o[2]) { return qc_from_matrix(i[0], o[0]); }
static qc_status c_rotate(double *const i[3], double *const o[2]) { return qc_rotate(i[0], i[1], o[0]); }
static qc_status c_rotate_inverse(double *const i[3], double *const o[2]) {
    return qc_rotate_inverse(i[0], i[1], o[0]);
}
static qc_status c_angular_distance(double *const i[3], double *const o[2]) {
    return qc_angular_distance(i[0], i[1], o[0]);
}
static qc_status c_rotation_equal(double *const i[3], double *const o[2]) {
    return qc_rotation_equal(i[0], i[1], i[2][0], (int32_t *)(void *)o[0]);
}
static qc_status c_canonicalize(double *const i[3], double *const o[2]) { return qc_canonicalize(i[0], o[0]); }

static const fdesc F[] = {
    {"qc_compose", 2, {4, 4}, {0, 0}, {"q", "p"}, 1, {4}, {"out"}, c_compose},
    {"qc_inverse", 1, {4}, {0}, {"q"}, 1, {4}, {"out"}, c_inverse},
    {"qc_conjugate", 1, {4}, {0}, {"q"}, 1, {4}, {"out"}, c_conjugate},
    {"qc_norm", 1, {4}, {0}, {"q"}, 1, {1}, {"out"}, c_norm},
    {"qc_normalize", 1, {4}, {0}, {"q"}, 1, {4}, {"out"}, c_normalize},
    {"qc_log", 1, {4}, {0}, {"q"}, 1, {4}, {"out"}, c_log},
    {"qc_exp", 1, {4}, {0}, {"q"}, 1, {4}, {"out"}, c_exp},
    {"qc_pow", 2, {4, 1}, {0, 1}, {"q", "t"}, 1, {4}, {"out"}, c_pow},
    {"qc_dot", 2, {4, 4}, {0, 0}, {"q", "p"}, 1, {1}, {"out"}, c_dot},
    {"qc_expmap", 1, {3}, {0}, {"v"}, 1, {4}, {"q"}, c_expmap},
    {"qc_logmap", 1, {4}, {0}, {"q"}, 1, {3}, {"v"}, c_logmap},
    {"qc_from_axis_angle", 2, {3, 1}, {0, 1}, {"axis", "angle"}, 1, {4}, {"q"}, c_from_axis_angle},
    {"qc_to_axis_angle", 1, {4}, {0}, {"q"}, 2, {3, 1}, {"axis", "angle"}, c_to_axis_angle},
    {"qc_to_matrix", 1, {4}, {0}, {"q"}, 1, {9}, {"R"}, c_to_matrix},
    {"qc_from_matrix", 1, {9}, {0}, {"R"}, 1, {4}, {"q"}, c_from_matrix},
    {"qc_rotate", 2, {4, 3}, {0, 0}, {"q", "v"}, 1, {3}, {"out"}, c_rotate},
    {"qc_rotate_inverse", 2, {4, 3}, {0, 0}, {"q", "v"}, 1, {3}, {"out"}, c_rotate_inverse},
    {"qc_angular_distance", 2, {4, 4}, {0, 0}, {"q", "p"}, 1, {1}, {"out"}, c_angular_distance},
    {"qc_rotation_equal", 3, {4, 4, 1}, {0, 0, 1}, {"q", "p", "tolerance"}, 1, {1}, {"out"},
     c_rotation_equal},
    {"qc_canonicalize", 1, {4}, {0}, {"q"}, 1, {4}, {"out"}, c_canonicalize},
};
#define NF ((int)(sizeof F / sizeof F[0]))

/* valid inputs for argument `name` of size n */
static void valid_input(const char *fn, const char *name, int n, double *x) {
    static const double q[4] = {0.5, -0.5, 0.5, 0.5};         /* unit */
    static const double p[4] = {0.6, 0.0, 0.8, 0.0};          /* unit */
    static const double v[3] = {0.3, -0.2, 0.1};
    /* rotation by 90 degrees about z */
    static const double R[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
    if (n == 9) memcpy(x, R, sizeof R);
    else if (n == 4) memcpy(x, strcmp(name, "p") == 0 ? p : q, 4 * sizeof(double));
    else if (n == 3) memcpy(x, v, 3 * sizeof(double));
    else if (strcmp(name, "tolerance") == 0) x[0] = 1e-3;
    else x[0] = strcmp(fn, "qc_pow") == 0 ? 0.3 : 0.7;
}

static double g_in[3][9], g_out[2][9];
static double *g_inp[3], *g_outp[2];
static void setup_call(const fdesc *f) {
    int k;
    for (k = 0; k < 3; ++k) {
        if (k < f->nin) valid_input(f->name, f->inname[k], f->insz[k], g_in[k]);
        g_inp[k] = g_in[k];
    }
    for (k = 0; k < 2; ++k) {
        tk_fill(g_out[k], 9);
        g_outp[k] = g_out[k];
    }
}
static int outputs_untouched(void) { return tk_untouched(g_out[0], 9) && tk_untouched(g_out[1], 9); }
static int message_names(const char *fn, const char *arg) {
    const char *m = qc_last_error_message();
    char quoted[64];
    snprintf(quoted, sizeof quoted, "'%s'", arg);
    return strstr(m, fn) == m && strstr(m, quoted) != NULL;
}

START_TEST(test_valid_inputs_succeed) {
    int i;
    for (i = 0; i < NF; ++i) {
        setup_call(&F[i]);
        ck_assert_msg(F[i].call(g_inp, g_outp) == QC_OK, "%s: %s", F[i].name, qc_last_error_message());
    }
}
END_TEST

/* NULL in each pointer argument: QC_ERR_NULL_POINTER naming the argument, outputs untouched */
START_TEST(test_null_pointers) {
    int i, k;
    for (i = 0; i < NF; ++i) {
        const fdesc *f = &F[i];
        for (k = 0; k < f->nin; ++k) {
            if (f->scalar[k]) continue;
            setup_call(f);
            g_inp[k] = NULL;
            ck_assert_int_eq(f->call(g_inp, g_outp), QC_ERR_NULL_POINTER);
            ck_assert_msg(message_names(f->name, f->inname[k]), "%s", qc_last_error_message());
            ck_assert(outputs_untouched());
        }
        for (k = 0; k < f->nout; ++k) {
            setup_call(f);
            g_outp[k] = NULL;
            ck_assert_int_eq(f->call(g_inp, g_outp), QC_ERR_NULL_POINTER);
            ck_assert_msg(message_names(f->name, f->outname[k]), "%s", qc_last_error_message());
            ck_assert(outputs_untouched());
        }
    }
}
END_TEST

/* NaN, +inf and -inf in each component of each input: QC_ERR_NOT_FINITE naming it */
START_TEST(test_non_finite_inputs) {
    const double bad[3] = {NAN, INFINITY, -INFINITY};
    int i, k, c, b;
    for (i = 0; i < NF; ++i) {
        const fdesc *f = &F[i];
        for (k = 0; k < f->nin; ++k)
            for (c = 0; c < f->insz[k]; ++c)
                for (b = 0; b < 3; ++b) {
                    setup_call(f);
                    g_in[k][c] = bad[b];
                    ck_assert_int_eq(f->call(g_inp, g_outp), QC_ERR_NOT_FINITE);
                    ck_assert_msg(message_names(f->name, f->inname[k]), "%s",
                                  qc_last_error_message());
                    ck_assert(outputs_untouched());
                }
    }
}
END_TEST

/* Output aliasing an input of the same size gives the same result as separate buffers. */
START_TEST(test_aliasing) {
    int i, k, m, c, n = 0;
    for (i = 0; i < NF; ++i) {
        const fdesc *f = &F[i];
        for (k = 0; k < f->nin; ++k)
            for (m = 0; m < f->nout; ++m) {
                double expect[9], buf[9];
                /* (rotation_equal's int32 output cannot meaningfully alias a double input; an
                 * output larger than the input aliases a buffer that starts with the input) */
                if (f->scalar[k] || f->call == c_rotation_equal) continue;
                setup_call(f);
                ck_assert_int_eq(f->call(g_inp, g_outp), QC_OK);
                memcpy(expect, g_out[m], sizeof expect);
                setup_call(f);
                memcpy(buf, g_in[k], sizeof buf);
                g_inp[k] = buf;
                g_outp[m] = buf;
                ck_assert_int_eq(f->call(g_inp, g_outp), QC_OK);
                for (c = 0; c < f->outsz[m]; ++c)
                    ck_assert_msg(memcmp(&buf[c], &expect[c], sizeof(double)) == 0,
                                  "%s: output '%s' aliasing input '%s'", f->name,
                                  f->outname[m], f->inname[k]);
                ++n;
            }
    }
    ck_assert_int_ge(n, 25);
}
END_TEST

/* ---- zero quaternion, non-unit, zero axis, non-rotation, overflow ---- */

START_TEST(test_zero_quaternion) {
    const double z[4] = {0, 0, 0, 0};
    double out[4];
    tk_fill(out, 4);
    ck_assert_int_eq(qc_inverse(z, out), QC_ERR_ZERO_QUATERNION);
    ck_assert(message_names("qc_inverse", "q"));
    ck_assert_int_eq(qc_log(z, out), QC_ERR_ZERO_QUATERNION);
    ck_assert(message_names("qc_log", "q"));
    ck_assert_int_eq(qc_normalize(z, out), QC_ERR_ZERO_QUATERNION);
    ck_assert(message_names("qc_normalize", "q"));
    ck_assert_int_eq(qc_pow(z, 2.0, out), QC_ERR_ZERO_QUATERNION);
    ck_assert(message_names("qc_pow", "q"));
    ck_assert(tk_untouched(out, 4));
    /* the zero quaternion is fine where it has a meaning */
    ck_assert_int_eq(qc_norm(z, out), QC_OK);
    ck_assert(out[0] == 0.0);
    ck_assert_int_eq(qc_exp(z, out), QC_OK);
    ck_assert(out[0] == 1.0 && out[1] == 0.0 && out[2] == 0.0 && out[3] == 0.0);
    ck_assert_int_eq(qc_conjugate(z, out), QC_OK);
    /* a rotation function sees it as non-unit */
    ck_assert_int_eq(qc_logmap(z, out), QC_ERR_NOT_UNIT);
}
END_TEST

/* Every rotation function refuses | |q| - 1 | > qc_unit_tolerance() (in each quaternion
 * argument) and accepts anything within it, with the result of q/|q|. */
START_TEST(test_not_unit) {
    const double tol = qc_unit_tolerance();
    const double scales_bad[2] = {1.0 + 1.5 * tol, 1.0 - 1.5 * tol};
    int i, k, s;
    for (i = 0; i < NF; ++i) {
        const fdesc *f = &F[i];
        int is_rot = strcmp(f->name, "qc_logmap") == 0 || strcmp(f->name, "qc_to_axis_angle") == 0 ||
                     strcmp(f->name, "qc_to_matrix") == 0 || strcmp(f->name, "qc_rotate") == 0 ||
                     strcmp(f->name, "qc_rotate_inverse") == 0 ||
                     strcmp(f->name, "qc_angular_distance") == 0 ||
                     strcmp(f->name, "qc_rotation_equal") == 0 ||
                     strcmp(f->name, "qc_canonicalize") == 0;
        if (!is_rot) continue;
        for (k = 0; k < f->nin; ++k) {
            if (f->insz[k] != 4) continue;
            for (s = 0; s < 2; ++s) {
                int c;
                setup_call(f);
                for (c = 0; c < 4; ++c) g_in[k][c] *= scales_bad[s];
                ck_assert_int_eq(f->call(g_inp, g_outp), QC_ERR_NOT_UNIT);
                ck_assert_msg(message_names(f->name, f->inname[k]), "%s", qc_last_error_message());
                ck_assert(outputs_untouched());
            }
        }
    }
}
END_TEST

START_TEST(test_near_unit_is_normalised) {
    /* within tolerance: same result as for q/|q| (to rounding) */
    const double tol = qc_unit_tolerance();
    double q[4] = {0.5, -0.5, 0.5, 0.5}, qs[4], R1[9], R2[9], v1[3], v2[3], w[3] = {1, 2, 3};
    double r1[3], r2[3];
    int i;
    for (i = 0; i < 4; ++i) qs[i] = q[i] * (1.0 + 0.9 * tol);
    ck_assert_int_eq(qc_to_matrix(q, R1), QC_OK);
    ck_assert_int_eq(qc_to_matrix(qs, R2), QC_OK);
    ck_assert_double_le(tk_dist(R1, R2, 9), 4 * TK_U);
    ck_assert_int_eq(qc_logmap(q, v1), QC_OK);
    ck_assert_int_eq(qc_logmap(qs, v2), QC_OK);
    ck_assert_double_le(tk_dist(v1, v2, 3), 8 * TK_U);
    ck_assert_int_eq(qc_rotate(q, w, r1), QC_OK);
    ck_assert_int_eq(qc_rotate(qs, w, r2), QC_OK);
    ck_assert_double_le(tk_dist(r1, r2, 3), 8 * TK_U * tk_len(w, 3));
    for (i = 0; i < 4; ++i) qs[i] = q[i] * (1.0 - 0.9 * tol);
    ck_assert_int_eq(qc_rotate_inverse(qs, w, r2), QC_OK);
}
END_TEST

START_TEST(test_zero_axis) {
    const double z[3] = {0, 0, 0};
    double out[4];
    tk_fill(out, 4);
    ck_assert_int_eq(qc_from_axis_angle(z, 1.0, out), QC_ERR_ZERO_AXIS);
    ck_assert(message_names("qc_from_axis_angle", "axis"));
    ck_assert(tk_untouched(out, 4));
}
END_TEST

START_TEST(test_not_rotation_matrix) {
    const double tol = qc_rotation_matrix_tolerance();
    double R[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1}, M[9], out[4];
    int i;
    tk_fill(out, 4);
    /* scaled: R^T R - I = (s^2 - 1) I */
    for (i = 0; i < 9; ++i) M[i] = R[i] * (1.0 + tol);
    ck_assert_int_eq(qc_from_matrix(M, out), QC_ERR_NOT_ROTATION);
    ck_assert(message_names("qc_from_matrix", "R"));
    /* a reflection (det -1), exactly orthonormal */
    for (i = 0; i < 9; ++i) M[i] = -R[i];
    ck_assert_int_eq(qc_from_matrix(M, out), QC_ERR_NOT_ROTATION);
    ck_assert(message_names("qc_from_matrix", "R"));
    /* the zero matrix and a general matrix */
    for (i = 0; i < 9; ++i) M[i] = 0.0;
    ck_assert_int_eq(qc_from_matrix(M, out), QC_ERR_NOT_ROTATION);
    for (i = 0; i < 9; ++i) M[i] = (double)(i + 1);
    ck_assert_int_eq(qc_from_matrix(M, out), QC_ERR_NOT_ROTATION);
    ck_assert(tk_untouched(out, 4));
    /* within the tolerance: accepted */
    for (i = 0; i < 9; ++i) M[i] = R[i] * (1.0 + 0.4 * tol);
    ck_assert_int_eq(qc_from_matrix(M, out), QC_OK);
    ck_assert_double_le(fabs(tk_len(out, 4) - 1.0), 2 * TK_U);
}
END_TEST

START_TEST(test_overflow) {
    const double big[4] = {800.0, 0.1, 0, 0}, huge[4] = {1e200, 1e200, 0, 0};
    const double tiny[4] = {1e-310, 0, 0, 0}, dmax[4] = {DBL_MAX, DBL_MAX, DBL_MAX, DBL_MAX};
    double out[4];
    tk_fill(out, 4);
    ck_assert_int_eq(qc_exp(big, out), QC_ERR_OVERFLOW);
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "qc_exp"));
    ck_assert_int_eq(qc_compose(huge, huge, out), QC_ERR_OVERFLOW);
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "qc_compose"));
    ck_assert_int_eq(qc_inverse(tiny, out), QC_ERR_OVERFLOW);
    ck_assert_int_eq(qc_norm(dmax, out), QC_ERR_OVERFLOW);
    ck_assert_int_eq(qc_dot(huge, huge, out), QC_ERR_OVERFLOW);
    ck_assert_int_eq(qc_pow(huge, 3.0, out), QC_ERR_OVERFLOW);
    ck_assert(tk_untouched(out, 4));
    /* large but representable: fine */
    ck_assert_int_eq(qc_norm(huge, out), QC_OK);
    ck_assert_double_le(fabs(out[0] / (1e200 * sqrt(2.0)) - 1.0), 2 * TK_U);
    ck_assert_int_eq(qc_compose(huge, tiny, out), QC_OK);
}
END_TEST

START_TEST(test_negative_tolerance) {
    const double q[4] = {1, 0, 0, 0};
    double buf[1];
    tk_fill(buf, 1);
    ck_assert_int_eq(qc_rotation_equal(q, q, -1e-3, (int32_t *)(void *)buf), QC_ERR_INVALID_ARGUMENT);
    ck_assert(message_names("qc_rotation_equal", "tolerance"));
    ck_assert(tk_untouched(buf, 1));
}
END_TEST

/* ---- values ---- */

START_TEST(test_conjugate_inverse_norm_normalize) {
    const double q[4] = {1, -2, 3, -4}, a[4] = {3, 4, 0, 0};
    double out[4], n;
    ck_assert_int_eq(qc_conjugate(q, out), QC_OK);
    ck_assert(out[0] == 1 && out[1] == 2 && out[2] == -3 && out[3] == 4);
    ck_assert_int_eq(qc_norm(a, &n), QC_OK);
    ck_assert(n == 5.0);
    ck_assert_int_eq(qc_normalize(a, out), QC_OK);
    ck_assert_double_le(fabs(out[0] - 0.6), TK_U);
    ck_assert_double_le(fabs(out[1] - 0.8), TK_U);
    ck_assert_int_eq(qc_inverse(q, out), QC_OK); /* q* / 30 */
    ck_assert_double_le(fabs(out[0] - 1.0 / 30), 2 * TK_U / 30);
    ck_assert_double_le(fabs(out[3] - 4.0 / 30), 2 * TK_U * 4 / 30);
    /* norm without overflow / underflow in the squares */
    {
        const double b[4] = {3e300, 4e300, 0, 0}, c[4] = {3e-300, 0, 4e-300, 0};
        ck_assert_int_eq(qc_norm(b, &n), QC_OK);
        ck_assert_double_le(fabs(n / 5e300 - 1.0), 2 * TK_U);
        ck_assert_int_eq(qc_norm(c, &n), QC_OK);
        ck_assert_double_le(fabs(n / 5e-300 - 1.0), 2 * TK_U);
        ck_assert_int_eq(qc_normalize(c, out), QC_OK);
        ck_assert_double_le(fabs(out[2] - 0.8), 2 * TK_U);
        ck_assert_int_eq(qc_inverse(c, out), QC_OK);
        ck_assert_double_le(fabs(out[0] / 1.2e299 - 1.0), 4 * TK_U); /* 3e-300 / 25e-600 */
    }
}
END_TEST

/* qc_normalize is idempotent: normalize(normalize(q)) == normalize(q) bit for bit, a quaternion
 * within the rounding of unit norm (| |q|^2 - 1 | <= 2^-52) maps to itself, and the result is
 * within 1.5 u of q/|q| (quad; measured 1.23 u on 1e6 such q); qc_normalize_n gives the same
 * bits on every dispatch path. q: random directions at magnitudes 1e-300 .. 1e300 and rounded
 * unit quaternions. */
START_TEST(test_normalize_idempotent) {
    static const char *paths[3] = {"portable", "avx2", "avx512"};
    enum { N = 64 };
    tk_rng r = {4242};
    const long rounds = tk_samples(400);
    double q[N * 4], a[N * 4], b[N * 4], c[N * 4], worst = 0.0;
    long it;
    int i, k, p;
    for (it = 0; it < rounds; ++it) {
        for (i = 0; i < N; ++i) {
            double *x = q + 4 * i, m = i % 3 == 0 ? 1.0 : exp(tk_range(&r, -690.0, 690.0));
            tk_unit_quat(&r, x);
            for (k = 0; k < 4; ++k) x[k] *= m;
            ck_assert_int_eq(qc_normalize(x, a + 4 * i), QC_OK);
            ck_assert_int_eq(qc_normalize(a + 4 * i, b + 4 * i), QC_OK);
            ck_assert_msg(memcmp(a + 4 * i, b + 4 * i, sizeof(double) * 4) == 0,
                          "normalize not idempotent at [%a, %a, %a, %a]", x[0], x[1], x[2], x[3]);
            {
                r128 n = 0, e = 0, d;
                for (k = 0; k < 4; ++k) n += (r128)x[k] * x[k];
                n = r128_sqrt(n);
                for (k = 0; k < 4; ++k) {
                    d = (r128)a[4 * i + k] - (r128)x[k] / n;
                    e += d * d;
                }
                worst = fmax(worst, (double)r128_sqrt(e) / TK_U);
            }
            if (i % 3 == 0) {
                /* a rounded unit quaternion (tk_unit_quat's) in the band is kept as it is */
                r128 s2 = 0;
                for (k = 0; k < 4; ++k) s2 += (r128)x[k] * x[k];
                if (fabs((double)(s2 - 1)) <= 0x1p-52)
                    ck_assert(memcmp(a + 4 * i, x, sizeof(double) * 4) == 0);
            }
        }
        for (p = 0; p < 3; ++p) {
            int32_t has = 0;
            ck_assert_int_eq(qc_batch_dispatch_supported(paths[p], &has), QC_OK);
            if (!has) continue;
            ck_assert_int_eq(qc_batch_set_dispatch(paths[p]), QC_OK);
            ck_assert_int_eq(qc_normalize_n(N, q, c, NULL, NULL), QC_OK);
            ck_assert(memcmp(a, c, sizeof a) == 0);
            ck_assert_int_eq(qc_normalize_n(N, a, c, NULL, NULL), QC_OK);
            ck_assert(memcmp(a, c, sizeof a) == 0);
        }
        ck_assert_int_eq(qc_batch_set_dispatch("auto"), QC_OK);
    }
    printf("qc_normalize: max %.3f u from q/|q|\n", worst);
    ck_assert_msg(worst <= 1.5, "normalize %.3f u", worst);
}
END_TEST

/* components near DBL_MAX: |q| overflows, but normalize and log are representable */
/* Found by fuzzing: a norm that overflows or is subnormal must not leak into the result.
 * The expected unit results are exact by symmetry (equal components). */
START_TEST(test_extreme_magnitudes_stay_unit) {
    const double big[4] = {DBL_MAX, DBL_MAX, 0, 0}, tiny[4] = {5e-324, 5e-324, 0, 0};
    const double axis_big[3] = {DBL_MAX, DBL_MAX, 0}, axis_tiny[3] = {5e-324, 5e-324, 5e-324};
    const double h = 0.70710678118654752440, t = 0.57735026918962576451;
    double out[4];
    ck_assert_int_eq(qc_normalize(big, out), QC_OK);
    ck_assert(fabs(out[0] - h) <= 2 * TK_U && fabs(out[1] - h) <= 2 * TK_U && out[2] == 0);
    ck_assert_int_eq(qc_normalize(tiny, out), QC_OK);
    ck_assert(fabs(out[0] - h) <= 2 * TK_U && fabs(out[1] - h) <= 2 * TK_U && out[2] == 0);
    ck_assert_int_eq(qc_from_axis_angle(axis_big, 1.0, out), QC_OK);
    ck_assert(fabs(out[1] - h * sin(0.5)) <= 4 * TK_U && out[3] == 0);
    ck_assert_int_eq(qc_from_axis_angle(axis_tiny, 1.0, out), QC_OK);
    ck_assert(fabs(out[1] - t * sin(0.5)) <= 4 * TK_U && fabs(out[3] - t * sin(0.5)) <= 4 * TK_U);
}
END_TEST

START_TEST(test_huge_normalize_log) {
    const double q[4] = {DBL_MAX, DBL_MAX, 0, 0};
    double out[4];
    ck_assert_int_eq(qc_normalize(q, out), QC_OK);
    ck_assert_double_le(fabs(out[0] - sqrt(0.5)), 2 * TK_U);
    ck_assert_double_le(fabs(out[1] - sqrt(0.5)), 2 * TK_U);
    ck_assert_int_eq(qc_log(q, out), QC_OK);
    ck_assert_double_le(fabs(out[0] - (log(DBL_MAX) + 0.5 * log(2.0))), 4 * TK_U * 710);
    ck_assert_double_le(fabs(out[1] - M_PI / 4), 4 * TK_U);
    ck_assert_int_eq(qc_norm(q, out), QC_ERR_OVERFLOW);
}
END_TEST

START_TEST(test_dot) {
    const double q[4] = {1, 2, 3, 4}, p[4] = {-2, 0.5, 1, 0.25};
    double d;
    ck_assert_int_eq(qc_dot(q, p, &d), QC_OK);
    ck_assert(d == -2 + 1 + 3 + 1);
}
END_TEST

/* Limits of eq. 5-7 at qv = 0, documented in the header. */
START_TEST(test_log_exp_pow_real_quaternions) {
    const double two[4] = {2, 0, 0, 0}, mtwo[4] = {-2, 0, 0, 0}, four[4] = {4, 0, 0, 0};
    const double mone[4] = {-1, 0, 0, 0}, one[4] = {1, 0, 0, 0};
    double out[4];
    ck_assert_int_eq(qc_log(two, out), QC_OK);
    ck_assert_double_le(fabs(out[0] - log(2.0)), TK_U);
    ck_assert(out[1] == 0 && out[2] == 0 && out[3] == 0);
    /* negative real: [log|q0|, pi, 0, 0], the x axis by choice */
    ck_assert_int_eq(qc_log(mtwo, out), QC_OK);
    ck_assert_double_le(fabs(out[0] - log(2.0)), TK_U);
    ck_assert(out[1] == M_PI && out[2] == 0 && out[3] == 0);
    ck_assert_int_eq(qc_log(one, out), QC_OK);
    ck_assert(out[0] == 0 && out[1] == 0 && out[2] == 0 && out[3] == 0);
    ck_assert_int_eq(qc_exp(one, out), QC_OK);
    ck_assert_double_le(fabs(out[0] - M_E), 2 * TK_U * M_E);
    ck_assert(out[1] == 0 && out[2] == 0 && out[3] == 0);
    ck_assert_int_eq(qc_pow(four, 0.5, out), QC_OK);
    ck_assert_double_le(fabs(out[0] - 2.0), 4 * TK_U);
    ck_assert(out[1] == 0 && out[2] == 0 && out[3] == 0);
    /* (-1)^(1/2) on the x-axis branch: exp([0, pi/2, 0, 0]) = [0, 1, 0, 0] (up to cos(pi/2)) */
    ck_assert_int_eq(qc_pow(mone, 0.5, out), QC_OK);
    ck_assert_double_le(fabs(out[0]), 2 * TK_U);
    ck_assert_double_le(fabs(out[1] - 1.0), 2 * TK_U);
    ck_assert(out[2] == 0 && out[3] == 0);
    /* exp(log(-2)) = -2 */
    ck_assert_int_eq(qc_log(mtwo, out), QC_OK);
    ck_assert_int_eq(qc_exp(out, out), QC_OK);
    ck_assert_double_le(fabs(out[0] + 2.0), 8 * TK_U);
    ck_assert_double_le(fabs(out[1]), 8 * TK_U);
    /* t = 0 gives 1, t = 1 gives q */
    ck_assert_int_eq(qc_pow(mtwo, 0.0, out), QC_OK);
    ck_assert(out[0] == 1 && out[1] == 0);
    ck_assert_int_eq(qc_pow(mtwo, 1.0, out), QC_OK);
    ck_assert_double_le(fabs(out[0] + 2.0), 8 * TK_U);
}
END_TEST

/* General log, exp, pow, inverse, compose against the quad reference on random general
 * quaternions (components ~ 10^[-3, 3]). Bound: each is a handful of correctly-rounded-ish
 * operations (|q|, log1p/log, atan2, exp, sin, cos: <= 1 ulp each in glibc) and products; 8 u
 * normwise covers their sum with margin and still fails on any wrong formula or branch. */
START_TEST(test_general_vs_reference) {
    tk_rng g = {99};
    int k, i;
    double worst_log = 0, worst_exp = 0, worst_inv = 0, worst_pow = 0, worst_cmp = 0;
    for (k = 0; k < 2000; ++k) {
        double q[4], p[4], out[4], t = tk_range(&g, -2.0, 2.0);
        r128 Q[4], P[4], ref[4], l[4];
        tk_quat(&g, q, pow(10.0, tk_range(&g, -3.0, 3.0)));
        if (k % 4 == 1) { /* near the unit sphere, where log|q| is tiny (log1p path) */
            double n = tk_len(q, 4), f = 1.0 + pow(10.0, tk_range(&g, -15.0, -2.0)) * (k % 8 == 1 ? 1 : -1);
            for (i = 0; i < 4; ++i) q[i] *= f / n;
        }
        tk_quat(&g, p, pow(10.0, tk_range(&g, -3.0, 3.0)));
        if (k % 4 == 0) q[1] = q[2] = q[3] = 0.0; /* real quaternions too */
        r128_load(Q, q, 4);
        r128_load(P, p, 4);
        ck_assert_int_eq(qc_log(q, out), QC_OK);
        r128_log(Q, ref);
        worst_log = fmax(worst_log, r128_err_rel(out, ref, 4));
        /* exp of a quaternion with moderate scalar part (no overflow) */
        {
            double e[4] = {tk_range(&g, -5, 5), q[1], q[2], q[3]};
            r128 E[4];
            for (i = 1; i < 4; ++i) e[i] = e[i] / (1.0 + fabs(e[i])) * 10.0;
            r128_load(E, e, 4);
            ck_assert_int_eq(qc_exp(e, out), QC_OK);
            r128_exp(E, ref);
            worst_exp = fmax(worst_exp, r128_err_rel(out, ref, 4));
        }
        ck_assert_int_eq(qc_inverse(q, out), QC_OK);
        r128_inverse(Q, ref);
        worst_inv = fmax(worst_inv, r128_err_rel(out, ref, 4));
        ck_assert_int_eq(qc_pow(q, t, out), QC_OK);
        r128_log(Q, l);
        for (i = 0; i < 4; ++i) l[i] *= (r128)t;
        r128_exp(l, ref);
        /* pow: log's relative error is multiplied by |t log q| in exp's argument */
        worst_pow = fmax(worst_pow, r128_err_rel(out, ref, 4) / (1.0 + fabs(t) * (double)r128_norm(l, 4)));
        ck_assert_int_eq(qc_compose(q, p, out), QC_OK);
        r128_compose(Q, P, ref);
        worst_cmp = fmax(worst_cmp, r128_err_rel(out, ref, 4));
    }
    ck_assert_double_le(worst_log, 8.0);
    ck_assert_double_le(worst_exp, 8.0);
    ck_assert_double_le(worst_inv, 8.0);
    ck_assert_double_le(worst_pow, 8.0);
    ck_assert_double_le(worst_cmp, 1.5); /* compose: the accuracy goal holds for any q, p */
}
END_TEST

START_TEST(test_expmap_logmap_values) {
    const double zero[3] = {0, 0, 0}, pix[3] = {M_PI, 0, 0}, small[3] = {1e-300, -2e-300, 0};
    double q[4], v[3];
    ck_assert_int_eq(qc_expmap(zero, q), QC_OK);
    ck_assert(q[0] == 1 && q[1] == 0 && q[2] == 0 && q[3] == 0);
    ck_assert_int_eq(qc_expmap(pix, q), QC_OK);
    ck_assert_double_le(fabs(q[0]), TK_U);
    ck_assert(q[1] == 1.0 && q[2] == 0 && q[3] == 0);
    /* tiny: [1, v/2], not the identity */
    ck_assert_int_eq(qc_expmap(small, q), QC_OK);
    ck_assert(q[0] == 1.0 && q[1] == 0.5e-300 && q[2] == -1e-300 && q[3] == 0);
    ck_assert_int_eq(qc_logmap(q, v), QC_OK);
    ck_assert(v[0] == 1e-300 && v[1] == -2e-300 && v[2] == 0);
    /* identity and its negative give 0 */
    {
        const double id[4] = {1, 0, 0, 0}, mid[4] = {-1, 0, 0, 0};
        ck_assert_int_eq(qc_logmap(id, v), QC_OK);
        ck_assert(v[0] == 0 && v[1] == 0 && v[2] == 0);
        ck_assert_int_eq(qc_logmap(mid, v), QC_OK);
        ck_assert(v[0] == 0 && v[1] == 0 && v[2] == 0);
    }
}
END_TEST

/* At exactly theta = pi (q0 = 0) the sign rule picks v with first non-zero component > 0, so
 * logmap(q) == logmap(-q) bit for bit. */
START_TEST(test_logmap_at_pi_sign_rule) {
    const double cases[4][4] = {{0, 0.6, -0.8, 0}, {0, -0.6, 0.8, 0}, {0, 0, -1, 0}, {0, 0, 0, -1}};
    int k, i;
    for (k = 0; k < 4; ++k) {
        double q[4], m[4], v[3], w[3];
        memcpy(q, cases[k], sizeof q);
        for (i = 0; i < 4; ++i) m[i] = -q[i];
        ck_assert_int_eq(qc_logmap(q, v), QC_OK);
        ck_assert_int_eq(qc_logmap(m, w), QC_OK);
        ck_assert(memcmp(v, w, sizeof v) == 0);
        ck_assert_double_le(fabs(tk_len(v, 3) - M_PI), 4 * TK_U);
        for (i = 0; i < 3 && v[i] == 0.0; ++i) {}
        ck_assert(i < 3 && v[i] > 0.0);
    }
}
END_TEST

/* q and -q are the same rotation: every rotation result is the same (bitwise: the formulas
 * are even in q, or canonicalise first). Over all angle regimes including pi. */
START_TEST(test_sign_invariance) {
    tk_rng g = {5};
    int k, i;
    for (k = 0; k < 2000; ++k) {
        double v[3], q[4], m[4], a[9], b[9], x[3] = {0.3, -1.2, 2.0}, ax[3], bx[3], aa, ba;
        double p[4];
        tk_rotvec(&g, v, k % 3 == 0 ? M_PI : tk_range(&g, 0.0, M_PI) * (k % 5 == 0 ? 1e-9 : 1.0));
        ck_assert_int_eq(qc_expmap(v, q), QC_OK);
        if (k % 21 == 0) q[0] = 0.0; /* exactly pi (angle is M_PI here) */
        for (i = 0; i < 4; ++i) m[i] = -q[i];
        ck_assert_int_eq(qc_logmap(q, a), QC_OK);
        ck_assert_int_eq(qc_logmap(m, b), QC_OK);
        ck_assert(memcmp(a, b, 3 * sizeof(double)) == 0);
        ck_assert_int_eq(qc_to_matrix(q, a), QC_OK);
        ck_assert_int_eq(qc_to_matrix(m, b), QC_OK);
        ck_assert(memcmp(a, b, 9 * sizeof(double)) == 0);
        ck_assert_int_eq(qc_rotate(q, x, a), QC_OK);
        ck_assert_int_eq(qc_rotate(m, x, b), QC_OK);
        ck_assert(memcmp(a, b, 3 * sizeof(double)) == 0);
        ck_assert_int_eq(qc_rotate_inverse(q, x, a), QC_OK);
        ck_assert_int_eq(qc_rotate_inverse(m, x, b), QC_OK);
        ck_assert(memcmp(a, b, 3 * sizeof(double)) == 0);
        ck_assert_int_eq(qc_to_axis_angle(q, ax, &aa), QC_OK);
        ck_assert_int_eq(qc_to_axis_angle(m, bx, &ba), QC_OK);
        ck_assert(memcmp(ax, bx, sizeof ax) == 0 && aa == ba);
        ck_assert_int_eq(qc_canonicalize(q, a), QC_OK);
        ck_assert_int_eq(qc_canonicalize(m, b), QC_OK);
        ck_assert(memcmp(a, b, 4 * sizeof(double)) == 0);
        tk_unit_quat(&g, p);
        ck_assert_int_eq(qc_angular_distance(q, p, &aa), QC_OK);
        ck_assert_int_eq(qc_angular_distance(m, p, &ba), QC_OK);
        ck_assert(aa == ba);
    }
}
END_TEST

START_TEST(test_axis_angle) {
    const double axis[3] = {0, 0, 5}, id[4] = {1, 0, 0, 0};
    double q[4], u[3], a;
    ck_assert_int_eq(qc_from_axis_angle(axis, M_PI / 2, q), QC_OK);
    ck_assert_double_le(fabs(q[0] - sqrt(0.5)), TK_U);
    ck_assert_double_le(fabs(q[3] - sqrt(0.5)), TK_U);
    ck_assert(q[1] == 0 && q[2] == 0);
    ck_assert_int_eq(qc_to_axis_angle(q, u, &a), QC_OK);
    ck_assert_double_le(fabs(a - M_PI / 2), 2 * TK_U);
    ck_assert_double_le(fabs(u[2] - 1.0), TK_U);
    /* negative angle: the shortest branch flips the axis, angle stays in [0, pi] */
    ck_assert_int_eq(qc_from_axis_angle(axis, -1.0, q), QC_OK);
    ck_assert_int_eq(qc_to_axis_angle(q, u, &a), QC_OK);
    ck_assert_double_le(fabs(a - 1.0), 2 * TK_U);
    ck_assert_double_le(fabs(u[2] + 1.0), TK_U);
    /* angle 3 pi / 2 is -pi/2 about the same axis */
    ck_assert_int_eq(qc_from_axis_angle(axis, 1.5 * M_PI, q), QC_OK);
    ck_assert_int_eq(qc_to_axis_angle(q, u, &a), QC_OK);
    ck_assert_double_le(fabs(a - M_PI / 2), 8 * TK_U);
    ck_assert_double_le(fabs(u[2] + 1.0), TK_U);
    /* identity: axis [1, 0, 0], angle 0 */
    ck_assert_int_eq(qc_to_axis_angle(id, u, &a), QC_OK);
    ck_assert(a == 0 && u[0] == 1 && u[1] == 0 && u[2] == 0);
}
END_TEST

START_TEST(test_matrix_values) {
    const double axis[3] = {0, 0, 1}, e[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
    double q[4], R[9], p[4];
    int i;
    ck_assert_int_eq(qc_from_axis_angle(axis, M_PI / 2, q), QC_OK);
    ck_assert_int_eq(qc_to_matrix(q, R), QC_OK);
    for (i = 0; i < 9; ++i) ck_assert_double_le(fabs(R[i] - e[i]), 2 * TK_U);
    ck_assert_int_eq(qc_from_matrix(e, p), QC_OK);
    ck_assert_double_le(tk_dist(p, q, 4), 2 * TK_U);
    /* 180 degrees: the textbook trace formula divides by ~0 here */
    {
        const double rx[9] = {1, 0, 0, 0, -1, 0, 0, 0, -1};
        const double rxy[9] = {0, 1, 0, 1, 0, 0, 0, 0, -1}; /* about (1, 1, 0)/sqrt 2 */
        const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        ck_assert_int_eq(qc_from_matrix(rx, p), QC_OK);
        ck_assert(p[0] == 0 && p[1] == 1 && p[2] == 0 && p[3] == 0);
        ck_assert_int_eq(qc_from_matrix(rxy, p), QC_OK);
        ck_assert_double_le(fabs(p[0]), TK_U);
        ck_assert_double_le(fabs(p[1] - sqrt(0.5)), TK_U);
        ck_assert_double_le(fabs(p[2] - sqrt(0.5)), TK_U);
        ck_assert_int_eq(qc_from_matrix(I, p), QC_OK);
        ck_assert(p[0] == 1 && p[1] == 0 && p[2] == 0 && p[3] == 0);
    }
}
END_TEST

/* A matrix that is orthonormal only to ~1e-6 (within the tolerance): the result is the
 * quaternion of the nearest rotation (quad reference), to ~1 u: 4 u. */
START_TEST(test_from_matrix_not_quite_orthonormal) {
    tk_rng g = {77};
    int k, i;
    for (k = 0; k < 500; ++k) {
        double q[4], R[9], out[4], ref[4];
        r128 Rq[9], Q[4];
        tk_unit_quat(&g, q);
        ck_assert_int_eq(qc_to_matrix(q, R), QC_OK);
        for (i = 0; i < 9; ++i) R[i] += 1.5e-6 * tk_range(&g, -1.0, 1.0);
        r128_load(Rq, R, 9);
        r128_from_matrix(Rq, Q);
        r128_store(ref, Q, 4);
        ck_assert_int_eq(qc_from_matrix(R, out), QC_OK);
        ck_assert_double_le(tk_qdist_sign(out, ref), 4 * TK_U);
    }
}
END_TEST

START_TEST(test_rotate_values) {
    const double axis[3] = {1, 1, 1}, x[3] = {1, 0, 0};
    double q[4], r[3], s[3];
    /* 120 degrees about (1,1,1) permutes the axes: x -> y */
    ck_assert_int_eq(qc_from_axis_angle(axis, 2 * M_PI / 3, q), QC_OK);
    ck_assert_int_eq(qc_rotate(q, x, r), QC_OK);
    ck_assert_double_le(fabs(r[0]), 2 * TK_U);
    ck_assert_double_le(fabs(r[1] - 1.0), 2 * TK_U);
    ck_assert_double_le(fabs(r[2]), 2 * TK_U);
    ck_assert_int_eq(qc_rotate_inverse(q, r, s), QC_OK);
    ck_assert_double_le(tk_dist(s, x, 3), 4 * TK_U);
    /* inverse: y -> x */
    ck_assert_int_eq(qc_rotate_inverse(q, x, r), QC_OK);
    ck_assert_double_le(fabs(r[2] - 1.0), 2 * TK_U);
}
END_TEST

START_TEST(test_rotation_equal_canonicalize_distance) {
    const double q[4] = {0.5, -0.5, 0.5, 0.5};
    double m[4], p[4], out[4], d, dv[3] = {1e-3, 0, 0}, e[4];
    int32_t eq = -1;
    int i;
    for (i = 0; i < 4; ++i) m[i] = -q[i];
    ck_assert_int_eq(qc_rotation_equal(q, m, 0.0, &eq), QC_OK);
    ck_assert_int_eq(eq, 1);
    ck_assert_int_eq(qc_expmap(dv, e), QC_OK);
    ck_assert_int_eq(qc_compose(q, e, p), QC_OK); /* 1e-3 rad away */
    /* p is rounded to double (~u/2 per component), which moves the angle by ~2 u absolute */
    ck_assert_int_eq(qc_angular_distance(q, p, &d), QC_OK);
    ck_assert_double_le(fabs(d - 1e-3), 8 * TK_U);
    ck_assert_int_eq(qc_angular_distance(m, p, &d), QC_OK);
    ck_assert_double_le(fabs(d - 1e-3), 8 * TK_U);
    ck_assert_int_eq(qc_rotation_equal(q, p, 2e-3, &eq), QC_OK);
    ck_assert_int_eq(eq, 1);
    ck_assert_int_eq(qc_rotation_equal(q, p, 5e-4, &eq), QC_OK);
    ck_assert_int_eq(eq, 0);
    ck_assert_int_eq(qc_angular_distance(q, q, &d), QC_OK);
    ck_assert(d == 0.0);
    /* a half turn away: pi */
    {
        const double pi_z[3] = {0, 0, M_PI};
        ck_assert_int_eq(qc_expmap(pi_z, e), QC_OK);
        ck_assert_int_eq(qc_compose(q, e, p), QC_OK);
        ck_assert_int_eq(qc_angular_distance(q, p, &d), QC_OK);
        ck_assert_double_le(fabs(d - M_PI), 1e-7); /* 2 atan2(1, ~1e-16): within cos(pi/2) */
    }
    /* canonicalize: w > 0; at w = 0 the first non-zero vector component > 0; no rescale */
    ck_assert_int_eq(qc_canonicalize(m, out), QC_OK);
    ck_assert(memcmp(out, q, sizeof q) == 0);
    {
        const double a[4] = {0, 0, -0.6, 0.8}, b[4] = {0, 0, 0, -1};
        double s[4] = {-0.5 * (1 + 5e-6), 0.5 * (1 + 5e-6), 0.5 * (1 + 5e-6), 0.5 * (1 + 5e-6)};
        ck_assert_int_eq(qc_canonicalize(a, out), QC_OK);
        ck_assert(out[0] == 0 && out[1] == 0 && out[2] == 0.6 && out[3] == -0.8);
        ck_assert_int_eq(qc_canonicalize(b, out), QC_OK);
        ck_assert(out[3] == 1);
        ck_assert_int_eq(qc_canonicalize(s, out), QC_OK);
        ck_assert(out[0] == -s[0] && out[1] == -s[1]);
    }
}
END_TEST

int main(void) {
    Suite *s = suite_create("algebra_units");
    TCase *te = tcase_create("errors");
    TCase *tv = tcase_create("values");
    tcase_add_test(te, test_valid_inputs_succeed);
    tcase_add_test(te, test_null_pointers);
    tcase_add_test(te, test_non_finite_inputs);
    tcase_add_test(te, test_aliasing);
    tcase_add_test(te, test_zero_quaternion);
    tcase_add_test(te, test_not_unit);
    tcase_add_test(te, test_near_unit_is_normalised);
    tcase_add_test(te, test_zero_axis);
    tcase_add_test(te, test_not_rotation_matrix);
    tcase_add_test(te, test_overflow);
    tcase_add_test(te, test_negative_tolerance);
    tcase_add_test(tv, test_conjugate_inverse_norm_normalize);
    tcase_add_test(tv, test_dot);
    tcase_add_test(tv, test_huge_normalize_log);
    tcase_add_test(tv, test_normalize_idempotent);
    tcase_add_test(tv, test_extreme_magnitudes_stay_unit);
    tcase_add_test(tv, test_log_exp_pow_real_quaternions);
    tcase_add_test(tv, test_general_vs_reference);
    tcase_add_test(tv, test_expmap_logmap_values);
    tcase_add_test(tv, test_logmap_at_pi_sign_rule);
    tcase_add_test(tv, test_sign_invariance);
    tcase_add_test(tv, test_axis_angle);
    tcase_add_test(tv, test_matrix_values);
    tcase_add_test(tv, test_from_matrix_not_quite_orthonormal);
    tcase_add_test(tv, test_rotate_values);
    tcase_add_test(tv, test_rotation_equal_canonicalize_distance);
    suite_add_tcase(s, te);
    suite_add_tcase(s, tv);
    return tk_run_suite(s, 0);
}
