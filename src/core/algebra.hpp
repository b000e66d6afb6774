// SPDX-License-Identifier: MIT
// General quaternion algebra, eq. 3-7 of the notes: valid for any quaternion, unit or not.
// Domain conditions (q != 0 for inverse and log) are the caller's to check.
#pragma once

#include <cmath>
#include <limits>

#include "../lanes/algebra.hpp"
#include "huge_trig.hpp"
#include "numerics.hpp"
#include "types.hpp"

namespace quatcalc {

// Eq. 3: q p = [q0 p0 - qv.pv, q0 pv + p0 qv + qv x pv], as written (one rounding per
// operation). Used where the last bit does not matter; compose() is the accurate one.
inline Quat compose_plain(const Quat& q, const Quat& p) {
    return Quat(q.w * p.w - q.v.dot(p.v), q.w * p.v + p.w * q.v + q.v.cross(p.v));
}

// Eq. 3 with every component a sum of 4 exact products (Dekker) accumulated with their
// errors (Ogita-Rump-Oishi Dot2) and rounded once: error <= u |r_i| + 2 gamma_4^2 sum |terms|,
// i.e. ~0.5 ulp per component even under cancellation, so the vector part of a product of
// small rotations keeps its relative accuracy (a plain product loses it: q0 pv + p0 qv with
// q0, p0 ~ 1 rounds at O(u |pv|) per term). Components beyond 2^995 (where the split would
// overflow) take the plain formula.
inline Quat compose(const Quat& q, const Quat& p) {
    const double a[4] = {q.w, q.v.x(), q.v.y(), q.v.z()};
    const double b[4] = {p.w, p.v.x(), p.v.y(), p.v.z()};
    if (!(max_abs(a, 4) < 0x1p995 && max_abs(b, 4) < 0x1p995)) return compose_plain(q, p);
    double h[4];
    lanes::compose<Scalar>(a, b, h);
    return Quat(h[0], h[1], h[2], h[3]);
}

inline Quat conjugate(const Quat& q) { return Quat(q.w, -q.v); }

inline double dot(const Quat& q, const Quat& p) { return q.w * p.w + q.v.dot(p.v); }

// Eq. 4: q^-1 = q* / |q|^2. Divides by |q| twice so that |q|^2 cannot overflow or underflow.
inline Quat inverse(const Quat& q) {
    const double c[4] = {q.w, q.v.x(), q.v.y(), q.v.z()};
    double r[4];
    lanes::inverse<Scalar>(c, norm(q), r);
    return Quat(r[0], r[1], r[2], r[3]);
}

// q/|q|, idempotent (lanes::normalize). Outside the direct range q is first scaled by a power
// of two into [1/2, 1) (exact but for components whose quotient is below the normal range
// anyway), so that |q| is finite and normal and lanes::normalize's exact squares are in range;
// the quotients are those of the unscaled q.
inline Quat normalized(const Quat& q) {
    double c[4] = {q.w, q.v.x(), q.v.y(), q.v.z()};
    const double m = max_abs(c, 4);
    if (!in_direct_range(m)) {
        const int e = exponent_of(m);
        for (double& x : c) x = std::ldexp(x, -e);
    }
    double r[4];
    lanes::normalize<Scalar>(c, scaled_norm<4>(c), r);
    return Quat(r[0], r[1], r[2], r[3]);
}

// log |q| with full accuracy near |q| = 1, where log(n) would lose the digits of n - 1:
// there 0.5 log1p(|q|^2 - 1) with |q|^2 - 1 from exact squares (double-double), which keeps
// its relative accuracy however close to 1 |q| is. Finite for every finite non-zero q.
inline double log_norm(const Quat& q) {
    const double n = norm(q);
    if (n > 0.5 && n < 2.0) {
        const double c[4] = {q.w, q.v.x(), q.v.y(), q.v.z()};
        const DD s = dd_add(lanes::dd_sum_squares<Scalar, 4>(c), -1.0);
        return 0.5 * std::log1p(s.hi + s.lo);
    }
    if (!std::isfinite(n)) return std::log(norm(q * 0x1p-600)) + 600.0 * 0.69314718055994531;
    return std::log(n);
}

// Eq. 5: log q = [log |q|, qv/|qv| atan2(|qv|, q0)]; eq. 5's acos through atan2. At qv = 0:
// [log q0, 0] for q0 > 0 and [log |q0|, pi, 0, 0] (the x axis, by choice) for q0 < 0.
inline Quat log(const Quat& q) {
    const double nv = norm(q.v);
    const double ln = log_norm(q);
    if (nv == 0.0) {
        if (q.w > 0.0) return Quat(ln, 0.0, 0.0, 0.0);
        return Quat(ln, kPi, 0.0, 0.0);
    }
    const double theta = std::atan2(nv, q.w);
    return Quat(ln, q.v * (theta / nv));
}

// exp([0, a]) beyond kTrigMax: sin and cos of the exact |a| (sin_cos_of_norm), then
// sin(h)/h b with b = a 2^-e, e the exponent of max |a_i| (exact; keeps the products in range),
// |b| a double-double: each component rounded about once, as below kTrigMax.
inline Quat exp_pure_huge(const Vec3& a) {
    const lanes::SinCos<Scalar> sc = sin_cos_of_norm(a.data(), 3);
    const int e = exponent_of(max_abs(a.data(), 3));
    const double b[3] = {std::ldexp(a.x(), -e), std::ldexp(a.y(), -e), std::ldexp(a.z(), -e)};
    const DD k = dd_div(sc.sin, dd_norm<3>(b));  // sin(h) / |b|
    double c[3];
    for (int i = 0; i < 3; ++i) c[i] = lanes::dd_scale<Scalar>(k, b[i], 0.0).hi;
    return Quat(dd_round(sc.cos), c[0], c[1], c[2]);
}

// exp([0, a]) = [cos h, sin(h)/h a], h = |a| (eq. 6 for a pure quaternion; eq. 13: Exp(v) is
// exp_pure(v/2)): the regimes of lanes::exp_pure up to kTrigMax, exp_pure_huge above it.
inline Quat exp_pure(const Vec3& a) {
    const double m = max_abs(a.data(), 3);
    if (m == 0.0) return Quat::identity();
    // A non-finite a (t log q overflowing in pow) has no angle to reduce: a quiet NaN result,
    // which the C layer reports as an overflow (no FP exception, no reduction of an infinity).
    if (!(std::isfinite(a.x()) && std::isfinite(a.y()) && std::isfinite(a.z()))) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        return Quat(nan, nan, nan, nan);
    }
    // (a component beyond kTrigMax first: |a| of components near DBL_MAX would overflow)
    if (m > lanes::kTrigMax) return exp_pure_huge(a);
    const double h0 = norm(a);
    if (h0 > lanes::kTrigMax) return exp_pure_huge(a);
    const lanes::Quat4<Scalar> r = lanes::exp_pure<Scalar>(a.data(), h0);
    return Quat(r.w, r.x, r.y, r.z);
}

// Eq. 6: exp q = exp(q0) [cos |qv|, sin |qv| qv/|qv|] = exp(q0) exp([0, qv]): exp_pure's care
// for |qv| (its rounding would turn [cos, sin] by up to |qv| u) and for small |qv|.
inline Quat exp(const Quat& q) { return exp_pure(q.v) * std::exp(q.w); }

// Eq. 7: q^t = exp(t log q).
inline Quat pow(const Quat& q, double t) {
    const Quat l = log(q);
    return exp(Quat(t * l.w, t * l.v));
}

}  // namespace quatcalc
