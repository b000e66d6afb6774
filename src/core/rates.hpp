// SPDX-License-Identifier: MIT
// Derivative rules over time (section 4.1, eq. 39-65): how body-frame angular velocities
// (omega = d/dt q, eq. 41) map through composition, inversion, difference and (-), and the
// conversions between a body rate, the raw quaternion derivative qdot and the world-frame rate.
// All quaternions are unit (rotations). Derivations: docs/rates.md.
#pragma once

#include "algebra.hpp"
#include "circle.hpp"
#include "jacobians.hpp"
#include "rotation.hpp"
#include "types.hpp"

namespace quatcalc {

// Eq. 52: d/dt (q1 q2) = q2^-1 omega1 q2 + omega2 = R(q2)^T omega1 + omega2.
inline Vec3 rate_compose(const Quat& q2, const Vec3& omega1, const Vec3& omega2) {
    return rotate_inverse(q2, omega1) + omega2;
}

// Eq. 56: d/dt (q^-1) = -q omega q^-1 = -R(q) omega.
inline Vec3 rate_inverse(const Quat& q, const Vec3& omega) { return -rotate(q, omega); }

// Eq. 58: d/dt (q1^-1 q2) = omega2 - R(q1^-1 q2)^T omega1 (eq. 52 applied to q1^-1 and q2,
// with eq. 56 for q1^-1).
inline Vec3 rate_between(const Quat& q1, const Quat& q2, const Vec3& omega1, const Vec3& omega2) {
    return rate_compose(q2, rate_inverse(q1, omega1), omega2);
}

// Eq. 60-65: the body rate of 1 (+) (q (-) p) = Exp(Log(p^-1 q)) = +-p^-1 q, where q has body
// rate omega_q and p has omega_p. Both signs have the same body rate, so it is eq. 58's rate
// (eq. 64) with q1 = p, q2 = q. Argument order as in boxminus(q, p) = q (-) p.
inline Vec3 rate_boxminus_group(const Quat& q, const Quat& p, const Vec3& omega_q,
                                const Vec3& omega_p) {
    return rate_between(p, q, omega_p, omega_q);
}

// The plain time derivative of the tangent vector d(t) = q (-) p = Log(p^-1 q) (eq. 59).
// Exp(d) = +-p^-1 q and the body rate of Exp(d(t)) is J_r(d) d/dt d (the defining property of
// the right Jacobian, eq. 67), so d/dt d = J_r^-1(d) omega_rel with omega_rel = eq. 58's rate.
// J_r^-1 is finite on the whole branch |d| <= pi; at |d| = pi exactly the tangent vector itself
// jumps to -d (two shortest branches) and this is the derivative of the branch returned.
inline Vec3 rate_boxminus_tangent(const Quat& q, const Quat& p, const Vec3& omega_q,
                                  const Vec3& omega_p) {
    return right_jacobian_inverse(boxminus(q, p)) * rate_boxminus_group(q, p, omega_q, omega_p);
}

// Eq. 39-41 inverted: qdot = 1/2 q [0, omega], the raw derivative of q(t) with body rate omega
// (q taken as q/|q|).
inline Quat qdot_from_body_rate(const Quat& q, const Vec3& omega) {
    return compose(normalized(q), Quat(0.0, omega)) * 0.5;
}

// omega = 2 vec(q^-1 qdot) for unit q (q taken as q/|q|). The scalar part of q^-1 qdot, q.qdot,
// is the radial (norm-changing) part of qdot, zero for an exact unit trajectory: dropping it
// projects qdot on the tangent space of the unit sphere at q, so this is a left inverse of
// qdot_from_body_rate.
inline Vec3 body_rate_from_qdot(const Quat& q, const Quat& qdot) {
    return 2.0 * compose(conjugate(normalized(q)), qdot).v;
}

// The world-frame (spatial) rate: q(t + dt) = Exp(omega_world dt) q(t) to first order, and
// Exp(R(q) w) q = q Exp(w), so omega_world = R(q) omega_body and back with R(q)^T.
inline Vec3 world_rate_from_body(const Quat& q, const Vec3& omega) { return rotate(q, omega); }
inline Vec3 body_rate_from_world(const Quat& q, const Vec3& omega_world) {
    return rotate_inverse(q, omega_world);
}

}  // namespace quatcalc
