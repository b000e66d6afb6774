// SPDX-License-Identifier: MIT
// The circle operators of section 3 (eq. 32-33) and what is built from them: the difference
// q1^-1 q2 (eq. 57), SLERP as linear interpolation in SO(3) (eq. 35-37) and the power of a
// rotation (eq. 14). Unit quaternions in, shortest branch throughout.
//
// Accuracy: boxminus and slerp carry p^-1 q, its Log, eta d, Exp and the final product as
// double-doubles and round once per output component (q (-) p of nearby rotations is the
// small vector part of p^-1 q, which a plain product would get only to ~u/|q (-) p|
// relative; and every intermediate rounding of ~1 u normwise would add up to > 2 u). What is
// left: that final rounding and the small errors of the arctangent (<= 0.015 u of the angle)
// and of sin/cos (~2^-58 relative), measured <= 1.0 u (docs/rotation.md). boxplus is
// compose(q, expmap(v)), <= 1.3 u. The arithmetic is lanes' at width 1; these adaptors add
// the ranges it does not cover.
#pragma once

#include <cmath>

#include "../lanes/circle.hpp"
#include "algebra.hpp"
#include "numerics.hpp"
#include "rotation.hpp"
#include "types.hpp"

namespace quatcalc {

// |v| as an unevaluated sum t + tl (|tl| <~ u t). Functions of the angle are evaluated at t and
// corrected to first order by their derivative times tl. Why: near pi the Jacobian
// coefficients are sensitive to the angle (t a'/a = -2 at pi for J_r's a), so the ~1 u rounding
// of |v| alone would cost ~2 u. tl = 0 where it does not matter (t < 2^-20) or the squares
// could overflow.
struct Angle {
    double t, tl;
};
inline Angle angle_of(const Vec3& v) {
    const double m = max_abs(v.data(), 3);
    if (!(m > 0x1p-20 && m < 0x1p400)) return {norm(v), 0.0};
    const DD t = dd_norm<3>(v.data());
    return {t.hi, t.lo};
}

// Eq. 32: q (+) v = q Exp(v), a body-frame (right) perturbation.
inline Quat boxplus(const Quat& q, const Vec3& v) { return compose(q, expmap(v)); }

// Eq. 57: q1^-1 q2 for unit q1 (the inverse is the conjugate, eq. 11).
inline Quat between(const Quat& q1, const Quat& q2) { return compose(conjugate(q1), q2); }

// A rotation vector as an unevaluated sum hi + lo, |lo| <~ u |hi|.
struct Vec3DD {
    Vec3 hi, lo;
};

// q (-) p = Log(p^-1 q) (eq. 33) as a double-double: p^-1 q = h + l (h bitwise between(p, q)),
// then lanes::logmap_dd where it applies: components of h.v 0 or with their largest in the
// direct range and |h.w| below kDirectMax; other ranges (never a unit quaternion) take
// logmap(h) with no low part. At exactly pi apart (p . q = 0) the sign rule picks one of the
// two opposite vectors, deterministically.
inline Vec3DD boxminus_dd(const Quat& q, const Quat& p) {
    const double pc[4] = {p.w, -p.v.x(), -p.v.y(), -p.v.z()};
    const double qc[4] = {q.w, q.v.x(), q.v.y(), q.v.z()};
    double h[4], l[4];
    lanes::compose_dd<Scalar>(pc, qc, nullptr, h, l);
    const double m = max_abs(h + 1, 3);
    if (!(m == 0.0 || (in_direct_range(m) && std::fabs(h[0]) < kDirectMax)))
        return {logmap(Quat(h[0], h[1], h[2], h[3])), Vec3::Zero()};
    DD d[3];
    bool flip;
    lanes::logmap_dd<Scalar>(h, l, d, flip);
    return {Vec3(d[0].hi, d[1].hi, d[2].hi), Vec3(d[0].lo, d[1].lo, d[2].lo)};
}
inline Vec3 boxminus(const Quat& q, const Quat& p) {
    const Vec3DD d = boxminus_dd(q, p);
    return d.hi + d.lo;
}

// Eq. 14 on the shortest branch: q^t = Exp(t Log q). Same result for q and -q.
inline Quat pow_unit(const Quat& q, double t) { return expmap(t * logmap(q)); }

// Eq. 35 given d = q2 (-) q1 (as a double-double): lanes::slerp_plan picks q1 Exp(eta d) or
// q2' Exp((eta - 1) d) (q2' = +-q2 the geodesic's end) and lanes::compose_exp_scaled evaluates
// it, rounded once at the end, while the scale is below kSlerpScaleMax (a plain product
// beyond). eta = 0 gives q1 and eta = 1 gives q2' bit for bit.
inline Quat slerp_given(const Quat& q1, const Quat& q2, double eta, const Vec3DD& d) {
    const double a[4] = {q1.w, q1.v.x(), q1.v.y(), q1.v.z()};
    const double b[4] = {q2.w, q2.v.x(), q2.v.y(), q2.v.z()};
    const DD dd[3] = {{d.hi.x(), d.lo.x()}, {d.hi.y(), d.lo.y()}, {d.hi.z(), d.lo.z()}};
    // the end's sign: the canonical flip of q1^-1 q2, as boxminus(q2, q1) took it
    auto flip = [&] {
        const Quat g = between(q1, q2);
        return lanes::canonical_flip<Scalar>(g.w, g.v.x(), g.v.y(), g.v.z());
    };
    const lanes::SlerpPlan<Scalar> P = lanes::slerp_plan<Scalar>(a, b, eta, dd, flip);
    const Quat base(P.base[0], P.base[1], P.base[2], P.base[3]);
    if (P.trivial) return base;
    if (!(std::fabs(P.s.hi) < lanes::kSlerpScaleMax))
        return compose(base, expmap(P.s.hi * (d.hi + d.lo))) * (1.0 + P.c);
    double o[4];
    lanes::compose_exp_scaled<Scalar>(
        P.base, P.s, dd, P.c, [](const double* x) { return scaled_norm<3>(x); }, o);
    return Quat(o[0], o[1], o[2], o[3]);
}
// The same with d as a double (its rounding then weighs as above).
inline Quat slerp_given(const Quat& q1, const Quat& q2, double eta, const Vec3& d) {
    return slerp_given(q1, q2, eta, Vec3DD{d, Vec3::Zero()});
}

// Eq. 35: q(eta) = q1 (+) eta (q2 (-) q1), the shortest geodesic, extrapolated for eta outside
// [0, 1]. eta = 0 returns q1 and eta = 1 returns the end of that geodesic, +-q2, bit for bit.
// At exactly 180 degrees (q1 . q2 = 0) the geodesic is the one of boxminus's sign rule.
inline Quat slerp(const Quat& q1, const Quat& q2, double eta) {
    if (eta == 0.0) return q1;
    return slerp_given(q1, q2, eta, boxminus_dd(q2, q1));
}

}  // namespace quatcalc
