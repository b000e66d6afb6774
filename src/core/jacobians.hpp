// SPDX-License-Identifier: MIT
// Jacobians on SO(3) in the convention of eq. 67: f(q (+) d) (-) f(q) = J d + O(|d|^2), plain
// differences for vector-valued f. The right Jacobian of Exp and its inverse carry the series;
// everything else is built from them and R(q) with the plain chain rule (eq. 83-85); the
// formulas beyond the notes are in docs/jacobians.md.
//
// Every operation X has X_j(inputs, J pointers...) returning the value and writing the
// Jacobians whose pointer is non-null (shared intermediates computed once).
// The arithmetic of J_r, J_r^-1 and of the value-and-Jacobian forms is lanes' (width 1, the
// same source as the batch kernels); these adaptors add the angles beyond kTrigMax.
#pragma once

#include <cmath>

#include "../lanes/jacobians.hpp"
#include "circle.hpp"
#include "numerics.hpp"
#include "rotation.hpp"
#include "types.hpp"

namespace quatcalc {

// J_r^-1 is singular where |v| = 2 pi k, k >= 1 (J_r has a zero eigenvalue pair there). True
// within a relative 1e-12 of such a point, where ||J_r^-1|| ~ |v|/| |v| - 2 pi k | > 1e12 and
// carries no meaningful digits for the caller. Hence also for every |v| > ~3e12, where the
// multiples of 2 pi are closer together than 2e-12 |v|.
inline bool log_coefficient_singular(double t) {
    // (std::round, not nearbyint: independent of the rounding mode; at a tie both neighbours
    // are pi away, not singular)
    const double k = std::round(t / (2.0 * kPi));
    return k >= 1.0 && std::fabs(t - 2.0 * kPi * k) <= 1e-12 * t;
}

// The coefficients a, b of J_r = I - a [v x] + b [v x]^2 and c of J_r^-1 = I + [v x]/2 +
// c [v x]^2 at the angle t (+ tl), for the time area's formulas built on them (beyond kTrigMax
// by libm's closed forms).
struct ExpCoefficients {
    double a, b;
};
inline ExpCoefficients exp_coefficients(double t) {
    if (!(t <= lanes::kTrigMax))
        return {(1.0 - std::cos(t)) / (t * t), (t - std::sin(t)) / (t * t * t)};
    const lanes::SeriesCoefficients<Scalar> k = lanes::exp_coefficients<Scalar>(DD{t, 0.0});
    return {-k.p, k.c};
}
inline double log_coefficient(double t, double tl) {
    if (!(t <= lanes::kTrigMax)) return 1.0 / (t * t) - 0.5 / (t * std::tan(0.5 * t));
    return lanes::log_coefficients<Scalar>(DD{t, tl}).c;
}

// Beyond kTrigMax (where lanes' sin and cos stop) the same matrices from the unit axis
// u = v/t, J = diag I + (c t^2) u u^T + (p t) [u x], with libm's sin and cos (t mod 2 pi is lost
// in t's rounding there anyway) and no overflow of c v v^T.
inline Mat3 so3_series_axis(const Vec3& v, double t, double pt, double ct2, double diag) {
    const Vec3 u = v / t;
    Mat3 J;
    lanes::so3_series_matrix<Scalar>(u.data(), {pt, ct2, diag, 0.0}, J.data());
    return J;
}

inline Mat3 right_jacobian(const Vec3& v) {
    const Angle g = angle_of(v);
    if (!(g.t <= lanes::kTrigMax)) {
        const double t = g.t, d = std::sin(t) / t;
        return so3_series_axis(v, t, -(1.0 - std::cos(t)) / t, 1.0 - d, d);
    }
    Mat3 J;
    lanes::right_jacobian<Scalar>(v.data(), DD{g.t, g.tl}, J.data());
    return J;
}
// J_l(v) = J_r(-v) = J_r(v)^T = R(Exp v) J_r(v).
inline Mat3 left_jacobian(const Vec3& v) { return right_jacobian(-v); }

inline Mat3 right_jacobian_inverse(const Vec3& v) {
    const Angle g = angle_of(v);
    if (!(g.t <= lanes::kTrigMax)) {
        const double t = g.t, h = 0.5 * t, d = h * std::cos(h) / std::sin(h);
        return so3_series_axis(v, t, 0.5 * t, 1.0 - d, d);
    }
    Mat3 J;
    lanes::right_jacobian_inverse<Scalar>(v.data(), DD{g.t, g.tl}, J.data());
    return J;
}
inline Mat3 left_jacobian_inverse(const Vec3& v) { return right_jacobian_inverse(-v); }

// vee of the skew part (M - M^T)/2: the exact inverse of hat on skew matrices, and the
// nearest skew matrix's vector otherwise.
inline Vec3 vee_skew(const Mat3& m) {
    return Vec3(0.5 * (m(2, 1) - m(1, 2)), 0.5 * (m(0, 2) - m(2, 0)), 0.5 * (m(1, 0) - m(0, 1)));
}

// ---- Jacobians of the operations ------------------------------------------------------------

// q1 q2 (eq. 74-75): J_q1 = R(q2)^T, J_q2 = I.
inline Quat compose_j(const Quat& q1, const Quat& q2, Mat3* J1, Mat3* J2) {
    if (J1) *J1 = to_matrix(q2).transpose();
    if (J2) *J2 = Mat3::Identity();
    return compose(q1, q2);
}
// q^-1 (eq. 80): J = -R(q).
inline Quat inverse_j(const Quat& q, Mat3* J) {
    if (J) *J = -to_matrix(q);
    return conjugate(q);
}
// q1^-1 q2 (eq. 82, 85): J_q1 = -R(q1^-1 q2)^T, J_q2 = I.
inline Quat between_j(const Quat& q1, const Quat& q2, Mat3* J1, Mat3* J2) {
    const Quat b = between(q1, q2);
    if (J1) *J1 = -to_matrix(b).transpose();
    if (J2) *J2 = Mat3::Identity();
    return b;
}
// R(q) v: J_q = -R [v x] (lanes::minus_r_hat), J_v = R.
inline Vec3 rotate_j(const Quat& q, const Vec3& v, Mat3* Jq, Mat3* Jv) {
    if (Jq || Jv) {
        const Mat3 R = to_matrix(q);
        if (Jq) lanes::minus_r_hat<Scalar>(R.data(), v.data(), Jq->data());
        if (Jv) *Jv = R;
    }
    return rotate(q, v);
}
// R(q)^T v: J_q = [(R^T v) x], J_v = R^T.
inline Vec3 rotate_inverse_j(const Quat& q, const Vec3& v, Mat3* Jq, Mat3* Jv) {
    const Vec3 r = rotate_inverse(q, v);
    if (Jq) *Jq = hat(r);
    if (Jv) *Jv = to_matrix(q).transpose();
    return r;
}
// Exp(v): J = J_r(v).
inline Quat expmap_j(const Vec3& v, Mat3* J) {
    if (J) *J = right_jacobian(v);
    return expmap(v);
}
// Log(q): J = J_r^-1(Log q) (|Log q| <= pi: never singular).
inline Vec3 logmap_j(const Quat& q, Mat3* J) {
    const Vec3 v = logmap(q);
    if (J) *J = right_jacobian_inverse(v);
    return v;
}
// q (+) v = q Exp(v): J_q = R(Exp v)^T, J_v = J_r(v).
inline Quat boxplus_j(const Quat& q, const Vec3& v, Mat3* Jq, Mat3* Jv) {
    const Quat e = expmap(v);
    if (Jq) *Jq = to_matrix(e).transpose();
    if (Jv) *Jv = right_jacobian(v);
    return compose(q, e);
}
// d = q (-) p = Log(p^-1 q): J_q = J_r^-1(d), J_p = -J_l^-1(d).
inline Vec3 boxminus_j(const Quat& q, const Quat& p, Mat3* Jq, Mat3* Jp) {
    const Vec3 d = boxminus(q, p);
    if (Jq) *Jq = right_jacobian_inverse(d);
    if (Jp) *Jp = -left_jacobian_inverse(d);  // (bitwise -J_q^T)
    return d;
}
// q(eta) = q1 Exp(eta d), d = q2 (-) q1 (eq. 35):
//   J_q1 = R(Exp(eta d))^T - eta J_r(eta d) J_l^-1(d),  J_q2 = eta J_r(eta d) J_r^-1(d),
//   d/deta = d (the geodesic's constant body rate).
inline Quat slerp_j(const Quat& q1, const Quat& q2, double eta, Mat3* J1, Mat3* J2, Vec3* deta) {
    const Vec3 d = boxminus(q2, q1);
    if (J1 || J2) {
        const Vec3 w = eta * d;
        const Mat3 R = to_matrix(expmap(w)), Jr = right_jacobian(w), Ri = right_jacobian_inverse(d);
        Mat3 A, B;
        lanes::slerp_jacobians<Scalar>(R.data(), Jr.data(), Ri.data(), eta, A.data(), B.data());
        if (J1) *J1 = A;
        if (J2) *J2 = B;
    }
    if (deta) *deta = d;
    return slerp_given(q1, q2, eta, d);
}
// q^t = Exp(t v), v = Log q (eq. 14): J_q = t J_r(t v) J_r^-1(v), d/dt = v.
inline Quat pow_unit_j(const Quat& q, double t, Mat3* Jq, Vec3* dt) {
    const Vec3 v = logmap(q);
    const Vec3 tv = t * v;
    if (Jq) {
        const Mat3 Jr = right_jacobian(tv), Ri = right_jacobian_inverse(v);
        lanes::mul3<Scalar>(t, Jr.data(), Ri.data(), Jq->data());
    }
    if (dt) *dt = v;
    return expmap(tv);
}

}  // namespace quatcalc
