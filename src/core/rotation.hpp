// SPDX-License-Identifier: MIT
// Rotations as unit quaternions, eq. 8-17 of the notes, and the maps between the group and its
// tangent space (rotation vectors). Functions here take unit quaternions; where a formula is
// invariant to the scale of q it is written that way, so that a slightly non-unit input gives
// the result of q/|q| without an explicit (and rounding) normalisation.
#pragma once

#include <cmath>

#include "../lanes/rotation.hpp"
#include "algebra.hpp"
#include "huge_trig.hpp"
#include "numerics.hpp"
#include "types.hpp"

namespace quatcalc {

// q with w >= 0; at w == 0 the first non-zero vector component positive. Makes every
// shortest-branch result independent of the sign of q.
inline Quat canonical(const Quat& q) {
    return lanes::canonical_flip<Scalar>(q.w, q.v.x(), q.v.y(), q.v.z()) ? -q : q;
}

// Exp(v) = exp(v/2) = [cos(theta/2), sin(theta/2)/theta v] (eq. 13, 15). Halving is exact
// (but for subnormal components, where the result rounds the same way), so this is exactly
// exp_pure's accuracy.
inline Quat expmap(const Vec3& v) { return exp_pure(0.5 * v); }

// Log(q): rotation vector, shortest branch (theta in [0, pi]), scale invariant in q:
// lanes::logmap with |qv| from dd_norm (scaled outside the direct range). Measured within 0.01 u
// of |v| of the correctly rounded component (docs/rotation.md).
inline Vec3 logmap(const Quat& q) {
    const double c[4] = {q.w, q.v.x(), q.v.y(), q.v.z()};
    double v[3];
    lanes::logmap<Scalar>(c, dd_norm<3>(c + 1), v);
    return Vec3(v[0], v[1], v[2]);
}

// Eq. 15: rotation by angle about axis (any non-zero length). Beyond kTrigMax the core's one
// reduction of huge angles (libm's below, as always).
inline Quat from_axis_angle(const Vec3& axis, double angle) {
    const double h = 0.5 * angle;
    if (std::fabs(h) > lanes::kTrigMax) {
        const lanes::SinCos<Scalar> sc = sin_cos_any(h);
        return Quat(dd_round(sc.cos), unit_vector(axis) * dd_round(sc.sin));
    }
    return Quat(std::cos(h), unit_vector(axis) * std::sin(h));
}

// Inverse of eq. 15 on the shortest branch: angle in [0, pi], unit axis ([1, 0, 0] at the
// identity). Scale invariant in q.
inline void to_axis_angle(const Quat& q_in, Vec3& axis, double& angle) {
    const Quat q = canonical(q_in);
    const double nv = norm(q.v);
    axis = nv == 0.0 ? Vec3(1.0, 0.0, 0.0) : unit_vector(q.v);
    angle = 2.0 * std::atan2(nv, q.w);
}

// Eq. 16 for q/|q|, in double-double: R = hi + lo with hi the entries rounded once.
// Every entry is N/|q|^2 with N a quadratic form of q (R00 = (w^2 + x^2 - y^2 - z^2)/|q|^2,
// R01 = 2 (xy - wz)/|q|^2, ...); the 10 products are exact (Dekker), N is summed exactly
// enough in double-double and divided by |q|^2 (itself a double-double): no cancellation
// (1 - 2(y^2 + z^2) near pi, xy - wz anywhere) and no error from |q| != 1 survives.
// q is near unit (the C layer checks), so every operand is far from split overflow.
inline void to_matrix_dd(const Quat& q, Mat3& hi, Mat3& lo) {
    const double w = q.w, x = q.v.x(), y = q.v.y(), z = q.v.z();
    const Split sw = split(w), sx = split(x), sy = split(y), sz = split(z);
    const DD ww = two_prod(sw, sw), xx = two_prod(sx, sx);
    const DD yy = two_prod(sy, sy), zz = two_prod(sz, sz);
    const DD xy = two_prod(sx, sy), xz = two_prod(sx, sz);
    const DD yz = two_prod(sy, sz), wx = two_prod(sw, sx);
    const DD wy = two_prod(sw, sy), wz = two_prod(sw, sz);
    const DD n2 = dd_add(dd_add(ww, xx), dd_add(yy, zz));
    const DD inv = dd_div(DD{1.0, 0.0}, n2);
    const DD inv2{2.0 * inv.hi, 2.0 * inv.lo};
    auto neg = [](const DD& a) { return DD{-a.hi, -a.lo}; };
    auto entry = [&](int i, int j, const DD& num, const DD& f) {
        DD p = two_prod(num.hi, f.hi);
        p = fast_two_sum(p.hi, p.lo + (num.hi * f.lo + num.lo * f.hi));
        hi(i, j) = p.hi;
        lo(i, j) = p.lo;
    };
    const DD wwxx = dd_add(ww, xx), yyzz = dd_add(yy, zz);
    const DD wwyy = dd_add(ww, yy), xxzz = dd_add(xx, zz);
    const DD wwzz = dd_add(ww, zz), xxyy = dd_add(xx, yy);
    entry(0, 0, dd_add(wwxx, neg(yyzz)), inv);
    entry(1, 1, dd_add(wwyy, neg(xxzz)), inv);
    entry(2, 2, dd_add(wwzz, neg(xxyy)), inv);
    entry(0, 1, dd_add(xy, neg(wz)), inv2);
    entry(1, 0, dd_add(xy, wz), inv2);
    entry(0, 2, dd_add(xz, wy), inv2);
    entry(2, 0, dd_add(xz, neg(wy)), inv2);
    entry(1, 2, dd_add(yz, neg(wx)), inv2);
    entry(2, 1, dd_add(yz, wx), inv2);
}

// Eq. 16 rounded: near-unit q (every rotation the C layer accepts) by lanes::matrix_near_unit,
// any other q by to_matrix_dd.
inline Mat3 to_matrix(const Quat& q) {
    const double c[4] = {q.w, q.v.x(), q.v.y(), q.v.z()};
    Mat3 hi;
    if (lanes::near_unit<Scalar>(c)) {
        lanes::matrix_near_unit<Scalar>(c[0], c[1], c[2], c[3], hi.data());
        return hi;
    }
    Mat3 lo;
    to_matrix_dd(q, hi, lo);
    return hi;
}

// The quaternion (canonical, unit) of the rotation nearest to R (Frobenius norm), R within
// the rotation-matrix tolerance of orthonormal: lanes::nearest_rotation (Shepperd's estimate with
// its first-order correction, power iteration only for matrices further from orthonormal than
// kMatrixFirstOrder) at width 1.
inline Quat from_matrix(const Mat3& R) {
    double e[6], q[4];
    lanes::gram_defect<Scalar>(R.data(), e);
    lanes::nearest_rotation<Scalar>(R.data(), e, q);
    return Quat(q[0], q[1], q[2], q[3]);
}

// Eq. 17: R(q) v = q v q^-1 for q/|q|, within ~0.5 ulp of |v| per component however v and
// R(q) v are oriented. Near-unit q (every rotation the C layer accepts): Rodrigues' form in
// compensated arithmetic (lanes::rotate_rodrigues). Any other q: R from
// to_matrix_dd (entries within ~u^2 of R(q/|q|)) times v, each component a compensated 3-term
// dot product. v is scaled by a power of two into the exact-product range (exact, rotation is
// linear).
inline Vec3 rotate(const Quat& q, const Vec3& v) {
    const double m = max_abs(v.data(), 3);
    if (m == 0.0) return Vec3::Zero();
    int e = 0;
    double x[3] = {v.x(), v.y(), v.z()};
    if (!(m > lanes::kProductMin && m < lanes::kProductMax)) {
        std::frexp(m, &e);
        for (double& xi : x) xi = std::ldexp(xi, -e);
    }
    const double c[4] = {q.w, q.v.x(), q.v.y(), q.v.z()};
    Vec3 r;
    if (lanes::near_unit<Scalar>(c)) {
        lanes::rotate_rodrigues<Scalar>(c[0], c[1], c[2], c[3], x[0], x[1], x[2], r[0], r[1], r[2]);
    } else {
        Mat3 hi, lo;
        to_matrix_dd(q, hi, lo);
        const Split sx[3] = {split(x[0]), split(x[1]), split(x[2])};
        for (int i = 0; i < 3; ++i) {
            DD s = two_prod(split(hi(i, 0)), sx[0]);
            s = dd_add(s, two_prod(split(hi(i, 1)), sx[1]));
            s = dd_add(s, two_prod(split(hi(i, 2)), sx[2]));
            r[i] = s.hi + (s.lo + (lo(i, 0) * x[0] + lo(i, 1) * x[1] + lo(i, 2) * x[2]));
        }
    }
    if (e != 0)
        for (int i = 0; i < 3; ++i) r[i] = std::ldexp(r[i], e);
    return r;
}

inline Vec3 rotate_inverse(const Quat& q, const Vec3& v) { return rotate(conjugate(q), v); }

// The angle of q^-1 p in [0, pi], same for either sign of q and p. Scale invariant.
inline double angular_distance(const Quat& q, const Quat& p) {
    const Quat d = compose(conjugate(q), p);
    return 2.0 * std::atan2(norm(d.v), std::fabs(d.w));
}

}  // namespace quatcalc
