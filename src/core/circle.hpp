// The circle operators of section 3 (eq. 32-33) and what is built from them: the difference
// q1^-1 q2 (eq. 57), SLERP as linear interpolation in SO(3) (eq. 35-37) and the power of a
// rotation (eq. 14). Unit quaternions in, shortest branch throughout.
#pragma once

#include "algebra.hpp"
#include "so3.hpp"
#include "types.hpp"

namespace quatcalc {

// Eq. 32: q (+) v = q Exp(v), a body-frame (right) perturbation.
inline Quat boxplus(const Quat& q, const Vec3& v) { return compose(q, expmap(v)); }

// Eq. 57: q1^-1 q2 for unit q1 (the inverse is the conjugate, eq. 11).
inline Quat between(const Quat& q1, const Quat& q2) { return compose(conjugate(q1), q2); }

// Eq. 33: q (-) p = Log(p^-1 q), so that p (+) (q (-) p) = q up to sign.
inline Vec3 boxminus(const Quat& q, const Quat& p) { return logmap(between(p, q)); }

// Eq. 14 on the shortest branch: q^t = Exp(t Log q).
inline Quat pow_unit(const Quat& q, double t) { return expmap(t * logmap(q)); }

// Eq. 35: q(eta) = q1 (+) eta (q2 (-) q1). eta = 0 gives q1 exactly (q1 times the identity is
// exact); eta = 1 gives q2 exactly, with the sign nearest q1 (the shortest path's end).
inline Quat slerp(const Quat& q1, const Quat& q2, double eta) {
    if (eta == 1.0) return dot(q1, q2) < 0.0 ? -q2 : q2;
    return boxplus(q1, eta * boxminus(q2, q1));
}

}  // namespace quatcalc
