// SPDX-License-Identifier: MIT
// Euler and Tait-Bryan angles: the 12 axis sequences, intrinsic or extrinsic (docs/euler.md).
// A sequence code c in [0, 24) names axes (n0, n1, n2) and angles (t0, t1, t2) in that order:
//   intrinsic (c < 12):  q = E_n0(t0) E_n1(t1) E_n2(t2)   (rotate about n0, then the new n1, ...)
//   extrinsic (c >= 12): q = E_n2(t2) E_n1(t1) E_n0(t0)   (rotate about the fixed n0 first)
// with E_a(t) = [cos(t/2), sin(t/2) e_a] (eq. 15). An intrinsic sequence is the extrinsic one of
// the reversed axes with the angles reversed.
#pragma once

#include <cmath>

#include "../lanes/euler.hpp"
#include "../lanes/trig.hpp"
#include "huge_trig.hpp"
#include "numerics.hpp"
#include "rotation.hpp"
#include "types.hpp"

namespace quatcalc {
namespace euler {

constexpr int kSequenceCount = lanes::kEulerSequences;
// Gimbal lock: the middle angle within this many radians of its singular value (0 or pi for
// proper Euler sequences, +-pi/2 for Tait-Bryan ones). There the first and third angles are
// ill-conditioned (a change e of the rotation moves them by up to ~e / distance), the
// Jacobian of the angles and the rates from an angular velocity are refused (QC_ERR_DOMAIN).
constexpr double kGimbalTolerance = 1e-6;
// Below this ratio of the two component pairs' norms (distance ~ 2 ratio, 2^-60 rad) only the
// sum (or difference) of the first and third angles affects the rotation above 0.008 u: the
// third angle is then set to 0 (the convention), the first takes the whole turn.
constexpr double kLockSplit = 0x1p-61;

// axis[3], extrinsic, proper, and the direct method's extrinsic form (i, j, k) with its sign e.
using Sequence = lanes::EulerSeq;

inline bool valid_sequence(int code) { return code >= 0 && code < kSequenceCount; }

// Codes 0..11: XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ intrinsic; 12..23 the same
// axes extrinsic (quatcalc.h, QC_EULER_*).
inline Sequence sequence(int code) { return lanes::euler_seq<lanes::Scalar>(code); }

// sin and cos of x in double-double, no libm (trig.hpp while |x| <= 2^24, huge_trig.hpp beyond).
inline lanes::SinCos<lanes::Scalar> sin_cos(double x) { return sin_cos_any(x); }

using QuatDD = lanes::QuatDDv<lanes::Scalar>;
using MatDD = lanes::MatDDv<lanes::Scalar>;

// The quaternion of the angles t in sequence code: the three axis quaternions E_a(t/2) (eq. 15;
// t/2 is exact) multiplied in double-double (eq. 3) and each component rounded once (error
// <= 0.5 ulp + ~0.02 u per component).
inline Quat from_euler(int code, const Vec3& t) {
    const QuatDD q = lanes::euler_product<lanes::Scalar>(sequence(code), [&](int axis, int n) {
        return lanes::euler_axis_quat<lanes::Scalar>(axis, sin_cos(0.5 * t[n]));
    });
    return Quat(dd_round(q.c[0]), dd_round(q.c[1]), dd_round(q.c[2]), dd_round(q.c[3]));
}

// The rotation matrix of the angles: the three axis matrices R_a(t) (full angles) multiplied
// in double-double, each entry rounded once.
inline Mat3 matrix_from_euler(int code, const Vec3& t) {
    const MatDD r = lanes::euler_product<lanes::Scalar>(sequence(code), [&](int axis, int n) {
        return lanes::euler_axis_matrix<lanes::Scalar>(axis, sin_cos(t[n]));
    });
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
    const double qc[4] = {q_in.w, q_in.v.x(), q_in.v.y(), q_in.v.z()};
    DD p[4];
    lanes::euler_pairs<Scalar>(s, qc, p);
    const DD &a = p[0], &b = p[1], &c = p[2], &d = p[3];
    const DD nab = dd_hypot(a, b), ncd = dd_hypot(c, d);
    const DD half2 = dd_atan2(ncd, nab);
    const DD h2{2.0 * half2.hi, 2.0 * half2.lo};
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
        lanes::euler_split<Scalar>(dd_atan2(b, a), dd_atan2(d, c), ncd.hi < nab.hi, h1, h3);
    }
    double t[3];
    lanes::euler_finish<Scalar>(s, h1, h2, h3, t);
    r.t = Vec3(t[0], t[1], t[2]);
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
