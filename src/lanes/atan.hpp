// SPDX-License-Identifier: MIT
// The arctangent of Log in double-double: a table reduction and a short series, with the same IEEE
// operations in every lane (no libm).
#pragma once

#include "dd.hpp"

namespace quatcalc {
namespace lanes {

// pi, pi/2 and 2 pi as double-doubles (hi the rounded value, lo the next 53 bits).
constexpr double kPiHi = 3.141592653589793116, kPiLo = 1.2246467991473532e-16;
constexpr double kHalfPiHi = 1.5707963267948966192, kHalfPiLo = 6.123233995736766e-17;
constexpr double kTwoPiHi = 6.283185307179586232, kTwoPiLo = 2.4492935982947064e-16;

// Reduction table of atan_ratio, index j: T_j = 2^-j, atan(T_j) and pi/2 - atan(T_j) as
// double-doubles (rounded from quad) for j = 0..8; j = 9 is T = 0 (ratios below 2^-8.5, no
// reduction); padded to 16 entries for lookup16.
inline constexpr double kAtanT[16] = {1.0,    0x1p-1, 0x1p-2, 0x1p-3, 0x1p-4, 0x1p-5,
                                      0x1p-6, 0x1p-7, 0x1p-8, 0.0,    0.0,    0.0,
                                      0.0,    0.0,    0.0,    0.0};
inline constexpr double kAtanHi[16] = {0.78539816339744828,
                                       0.46364760900080609,
                                       0.24497866312686414,
                                       0.12435499454676144,
                                       0.06241880999595735,
                                       0.031239833430268277,
                                       0.015623728620476831,
                                       0.0078123410601011111,
                                       0.0039062301319669718,
                                       0.0,
                                       0.0,
                                       0.0,
                                       0.0,
                                       0.0,
                                       0.0,
                                       0.0};
inline constexpr double kAtanLo[16] = {3.061616997868383e-17,
                                       2.2698777452961687e-17,
                                       1.0698755618734451e-17,
                                       -3.1253241424539383e-18,
                                       -1.5490756308295046e-18,
                                       -1.188442711587748e-18,
                                       -4.9136001365663039e-19,
                                       1.5247608492487475e-19,
                                       7.0238526236396441e-20,
                                       0.0,
                                       0.0,
                                       0.0,
                                       0.0,
                                       0.0,
                                       0.0,
                                       0.0};
inline constexpr double kAtanCoHi[16] = {0.78539816339744828,
                                         1.1071487177940904,
                                         1.3258176636680326,
                                         1.4464413322481351,
                                         1.5083775167989393,
                                         1.5395564933646284,
                                         1.5551725981744198,
                                         1.5629839857347956,
                                         1.5668900966629296,
                                         1.5707963267948966,
                                         0.0,
                                         0.0,
                                         0.0,
                                         0.0,
                                         0.0,
                                         0.0};
inline constexpr double kAtanCoLo[16] = {3.061616997868383e-17,
                                         9.4044713735663794e-17,
                                         -8.8244293739511363e-17,
                                         9.2113239715450516e-17,
                                         -6.6075234508751206e-18,
                                         -6.5948754553328313e-17,
                                         1.4886166119650498e-17,
                                         -6.9891758563806151e-17,
                                         9.282080486770799e-17,
                                         6.123233995736766e-17,
                                         0.0,
                                         0.0,
                                         0.0,
                                         0.0,
                                         0.0,
                                         0.0};

// p(z) = sum_{k=1..10} (-1)^k z^(k-1)/(2k+1), atan r = r + r z p(r^2) through r^21 (Estrin's
// scheme; also the fast tier's, src/lanes/fast_circle.hpp).
template <class T>
inline typename T::V atan_tail(typename T::V z) {
    using V = typename T::V;
    auto c = [](double x) { return T::set1(x); };
    const V z2 = z * z, z4 = z2 * z2;
    const V p01 = c(-1.0 / 3.0) + z * c(1.0 / 5.0), p23 = c(-1.0 / 7.0) + z * c(1.0 / 9.0);
    const V p45 = c(-1.0 / 11.0) + z * c(1.0 / 13.0), p67 = c(-1.0 / 15.0) + z * c(1.0 / 17.0);
    const V p89 = c(-1.0 / 19.0) + z * c(1.0 / 21.0);
    return (p01 + z2 * p23) + z4 * ((p45 + z2 * p67) + z4 * p89);
}

// atan(r) for a double-double r = rh + rl with |r| <= 3 - 2 sqrt 2 = 0.1716 (the reduction's
// bound, at y/x = 1/sqrt 2), as a double-double. Taylor series atan r = r - r^3/3 + r^5/5 ...
// through r^21/21: the series alternates with decreasing terms, so the truncation is below
// the first omitted term, |r| (r^2)^11/23 < 2^-60 |r|. Only d = atan(rh) - rh = rh p(rh^2),
// |d| < 0.01 |rh|, is rounded (Estrin's scheme, for a short dependency chain: a few u of d,
// < 0.05 u of |r|, 0.047 u measured against quad); rl enters through atan' = 1/(1 + r^2)
// = 1 - r^2 + O(r^4) (the O(r^4 rl) left is < 2^-63 |r|).
template <class T>
inline DDv<T> atan_reduced(const DDv<T>& r) {
    using V = typename T::V;
    const V z = r.hi * r.hi;
    const V p = atan_tail<T>(z);
    const V d = r.hi * (z * p);
    return fast_two_sum<T>(r.hi, d + (r.lo - r.lo * z));
}

// atan(y/x), or pi/2 - atan(y/x) in the lanes of co, for 0 <= y <= x (y, x double-doubles: the
// norm |qv| with its low part, w with the low part of a compensated product, or a low part 0;
// rx = 1/xh rounded), as a double-double. Rounding atan's result (half an ulp of the angle: up
// to 1 u relative at the bottom of a binade) would be the largest error left in Log, so the
// angle is split as c + atan(r), r = (y - x Tj)/(x + y Tj), with Tj = 2^-j the power of two
// nearest to y/x (j = 0..8) and c = atan(Tj) (or pi/2 - atan(Tj)) a double-double constant, or
// Tj = 0 below y/x = 2^-8.5. y - x Tj and x + y Tj are formed in double-double (yh - xh Tj is
// exact, Sterbenz: y/x is within sqrt 2 of Tj), r by dd_div_r and atan(r) by atan_reduced: the
// error is O(u^2) plus atan_reduced's < 0.05 u of |r|, and |r| <= 0.29 of the angle (all of it
// only for Tj = 0 without co, which Log's regimes never use): <= 0.015 u of the angle
// otherwise (0.011 u measured). Any j is correct near the boundaries (|r| then exceeds 0.1716
// by O(u) only), so j comes from y/x rounded twice (yh rx).
// Exact products (two_prod in dd_div_r) need yh - xh Tj 0 or above 2^-968: it is a multiple of
// ulp(yh) or ulp(xh Tj), so yh and xh Tj above 2^-900 suffice.
template <class T>
inline DDv<T> atan_ratio(typename T::V yh, typename T::V yl, typename T::V xh, typename T::V xl,
                         typename T::V rx, typename T::M co) {
    using V = typename T::V;
    const V t = yh * rx;
    // j = -floor(log2(t sqrt 2)), in [0, 9]; exponent() is -1023 for t = 0 (j = 9)
    V j = T::set1(0.0) - T::exponent(t * T::set1(1.4142135623730951));
    j = T::vmax(T::vmin(j, T::set1(9.0)), T::set1(0.0));
    const V Tj = T::lookup16(kAtanT, j);
    // y - x Tj: yh - xh Tj is exact; the low parts as a second term (not normalised: dd_div_r
    // needs no more, and where yh - xh Tj cancels to a few ulps the quotient is O(u) and its
    // rounding O(u^2)). x + y Tj: an exact two_sum and the low parts.
    const DDv<T> num{yh - xh * Tj, yl - xl * Tj};
    const DDv<T> s = two_sum<T>(xh, yh * Tj);
    const DDv<T> den{s.hi, s.lo + (xl + yl * Tj)};
    DDv<T> a = atan_reduced<T>(dd_div_r<T>(num, den, T::set1(1.0) / den.hi));
    a = DDv<T>{T::select(co, -a.hi, a.hi), T::select(co, -a.lo, a.lo)};
    const V ch = T::select(co, T::lookup16(kAtanCoHi, j), T::lookup16(kAtanHi, j));
    const V cl = T::select(co, T::lookup16(kAtanCoLo, j), T::lookup16(kAtanLo, j));
    const DDv<T> c = fast_two_sum<T>(ch, a.hi);
    return fast_two_sum<T>(c.hi, (c.lo + a.lo) + cl);
}

// atan2(y, x) in (-pi, pi] for double-doubles not both zero (the core rescales them so that the
// larger is in [1/2, 1), where atan_ratio's products are exact), with xneg, yneg the sign bits
// of x.hi and y.hi: the octant folded onto 0 <= y <= x and unfolded with pi in double-double.
template <class T>
inline DDv<T> dd_atan2_direct(const DDv<T>& y_in, const DDv<T>& x_in, typename T::M xneg,
                              typename T::M yneg) {
    const DDv<T> y = dd_abs<T>(y_in), x = dd_abs<T>(x_in);
    const typename T::M co = dd_less<T>(x, y);
    const DDv<T> n = DDv<T>::select(co, x, y), d = DDv<T>::select(co, y, x);
    DDv<T> a = atan_ratio<T>(n.hi, n.lo, d.hi, d.lo, T::set1(1.0) / d.hi, co);
    a = DDv<T>::select(xneg, dd_sub<T>(dd_const<T>(kPiHi, kPiLo), a), a);
    return DDv<T>::select(yneg, neg<T>(a), a);
}
// x reduced to (-pi, pi] by adding a multiple of 2 pi, for |x| < 4 pi (at most two steps each
// way; exact in double-double).
template <class T>
inline DDv<T> dd_wrap_pi(DDv<T> x) {
    const DDv<T> pi = dd_const<T>(kPiHi, kPiLo), two_pi = dd_const<T>(kTwoPiHi, kTwoPiLo);
    for (int k = 0; k < 2; ++k) {
        const typename T::M m = dd_less<T>(pi, x);
        if (T::any(m)) x = DDv<T>::select(m, dd_sub<T>(x, two_pi), x);
    }
    for (int k = 0; k < 2; ++k) {
        const typename T::M m = T::mnot(dd_less<T>(neg<T>(pi), x));
        if (T::any(m)) x = DDv<T>::select(m, dd_add<T>(x, two_pi), x);
    }
    return x;
}

}  // namespace lanes
}  // namespace quatcalc
