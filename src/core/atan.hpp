// SPDX-License-Identifier: MIT
// The arctangent of Log (so3.hpp logmap, circle.hpp logmap_dd) and logmap's regimes, written
// once over a lanes traits class I (lanes.hpp): the scalar core instantiates them with
// lanes::Scalar, the batch kernel (src/batch/simd_logmap.hpp) with its SIMD traits, so every
// lane performs the scalar core's IEEE operations in the same order. No libm; no Eigen (the
// kernels include no Eigen header); only templates and constant data (an inline function
// compiled in a *_avx*.cpp unit must not be shared with the baseline-ISA core).
#pragma once

#include "lanes.hpp"

namespace quatcalc {
namespace lanes {

// Reduction table of atan_ratio, index j: T_j = 2^-j, atan(T_j) and pi/2 - atan(T_j) as
// double-doubles (rounded from quad) for j = 0..8; j = 9 is T = 0 (ratios below 2^-8.5, no
// reduction); padded to 16 entries for lookup16.
inline constexpr double kAtanT[16] = {1.0,    0x1p-1, 0x1p-2, 0x1p-3, 0x1p-4, 0x1p-5,
                                      0x1p-6, 0x1p-7, 0x1p-8, 0.0,    0.0,    0.0,
                                      0.0,    0.0,    0.0,    0.0};
inline constexpr double kAtanHi[16] = {
    0.78539816339744828,    0.46364760900080609,   0.24497866312686414,
    0.12435499454676144,    0.06241880999595735,   0.031239833430268277,
    0.015623728620476831,   0.0078123410601011111, 0.0039062301319669718,
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
inline constexpr double kAtanLo[16] = {
    3.061616997868383e-17,   2.2698777452961687e-17,  1.0698755618734451e-17,
    -3.1253241424539383e-18, -1.5490756308295046e-18, -1.188442711587748e-18,
    -4.9136001365663039e-19, 1.5247608492487475e-19,  7.0238526236396441e-20,
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
inline constexpr double kAtanCoHi[16] = {
    0.78539816339744828, 1.1071487177940904, 1.3258176636680326, 1.4464413322481351,
    1.5083775167989393,  1.5395564933646284, 1.5551725981744198, 1.5629839857347956,
    1.5668900966629296,  1.5707963267948966, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
inline constexpr double kAtanCoLo[16] = {
    3.061616997868383e-17,   9.4044713735663794e-17, -8.8244293739511363e-17,
    9.2113239715450516e-17,  -6.6075234508751206e-18, -6.5948754553328313e-17,
    1.4886166119650498e-17,  -6.9891758563806151e-17, 9.282080486770799e-17,
    6.123233995736766e-17,   0.0, 0.0, 0.0, 0.0, 0.0, 0.0};

// x / y for double-doubles with ry = 1/y.hi (rounded) given, relative error O(u^2): lanes.hpp's
// dd_div with its two divisions replaced by products with ry (q is then within ~2u of x/y,
// the remainder x - q y is still formed exactly and corrects it), so that a reciprocal known
// early takes the divisions off logmap's critical path. Exact product: |x.hi| 0 or >= 2^-968.
template <class I>
inline DDv<I> dd_div_r(const DDv<I>& x, const DDv<I>& y, typename I::V ry) {
    const typename I::V q = x.hi * ry;
    const DDv<I> p = two_prod<I>(q, y.hi);
    const typename I::V r = ((((x.hi - p.hi) - p.lo) + x.lo) - q * y.lo) * ry;
    return fast_two_sum<I>(q, r);
}

// atan(r) for a double-double r = rh + rl with |r| <= 3 - 2 sqrt 2 = 0.1716 (the reduction's
// bound, at y/x = 1/sqrt 2), as a double-double. Taylor series atan r = r - r^3/3 + r^5/5 ...
// through r^21/21: the series alternates with decreasing terms, so the truncation is below
// the first omitted term, |r| (r^2)^11/23 < 2^-60 |r|. Only d = atan(rh) - rh = rh p(rh^2),
// |d| < 0.01 |rh|, is rounded (Estrin's scheme, for a short dependency chain: a few u of d,
// < 0.05 u of |r|, 0.047 u measured against quad); rl enters through atan' = 1/(1 + r^2)
// = 1 - r^2 + O(r^4) (the O(r^4 rl) left is < 2^-63 |r|).
template <class I>
inline DDv<I> atan_reduced(const DDv<I>& r) {
    using V = typename I::V;
    auto c = [](double x) { return I::set1(x); };
    const V z = r.hi * r.hi, z2 = z * z, z4 = z2 * z2;
    // p(z) = sum_{k=1..10} (-1)^k z^(k-1)/(2k+1)
    const V p01 = c(-1.0 / 3.0) + z * c(1.0 / 5.0), p23 = c(-1.0 / 7.0) + z * c(1.0 / 9.0);
    const V p45 = c(-1.0 / 11.0) + z * c(1.0 / 13.0), p67 = c(-1.0 / 15.0) + z * c(1.0 / 17.0);
    const V p89 = c(-1.0 / 19.0) + z * c(1.0 / 21.0);
    const V p = (p01 + z2 * p23) + z4 * ((p45 + z2 * p67) + z4 * p89);
    const V d = r.hi * (z * p);
    return fast_two_sum<I>(r.hi, d + (r.lo - r.lo * z));
}

// atan(y/x), or pi/2 - atan(y/x) in the lanes of co, for 0 <= y <= x (y, x double-doubles: the
// norm |qv| with its low part, w with the low part of a compensated product, or a low part 0;
// rx = 1/xh rounded), as a double-double. Rounding atan's result (half an ulp of the angle: up
// to 1 u relative at the bottom of a binade) would be the largest error left in logmap, so the
// angle is split as c + atan(r), r = (y - x T)/(x + y T), with T = 2^-j the power of two
// nearest to y/x (j = 0..8) and c = atan(T) (or pi/2 - atan(T)) a double-double constant, or
// T = 0 below y/x = 2^-8.5. y - x T and x + y T are formed in double-double (yh - xh T is
// exact, Sterbenz: y/x is within sqrt 2 of T), r by dd_div_r and atan(r) by atan_reduced: the
// error is O(u^2) plus atan_reduced's < 0.05 u of |r|, and |r| <= 0.29 of the angle (all of it
// only for T = 0 without co, which logmap's regimes never use): <= 0.015 u of the angle
// otherwise (0.011 u measured). Any j is correct near the boundaries (|r| then exceeds 0.1716
// by O(u) only), so j comes from y/x rounded twice (yh rx).
// Exact products (two_prod in dd_div_r) need yh - xh T 0 or above 2^-968: it is a multiple of
// ulp(yh) or ulp(xh T), so yh and xh T above 2^-900 suffice.
template <class I>
inline DDv<I> atan_ratio(typename I::V yh, typename I::V yl, typename I::V xh, typename I::V xl,
                         typename I::V rx, typename I::M co) {
    using V = typename I::V;
    const V t = yh * rx;
    // j = -floor(log2(t sqrt 2)), in [0, 9]; exponent() is -1023 for t = 0 (j = 9)
    V j = I::set1(0.0) - I::exponent(t * I::set1(1.4142135623730951));
    j = I::vmax(I::vmin(j, I::set1(9.0)), I::set1(0.0));
    const V T = I::lookup16(kAtanT, j);
    // y - x T: yh - xh T is exact; the low parts as a second term (not normalised: dd_div_r
    // needs no more, and where yh - xh T cancels to a few ulps the quotient is O(u) and its
    // rounding O(u^2)). x + y T: an exact two_sum and the low parts.
    const DDv<I> num{yh - xh * T, yl - xl * T};
    const DDv<I> s = two_sum<I>(xh, yh * T);
    const DDv<I> den{s.hi, s.lo + (xl + yl * T)};
    DDv<I> a = atan_reduced<I>(dd_div_r<I>(num, den, I::set1(1.0) / den.hi));
    a = DDv<I>{I::select(co, -a.hi, a.hi), I::select(co, -a.lo, a.lo)};
    const V ch = I::select(co, I::lookup16(kAtanCoHi, j), I::lookup16(kAtanHi, j));
    const V cl = I::select(co, I::lookup16(kAtanCoLo, j), I::lookup16(kAtanLo, j));
    const DDv<I> c = fast_two_sum<I>(ch, a.hi);
    return fast_two_sum<I>(c.hi, (c.lo + a.lo) + cl);
}

// ---- Log's regimes (so3.hpp logmap, circle.hpp logmap_dd) ---------------------------------
// v = k qv with k = 2 phi/|qv|, phi = atan2(|qv|, w), for q canonical (w >= 0) and |qv| > 0.

// so3.hpp canonical()'s sign rule: flip q when w < 0, or w == 0 and the first non-zero vector
// component is negative.
template <class I>
inline typename I::M canonical_flip(typename I::V w, typename I::V x, typename I::V y,
                                    typename I::V z) {
    const typename I::V zero = I::set1(0.0);
    const typename I::M wz = I::eq(w, zero);
    if (!I::any(wz)) return I::lt(w, zero);  // (the usual case, at less cost)
    typename I::M f = I::lt(z, zero);
    f = I::mor(I::lt(y, zero), I::mand(I::eq(y, zero), f));
    f = I::mor(I::lt(x, zero), I::mand(I::eq(x, zero), f));
    return I::mor(I::lt(w, zero), I::mand(wz, f));
}

// The small-angle regime, |qv| < w/128 (nvh: |qv| rounded).
template <class I>
inline typename I::M log_series_regime(typename I::V w, typename I::V nvh) {
    return I::lt(nvh, w * I::set1(0x1p-7));
}

// k there: 2/(w + wl) (1 - t^2/3 + t^4/5 ...), t = |qv|/w, with 2/(w + wl) a double-double:
// relative accuracy of v down to the smallest angle. |qv|'s rounding only enters through
// t^2/3 (< 2^-14): nvh need not carry its low part. Truncation t^10/11 < 2^-70. rw = 1/w.
template <class I>
inline DDv<I> log_k_series(typename I::V w, typename I::V wl, typename I::V rw,
                           typename I::V nvh) {
    using V = typename I::V;
    const V t = nvh * rw, t2 = t * t;
    auto c = [](double x) { return I::set1(x); };
    const V d = t2 * (c(1.0 / 3.0) - t2 * (c(1.0 / 5.0) - t2 * (c(1.0 / 7.0) - t2 * c(1.0 / 9.0))));
    const DDv<I> i = dd_div_r<I>(DDv<I>{I::set1(2.0), I::set1(0.0)}, DDv<I>{w, wl}, rw);
    return fast_two_sum<I>(i.hi, i.lo - i.hi * d);
}

// k elsewhere, with |qv| = nv a double-double (its error would pass to phi at weight
// sin(theta)) and w = w + wl (rw = 1/w, rn = 1/nv.hi): phi = atan(|qv|/w) for w > |qv|
// (theta < pi/2), else pi/2 - atan(w/|qv|), both by one atan_ratio on the selected operands.
template <class I>
inline DDv<I> log_k_atan(typename I::V w, typename I::V wl, typename I::V rw, const DDv<I>& nv,
                         typename I::V rn) {
    const typename I::M direct = I::gt(w, nv.hi);
    const DDv<I> phi =
        atan_ratio<I>(I::select(direct, nv.hi, w), I::select(direct, nv.lo, wl),
                      I::select(direct, w, nv.hi), I::select(direct, wl, nv.lo),
                      I::select(direct, rw, rn), I::mnot(direct));
    const typename I::V two = I::set1(2.0);
    return dd_div_r<I>(DDv<I>{two * phi.hi, two * phi.lo}, nv, rn);
}

// v_i = k x_i: the product exact, so v_i is one rounding from k's value.
template <class I>
inline typename I::V log_component(const DDv<I>& k, typename I::V x) {
    const DDv<I> p = two_prod<I>(k.hi, x);
    return p.hi + (p.lo + k.lo * x);
}

}  // namespace lanes
}  // namespace quatcalc
