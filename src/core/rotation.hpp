// SPDX-License-Identifier: MIT
// Rotations as unit quaternions, eq. 8-17 of the notes, and the maps between the group and its
// tangent space (rotation vectors). Functions here take unit quaternions; where a formula is
// invariant to the scale of q it is written that way, so that a slightly non-unit input gives
// the result of q/|q| without an explicit (and rounding) normalisation.
#pragma once

#include <cmath>

#include "../lanes/rotation.hpp"
#include "algebra.hpp"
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

// Eq. 15: rotation by angle about axis (any non-zero length).
inline Quat from_axis_angle(const Vec3& axis, double angle) {
    const double h = 0.5 * angle;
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

// Shepperd's method gives a first estimate c: the column of M(R) with the largest diagonal,
// where M is the symmetric 4x4 with M(R(q)) = 4 q q^T, linear in R (m00 = 1 + tr R,
// m01 = R21 - R12, ...), so the square root is never taken of a cancelled small number.
// Then one step of power iteration, q = M c / |M c|: since q^T M q = tr(R(q)^T R) + 1, M's
// dominant eigenvector is the quaternion of the rotation nearest to R (Frobenius norm,
// Bar-Itzhack), and M's other eigenvalues are O(|R^T R - I|) against ~4, so the step removes
// the first-order error of Shepperd's estimate (of the order of the rounding of R's entries,
// up to ~2 u; more steps for a matrix further from orthonormal). The step is evaluated in
// double-double (M's entries are exact sums of R's, products exact) so that its own rounding does
// not bring back what it removes. Result canonical, unit.
inline Quat from_matrix(const Mat3& R) {
    auto sum3 = [](double a, double b, double c, double d) {  // a + b + c + d, double-double
        return dd_add(dd_add(two_sum(a, b), c), d);
    };
    const double r00 = R(0, 0), r11 = R(1, 1), r22 = R(2, 2);
    DD m[4][4];
    m[0][0] = sum3(1.0, r00, r11, r22);
    m[1][1] = sum3(1.0, r00, -r11, -r22);
    m[2][2] = sum3(1.0, -r00, r11, -r22);
    m[3][3] = sum3(1.0, -r00, -r11, r22);
    m[0][1] = m[1][0] = two_sum(R(2, 1), -R(1, 2));
    m[0][2] = m[2][0] = two_sum(R(0, 2), -R(2, 0));
    m[0][3] = m[3][0] = two_sum(R(1, 0), -R(0, 1));
    m[1][2] = m[2][1] = two_sum(R(0, 1), R(1, 0));
    m[1][3] = m[3][1] = two_sum(R(0, 2), R(2, 0));
    m[2][3] = m[3][2] = two_sum(R(1, 2), R(2, 1));
    int k = 0;
    for (int i = 1; i < 4; ++i)
        if (m[i][i].hi > m[k][k].hi) k = i;
    // one power-iteration step from the unit estimate c: M c / |M c|
    auto step = [&m](const double* c, double* out) {
        Split sc[4];
        DD p[4];
        double ph[4];
        for (int j = 0; j < 4; ++j) sc[j] = split(c[j]);
        for (int i = 0; i < 4; ++i) {
            DD s{0.0, 0.0};
            for (int j = 0; j < 4; ++j) {
                const DD t = two_prod(split(m[i][j].hi), sc[j]);
                s = dd_add(s, DD{t.hi, t.lo + m[i][j].lo * c[j]});
            }
            p[i] = s;
            ph[i] = s.hi;
        }
        // |p| with p's low parts: |p_hi + p_lo| = |p_hi| + p_hi.p_lo/|p_hi| + O(u^2)
        DD n = dd_norm<4>(ph);
        n = fast_two_sum(
            n.hi,
            n.lo + (ph[0] * p[0].lo + ph[1] * p[1].lo + ph[2] * p[2].lo + ph[3] * p[3].lo) / n.hi);
        for (int i = 0; i < 4; ++i) out[i] = dd_div(p[i], n).hi;
    };
    double c[4] = {m[0][k].hi, m[1][k].hi, m[2][k].hi, m[3][k].hi};
    const double cn = scaled_norm<4>(c);
    for (double& ci : c) ci /= cn;
    // Each step shrinks the error by ~|R^T R - I|/4: one step suffices for a matrix that is
    // orthonormal to rounding; one further from it (up to the accepted tolerance) takes up to
    // two more, detected by how far the step moved.
    double r[4];
    for (int it = 0; it < 3; ++it) {
        step(c, r);
        const double d = std::fabs(r[0] - c[0]) + std::fabs(r[1] - c[1]) + std::fabs(r[2] - c[2]) +
                         std::fabs(r[3] - c[3]);
        for (int i = 0; i < 4; ++i) c[i] = r[i];
        if (d < 0x1p-30) break;
    }
    const Quat q(c[0], c[1], c[2], c[3]);
    return canonical(q);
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
