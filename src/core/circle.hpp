// SPDX-License-Identifier: MIT
// The circle operators of section 3 (eq. 32-33) and what is built from them: the difference
// q1^-1 q2 (eq. 57), SLERP as linear interpolation in SO(3) (eq. 35-37) and the power of a
// rotation (eq. 14). Unit quaternions in, shortest branch throughout.
//
// Accuracy: boxminus and slerp carry p^-1 q, its Log, eta d, Exp and the final product as
// double-doubles and round once per output component (q (-) p of nearby rotations is the
// small vector part of p^-1 q, which a plain product would get only to ~u/|q (-) p|
// relative; and every intermediate rounding of ~1 u normwise would add up to > 2 u). What is
// left: that final rounding and the small errors of atan.hpp's arctangent (<= 0.015 u of the
// angle) and trig.hpp's sin/cos (~2^-58 relative), measured <= 1.0 u in
// tests/calculus/test_calculus_accuracy.c. boxplus is compose(q, expmap(v)), <= 1.3 u.
// The double-double arithmetic is circle_lanes.hpp's, written once over the lanes traits: the
// batch kernels (src/batch/simd_circle.hpp) run it in SIMD lanes, taking the branches below by
// per-lane selects, with the same results bit for bit.
#pragma once

#include <cmath>

#include "algebra.hpp"
#include "circle_lanes.hpp"
#include "numerics.hpp"
#include "so3.hpp"
#include "types.hpp"

namespace quatcalc {

namespace detail {
// Out-parameter forms of numerics.hpp's error-free transformations (used by jacobians.hpp).
inline void two_prod(double a, double b, double& p, double& e) {
    const DD r = quatcalc::two_prod(a, b);
    p = r.hi;
    e = r.lo;
}
inline void two_sum(double a, double b, double& s, double& e) {
    const DD r = quatcalc::two_sum(a, b);
    s = r.hi;
    e = r.lo;
}
// (n + nl) / (d + dl) rounded about once.
inline double div_dd(double n, double nl, double d, double dl) {
    const DD r = dd_div(DD{n, nl}, DD{d, dl});
    return r.hi + r.lo;
}
}  // namespace detail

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

namespace detail {
// detail::compose_dd (algebra.hpp) is the compensated product used below.
inline void to_array(const Quat& q, double* a) {
    a[0] = q.w;
    a[1] = q.v.x();
    a[2] = q.v.y();
    a[3] = q.v.z();
}
}  // namespace detail

// q1^-1 q2 = hi + lo: hi bitwise as between() (circle_lanes.hpp's compose_dd, which is
// algebra.hpp's compose) and lo its remaining error.
inline void between_dd(const Quat& q1, const Quat& q2, Quat& hi, Quat& lo) {
    double a[4], b[4], h[4], l[4];
    detail::to_array(conjugate(q1), a);
    detail::to_array(q2, b);
    detail::compose_dd(a, b, nullptr, h, l);
    hi = Quat(h[0], h[1], h[2], h[3]);
    lo = Quat(l[0], l[1], l[2], l[3]);
}

// A rotation vector (or a quaternion) as an unevaluated sum hi + lo, |lo| <~ u |hi|.
struct Vec3DD {
    Vec3 hi, lo;
};

// Log(hi + lo) as a double-double vector: so3.hpp's logmap carried on with the low parts
// (the same regimes of atan.hpp, with w's low part; circle_lanes.hpp log_dd_k_atan, shared with
// the batch kernels), so that boxminus and slerp pay no intermediate rounding: the errors left
// are atan_ratio's (<= 0.015 u of the angle) and O(u^2).
// Sign: canonical on hi, exactly as logmap(hi) (hi is the rounding of hi + lo, so it has the
// sign of the exact value). Components of hi in [2^-450, 2^450] keep their low parts; other
// ranges (never a unit quaternion) take logmap(hi) with no low part.
inline Vec3DD logmap_dd(const Quat& hi_in, const Quat& lo_in) {
    using S = lanes::Scalar;
    const bool flip = lanes::canonical_flip<S>(hi_in.w, hi_in.v.x(), hi_in.v.y(), hi_in.v.z());
    const Quat hi = flip ? -hi_in : hi_in, lo = flip ? -lo_in : lo_in;
    const double nv0 = norm(hi.v);
    const double m = max_abs(hi.v.data(), 3);
    if (nv0 == 0.0 || !(m > 0x1p-450 && m < 0x1p450 && std::fabs(hi.w) < 0x1p450))
        return {logmap(hi), Vec3::Zero()};
    // (rw is used only where w > |qv| >= 2^-450: no 1/0 or overflow at w = 0 or subnormal w)
    const double w = hi.w, wl = lo.w, rw = 1.0 / (w > 0x1p-1000 ? w : 1.0);
    // (the series term's own errors are < 2^-14 u)
    const DD k = lanes::log_series_regime<S>(w, nv0)
                     ? lanes::log_k_series<S>(w, wl, rw, nv0)
                     : lanes::log_dd_k_atan<S>(w, wl, rw, hi.v.data(), lo.v.data());
    Vec3DD r;
    for (int i = 0; i < 3; ++i) {
        const DD c = lanes::dd_scale<S>(k, hi.v[i], lo.v[i]);
        r.hi[i] = c.hi;
        r.lo[i] = c.lo;
    }
    return r;
}

// Eq. 33: q (-) p = Log(p^-1 q), so that p (+) (q (-) p) = q up to sign. At exactly pi apart
// (p . q = 0) logmap's sign rule picks one of the two opposite vectors, deterministically.
// p^-1 q (between_dd) and its Log (logmap_dd) are carried as double-doubles and rounded once
// at the end: the error is that rounding plus the arctangent's (table in
// test_calculus_accuracy).
inline Vec3DD boxminus_dd(const Quat& q, const Quat& p) {
    Quat hi, lo;
    between_dd(p, q, hi, lo);
    return logmap_dd(hi, lo);
}
inline Vec3 boxminus(const Quat& q, const Quat& p) {
    const Vec3DD d = boxminus_dd(q, p);
    return d.hi + d.lo;
}

// Eq. 14 on the shortest branch: q^t = Exp(t Log q). Same result for q and -q.
inline Quat pow_unit(const Quat& q, double t) { return expmap(t * logmap(q)); }

// True when logmap(between(q1, q2)) works on -(q1^-1 q2), i.e. when the geodesic from q1 that
// boxminus(q2, q1) describes ends at -q2 (so that eta = 1 must return -q2).
inline bool slerp_end_flips(const Quat& q1, const Quat& q2) {
    const Quat b = between(q1, q2);
    return lanes::canonical_flip<lanes::Scalar>(b.w, b.v.x(), b.v.y(), b.v.z());
}

// Exp(a + al) = hi + lo, a + al a double-double rotation vector with |a| <= 2^20: algebra.hpp's
// exp_pure(v/2) carried on with the low parts (circle_lanes.hpp's exp_dd_series / exp_dd_trig,
// shared with the batch kernels), so that the only errors left are those of the final
// roundings and O(2^-58) relative (trig.hpp's sin and cos of the half angle).
inline void expmap_dd(const Vec3& a_in, const Vec3& al_in, Quat& hi, Quat& lo) {
    using S = lanes::Scalar;
    const Vec3 a = 0.5 * a_in, al = 0.5 * al_in;
    const double h0 = norm(a);
    if (h0 == 0.0) {
        hi = Quat::identity();
        lo = Quat(0.0, al);
        return;
    }
    const lanes::ExpDD<S> e =
        h0 < 0.0625 ? lanes::exp_dd_series<S>(h0) : lanes::exp_dd_trig<S>(a.data(), al.data());
    double h[4], l[4];
    lanes::exp_components<S>(e, a.data(), al.data(), h, l);
    hi = Quat(h[0], h[1], h[2], h[3]);
    lo = Quat(l[0], l[1], l[2], l[3]);
}

// (1 + c) base Exp((s + sl) (d + dl)) rounded once per component (s + sl, d + dl
// double-doubles, c a small scale correction).
inline Quat compose_exp_scaled(const Quat& base, double s, double sl, const Vec3DD& d,
                               double c = 0.0) {
    using S = lanes::Scalar;
    if (!(std::fabs(s) < 0x1p18)) return compose(base, expmap(s * (d.hi + d.lo))) * (1.0 + c);
    Vec3 a, al;
    for (int i = 0; i < 3; ++i) {
        const DD r = lanes::dd_scale<S>(DD{s, sl}, d.hi[i], d.lo[i]);
        a[i] = r.hi;
        al[i] = r.lo;
    }
    Quat eh, el;
    expmap_dd(a, al, eh, el);
    double x[4], y[4], yl[4], h[4], l[4];
    detail::to_array(base, x);
    detail::to_array(eh, y);
    detail::to_array(el, yl);
    lanes::compose_dd<S>(x, y, yl, h, l);
    for (int i = 0; i < 4; ++i) h[i] = lanes::round_scaled<S>(h[i], l[i], c);
    return Quat(h[0], h[1], h[2], h[3]);
}

// Eq. 35 given d = q2 (-) q1 (as a double-double): q(eta) = q1 Exp(eta d) = q2' Exp((eta - 1)
// d), q2' = +-q2 the geodesic's end. The second form is used for eta > 1/2 and |d| >= 1: d's
// own error then weighs |eta - 1| < 1/2 instead of eta for eta in [0, 1]. eta d, Exp and the
// product are carried in double-double and rounded once at the end (compose_exp_scaled): the
// error left is that rounding, sin/cos's and |eta d|/2 times d's relative error (the
// arctangent's).
// eta = 0 gives q1 and eta = 1 gives q2' bit for bit.
inline Quat slerp_given(const Quat& q1, const Quat& q2, double eta, const Vec3DD& d) {
    using S = lanes::Scalar;
    if (eta == 0.0) return q1;
    // (for |d| < 1 the first form is as accurate, and it keeps q1's scale for near-unit input)
    if (!lanes::slerp_from_end<S>(eta, lanes::dot3<S>(d.hi.data(), d.hi.data())))
        return compose_exp_scaled(q1, eta, 0.0, d);
    const Quat end = slerp_end_flips(q1, q2) ? -q2 : q2;
    if (eta == 1.0) return end;
    const DD e1 = two_sum(eta, -1.0);  // eta - 1 exactly
    double a1[4], a2[4];
    detail::to_array(q1, a1);
    detail::to_array(q2, a2);
    return compose_exp_scaled(end, e1.hi, e1.lo, d, lanes::slerp_rescale<S>(a1, a2));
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
