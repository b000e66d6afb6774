// Rotations as unit quaternions, eq. 8-17 of the notes, and the maps between the group and its
// tangent space (rotation vectors). Functions here take unit quaternions; where a formula is
// invariant to the scale of q it is written that way, so that a slightly non-unit input gives
// the result of q/|q| without an explicit (and rounding) normalisation.
#pragma once

#include <cmath>

#include "algebra.hpp"
#include "numerics.hpp"
#include "types.hpp"

namespace quatcalc {

// q with w >= 0; at w == 0 the first non-zero vector component positive. Makes every
// shortest-branch result independent of the sign of q.
inline Quat canonical(const Quat& q) {
    bool flip;
    if (q.w != 0.0) {
        flip = q.w < 0.0;
    } else if (q.v.x() != 0.0) {
        flip = q.v.x() < 0.0;
    } else if (q.v.y() != 0.0) {
        flip = q.v.y() < 0.0;
    } else {
        flip = q.v.z() < 0.0;
    }
    return flip ? -q : q;
}

// Exp(v) = exp(v/2) = [cos(theta/2), sin(theta/2)/theta v] (eq. 13, 15).
inline Quat expmap(const Vec3& v) {
    const double theta = norm(v);
    const double h = 0.5 * theta;
    // sin(h)/theta is accurate for any theta > 0: sin is within an ulp and the quotient rounds
    // once. theta == 0 takes the limit 1/2.
    const double s = theta == 0.0 ? 0.5 : std::sin(h) / theta;
    return Quat(std::cos(h), s * v);
}

// Log(q): rotation vector, shortest branch (theta in [0, pi]). Scale invariant in q.
inline Vec3 logmap(const Quat& q_in) {
    const Quat q = canonical(q_in);
    const double nv = norm(q.v);
    if (nv == 0.0) return Vec3::Zero();
    const double theta = 2.0 * std::atan2(nv, q.w);
    return q.v * (theta / nv);
}

// Eq. 15: rotation by angle about axis (any non-zero length).
inline Quat from_axis_angle(const Vec3& axis, double angle) {
    const double h = 0.5 * angle;
    return Quat(std::cos(h), (axis / norm(axis)) * std::sin(h));
}

// Inverse of eq. 15 on the shortest branch: angle in [0, pi], unit axis ([1, 0, 0] at the
// identity). Scale invariant in q.
inline void to_axis_angle(const Quat& q_in, Vec3& axis, double& angle) {
    const Quat q = canonical(q_in);
    const double nv = norm(q.v);
    axis = nv == 0.0 ? Vec3(1.0, 0.0, 0.0) : Vec3(q.v / nv);
    angle = 2.0 * std::atan2(nv, q.w);
}

// Eq. 16, written with s = 2/|q|^2 so that it is R(q/|q|) for any non-zero q.
inline Mat3 to_matrix(const Quat& q) {
    const double w = q.w, x = q.v.x(), y = q.v.y(), z = q.v.z();
    const double s = 2.0 / (w * w + x * x + y * y + z * z);
    const double xx = s * x * x, yy = s * y * y, zz = s * z * z;
    const double xy = s * x * y, xz = s * x * z, yz = s * y * z;
    const double wx = s * w * x, wy = s * w * y, wz = s * w * z;
    Mat3 R;
    R << 1.0 - (yy + zz), xy - wz, xz + wy,
         xy + wz, 1.0 - (xx + zz), yz - wx,
         xz - wy, yz + wx, 1.0 - (xx + yy);
    return R;
}

// Shepperd's method: build q from the largest of 4 q0^2, 4 q1^2, 4 q2^2, 4 q3^2, so that the
// square root is never taken of a cancelled small number. Result canonical, unit.
inline Quat from_matrix(const Mat3& R) {
    const double t = R(0, 0) + R(1, 1) + R(2, 2);
    Quat q;
    if (t >= R(0, 0) && t >= R(1, 1) && t >= R(2, 2)) {
        const double r = std::sqrt(1.0 + t);
        const double s = 0.5 / r;
        q = Quat(0.5 * r, (R(2, 1) - R(1, 2)) * s, (R(0, 2) - R(2, 0)) * s, (R(1, 0) - R(0, 1)) * s);
    } else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2)) {
        const double r = std::sqrt(1.0 + R(0, 0) - R(1, 1) - R(2, 2));
        const double s = 0.5 / r;
        q = Quat((R(2, 1) - R(1, 2)) * s, 0.5 * r, (R(0, 1) + R(1, 0)) * s, (R(0, 2) + R(2, 0)) * s);
    } else if (R(1, 1) >= R(2, 2)) {
        const double r = std::sqrt(1.0 - R(0, 0) + R(1, 1) - R(2, 2));
        const double s = 0.5 / r;
        q = Quat((R(0, 2) - R(2, 0)) * s, (R(0, 1) + R(1, 0)) * s, 0.5 * r, (R(1, 2) + R(2, 1)) * s);
    } else {
        const double r = std::sqrt(1.0 - R(0, 0) - R(1, 1) + R(2, 2));
        const double s = 0.5 / r;
        q = Quat((R(1, 0) - R(0, 1)) * s, (R(0, 2) + R(2, 0)) * s, (R(1, 2) + R(2, 1)) * s, 0.5 * r);
    }
    return canonical(normalized(q));
}

// Eq. 17: R(q) v = q v q^-1, as v + w t + qv x t with t = 2/|q|^2 (qv x v).
inline Vec3 rotate(const Quat& q, const Vec3& v) {
    const double s = 2.0 / (q.w * q.w + q.v.squaredNorm());
    const Vec3 t = s * q.v.cross(v);
    return v + q.w * t + q.v.cross(t);
}

inline Vec3 rotate_inverse(const Quat& q, const Vec3& v) { return rotate(conjugate(q), v); }

// The angle of q^-1 p in [0, pi], same for either sign of q and p. Scale invariant.
inline double angular_distance(const Quat& q, const Quat& p) {
    const Quat d = compose(conjugate(q), p);
    return 2.0 * std::atan2(norm(d.v), std::fabs(d.w));
}

}  // namespace quatcalc
