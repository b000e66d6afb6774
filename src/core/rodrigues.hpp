// SPDX-License-Identifier: MIT
// Rodrigues parameters (docs/rodrigues.md): modified Rodrigues parameters (MRP, the
// stereographic projection of the unit quaternion from -1) sigma = qv/(1 + q0) = u tan(theta/4),
// and Gibbs vectors (classical Rodrigues parameters, the gnomonic projection) g = qv/q0 =
// u tan(theta/2). Every formula is written for q/|q| (scale invariant in q).
#pragma once

#include <cmath>

#include "algebra.hpp"
#include "numerics.hpp"
#include "rotation.hpp"
#include "types.hpp"

namespace quatcalc {
namespace rodrigues {

// sigma of q/|q| as given (no sign change): qv/(|q| + q0). For q0 < 0 the denominator cancels;
// there |q| + q0 = |qv|^2/(|q| - q0) (both terms of |q| - q0 positive), sigma =
// qv (|q| - q0)/|qv|^2. Needs qv != 0 when q0 < 0 (q = -1 has no MRP: |sigma| infinite).
inline Vec3 mrp_as_given(const Quat& q) {
    const double n = norm(q);
    if (q.w >= 0.0) return q.v / (n + q.w);
    const double nv = norm(q.v);
    return (q.v / nv) * ((n - q.w) / nv);
}

// The MRP with |sigma| <= 1: that of the representative with q0 >= 0 (canonical; at q0 = 0
// both sigma and its shadow have norm 1 and the canonical sign rule picks one).
inline Vec3 mrp_shortest(const Quat& q) { return mrp_as_given(canonical(q)); }

// The shadow MRP -sigma/|sigma|^2 (the MRP of -q), for sigma != 0; written as
// -(sigma/|sigma|)/|sigma| so that no square overflows or underflows.
inline Vec3 mrp_shadow(const Vec3& s) {
    const double n = norm(s);
    return -(s / n) / n;
}

// q = [1 - |s|^2, 2 s]/(1 + |s|^2), with |s|^2 an exact sum of squares and the quotients
// formed in double-double (each component rounded once) while |s| <= 2^500. Beyond, the same
// quaternion from t = s/|s|^2 (the negated shadow): [|t|^2 - 1, 2 t]/(1 + |t|^2), so that
// nothing overflows (there q0 = -1 to rounding and the vector part is below 2^-499).
inline Quat from_mrp(const Vec3& s) {
    const double m = max_abs(s.data(), 3);
    if (m <= 0x1p500) {
        const DD s2 = m < 0x1p-450 ? DD{0.0, 0.0} : lanes::dd_sum_squares<Scalar, 3>(s.data());
        const DD d = dd_add(s2, 1.0);
        const DD w = dd_div(dd_add(dd_neg(s2), 1.0), d);
        const DD k = dd_div(DD{2.0, 0.0}, d);
        auto comp = [&](double x) {
            const DD p = two_prod(k.hi, x);
            return p.hi + (p.lo + k.lo * x);
        };
        return Quat(w.hi + w.lo, comp(s.x()), comp(s.y()), comp(s.z()));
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
inline Vec3 to_gibbs(const Quat& q) { return q.v / q.w; }

// q = [1, g]/sqrt(1 + |g|^2) (q0 > 0): 1 + |g|^2 from exact squares, its square root and
// reciprocal in double-double, each component rounded once, while |g| <= 2^500; beyond, as
// [1/|g|, g/|g|]/sqrt(1 + 1/|g|^2) with |g| = m |g/m| (m = max |g_i|), so that a |g| beyond
// DBL_MAX still gives the unit direction (and 1/|g| = 0).
inline Quat from_gibbs(const Vec3& g) {
    const double m = max_abs(g.data(), 3);
    if (m <= 0x1p500) {
        const DD g2 = m < 0x1p-450 ? DD{0.0, 0.0} : lanes::dd_sum_squares<Scalar, 3>(g.data());
        const DD k = dd_div(DD{1.0, 0.0}, dd_sqrt(dd_add(g2, 1.0)));
        auto comp = [&](double x) {
            const DD p = two_prod(k.hi, x);
            return p.hi + (p.lo + k.lo * x);
        };
        return Quat(k.hi + k.lo, comp(g.x()), comp(g.y()), comp(g.z()));
    }
    const Vec3 s = g / m;
    const double n = norm(s);
    const double r = 1.0 / (m * n), d = std::sqrt(1.0 + r * r);
    return Quat(r / d, (s / n) / d);
}

}  // namespace rodrigues
}  // namespace quatcalc
