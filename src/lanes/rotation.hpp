// SPDX-License-Identifier: MIT
// Rotations in lanes: the sign rule of the shortest branch, Log (rotation vector) with its
// regimes, Exp, and eq. 16-17 for near-unit quaternions in compensated arithmetic. Quaternions
// are arrays w, x, y, z of lanes values, vectors x, y, z. The *_checked forms are what a C entry
// point does per element, for the lanes a kernel reproduces bitwise (their mask).
#pragma once

#include "algebra.hpp"
#include "atan.hpp"
#include "dd.hpp"
#include "tolerances.hpp"

namespace quatcalc {
namespace lanes {

// ---- Log: v = k qv with k = 2 phi/|qv|, phi = atan2(|qv|, w), for q canonical (w >= 0) --------

// v = k qv with k = 2 phi/|qv|, phi = atan2(|qv|, w), for q canonical (w >= 0) and |qv| > 0.

// The canonical sign rule (the core's canonical()): flip q when w < 0, or w == 0 and the first
// non-zero vector component is negative.
template <class T>
inline typename T::M canonical_flip(typename T::V w, typename T::V x, typename T::V y,
                                    typename T::V z) {
    const typename T::V zero = T::set1(0.0);
    const typename T::M wz = T::eq(w, zero);
    if (!T::any(wz)) return T::lt(w, zero);  // (the usual case, at less cost)
    typename T::M f = T::lt(z, zero);
    f = T::mor(T::lt(y, zero), T::mand(T::eq(y, zero), f));
    f = T::mor(T::lt(x, zero), T::mand(T::eq(x, zero), f));
    return T::mor(T::lt(w, zero), T::mand(wz, f));
}

// The small-angle regime, |qv| < w/128 (nvh: |qv| rounded).
template <class T>
inline typename T::M log_series_regime(typename T::V w, typename T::V nvh) {
    return T::lt(nvh, w * T::set1(0x1p-7));
}

// k there: 2/(w + wl) (1 - t^2/3 + t^4/5 ...), t = |qv|/w, with 2/(w + wl) a double-double:
// relative accuracy of v down to the smallest angle. |qv|'s rounding only enters through
// t^2/3 (< 2^-14): nvh need not carry its low part. Truncation t^10/11 < 2^-70. rw = 1/w.
template <class T>
inline DDv<T> log_k_series(typename T::V w, typename T::V wl, typename T::V rw, typename T::V nvh) {
    using V = typename T::V;
    const V t = nvh * rw, t2 = t * t;
    auto c = [](double x) { return T::set1(x); };
    const V d = t2 * (c(1.0 / 3.0) - t2 * (c(1.0 / 5.0) - t2 * (c(1.0 / 7.0) - t2 * c(1.0 / 9.0))));
    const DDv<T> i = dd_div_r<T>(DDv<T>{T::set1(2.0), T::set1(0.0)}, DDv<T>{w, wl}, rw);
    return fast_two_sum<T>(i.hi, i.lo - i.hi * d);
}

// k elsewhere, with |qv| = nv a double-double (its error would pass to phi at weight
// sin(theta)) and w = w + wl (rw = 1/w, rn = 1/nv.hi): phi = atan(|qv|/w) for w > |qv|
// (theta < pi/2), else pi/2 - atan(w/|qv|), both by one atan_ratio on the selected operands.
template <class T>
inline DDv<T> log_k_atan(typename T::V w, typename T::V wl, typename T::V rw, const DDv<T>& nv,
                         typename T::V rn) {
    const typename T::M direct = T::gt(w, nv.hi);
    const DDv<T> phi = atan_ratio<T>(T::select(direct, nv.hi, w), T::select(direct, nv.lo, wl),
                                     T::select(direct, w, nv.hi), T::select(direct, wl, nv.lo),
                                     T::select(direct, rw, rn), T::mnot(direct));
    const typename T::V two = T::set1(2.0);
    return dd_div_r<T>(DDv<T>{two * phi.hi, two * phi.lo}, nv, rn);
}

// Log(q) given nv = |qv| as a double-double (the core's dd_norm, the kernels' direct form of
// it); the canonical sign is applied here, and qv = 0 gives 0. Accuracy: phi from atan_ratio is
// a double-double (error O(u^2) plus <= 0.015 u of phi), k = 2 phi/|qv| a double-double
// multiplied exactly, so v_i is one rounding from k's value. Small angles (|qv| < w/128):
// k = 2/w (1 - t^2/3 + ...), relative accuracy of v down to the smallest angle.
// nonzero: the caller has qv != 0 in every lane (the zero-vector lanes' selects are left out).
template <class T, bool nonzero = false>
inline void logmap(const typename T::V* q_in, const DDv<T>& nv, typename T::V* v) {
    using V = typename T::V;
    const typename T::M flip = canonical_flip<T>(q_in[0], q_in[1], q_in[2], q_in[3]);
    V q[4];
    for (int i = 0; i < 4; ++i) q[i] = T::select(flip, -q_in[i], q_in[i]);
    // rw = 1/w is used only where w > |qv| (the series and atan_ratio's direct form), which a
    // w at or below 2^-1000 cannot satisfy for a near-unit q: 1/w there would be 1/0 at w = 0 or
    // overflow for a subnormal w, so those lanes take 1/1
    const V zero = T::set1(0.0), one = T::set1(1.0);
    const V w = q[0], rw = one / T::select(T::gt(w, T::set1(0x1p-1000)), w, one);
    const typename T::M ser = log_series_regime<T>(w, nv.hi);
    typename T::M zv = T::eq(zero, one), atan = T::mnot(ser);
    if (!nonzero) {
        zv = T::eq(nv.hi, zero);
        atan = T::mnot(T::mor(ser, zv));
    }
    const DDv<T> k = choose<T, DDv<T>>(
        ser, atan, [&] { return log_k_series<T>(w, zero, rw, nv.hi); },
        [&] { return log_k_atan<T>(w, zero, rw, nv, T::set1(1.0) / nv.hi); });
    for (int i = 0; i < 3; ++i) {
        const DDv<T> p = two_prod<T>(k.hi, q[i + 1]);  // v_i = k x_i, one rounding from k's value
        const V r = p.hi + (p.lo + k.lo * q[i + 1]);
        v[i] = nonzero ? r : T::select(zv, zero, r);
    }
}

// qc_logmap per lane. Lanes are reproduced when |q|^2 is within kUnitTolerance of 1 (then the C
// layer's test passes and every |q_i| <= 1.00001), no component other than 0 is below
// kProductMin (every exact product of the regimes is then 0 or above 2^-800, and |qv| is in the
// direct range) and qv is not 0 (whose lanes would evaluate the regimes at |qv| = 0).
template <class T>
inline typename T::M logmap_checked(const typename T::V* q, typename T::V* v) {
    typename T::M ok = T::mand(clearly_unit<T>(q), not_tiny<T, 4>(q));
    ok = T::mand(ok, T::gt(max_abs<T, 3>(q + 1), T::set1(0.0)));
    if (!T::all(ok)) return ok;
    logmap<T, true>(q, dd_sqrt<T>(dd_sum_squares<T, 3>(q + 1)), v);
    return ok;
}

// ---- Exp(v) = exp(v/2) = [cos(theta/2), sin(theta/2)/theta v] (eq. 13, 15) -----------------

// qc_expmap per lane: exp_pure of v/2 (halving is exact but for subnormal components, which the
// kernels leave to the core).
template <class T>
inline typename T::M expmap_checked(const typename T::V* v, typename T::V* q) {
    using V = typename T::V;
    const V h = T::set1(0.5);
    const V a[3] = {h * v[0], h * v[1], h * v[2]};
    const V s = sum_squares_clamped<T>(a);
    const typename T::M ok = exp_pure_accepts<T>(a, s);
    if (!T::all(ok)) return ok;
    const Quat4<T> r = exp_pure_sq<T>(a, s);
    q[0] = r.w;
    q[1] = r.x;
    q[2] = r.y;
    q[3] = r.z;
    return ok;
}

// ---- Eq. 16-17 for q near unit ---------------------------------------------------------------
// Near unit: | |q|^2 - 1 | < kNearUnitSquaredNorm, which every rotation the C layer accepts
// satisfies; 1/|q|^2 is then a short series in delta = |q|^2 - 1 instead of a double-double
// division.

// R(q/|q|) v = v + (2/|q|^2) (w c + u x c), c = u x v, for q = [w, u] near unit (| |q| - 1 | <=
// 1e-5, the C layer checks). Every product is exact (two_prod) and every sum carries its error,
// so c and d = w c + u x c are double-doubles within O(u^2 |v|); 2/|q|^2 = 2 + s_l with
// s_l = -2 delta (1 - delta (1 - delta)), delta = |q|^2 - 1 from exact squares (|delta| <=
// 2.1e-5: the truncation is delta^4 ~ 2e-19 relative, and s_l d is 4e-5 of the result, so its
// roundings are negligible); 2 d is exact. The result v + 2 d + s_l d is one two_sum and one
// rounding: within ~0.5 ulp of |v| per component plus O(u^2 |v|).
// Operands: the components of q and v in the exact-product range (callers scale v by a power of
// two otherwise). The steps of rotate_rodrigues, each per component; callers may pass the
// components in any lane arrangement (one component per lane for a single rotation).
// c = a b - c d as a double-double (error O(u^2 (|a b| + |c d|))): a component of u x v.
template <class T>
inline DDv<T> rodrigues_cross(typename T::V a, typename T::V b, typename T::V c, typename T::V d) {
    const DDv<T> p = two_prod<T>(a, b), q = two_prod<T>(c, d);
    const DDv<T> s = two_sum<T>(p.hi, -q.hi);
    return {s.hi, s.lo + (p.lo - q.lo)};
}
// d_i = w c_i + a c_j - b c_k (a component of w c + u x c): three exact products of c's high
// parts, two two_sums, and the products with c's low parts added plainly (O(u) of the sum).
template <class T>
inline DDv<T> rodrigues_d(typename T::V w, const DDv<T>& c0, typename T::V a, const DDv<T>& c1,
                          typename T::V b, const DDv<T>& c2) {
    using V = typename T::V;
    const DDv<T> p0 = two_prod<T>(w, c0.hi), p1 = two_prod<T>(a, c1.hi),
                 p2 = two_prod<T>(-b, c2.hi);
    const DDv<T> s1 = two_sum<T>(p0.hi, p1.hi);
    const DDv<T> s2 = two_sum<T>(s1.hi, p2.hi);
    const V lo =
        ((s1.lo + s2.lo) + ((p0.lo + p1.lo) + p2.lo)) + ((w * c0.lo + a * c1.lo) - b * c2.lo);
    return {s2.hi, lo};
}
// s_l = 2/|q|^2 - 2 = -2 delta (1 - delta (1 - delta)), delta = |q|^2 - 1 from exact squares
// summed by two_sums (n2.hi - 1 is exact by Sterbenz).
template <class T>
inline typename T::V rodrigues_scale(typename T::V w, typename T::V x, typename T::V y,
                                     typename T::V z) {
    using V = typename T::V;
    const V q[4] = {w, x, y, z};
    const DDv<T> n2 = sum_squares<T, 4>(q);
    const V one = T::set1(1.0), two = T::set1(2.0);
    const V delta = (n2.hi - one) + n2.lo;
    return -two * (delta * (one - delta * (one - delta)));
}
// v + (2 + s_l) d: 2 d is exact, one two_sum and one rounding.
template <class T>
inline typename T::V rodrigues_out(typename T::V v, const DDv<T>& d, typename T::V sl) {
    const typename T::V two = T::set1(2.0);
    const DDv<T> r = two_sum<T>(v, two * d.hi);
    return r.hi + (r.lo + (two * d.lo + sl * d.hi));
}

// Eq. 16 for q/|q|: R = I - (2/|q|^2)([u x]^2 - w [u x]) written entry by entry as
// R_ii = 1 - 2 (u_j^2 + u_k^2)/|q|^2 and R_ij = 2 (u_i u_j -+ w u_k)/|q|^2, with the ten
// products exact, the sums double-doubles, and 1/|q|^2 = 1 + s_l/2: each entry is one
// two_sum (diagonal) or exact doubling and one rounding: within ~0.5 ulp (no cancellation
// survives in 1 - 2(y^2 + z^2) near pi or in u_i u_j - w u_k anywhere). R row-major.
template <class T>
inline void matrix_near_unit(typename T::V w, typename T::V x, typename T::V y, typename T::V z,
                             typename T::V R[9]) {
    using V = typename T::V;
    using D = DDv<T>;
    const D xx = two_prod<T>(x, x), yy = two_prod<T>(y, y), zz = two_prod<T>(z, z);
    const D xy = two_prod<T>(x, y), xz = two_prod<T>(x, z), yz = two_prod<T>(y, z);
    const D wx = two_prod<T>(w, x), wy = two_prod<T>(w, y), wz = two_prod<T>(w, z);
    const V h = T::set1(0.5) * rodrigues_scale<T>(w, x, y, z);  // 1/|q|^2 - 1
    const V one = T::set1(1.0), two = T::set1(2.0);
    // 1 - 2 (a + b)(1 + h)
    auto diag = [&](const D& a, const D& b) {
        const D t = dd_add<T>(a, b);
        const D r = two_sum<T>(one, -two * t.hi);
        return r.hi + (r.lo - two * (t.lo + t.hi * h));
    };
    // 2 (a + b)(1 + h)
    auto off = [&](const D& a, const D& b) {
        const D t = dd_add<T>(a, b);
        return two * (t.hi + (t.lo + t.hi * h));
    };
    R[0] = diag(yy, zz);
    R[4] = diag(xx, zz);
    R[8] = diag(xx, yy);
    R[1] = off(xy, neg<T>(wz));
    R[3] = off(xy, wz);
    R[2] = off(xz, wy);
    R[6] = off(xz, neg<T>(wy));
    R[5] = off(yz, neg<T>(wx));
    R[7] = off(yz, wx);
}

// sl: rodrigues_scale(w, x, y, z).
template <class T>
inline void rotate_rodrigues_scaled(typename T::V w, typename T::V x, typename T::V y,
                                    typename T::V z, typename T::V sl, typename T::V vx,
                                    typename T::V vy, typename T::V vz, typename T::V& ox,
                                    typename T::V& oy, typename T::V& oz) {
    using D = DDv<T>;
    const D cx = rodrigues_cross<T>(y, vz, z, vy), cy = rodrigues_cross<T>(z, vx, x, vz),
            cz = rodrigues_cross<T>(x, vy, y, vx);
    const D dx = rodrigues_d<T>(w, cx, y, cz, z, cy);
    const D dy = rodrigues_d<T>(w, cy, z, cx, x, cz);
    const D dz = rodrigues_d<T>(w, cz, x, cy, y, cx);
    ox = rodrigues_out<T>(vx, dx, sl);
    oy = rodrigues_out<T>(vy, dy, sl);
    oz = rodrigues_out<T>(vz, dz, sl);
}
template <class T>
inline void rotate_rodrigues(typename T::V w, typename T::V x, typename T::V y, typename T::V z,
                             typename T::V vx, typename T::V vy, typename T::V vz,
                             typename T::V& ox, typename T::V& oy, typename T::V& oz) {
    rotate_rodrigues_scaled<T>(w, x, y, z, rodrigues_scale<T>(w, x, y, z), vx, vy, vz, ox, oy, oz);
}

// qc_rotate (INV: qc_rotate_inverse, the rotation by the conjugate) per lane. Lanes are
// reproduced when q is clearly unit (so near unit: Rodrigues' form), q and v are in the exact
// product range and max |v_i| is in (kProductMin, kProductMax) (the core then does not scale v;
// every intermediate is below 2^404, the results finite).
template <class T, bool INV>
inline typename T::M rotate_checked(const typename T::V* q_in, const typename T::V* v,
                                    typename T::V* out) {
    using V = typename T::V;
    const V q[4] = {q_in[0], INV ? -q_in[1] : q_in[1], INV ? -q_in[2] : q_in[2],
                    INV ? -q_in[3] : q_in[3]};
    typename T::M ok = T::mand(in_product_range<T, 4>(q), clearly_unit<T>(q));
    // (declined before the arithmetic: a huge q or v would overflow there, inf - inf)
    if (!T::all(ok)) return ok;
    // q's part before v's test: for one q and many v it stays out of the loop
    const V sl = rodrigues_scale<T>(q[0], q[1], q[2], q[3]);
    const V m = max_abs<T, 3>(v);
    ok = T::mand(T::gt(m, T::set1(kProductMin)), T::lt(m, T::set1(kProductMax)));
    ok = T::mand(ok, in_product_range<T, 3>(v));
    if (!T::all(ok)) return ok;
    rotate_rodrigues_scaled<T>(q[0], q[1], q[2], q[3], sl, v[0], v[1], v[2], out[0], out[1],
                               out[2]);
    return ok;
}

// qc_to_matrix per lane (R row-major; entries of a unit q's matrix are bounded).
template <class T>
inline typename T::M to_matrix_checked(const typename T::V* q, typename T::V* R) {
    matrix_near_unit<T>(q[0], q[1], q[2], q[3], R);
    return T::mand(in_product_range<T, 4>(q), clearly_unit<T>(q));
}

}  // namespace lanes
}  // namespace quatcalc
