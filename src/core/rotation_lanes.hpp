// SPDX-License-Identifier: MIT
// Rotations of near-unit quaternions in compensated arithmetic, written once over the lanes
// traits (lanes.hpp) for the scalar core (so3.hpp) and the batch kernels: eq. 16 (the matrix)
// and eq. 17 in Rodrigues' form. Near unit means | |q|^2 - 1 | < 2.5e-5, which every rotation
// the C layer accepts satisfies (| |q| - 1 | <= 1e-5); 1/|q|^2 is then a short series in
// delta = |q|^2 - 1 instead of a double-double division.
#pragma once

#include "lanes.hpp"

namespace quatcalc {
namespace lanes {

// The near-unit range of this file's forms: | |q|^2 - 1 | below this (every rotation the C layer
// accepts, | |q| - 1 | <= 1e-5, is inside; the series' truncation is then below 2e-19).
constexpr double kNearUnitSquaredNorm = 2.5e-5;

// R(q/|q|) v = v + (2/|q|^2) (w c + u x c), c = u x v, for q = [w, u] near unit (| |q| - 1 | <=
// 1e-5, the C layer checks). Every product is exact (two_prod) and every sum carries its error,
// so c and d = w c + u x c are double-doubles within O(u^2 |v|); 2/|q|^2 = 2 + s_l with
// s_l = -2 delta (1 - delta (1 - delta)), delta = |q|^2 - 1 from exact squares (|delta| <=
// 2.1e-5: the truncation is delta^4 ~ 2e-19 relative, and s_l d is 4e-5 of the result, so its
// roundings are negligible); 2 d is exact. The result v + 2 d + s_l d is one two_sum and one
// rounding: within ~0.5 ulp of |v| per component plus O(u^2 |v|).
// Operands: the components of q and v in the exact-product range of lanes.hpp (callers scale v
// by a power of two otherwise).
// The steps of rotate_rodrigues, each per component; callers may pass the components in any
// lane arrangement (one component per lane for a single rotation, simd_single.hpp).
// c = a b - c d as a double-double (error O(u^2 (|a b| + |c d|))): a component of u x v.
template <class I>
inline DDv<I> rodrigues_cross(typename I::V a, typename I::V b, typename I::V c, typename I::V d) {
    const DDv<I> p = two_prod<I>(a, b), q = two_prod<I>(c, d);
    const DDv<I> s = two_sum<I>(p.hi, -q.hi);
    return {s.hi, s.lo + (p.lo - q.lo)};
}
// d_i = w c_i + a c_j - b c_k (a component of w c + u x c): three exact products of c's high
// parts, two two_sums, and the products with c's low parts added plainly (O(u) of the sum).
template <class I>
inline DDv<I> rodrigues_d(typename I::V w, const DDv<I>& c0, typename I::V a, const DDv<I>& c1,
                          typename I::V b, const DDv<I>& c2) {
    using V = typename I::V;
    const DDv<I> p0 = two_prod<I>(w, c0.hi), p1 = two_prod<I>(a, c1.hi),
                 p2 = two_prod<I>(-b, c2.hi);
    const DDv<I> s1 = two_sum<I>(p0.hi, p1.hi);
    const DDv<I> s2 = two_sum<I>(s1.hi, p2.hi);
    const V lo = ((s1.lo + s2.lo) + ((p0.lo + p1.lo) + p2.lo)) + ((w * c0.lo + a * c1.lo) - b * c2.lo);
    return {s2.hi, lo};
}
// s_l = 2/|q|^2 - 2 = -2 delta (1 - delta (1 - delta)), delta = |q|^2 - 1 from exact squares
// summed by two_sums (n2.hi - 1 is exact by Sterbenz).
template <class I>
inline typename I::V rodrigues_scale(typename I::V w, typename I::V x, typename I::V y,
                                     typename I::V z) {
    using V = typename I::V;
    const V q[4] = {w, x, y, z};
    const DDv<I> n2 = sum_squares<I, 4>(q);
    const V one = I::set1(1.0), two = I::set1(2.0);
    const V delta = (n2.hi - one) + n2.lo;
    return -two * (delta * (one - delta * (one - delta)));
}
// v + (2 + s_l) d: 2 d is exact, one two_sum and one rounding.
template <class I>
inline typename I::V rodrigues_out(typename I::V v, const DDv<I>& d, typename I::V sl) {
    const typename I::V two = I::set1(2.0);
    const DDv<I> r = two_sum<I>(v, two * d.hi);
    return r.hi + (r.lo + (two * d.lo + sl * d.hi));
}

// Eq. 16 for q/|q|: R = I - (2/|q|^2)([u x]^2 - w [u x]) written entry by entry as
// R_ii = 1 - 2 (u_j^2 + u_k^2)/|q|^2 and R_ij = 2 (u_i u_j -+ w u_k)/|q|^2, with the ten
// products exact, the sums double-doubles, and 1/|q|^2 = 1 + s_l/2: each entry is one
// two_sum (diagonal) or exact doubling and one rounding: within ~0.5 ulp (no cancellation
// survives in 1 - 2(y^2 + z^2) near pi or in u_i u_j - w u_k anywhere). R row-major.
template <class I>
inline void matrix_near_unit(typename I::V w, typename I::V x, typename I::V y, typename I::V z,
                             typename I::V R[9]) {
    using V = typename I::V;
    using D = DDv<I>;
    const D xx = two_prod<I>(x, x), yy = two_prod<I>(y, y), zz = two_prod<I>(z, z);
    const D xy = two_prod<I>(x, y), xz = two_prod<I>(x, z), yz = two_prod<I>(y, z);
    const D wx = two_prod<I>(w, x), wy = two_prod<I>(w, y), wz = two_prod<I>(w, z);
    const V h = I::set1(0.5) * rodrigues_scale<I>(w, x, y, z);  // 1/|q|^2 - 1
    const V one = I::set1(1.0), two = I::set1(2.0);
    // 1 - 2 (a + b)(1 + h)
    auto diag = [&](const D& a, const D& b) {
        const D t = dd_add<I>(a, b);
        const D r = two_sum<I>(one, -two * t.hi);
        return r.hi + (r.lo - two * (t.lo + t.hi * h));
    };
    // 2 (a + b)(1 + h)
    auto off = [&](const D& a, const D& b) {
        const D t = dd_add<I>(a, b);
        return two * (t.hi + (t.lo + t.hi * h));
    };
    R[0] = diag(yy, zz);
    R[4] = diag(xx, zz);
    R[8] = diag(xx, yy);
    R[1] = off(xy, neg<I>(wz));
    R[3] = off(xy, wz);
    R[2] = off(xz, wy);
    R[6] = off(xz, neg<I>(wy));
    R[5] = off(yz, neg<I>(wx));
    R[7] = off(yz, wx);
}

template <class I>
inline void rotate_rodrigues(typename I::V w, typename I::V x, typename I::V y, typename I::V z,
                             typename I::V vx, typename I::V vy, typename I::V vz,
                             typename I::V& ox, typename I::V& oy, typename I::V& oz) {
    using D = DDv<I>;
    const D cx = rodrigues_cross<I>(y, vz, z, vy), cy = rodrigues_cross<I>(z, vx, x, vz),
            cz = rodrigues_cross<I>(x, vy, y, vx);
    const D dx = rodrigues_d<I>(w, cx, y, cz, z, cy);
    const D dy = rodrigues_d<I>(w, cy, z, cx, x, cz);
    const D dz = rodrigues_d<I>(w, cz, x, cy, y, cx);
    const typename I::V sl = rodrigues_scale<I>(w, x, y, z);
    ox = rodrigues_out<I>(vx, dx, sl);
    oy = rodrigues_out<I>(vy, dy, sl);
    oz = rodrigues_out<I>(vz, dz, sl);
}

}  // namespace lanes
}  // namespace quatcalc
