/* SPDX-License-Identifier: MIT */
/* Euler and Tait-Bryan angles (header section EULER): the definition of every convention against
 * compositions of axis rotations, ranges, sign invariance, the gimbal-lock convention and flag,
 * Jacobians and rate maps against finite differences and against each other, the aerospace
 * 3-2-1 matrix and a worked yaw-pitch-roll example from the textbook half-angle formulas,
 * matrix forms, batches (bitwise the single calls) and error statuses. */
#include <check.h>
#include <stdio.h>

#include "check_main.h"
#include "testkit.h"

#define PI 3.14159265358979323846
static const int axes[12][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0},
                                {0, 1, 0}, {0, 2, 0}, {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2}};
static int proper(int code) {
    return axes[code % 12][0] == axes[code % 12][2];
}

static void axis_quat(int a, double t, double q[4]) {
    double e[3] = {0, 0, 0};
    e[a] = 1.0;
    ck_assert_int_eq(qc_from_axis_angle(e, t, q), QC_OK);
}

/* random angles in the documented ranges */
static void random_angles(tk_rng *r, int code, double t[3]) {
    t[0] = tk_range(r, -PI, PI);
    t[2] = tk_range(r, -PI, PI);
    t[1] = proper(code) ? tk_range(r, 0.01, PI - 0.01) : tk_range(r, -PI / 2 + 0.01, PI / 2 - 0.01);
}

static double wrap(double x) {
    while (x > PI) x -= 2 * PI;
    while (x <= -PI) x += 2 * PI;
    return x;
}

START_TEST(test_definition_of_every_convention) {
    tk_rng r = {11};
    int code, k;
    for (code = 0; code < 24; ++code) {
        const int *ax = axes[code % 12];
        for (k = 0; k < 200; ++k) {
            double t[3], q[4], f[3][4], p[4], want[4], R[9], Rq[9];
            int i;
            for (i = 0; i < 3; ++i) t[i] = tk_range(&r, -7.0, 7.0); /* any finite angles */
            ck_assert_int_eq(qc_from_euler(code, t, q), QC_OK);
            for (i = 0; i < 3; ++i) axis_quat(ax[i], t[i], f[i]);
            if (code < 12) { /* intrinsic: E_A(t0) E_B(t1) E_C(t2) */
                qc_compose(f[0], f[1], p);
                qc_compose(p, f[2], want);
            } else { /* extrinsic: E_C(t2) E_B(t1) E_A(t0) */
                qc_compose(f[2], f[1], p);
                qc_compose(p, f[0], want);
            }
            ck_assert_msg(tk_qdist_sign(q, want) < 1e-15,
                          "code %d: from_euler is not the documented product", code);
            ck_assert_msg(fabs(tk_len(q, 4) - 1.0) < 4e-16, "from_euler not unit");
            ck_assert_int_eq(qc_matrix_from_euler(code, t, R), QC_OK);
            qc_to_matrix(q, Rq);
            ck_assert_msg(tk_dist(R, Rq, 9) < 2e-15, "code %d: matrix_from_euler != R(from_euler)",
                          code);
        }
    }
}
END_TEST

START_TEST(test_ranges_sign_and_round_trip) {
    tk_rng r = {12};
    int code, k;
    for (code = 0; code < 24; ++code)
        for (k = 0; k < 300; ++k) {
            double q[4], m[4], t[3], tm[3], back[4], s[4];
            int32_t g = -1, i;
            tk_unit_quat(&r, q);
            for (i = 0; i < 4; ++i) m[i] = -q[i];
            ck_assert_int_eq(qc_to_euler(code, q, t, &g), QC_OK);
            ck_assert_int_eq(qc_to_euler(code, m, tm, NULL), QC_OK);
            ck_assert_msg(memcmp(t, tm, sizeof t) == 0, "q and -q give different angles");
            ck_assert(g == 0 || g == 1);
            ck_assert(t[0] > -PI && t[0] <= PI && t[2] > -PI && t[2] <= PI);
            if (proper(code))
                ck_assert(t[1] >= 0.0 && t[1] <= PI);
            else
                ck_assert(t[1] >= -PI / 2 && t[1] <= PI / 2);
            ck_assert_int_eq(qc_from_euler(code, t, back), QC_OK);
            ck_assert_msg(tk_qdist_sign(back, q) < 4e-16, "round trip");
            /* within the unit tolerance: the angles of q/|q| */
            for (i = 0; i < 4; ++i) s[i] = q[i] * (1.0 + 0.9e-5);
            ck_assert_int_eq(qc_to_euler(code, s, tm, NULL), QC_OK);
            for (i = 0; i < 3; ++i) ck_assert(fabs(wrap(tm[i] - t[i])) < 1e-14);
        }
}
END_TEST

START_TEST(test_gimbal_lock_convention) {
    tk_rng r = {13};
    int code, k;
    double tol = qc_euler_gimbal_tolerance();
    ck_assert(tol == 1e-6);
    for (code = 0; code < 24; ++code)
        for (k = 0; k < 50; ++k) {
            const double a = tk_range(&r, -PI, PI), c = tk_range(&r, -PI, PI);
            double t[3] = {a, 0.0, c}, q[4], u[3], back[4], J[9], R[9];
            int32_t g = -1;
            if (!proper(code))
                t[1] = (k & 1) ? PI / 2 : -PI / 2;
            else if (k & 1)
                t[1] = PI;
            qc_from_euler(code, t, q);
            ck_assert_int_eq(qc_to_euler(code, q, u, &g), QC_OK);
            ck_assert_msg(g == 1, "code %d: gimbal lock not flagged", code);
            ck_assert_int_eq(qc_from_euler(code, u, back), QC_OK);
            ck_assert_msg(tk_qdist_sign(back, q) < 4e-16, "code %d: round trip at gimbal lock",
                          code);
            ck_assert(fabs(u[1] - t[1]) <
                      2e-8); /* within sqrt(u): t[1] is the double nearest pi/2 */
            if (proper(code) && !(k & 1)) {
                /* exactly singular (sin 0 = 0): third angle 0, the first the whole turn */
                ck_assert_msg(u[2] == 0.0, "code %d: third angle %g at exact gimbal lock", code,
                              u[2]);
                ck_assert(fabs(wrap(u[0] - wrap(a + c))) < 1e-15);
                ck_assert(u[1] == 0.0);
            }
            ck_assert_int_eq(qc_jacobian_to_euler(code, q, J), QC_ERR_DOMAIN);
            ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "qc_jacobian_to_euler"));
            ck_assert_int_eq(qc_euler_rates_from_angular_velocity(code, QC_FRAME_BODY, t, t, u),
                             QC_ERR_DOMAIN);
            qc_to_matrix(q, R);
            ck_assert_int_eq(qc_matrix_to_euler(code, R, u, &g), QC_OK);
            ck_assert(g == 1);
        }
    /* exactly singular Tait-Bryan quaternion (components with q0 = qy, qx = -qz): intrinsic
     * ZYX at pitch +90 degrees, roll set to 0, yaw carrying the whole turn */
    {
        const double q[4] = {0.5, -0.5, 0.5, 0.5};
        double t[3], back[4];
        int32_t g = 0;
        ck_assert_int_eq(qc_to_euler(QC_EULER_INTRINSIC_ZYX, q, t, &g), QC_OK);
        ck_assert(g == 1 && t[2] == 0.0);
        ck_assert(fabs(t[1] - PI / 2) < 1e-15);
        qc_from_euler(QC_EULER_INTRINSIC_ZYX, t, back);
        ck_assert(tk_qdist_sign(back, q) < 3e-16);
        /* E_Z(y) E_Y(90 deg) = [c, -s, c, s] / sqrt 2 with c, s = cos, sin(y/2): y = 90 deg */
        ck_assert(fabs(t[0] - PI / 2) < 1e-15);
    }
    /* near, not at, the singularity: flagged, the angles still exact (third not forced to 0) */
    for (code = 0; code < 24; ++code) {
        double t[3] = {0.7, proper(code) ? 3e-7 : PI / 2 - 3e-7, -1.2}, q[4], u[3], back[4];
        int32_t g = 0;
        qc_from_euler(code, t, q);
        qc_to_euler(code, q, u, &g);
        ck_assert(g == 1);
        qc_from_euler(code, u, back);
        ck_assert(tk_qdist_sign(back, q) < 4e-16);
        ck_assert_msg(fabs(u[2] - t[2]) < 1e-8, "code %d: near-lock third angle %.17g", code, u[2]);
        t[1] = proper(code) ? 2e-6 : PI / 2 - 2e-6;
        qc_from_euler(code, t, q);
        qc_to_euler(code, q, u, &g);
        ck_assert(g == 0);
    }
}
END_TEST

/* central differences: column k of J = (f(t + h e_k) (-) f(t - h e_k)) / 2h */
START_TEST(test_jacobians_by_finite_differences) {
    tk_rng r = {14};
    const double h = 1e-6;
    int code, k, col, i;
    for (code = 0; code < 24; ++code)
        for (k = 0; k < 20; ++k) {
            double t[3], q[4], J[9], Ji[9], P[9], tp[3], tm[3], qp[4], qm[4], d[3];
            random_angles(&r, code, t);
            qc_from_euler(code, t, q);
            ck_assert_int_eq(qc_jacobian_from_euler(code, t, J), QC_OK);
            for (col = 0; col < 3; ++col) {
                memcpy(tp, t, sizeof t);
                memcpy(tm, t, sizeof t);
                tp[col] += h;
                tm[col] -= h;
                qc_from_euler(code, tp, qp);
                qc_from_euler(code, tm, qm);
                qc_boxminus(qp, qm, d);
                for (i = 0; i < 3; ++i)
                    ck_assert_msg(fabs(d[i] / (2 * h) - J[3 * i + col]) < 1e-8, "from J");
            }
            ck_assert_int_eq(qc_jacobian_to_euler(code, q, Ji), QC_OK);
            for (col = 0; col < 3; ++col) {
                double v[3] = {0, 0, 0}, a[4], b[4];
                v[col] = h;
                qc_boxplus(q, v, a);
                v[col] = -h;
                qc_boxplus(q, v, b);
                qc_to_euler(code, a, tp, NULL);
                qc_to_euler(code, b, tm, NULL);
                for (i = 0; i < 3; ++i) {
                    const double fd = wrap(tp[i] - tm[i]) / (2 * h);
                    ck_assert_msg(fabs(fd - Ji[3 * i + col]) < 1e-7 * (1 + fabs(fd)),
                                  "to J code %d", code);
                }
            }
            /* inverse of each other */
            for (i = 0; i < 9; ++i) {
                int a = i / 3, b = i % 3, m;
                P[i] = 0;
                for (m = 0; m < 3; ++m) P[i] += Ji[3 * a + m] * J[3 * m + b];
                ck_assert(fabs(P[i] - (a == b)) < 1e-12);
            }
        }
}
END_TEST

START_TEST(test_rate_maps) {
    tk_rng r = {15};
    const double h = 1e-6;
    int code, k, i;
    for (code = 0; code < 24; ++code)
        for (k = 0; k < 20; ++k) {
            double t[3], rates[3], wb[3], ww[3], q[4], tp[3], tm[3], qp[4], qm[4], d[3], wr[3],
                back[3], J[9];
            random_angles(&r, code, t);
            for (i = 0; i < 3; ++i) rates[i] = tk_range(&r, -2, 2);
            ck_assert_int_eq(
                qc_angular_velocity_from_euler_rates(code, QC_FRAME_BODY, t, rates, wb), QC_OK);
            ck_assert_int_eq(
                qc_angular_velocity_from_euler_rates(code, QC_FRAME_WORLD, t, rates, ww), QC_OK);
            /* body rate = (q(t + h rates) (-) q(t - h rates)) / 2h (eq. 41) */
            for (i = 0; i < 3; ++i) {
                tp[i] = t[i] + h * rates[i];
                tm[i] = t[i] - h * rates[i];
            }
            qc_from_euler(code, tp, qp);
            qc_from_euler(code, tm, qm);
            qc_boxminus(qp, qm, d);
            for (i = 0; i < 3; ++i) ck_assert(fabs(d[i] / (2 * h) - wb[i]) < 1e-8);
            /* world = R(q) body; body = J rates */
            qc_from_euler(code, t, q);
            qc_rotate(q, wb, wr);
            ck_assert(tk_dist(wr, ww, 3) < 1e-14);
            qc_jacobian_from_euler(code, t, J);
            for (i = 0; i < 3; ++i)
                ck_assert(fabs(J[3 * i] * rates[0] + J[3 * i + 1] * rates[1] +
                               J[3 * i + 2] * rates[2] - wb[i]) < 1e-14);
            /* the inverse maps */
            ck_assert_int_eq(qc_euler_rates_from_angular_velocity(code, QC_FRAME_BODY, t, wb, back),
                             QC_OK);
            ck_assert(tk_dist(back, rates, 3) < 1e-12);
            ck_assert_int_eq(
                qc_euler_rates_from_angular_velocity(code, QC_FRAME_WORLD, t, ww, back), QC_OK);
            ck_assert(tk_dist(back, rates, 3) < 1e-12);
        }
}
END_TEST

/* The aerospace 3-2-1 sequence and its textbook formulas (independent of the library). */
START_TEST(test_yaw_pitch_roll) {
    const double y = 0.3, p = 0.2, rl = 0.1;
    const double t[3] = {y, p, rl};
    const double cy = cos(y / 2), sy = sin(y / 2), cp = cos(p / 2), sp = sin(p / 2),
                 cr = cos(rl / 2), sr = sin(rl / 2);
    const double want[4] = {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                            cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy};
    double q[4], u[3], rates[3] = {0.01, 0.02, 0.03}, w[3], M[9];
    const double M321[9] = {-sin(p),          0,        1, cos(p) * sin(rl), cos(rl), 0,
                            cos(p) * cos(rl), -sin(rl), 0};
    int i;
    ck_assert_int_eq(qc_from_euler(QC_EULER_INTRINSIC_ZYX, t, q), QC_OK);
    ck_assert(tk_dist(q, want, 4) < 4e-16);
    /* the same rotation as extrinsic x-y-z with [roll, pitch, yaw] (ROS setRPY, SciPy "xyz") */
    {
        const double e[3] = {rl, p, y};
        double qe[4];
        qc_from_euler(QC_EULER_EXTRINSIC_XYZ, e, qe);
        ck_assert(tk_qdist_sign(q, qe) < 4e-16);
    }
    ck_assert_int_eq(qc_to_euler(QC_EULER_INTRINSIC_ZYX, q, u, NULL), QC_OK);
    ck_assert(tk_dist(u, t, 3) < 1e-15);
    ck_assert_int_eq(qc_jacobian_from_euler(QC_EULER_INTRINSIC_ZYX, t, M), QC_OK);
    ck_assert(tk_dist(M, M321, 9) < 1e-15);
    qc_angular_velocity_from_euler_rates(QC_EULER_INTRINSIC_ZYX, QC_FRAME_BODY, t, rates, w);
    for (i = 0; i < 3; ++i)
        ck_assert(fabs(w[i] - (M321[3 * i] * rates[0] + M321[3 * i + 1] * rates[1] +
                               M321[3 * i + 2] * rates[2])) < 1e-16);
    printf(
        "worked example: yaw 0.3, pitch 0.2, roll 0.1 (QC_EULER_INTRINSIC_ZYX) -> q = "
        "[%.15f, %.15f, %.15f, %.15f]\n",
        q[0], q[1], q[2], q[3]);
}
END_TEST

START_TEST(test_matrix_to_euler) {
    tk_rng r = {16};
    int code, k, i;
    for (code = 0; code < 24; ++code)
        for (k = 0; k < 100; ++k) {
            double q[4], R[9], t[3], u[3];
            int32_t g = -1, h = -1;
            tk_unit_quat(&r, q);
            qc_to_matrix(q, R);
            ck_assert_int_eq(qc_to_euler(code, q, t, &g), QC_OK);
            ck_assert_int_eq(qc_matrix_to_euler(code, R, u, &h), QC_OK);
            ck_assert_int_eq(g, h);
            for (i = 0; i < 3; ++i) ck_assert(fabs(wrap(u[i] - t[i])) < 1e-12);
        }
    {
        double R[9], t[3];
        const double q[4] = {0.5, 0.5, 0.5, 0.5};
        qc_to_matrix(q, R);
        for (i = 0; i < 9; ++i) R[i] *= 1.1;
        tk_fill(t, 3);
        ck_assert_int_eq(qc_matrix_to_euler(QC_EULER_INTRINSIC_XYZ, R, t, NULL),
                         QC_ERR_NOT_ROTATION);
        ck_assert(tk_untouched(t, 3));
        ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "qc_matrix_to_euler: argument 'R'"));
    }
}
END_TEST

START_TEST(test_batches_match_single_calls) {
    enum { N = 37 };
    tk_rng r = {17};
    double q[4 * N], t[3 * N], R[9 * N], out4[4 * N], out3[3 * N], out9[9 * N], one[9];
    size_t fb = 99, nb = 99, i;
    int code;
    for (i = 0; i < N; ++i) {
        tk_unit_quat(&r, q + 4 * i);
        qc_to_matrix(q + 4 * i, R + 9 * i);
        t[3 * i] = tk_range(&r, -3, 3);
        t[3 * i + 1] = tk_range(&r, -1.5, 1.5);
        t[3 * i + 2] = tk_range(&r, -3, 3);
    }
    for (code = 0; code < 24; code += 5) {
        ck_assert_int_eq(qc_from_euler_n(N, code, t, out4, &fb, &nb), QC_OK);
        ck_assert(fb == N && nb == 0);
        for (i = 0; i < N; ++i) {
            qc_from_euler(code, t + 3 * i, one);
            ck_assert(!memcmp(one, out4 + 4 * i, 32));
        }
        ck_assert_int_eq(qc_to_euler_n(N, code, q, out3, &fb, &nb), QC_OK);
        for (i = 0; i < N; ++i) {
            qc_to_euler(code, q + 4 * i, one, NULL);
            ck_assert(!memcmp(one, out3 + 3 * i, 24));
        }
        ck_assert_int_eq(qc_matrix_from_euler_n(N, code, t, out9, &fb, &nb), QC_OK);
        for (i = 0; i < N; ++i) {
            qc_matrix_from_euler(code, t + 3 * i, one);
            ck_assert(!memcmp(one, out9 + 9 * i, 72));
        }
        ck_assert_int_eq(qc_matrix_to_euler_n(N, code, R, out3, &fb, &nb), QC_OK);
        for (i = 0; i < N; ++i) {
            qc_matrix_to_euler(code, R + 9 * i, one, NULL);
            ck_assert(!memcmp(one, out3 + 3 * i, 24));
        }
    }
    /* bad elements: reported, untouched, the others computed */
    q[4 * 5] = NAN;
    q[4 * 9 + 1] *= 2.0;
    tk_fill(out3, 3 * N);
    ck_assert_int_eq(qc_to_euler_n(N, QC_EULER_INTRINSIC_ZYX, q, out3, &fb, &nb),
                     QC_ERR_NOT_FINITE);
    ck_assert(fb == 5 && nb == 2);
    ck_assert(tk_untouched(out3 + 15, 3) && tk_untouched(out3 + 27, 3) && !tk_untouched(out3, 3));
    ck_assert_ptr_nonnull(
        strstr(qc_last_error_message(), "qc_to_euler_n: element 5 (first of 2 failing)"));
    /* an unknown sequence fails every element */
    ck_assert_int_eq(qc_from_euler_n(N, 24, t, out4, &fb, &nb), QC_ERR_INVALID_ARGUMENT);
    ck_assert(fb == 0 && nb == N);
}
END_TEST

/* The batch forms on every dispatch path the CPU supports, for all 24 sequences: every element
 * bitwise the single call's (so the paths agree with each other), over inputs that the SIMD
 * kernels take and inputs they leave to the scalar core, mixed within blocks: random, at and near
 * gimbal lock, zero and -0 components or angles, tiny and huge angles, unit to ~1e-13 only. */
enum { NK = 203 };
static void kernel_inputs(int code, double *t, double *q, double *R) {
    static const double dist[] = {0.3, 1e-3, 0x1p-28, 0x1p-31, 1e-9, 1e-13, 1e-17, 0.0};
    static const double odd_t[][3] = {
        {0, 0, 0},       {-0.0, 0.5, -0.0}, {1e-300, 0.2, -1e-100}, {0x1p-291, -0x1p-289, 0x1p-290},
        {1e6, -3e5, 2e7}, {3e7, 1, -2},      {0x1p24, 0x1p25, -0x1p24}, {PI, -PI, PI / 2},
        {1e-20, 1e-10, 1e-5}};
    static const double odd_q[][4] = {{1, 0, 0, 0},  {0, 1, 0, 0},    {0, 0, -1, 0},
                                      {0, 0, 0, 1},  {0.5, -0.5, 0.5, -0.5},
                                      {0.6, -0.0, 0.8, 0}, {-0.0, 0.6, 0.0, -0.8},
                                      {1, 1e-200, 0, -1e-300}, {0.8, 0x1p-1070, 0.6, 0}};
    tk_rng r = {1000 + (unsigned)code};
    const double sing = proper(code) ? 0.0 : PI / 2;
    size_t i;
    for (i = 0; i < NK; ++i) {
        double *ti = t + 3 * i, *qi = q + 4 * i;
        const size_t kind = i % 4;
        random_angles(&r, code, ti);
        if (kind == 1) { /* near a singular value, either side */
            const double d = dist[(i / 4) % 8], sg = (i / 32) % 2 ? -1.0 : 1.0;
            ti[1] = proper(code) && ((i / 64) % 2) ? PI - d : sing + sg * d;
            if (proper(code) && !((i / 64) % 2)) ti[1] = d;
        } else if (kind == 2 && (i / 4) % 2 == 0) {
            memcpy(ti, odd_t[(i / 8) % 9], sizeof odd_t[0]);
        }
        ck_assert_int_eq(qc_from_euler(code, ti, qi), QC_OK);
        if (kind == 3 && (i / 4) % 2 == 0) {
            memcpy(qi, odd_q[(i / 8) % 9], sizeof odd_q[0]);
        } else if (kind == 3) { /* off unit by ~1e-13, or the other sign */
            int c;
            for (c = 0; c < 4; ++c) qi[c] *= (i / 8) % 2 ? 1.0 + 1e-13 : -1.0;
        }
        ck_assert_int_eq(qc_to_matrix(qi, R + 9 * i), QC_OK);
        if (kind == 2) R[9 * i + 1] += 1e-12; /* not quite orthogonal */
    }
}
START_TEST(test_batch_kernels_on_every_path) {
    static const char *const paths[] = {"portable", "avx2", "avx512"};
    static double t[3 * NK], q[4 * NK], R[9 * NK], o4[4 * NK], o3[3 * NK], o9[9 * NK];
    const char *saved = qc_batch_dispatch_name();
    double one[9];
    size_t fb, nb, i;
    int p, code, ok, ran = 0;
    for (p = 0; p < 3; ++p) {
        ck_assert_int_eq(qc_batch_dispatch_supported(paths[p], &ok), QC_OK);
        if (!ok) continue;
        ck_assert_int_eq(qc_batch_set_dispatch(paths[p]), QC_OK);
        ++ran;
        for (code = 0; code < 24; ++code) {
            kernel_inputs(code, t, q, R);
            ck_assert_int_eq(qc_from_euler_n(NK, code, t, o4, &fb, &nb), QC_OK);
            ck_assert_int_eq(qc_to_euler_n(NK, code, q, o3, &fb, &nb), QC_OK);
            for (i = 0; i < NK; ++i) {
                ck_assert_int_eq(qc_from_euler(code, t + 3 * i, one), QC_OK);
                if (memcmp(one, o4 + 4 * i, 32))
                    ck_abort_msg("%s from_euler code %d element %zu", paths[p], code, i);
                ck_assert_int_eq(qc_to_euler(code, q + 4 * i, one, NULL), QC_OK);
                if (memcmp(one, o3 + 3 * i, 24))
                    ck_abort_msg("%s to_euler code %d element %zu", paths[p], code, i);
            }
            ck_assert_int_eq(qc_matrix_from_euler_n(NK, code, t, o9, &fb, &nb), QC_OK);
            ck_assert_int_eq(qc_matrix_to_euler_n(NK, code, R, o3, &fb, &nb), QC_OK);
            for (i = 0; i < NK; ++i) {
                ck_assert_int_eq(qc_matrix_from_euler(code, t + 3 * i, one), QC_OK);
                if (memcmp(one, o9 + 9 * i, 72))
                    ck_abort_msg("%s matrix_from_euler code %d element %zu", paths[p], code, i);
                ck_assert_int_eq(qc_matrix_to_euler(code, R + 9 * i, one, NULL), QC_OK);
                if (memcmp(one, o3 + 3 * i, 24))
                    ck_abort_msg("%s matrix_to_euler code %d element %zu", paths[p], code, i);
            }
        }
        /* bad elements inside a block: statuses, counts, outputs untouched, neighbours kept */
        code = QC_EULER_EXTRINSIC_XZY;
        kernel_inputs(code, t, q, R);
        t[3 * 41 + 1] = INFINITY;
        t[3 * 42] = NAN;
        tk_fill(o4, 4 * NK);
        ck_assert_int_eq(qc_from_euler_n(NK, code, t, o4, &fb, &nb), QC_ERR_NOT_FINITE);
        ck_assert(fb == 41 && nb == 2);
        ck_assert(tk_untouched(o4 + 4 * 41, 8) && !tk_untouched(o4 + 4 * 40, 4) &&
                  !tk_untouched(o4 + 4 * 43, 4));
        tk_fill(o9, 9 * NK);
        ck_assert_int_eq(qc_matrix_from_euler_n(NK, code, t, o9, &fb, &nb), QC_ERR_NOT_FINITE);
        ck_assert(fb == 41 && nb == 2 && tk_untouched(o9 + 9 * 41, 18));
        for (i = 0; i < 4; ++i) q[4 * 50 + i] *= 1.01;
        tk_fill(o3, 3 * NK);
        ck_assert_int_eq(qc_to_euler_n(NK, code, q, o3, &fb, &nb), QC_ERR_NOT_UNIT);
        ck_assert(fb == 50 && nb == 1 && tk_untouched(o3 + 150, 3) && !tk_untouched(o3 + 147, 3));
        qc_to_euler(code, q + 4 * 51, one, NULL);
        ck_assert(!memcmp(one, o3 + 153, 24));
        R[9 * 60 + 4] = 3.0;
        tk_fill(o3, 3 * NK);
        ck_assert_int_eq(qc_matrix_to_euler_n(NK, code, R, o3, &fb, &nb), QC_ERR_NOT_ROTATION);
        ck_assert(fb == 60 && nb == 1 && tk_untouched(o3 + 180, 3) && !tk_untouched(o3 + 183, 3));
    }
    ck_assert_int_eq(qc_batch_set_dispatch(saved), QC_OK);
    printf("euler batch kernels: %d dispatch paths tested\n", ran);
}
END_TEST

START_TEST(test_errors) {
    const double t[3] = {0.1, 0.2, 0.3}, q[4] = {1, 0, 0, 0};
    double out[9];
    int32_t g = 7;
    tk_fill(out, 9);
    ck_assert_int_eq(qc_from_euler(-1, t, out), QC_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(qc_from_euler(24, t, out), QC_ERR_INVALID_ARGUMENT);
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "argument 'seq' = 24"));
    ck_assert_int_eq(qc_to_euler(3, q, out, NULL), QC_OK);
    ck_assert_int_eq(qc_angular_velocity_from_euler_rates(0, 2, t, t, out),
                     QC_ERR_INVALID_ARGUMENT);
    ck_assert_ptr_nonnull(strstr(qc_last_error_message(), "argument 'frame' = 2"));
    tk_fill(out, 9);
    ck_assert_int_eq(qc_to_euler(0, (const double[4]){1.5, 0, 0, 0}, out, &g), QC_ERR_NOT_UNIT);
    ck_assert(tk_untouched(out, 3) && g == 7);
}
END_TEST

int main(void) {
    Suite *s = suite_create("euler");
    TCase *tc = tcase_create("euler");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_definition_of_every_convention);
    tcase_add_test(tc, test_ranges_sign_and_round_trip);
    tcase_add_test(tc, test_gimbal_lock_convention);
    tcase_add_test(tc, test_jacobians_by_finite_differences);
    tcase_add_test(tc, test_rate_maps);
    tcase_add_test(tc, test_yaw_pitch_roll);
    tcase_add_test(tc, test_matrix_to_euler);
    tcase_add_test(tc, test_batches_match_single_calls);
    tcase_add_test(tc, test_batch_kernels_on_every_path);
    tcase_add_test(tc, test_errors);
    suite_add_tcase(s, tc);
    return tk_run_suite(s, 0);
}
