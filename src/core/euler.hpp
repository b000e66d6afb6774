// SPDX-License-Identifier: MIT
// Euler and Tait-Bryan angles: the 12 axis sequences, intrinsic or extrinsic (docs/euler.md).
// A sequence code c in [0, 24) names axes (n0, n1, n2) and angles (t0, t1, t2) in that order:
//   intrinsic (c < 12):  q = E_n0(t0) E_n1(t1) E_n2(t2)   (rotate about n0, then the new n1, ...)
//   extrinsic (c >= 12): q = E_n2(t2) E_n1(t1) E_n0(t0)   (rotate about the fixed n0 first)
// with E_a(t) = [cos(t/2), sin(t/2) e_a] (eq. 15). An intrinsic sequence is the extrinsic one of
// the reversed axes with the angles reversed.
#pragma once

#include <cmath>

#include "../lanes/trig.hpp"
#include "huge_trig.hpp"
#include "numerics.hpp"
#include "rotation.hpp"
#include "types.hpp"

namespace quatcalc {
namespace euler {

constexpr int kSequenceCount = 24;
// Gimbal lock: the middle angle within this many radians of its singular value (0 or pi for
// proper Euler sequences, +-pi/2 for Tait-Bryan ones). There the first and third angles are
// ill-conditioned (a change e of the rotation moves them by up to ~e / distance), the
// Jacobian of the angles and the rates from an angular velocity are refused (QC_ERR_DOMAIN).
constexpr double kGimbalTolerance = 1e-6;
// Below this ratio of the two component pairs' norms (distance ~ 2 ratio, 2^-60 rad) only the
// sum (or difference) of the first and third angles affects the rotation above 0.008 u: the
// third angle is then set to 0 (the convention), the first takes the whole turn.
constexpr double kLockSplit = 0x1p-61;

struct Sequence {
    int axis[3];  // axes of t0, t1, t2 (0 = x, 1 = y, 2 = z)
    bool extrinsic;
    bool proper;  // axis[0] == axis[2] (proper Euler); otherwise Tait-Bryan
};

inline bool valid_sequence(int code) { return code >= 0 && code < kSequenceCount; }

// Codes 0..11: XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ intrinsic; 12..23 the same
// axes extrinsic (quatcalc.h, QC_EULER_*).
inline Sequence sequence(int code) {
    static constexpr int kAxes[12][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0},
                                         {2, 0, 1}, {2, 1, 0}, {0, 1, 0}, {0, 2, 0},
                                         {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2}};
    const int* a = kAxes[code % 12];
    return {{a[0], a[1], a[2]}, code >= 12, a[0] == a[2]};
}

// sin and cos of x in double-double, no libm (trig.hpp while |x| <= 2^24, huge_trig.hpp beyond).
inline lanes::SinCos<lanes::Scalar> sin_cos(double x) { return sin_cos_any(x); }

// A quaternion with double-double components w, x, y, z.
struct QuatDD {
    DD c[4];
};

// E_a(t) = [cos(t/2), sin(t/2) e_a] (eq. 15); t/2 is exact.
inline QuatDD axis_quat(int axis, double angle) {
    const lanes::SinCos<lanes::Scalar> sc = sin_cos(0.5 * angle);
    QuatDD q{{sc.cos, {0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}}};
    q.c[1 + axis] = sc.sin;
    return q;
}

// Eq. 3 in double-double (every product and sum with error O(u^2)).
inline QuatDD mul(const QuatDD& p, const QuatDD& q) {
    auto m = [&](int a, int b) { return dd_mul(p.c[a], q.c[b]); };
    QuatDD r;
    r.c[0] = dd_sub(dd_sub(m(0, 0), m(1, 1)), dd_add(m(2, 2), m(3, 3)));
    r.c[1] = dd_add(dd_add(m(0, 1), m(1, 0)), dd_sub(m(2, 3), m(3, 2)));
    r.c[2] = dd_add(dd_sub(m(0, 2), m(1, 3)), dd_add(m(2, 0), m(3, 1)));
    r.c[3] = dd_add(dd_add(m(0, 3), m(1, 2)), dd_sub(m(3, 0), m(2, 1)));
    return r;
}

// The product of the sequence's three axis factors make(axis, angle) in its order: intrinsic
// F0 F1 F2, extrinsic F2 F1 F0 (for quaternions and matrices alike).
template <class Make>
inline auto sequence_product(int code, const Vec3& t, Make make) {
    const Sequence s = sequence(code);
    const auto f0 = make(s.axis[0], t[0]), f1 = make(s.axis[1], t[1]), f2 = make(s.axis[2], t[2]);
    return s.extrinsic ? mul(mul(f2, f1), f0) : mul(mul(f0, f1), f2);
}

// The quaternion of the angles t in sequence code: the three axis quaternions multiplied in
// double-double and each component rounded once (error <= 0.5 ulp + ~0.02 u per component).
inline Quat from_euler(int code, const Vec3& t) {
    const QuatDD q = sequence_product(code, t, axis_quat);
    return Quat(dd_round(q.c[0]), dd_round(q.c[1]), dd_round(q.c[2]), dd_round(q.c[3]));
}

// R_a(t), the rotation matrix about coordinate axis a, in double-double.
struct MatDD {
    DD m[3][3];
};
inline MatDD axis_matrix(int a, double angle) {
    const lanes::SinCos<lanes::Scalar> sc = sin_cos(angle);
    MatDD r;
    for (auto& row : r.m)
        for (DD& e : row) e = {0.0, 0.0};
    const int j = (a + 1) % 3, k = (a + 2) % 3;
    r.m[a][a] = {1.0, 0.0};
    r.m[j][j] = r.m[k][k] = sc.cos;
    r.m[j][k] = dd_neg(sc.sin);
    r.m[k][j] = sc.sin;
    return r;
}
inline MatDD mul(const MatDD& a, const MatDD& b) {
    MatDD r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            r.m[i][j] = dd_add(dd_add(dd_mul(a.m[i][0], b.m[0][j]), dd_mul(a.m[i][1], b.m[1][j])),
                               dd_mul(a.m[i][2], b.m[2][j]));
    return r;
}

// The rotation matrix of the angles: the three axis matrices (full angles) multiplied in
// double-double, each entry rounded once.
inline Mat3 matrix_from_euler(int code, const Vec3& t) {
    const MatDD r = sequence_product(code, t, axis_matrix);
    Mat3 R;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) R(i, j) = dd_round(r.m[i][j]);
    return R;
}

struct Angles {
    Vec3 t;           // t0, t1, t2 in the sequence's order
    double distance;  // of the middle angle from its singular value, radians
    bool gimbal;      // distance <= kGimbalTolerance
};

// The direct quaternion method (Bernardes and Viollet 2022), with every step that decides the
// first and third angles in double-double. For the extrinsic form (i, j, k) of the sequence,
// q = E_k(h3) E_j(h2) E_i(h1):
//   proper (k the third axis, e = Levi-Civita(i, j, k)): a = q0, b = qi, c = qj, d = e qk and
//     q = [cos(h2/2) cos(s), cos(h2/2) sin(s) e_i, sin(h2/2) cos(m) e_j, e sin(h2/2) sin(m) e_k],
//     s = (h1 + h3)/2, m = (h3 - h1)/2;
//   Tait-Bryan: the same after a 45 degree change of components, a = q0 - qj, b = qi + e qk,
//     c = qj + q0, d = e qk - qi (exact as double-doubles), with h2 offset by pi/2 and h3 by
//     the sign e.
// Then h2 = 2 atan2(|(c, d)|, |(a, b)|), s = atan2(b, a), m = atan2(d, c), h1 = s - m,
// h3 = s + m, all in double-double, wrapped to (-pi, pi] and rounded once. q is made canonical
// first, so q and -q give the same bits; every formula is invariant to the scale of q.
// Near a singularity every quantity keeps its relative accuracy (the component pairs are exact):
// the angles returned are those of the given q to ~1 u, and so reproduce it, at any distance.
inline Angles to_euler(int code, const Quat& q_in) {
    const Sequence s = sequence(code);
    const Quat q = canonical(q_in);
    int i = s.axis[0], j = s.axis[1], k = s.axis[2];
    if (!s.extrinsic) {
        i = s.axis[2];
        k = s.axis[0];
    }
    if (s.proper) k = 3 - i - j;
    const double e = (j - i + 3) % 3 == 1 ? 1.0 : -1.0;  // Levi-Civita of (i, j, k)
    const double c4[4] = {q.w, q.v.x(), q.v.y(), q.v.z()};
    const double q0 = c4[0], qi = c4[1 + i], qj = c4[1 + j], qk = e * c4[1 + k];
    DD a{q0, 0.0}, b{qi, 0.0}, c{qj, 0.0}, d{qk, 0.0};
    if (!s.proper) {
        a = two_sum(q0, -qj);
        b = two_sum(qi, qk);
        c = two_sum(qj, q0);
        d = two_sum(qk, -qi);
    }
    const DD nab = dd_hypot(a, b), ncd = dd_hypot(c, d);
    const DD half2 = dd_atan2(ncd, nab);
    DD h2{2.0 * half2.hi, 2.0 * half2.lo};
    const double lo = nab.hi < ncd.hi ? nab.hi : ncd.hi, hi = nab.hi < ncd.hi ? ncd.hi : nab.hi;
    Angles r;
    r.distance = 2.0 * std::atan2(lo, hi);
    r.gimbal = r.distance <= kGimbalTolerance;
    const DD zero{0.0, 0.0};
    DD h1, h3;
    if (ncd.hi <= kLockSplit * nab.hi) {  // h2 ~ 0: only h1 + h3 = 2 s counts
        const DD sp = dd_atan2(b, a);
        const DD two = dd_wrap_pi(DD{2.0 * sp.hi, 2.0 * sp.lo});
        h1 = s.extrinsic ? two : zero;
        h3 = s.extrinsic ? zero : two;
    } else if (nab.hi <= kLockSplit * ncd.hi) {  // h2 ~ pi: only h3 - h1 = 2 m counts
        const DD mp = dd_atan2(d, c);
        const DD two = DD{2.0 * mp.hi, 2.0 * mp.lo};
        h1 = s.extrinsic ? dd_wrap_pi(dd_neg(two)) : zero;
        h3 = s.extrinsic ? zero : dd_wrap_pi(two);
    } else {
        // Rounded together: the rotation depends most on h1 + h3 (h2 < pi/2) or h3 - h1 (all
        // of it at the singularity), and the two roundings of h1 and h3 would add up in it
        // (measured: 2.3 u in the round trip). So one angle is rounded first and the other is
        // formed from it and the exact 2 s or 2 m: that combination then carries one rounding.
        // First: an angle that is a double already (nothing moves into the other), else the one
        // of the larger magnitude (the combination then carries the smaller one's rounding).
        const DD sp = dd_atan2(b, a), mp = dd_atan2(d, c);
        h1 = dd_wrap_pi(dd_sub(sp, mp));
        h3 = dd_wrap_pi(dd_add(sp, mp));
        const bool sum = ncd.hi < nab.hi;
        const DD two{2.0 * (sum ? sp.hi : mp.hi), 2.0 * (sum ? sp.lo : mp.lo)};  // h3 +- h1
        const bool first1 = h1.lo == 0.0 || (h3.lo != 0.0 && std::fabs(h1.hi) >= std::fabs(h3.hi));
        if (first1) {
            h1 = DD{dd_round(h1), 0.0};
            h3 = dd_wrap_pi(sum ? dd_sub(two, h1) : dd_add(two, h1));
        } else {
            h3 = DD{dd_round(h3), 0.0};
            h1 = dd_wrap_pi(sum ? dd_sub(two, h3) : dd_sub(h3, two));
        }
    }
    if (!s.proper) {
        h2 = dd_sub(h2, kHalfPiDD);
        if (e < 0.0) h3 = dd_wrap_pi(dd_neg(h3));
    }
    // (+ 0.0: a zero angle is +0)
    const double t1 = dd_round(h1) + 0.0, t2 = dd_round(h2) + 0.0, t3 = dd_round(h3) + 0.0;
    r.t = s.extrinsic ? Vec3(t1, t2, t3) : Vec3(t3, t2, t1);
    return r;
}

// v rotated by angle about coordinate axis a (active).
inline Vec3 rotate_axis(int a, double angle, const Vec3& v) {
    const double c = std::cos(angle), sn = std::sin(angle);
    const int j = (a + 1) % 3, k = (a + 2) % 3;
    Vec3 r = v;
    r[j] = c * v[j] - sn * v[k];
    r[k] = sn * v[j] + c * v[k];
    return r;
}

// M with omega = M tdot for the angular velocity of q(t) = from_euler(code, t(t)): body frame
// (frame 0, eq. 41's omega) or world frame (frame 1, R(q) omega). For the intrinsic sequence
// q = E_a0(u0) E_a1(u1) E_a2(u2) the columns are, body: R_a2(u2)^T R_a1(u1)^T e_a0,
// R_a2(u2)^T e_a1, e_a2; world: e_a0, R_a0(u0) e_a1, R_a0(u0) R_a1(u1) e_a2. An extrinsic
// sequence is the intrinsic one of the reversed axes and angles. The body-frame M is also the
// Jacobian of from_euler in eq. 67's convention: q(t + d) (-) q(t) = M d + O(|d|^2).
inline Mat3 rate_matrix(int code, const Vec3& t, bool world) {
    const Sequence s = sequence(code);
    int a[3] = {s.axis[0], s.axis[1], s.axis[2]};
    double u[3] = {t[0], t[1], t[2]};
    if (s.extrinsic) {
        a[0] = s.axis[2];
        a[2] = s.axis[0];
        u[0] = t[2];
        u[2] = t[0];
    }
    const Vec3 e0 = Vec3::Unit(a[0]), e1 = Vec3::Unit(a[1]), e2 = Vec3::Unit(a[2]);
    Vec3 col[3];
    if (world) {
        col[0] = e0;
        col[1] = rotate_axis(a[0], u[0], e1);
        col[2] = rotate_axis(a[0], u[0], rotate_axis(a[1], u[1], e2));
    } else {
        col[0] = rotate_axis(a[2], -u[2], rotate_axis(a[1], -u[1], e0));
        col[1] = rotate_axis(a[2], -u[2], e1);
        col[2] = e2;
    }
    Mat3 M;
    for (int n = 0; n < 3; ++n) M.col(s.extrinsic ? 2 - n : n) = col[n];
    return M;
}

// Whether the angles t are at gimbal lock: |det M| = |sin t1| (proper) or |cos t1|
// (Tait-Bryan) within kGimbalTolerance of 0.
inline bool angles_at_gimbal(int code, const Vec3& t) {
    const double m = sequence(code).proper ? std::sin(t[1]) : std::cos(t[1]);
    return !(std::fabs(m) > kGimbalTolerance);
}

// M^-1 by cofactors (rows c1 x c2, c2 x c0, c0 x c1 over det), for M away from gimbal lock.
inline Mat3 inverse_by_columns(const Mat3& M) {
    const Vec3 c0 = M.col(0), c1 = M.col(1), c2 = M.col(2);
    const double det = c0.dot(c1.cross(c2));
    Mat3 r;
    r.row(0) = c1.cross(c2) / det;
    r.row(1) = c2.cross(c0) / det;
    r.row(2) = c0.cross(c1) / det;
    return r;
}

}  // namespace euler
}  // namespace quatcalc
