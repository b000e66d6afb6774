// SPDX-License-Identifier: MIT
// Bridges between the tangent-space calculus and the four raw components of a quaternion:
// the 4x3 / 3x4 Jacobians of (+) and (-) at the origin of the chart (what Ceres-style
// manifolds call PlusJacobian / MinusJacobian), and the ordinary 4x4 derivatives of the
// general-quaternion functions of eq. 3-7 (compose, log, exp, pow) with respect to their raw
// components. All matrices row-major. Derivations: docs/raw.md.
#pragma once

#include <cmath>

#include "algebra.hpp"
#include "numerics.hpp"
#include "types.hpp"

namespace quatcalc {

using Mat43 = Eigen::Matrix<double, 4, 3, Eigen::RowMajor>;
using Mat34 = Eigen::Matrix<double, 3, 4, Eigen::RowMajor>;

// 4x4 matrices of left and right multiplication (eq. 3): q p = L(q) p = Rm(p) q, with
//   L(q)  = [[q0, -qv^T], [qv, q0 I + [qv x]]],   Rm(p) = [[p0, -pv^T], [pv, p0 I - [pv x]]].
inline Mat4 left_product_matrix(const Quat& q) {
    Mat4 m;
    m(0, 0) = q.w;
    m.block<1, 3>(0, 1) = -q.v.transpose();
    m.block<3, 1>(1, 0) = q.v;
    m.block<3, 3>(1, 1) = q.w * Mat3::Identity() + hat(q.v);
    return m;
}
inline Mat4 right_product_matrix(const Quat& p) {
    Mat4 m;
    m(0, 0) = p.w;
    m.block<1, 3>(0, 1) = -p.v.transpose();
    m.block<3, 1>(1, 0) = p.v;
    m.block<3, 3>(1, 1) = p.w * Mat3::Identity() - hat(p.v);
    return m;
}

// d/dd (q (+) d) at d = 0 for unit q: q Exp(d) = q [1, d/2] + O(|d|^2) (eq. 32, 13), so the
// derivative is the last three columns of L(q)/2:  1/2 [[-qv^T], [q0 I + [qv x]]].
// q is taken as q/|q| (the rule for rotations), here and in raw_minus_jacobian.
inline Mat43 raw_plus_jacobian(const Quat& q) {
    return 0.5 * left_product_matrix(normalized(q)).rightCols<3>();
}

// d/dx (x (-) q) = d/dx Log(q^-1 x) at x = q, for unit q (eq. 33). With x = q + e,
// q^-1 x = 1 + q* e and Log(1 + f) = 2 f_v + O(|f|^2), so the derivative is twice the vector
// rows of L(q*):  2 [-qv | q0 I - [qv x]]. It annihilates q (Log is scale invariant) and is
// the left inverse of raw_plus_jacobian: raw_minus_jacobian(q) raw_plus_jacobian(q) = I.
inline Mat34 raw_minus_jacobian(const Quat& q) {
    return 2.0 * left_product_matrix(conjugate(normalized(q))).bottomRows<3>();
}

// d log q / dq for q != 0, log q = [log|q|, qv theta/s], s = |qv|, theta = atan2(s, q0),
// n = |q|, u = qv/s (eq. 5):
//   row 0:        q^T / n^2                       (d log|q|)
//   rows 1-3:     [ -qv/n^2 | g I + (q0/n^2 - g) u u^T ],   g = theta/s
// (the vector part changes by q0/n^2 along u and by g across it). Limit s -> 0 with q0 > 0:
// g -> 1/q0 and q0/n^2 -> 1/q0, so the block is I/q0 and the whole matrix is I/q0.
// For s = 0, q0 < 0 (the negative real axis, the branch cut of eq. 5) log is discontinuous:
// the caller must reject it (raw_log_differentiable). Near the cut g ~ pi/s grows without bound.
inline bool raw_log_differentiable(const Quat& q) { return !(q.v.isZero(0.0) && q.w <= 0.0); }

inline Mat4 raw_jacobian_log(const Quat& q) {
    const double n = norm(q);
    const double s = norm(q.v);
    // q_i/n^2 as (q_i/n)/n: no overflow or underflow of n^2 for extreme |q|.
    const double w_n2 = (q.w / n) / n;
    const Vec3 v_n2 = (q.v / n) / n;
    Mat4 J;
    J(0, 0) = w_n2;
    J.block<1, 3>(0, 1) = v_n2.transpose();
    J.block<3, 1>(1, 0) = -v_n2;
    if (s == 0.0) {
        J.block<3, 3>(1, 1) = (1.0 / q.w) * Mat3::Identity();  // the limit above (q0 > 0)
    } else {
        // g = atan2(s, q0)/s; for q0 > 0 and x = s/q0 < 1e-4 by atan(x)/x = 1 - x^2/3 + x^4/5
        // (next term x^6/7 < 2^-80), so that a subnormal s does not spoil atan2's quotient.
        // (x only where q0 > s: s/q0 for a subnormal q0 would overflow)
        const double x = q.w > s ? s / q.w : 1.0;
        const double g = x < 1e-4 ? (1.0 + x * x * (-1.0 / 3 + x * x * (1.0 / 5))) / q.w
                                  : std::atan2(s, q.w) / s;
        const Vec3 u = q.v / s;
        J.block<3, 3>(1, 1) = g * Mat3::Identity() + (w_n2 - g) * (u * u.transpose());
    }
    return J;
}

// sinc(s) = sin(s)/s and m(s) = cos s - sinc s, the coefficients of d exp / dq. Below
// s = 0.125 m is cancelled, so it is taken as s^2 c(s) with the Taylor series
// c = (cos s - sinc s)/s^2 = sum_k (-1)^k 2k/(2k+1)! s^(2k-2); the first neglected terms are
// below 2^-60 relative there (12/13! s^10 / (1/3) ~ 5e-18 for c, s^12/13! for sinc).
struct ExpRawCoefficients {
    double sinc, c;  // c: the small-s series (s < 0.125) or m(s) itself (s >= 0.125)
    bool series;
};
inline ExpRawCoefficients exp_raw_coefficients(double s) {
    const double s2 = s * s;
    if (s < 0.125) {
        const double sinc =
            1.0 + s2 * (-1.0 / 6 +
                        s2 * (1.0 / 120 +
                              s2 * (-1.0 / 5040 + s2 * (1.0 / 362880 + s2 * (-1.0 / 39916800)))));
        const double c =
            -1.0 / 3 +
            s2 * (1.0 / 30 + s2 * (-1.0 / 840 + s2 * (1.0 / 45360 + s2 * (-1.0 / 3991680))));
        return {sinc, c, true};
    }
    const double sinc = std::sin(s) / s;
    return {sinc, std::cos(s) - sinc, false};
}

// d exp q / dq, exp q = e^q0 [cos s, sinc(s) qv] (eq. 6), u = qv/s:
//   column 0:   exp q                                      (d/dq0 = exp q)
//   row 0:      -e^q0 sinc(s) qv^T                          (d cos s/dqv = -sin s u)
//   block:      e^q0 (sinc(s) I + (cos s - sinc s) u u^T)   (radial: cos s, across: sinc s)
// Entire function: no singular point; at qv = 0 the matrix is e^q0 I. Written with u u^T
// (not qv qv^T / s^2) above the series range so that huge |qv| does not overflow.
inline Mat4 raw_jacobian_exp(const Quat& q) {
    const double s = norm(q.v);
    const double e = std::exp(q.w);
    const ExpRawCoefficients k = exp_raw_coefficients(s);
    Mat3 radial;
    if (k.series) {
        radial = k.c * (q.v * q.v.transpose());
    } else {
        const Vec3 u = q.v / s;
        radial = k.c * (u * u.transpose());
    }
    Mat4 J;
    const Quat ex = exp(q);
    J(0, 0) = ex.w;
    J.block<3, 1>(1, 0) = ex.v;
    J.block<1, 3>(0, 1) = -(e * k.sinc) * q.v.transpose();
    J.block<3, 3>(1, 1) = e * (k.sinc * Mat3::Identity() + radial);
    return J;
}

// q^t = exp(t log q) (eq. 7): by the chain rule d/dq = t Jexp(t log q) Jlog(q) and
// d/dt = Jexp(t log q) log q. Same domain as raw_jacobian_log.
struct PowRawJacobians {
    Mat4 J_q;
    Vec4 d_t;
};
inline PowRawJacobians raw_jacobian_pow(const Quat& q, double t) {
    const Quat l = log(q);
    const Mat4 Je = raw_jacobian_exp(l * t);
    PowRawJacobians r;
    r.J_q = t * (Je * raw_jacobian_log(q));
    r.d_t = Je * Vec4(l.w, l.v.x(), l.v.y(), l.v.z());
    return r;
}

}  // namespace quatcalc
