// SPDX-License-Identifier: MIT
// Rodrigues parameters (docs/rodrigues.md): modified Rodrigues parameters (MRP, the
// stereographic projection of the unit quaternion from -1) sigma = qv/(1 + q0) = u tan(theta/4),
// and Gibbs vectors (classical Rodrigues parameters, the gnomonic projection) g = qv/q0 =
// u tan(theta/2). Every formula is written for q/|q| (scale invariant in q).
#pragma once

#include <cmath>

#include "../lanes/rodrigues.hpp"
#include "algebra.hpp"
#include "numerics.hpp"
#include "rotation.hpp"
#include "types.hpp"

namespace quatcalc {
namespace rodrigues {

// The formulas are lanes' (src/lanes/rodrigues.hpp, shared with the batch kernels) at width
// 1; here the norms and the ranges the kernels leave to the core.

// sigma of q/|q| as given (no sign change); needs qv != 0 when q0 < 0 (q = -1 has no MRP:
// |sigma| infinite).
inline Vec3 mrp_as_given(const Quat& q) {
    const double c[4] = {q.w, q.v.x(), q.v.y(), q.v.z()};
    Vec3 s;
    lanes::mrp_as_given<Scalar>(c, norm(q), q.w < 0.0 ? norm(q.v) : 1.0, s.data());
    return s;
}

// The MRP with |sigma| <= 1: that of the representative with q0 >= 0 (canonical).
inline Vec3 mrp_shortest(const Quat& q) {
    const double c[4] = {q.w, q.v.x(), q.v.y(), q.v.z()};
    Vec3 s;
    lanes::mrp_shortest<Scalar>(c, norm(q), s.data());
    return s;
}

// The shadow MRP -sigma/|sigma|^2 (the MRP of -q), for sigma != 0.
inline Vec3 mrp_shadow(const Vec3& s) {
    Vec3 r;
    lanes::mrp_shadow<Scalar>(s.data(), norm(s), r.data());
    return r;
}

// q = [1 - |s|^2, 2 s]/(1 + |s|^2) in double-double while |s| <= 2^500 (lanes::from_mrp_direct).
// Beyond, the same quaternion from t = s/|s|^2 (the negated shadow): [|t|^2 - 1, 2 t]/(1 + |t|^2),
// so that nothing overflows (there q0 = -1 to rounding and the vector part is below 2^-499).
inline Quat from_mrp(const Vec3& s) {
    if (max_abs(s.data(), 3) <= 0x1p500) {
        double q[4];
        lanes::from_mrp_direct<Scalar>(s.data(), lanes::small_or_squares<Scalar>(s.data()), q);
        return Quat(q[0], q[1], q[2], q[3]);
    }
    const double n = norm(s);
    const Vec3 t = (s / n) / n;
    const double t2 = t.squaredNorm(), d = 1.0 + t2;
    return Quat((t2 - 1.0) / d, t * (2.0 / d));
}

// B(sigma) = (1 - |sigma|^2) I + 2 [sigma x] + 2 sigma sigma^T: d sigma/dt = B omega / 4 for the
// body rate omega (q dot = 1/2 q [0, omega], eq. 41), and sigma(q (+) d) - sigma(q) = B d / 4.
inline Mat3 mrp_b(const Vec3& s) {
    return (1.0 - s.squaredNorm()) * Mat3::Identity() + 2.0 * hat(s) + 2.0 * s * s.transpose();
}

// The inverse map, omega = J sigma_dot, J = 4 B^T/(1 + |sigma|^2)^2, written with the unit
// quaternion q of sigma (1 + q0 = 2/(1 + |sigma|^2), sigma = qv/(1 + q0)) so that it stays
// bounded for any sigma: J = 2 ((1 + q0)(q0 I - [qv x]) + qv qv^T). Also the Jacobian of
// from_mrp in eq. 67's convention: q(sigma + d) (-) q(sigma) = J d + O(|d|^2).
inline Mat3 mrp_b_inverse_times_4(const Quat& q) {
    return 2.0 * ((1.0 + q.w) * (q.w * Mat3::Identity() - hat(q.v)) + q.v * q.v.transpose());
}

// Gibbs vector g = qv/q0 (q0 != 0; the same for q and -q).
inline Vec3 to_gibbs(const Quat& q) {
    const double c[4] = {q.w, q.v.x(), q.v.y(), q.v.z()};
    Vec3 g;
    lanes::to_gibbs<Scalar>(c, g.data());
    return g;
}

// q = [1, g]/sqrt(1 + |g|^2) (q0 > 0) in double-double while |g| <= 2^500
// (lanes::from_gibbs_direct); beyond, as [1/|g|, g/|g|]/sqrt(1 + 1/|g|^2) with |g| = m |g/m|
// (m = max |g_i|), so that a |g| beyond DBL_MAX still gives the unit direction (and 1/|g| = 0).
inline Quat from_gibbs(const Vec3& g) {
    const double m = max_abs(g.data(), 3);
    if (m <= 0x1p500) {
        double q[4];
        lanes::from_gibbs_direct<Scalar>(g.data(), lanes::small_or_squares<Scalar>(g.data()), q);
        return Quat(q[0], q[1], q[2], q[3]);
    }
    const Vec3 s = g / m;
    const double n = norm(s);
    const double r = 1.0 / (m * n), d = std::sqrt(1.0 + r * r);
    return Quat(r / d, (s / n) / d);
}

}  // namespace rodrigues
}  // namespace quatcalc
