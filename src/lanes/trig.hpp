// SPDX-License-Identifier: MIT
// sin and cos together of a double-double argument x = hi + lo, |hi| <= kTrigMax, with the same
// IEEE operations in every lane (no libm: glibc's sin/cos are neither vectorisable nor
// reproducible by a kernel). Results are double-doubles hi + lo, not renormalised (|lo| <= ~2
// ulp(hi)): every caller adds lo to something or rounds hi + lo, and a kernel's speed is bound
// by the number of additions.
//
// Error (u = 2^-53), f = sin x or cos x: |hi + lo - f| <= 0.017 u |f| + 2^-83, measured
// against __float128 on 6e6 arguments of either sign in [1/16, 2^24] (log-uniform) and next to
// multiples of pi/2 (max 0.0159 u relative, 2^-84 absolute in the reduction); hi + lo rounded
// to double is then within 0.508 ulp of f (measured 0.5071 where |f| > 2^-20; smaller |f| have
// the absolute bound).
//
// 1. Reduction (Cody-Waite): k = round(hi 2/pi), r = x - k pi/2 with pi/2 = C1 + C2 + C3 + d,
//    |d| < 2^-114. C1 and C2 have 29 significant bits and k < 2^24 (|hi| <= 2^24), so k C1 and
//    k C2 are exact. hi - k C1 is exact: for k != 0, |hi| >= 2^e >= 1/2 and hi, k C1 are
//    multiples of ulp(hi) = 2^(e-52) <= 2^-29 (C1 is one of 2^-26), with a difference below
//    pi/4 + 2^-27 < 2^(e+1). (hi - k C1) - k C2 is an exact two_sum; lo - k C3 (< 2^-29) is
//    rounded, an error below 2^-53 (|lo| + |k C3|) <= ~2^-106 |hi| + 2^-88, i.e. below the
//    uncertainty of hi + lo itself, and joins by a two_sum. Error: that plus k |d| < 2^-90,
//    absolute. |r| <= pi/4 + 2^-27 (the excess where hi 2/pi rounds across a half-integer).
// 2. sin r = r + r z P(z), P = -1/6 + z Sp(z); cos r = 1 + z (-1/2 + z (1/24 + z U(z))),
//    z = r^2 (double-double). Taylor through r^17 and r^18: the truncation, r^19/19! and
//    r^20/20! at |r| = pi/4, is below 2^-63 of sin r and 2^-67 of cos r, negligible. Sp and U
//    are evaluated in double (relative weight in the result <= 0.0032 and 5e-4, so their
//    few-u errors cost ~0.01 u and ~0.002 u), the -1/6, 1/24, -1/2 and 1 steps in
//    double-double (each a fast_two_sum: the constant dominates).
// 3. Quadrant: sin x and cos x are +-sin r or +-cos r by k mod 4 (selects).
#pragma once

#include "dd.hpp"

namespace quatcalc {
namespace lanes {

constexpr double kPi = 3.14159265358979323846;

// The bound B on |hi|: k C1, k C2 stay exact for k < 2^24.
constexpr double kTrigMax = 0x1p24;
// 2/pi rounded, and pi/2 = kPiHalf1 + kPiHalf2 + kPiHalf3 + d (|d| < 2^-114; the first two of
// 29 significant bits) for the Cody-Waite reduction (also the fast tier's).
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
constexpr double kPiHalf1 = 0x1.921fb54p+0, kPiHalf2 = 0x1.10b4612p-30,
                 kPiHalf3 = -0x1.676733ae8fe48p-60;

// The tails of the Taylor series of sin and cos in z = r^2 (|r| <= pi/4 + 2^-27), in double
// (also the fast tier's, src/lanes/fast_circle.hpp): sin r = r + r z (-1/6 + z Sp(z)),
// Sp = 1/5! - z/7! + ... + z^6/17!; cos r = 1 + z (-1/2 + z (1/24 + z U(z))),
// U = -1/6! + z/8! - ... - z^6/18! (rounded coefficients).
template <class T>
inline typename T::V sin_tail(typename T::V zh) {
    typename T::V Sp = T::set1(0x1.952c77030ad4ap-49);
    Sp = T::set1(-0x1.ae7f3e733b81fp-41) + zh * Sp;
    Sp = T::set1(0x1.6124613a86d09p-33) + zh * Sp;
    Sp = T::set1(-0x1.ae64567f544e4p-26) + zh * Sp;
    Sp = T::set1(0x1.71de3a556c734p-19) + zh * Sp;
    Sp = T::set1(-0x1.a01a01a01a01ap-13) + zh * Sp;
    Sp = T::set1(0x1.1111111111111p-7) + zh * Sp;
    return Sp;
}
template <class T>
inline typename T::V cos_tail(typename T::V zh) {
    typename T::V U = T::set1(-0x1.6827863b97d97p-53);
    U = T::set1(0x1.ae7f3e733b81fp-45) + zh * U;
    U = T::set1(-0x1.93974a8c07c9dp-37) + zh * U;
    U = T::set1(0x1.1eed8eff8d898p-29) + zh * U;
    U = T::set1(-0x1.27e4fb7789f5cp-22) + zh * U;
    U = T::set1(0x1.a01a01a01a01ap-16) + zh * U;
    U = T::set1(-0x1.6c16c16c16c17p-10) + zh * U;
    return U;
}

template <class T>
struct SinCos {
    DDv<T> sin, cos;
};

// sin and cos of r + j pi/2 given the reduced argument r (|r| <= pi/4 + 2^-27, a double-double
// not necessarily normalised) and j = k mod 4 in {-2, ..., 2}: steps 2 and 3 above, for this
// file's reduction and for the core's beyond kTrigMax (src/core/huge_trig.hpp). (Products of r
// do not underflow while |r| >= 2^-480; r = 0 is exact too.)
template <class T>
inline SinCos<T> sin_cos_reduced(const DDv<T>& r, typename T::V j) {
    using V = typename T::V;
    using D = DDv<T>;
    const D p = two_prod<T>(r.hi, r.hi);
    const D z{p.hi, p.lo + T::set1(2.0) * (r.hi * r.lo)};  // r^2
    const V zh = z.hi;

    // sin r = r + r (z P), P = -1/6 + z Sp, Sp = 1/5! - z/7! + ... + z^6/17! (rounded coefficients)
    const V Sp = sin_tail<T>(zh);
    const D P = add_const<T>(-0x1.5555555555555p-3, -0x1.5555555555555p-57, zh * Sp);
    const D rzp = mul_dd<T>(r, mul_dd<T>(z, P));  // |r z P| <= 0.103 |r|
    const D s0 = fast_two_sum<T>(r.hi, rzp.hi);
    const D s{s0.hi, s0.lo + (r.lo + rzp.lo)};

    // cos r = 1 + z (-1/2 + z Q), Q = 1/24 + z U, U = -1/6! + z/8! - ... - z^6/18!
    const V U = cos_tail<T>(zh);
    const D Q = add_const<T>(0x1.5555555555555p-5, 0x1.5555555555555p-59, zh * U);
    const D Pc = add_const<T>(-0.5, mul_dd<T>(z, Q));
    const D c = add_const<T>(1.0, mul_dd<T>(z, Pc));

    // x = r + j pi/2: sin x = sin r, cos r, -sin r, -cos r for j = 0, 1, +-2, -1;
    // cos x = cos r, -sin r, -cos r, sin r.
    const V aj = T::abs(j);
    const typename T::M odd = T::eq(aj, T::set1(1.0)), two = T::eq(aj, T::set1(2.0));
    const typename T::M sneg = T::mor(two, T::eq(j, T::set1(-1.0)));
    const typename T::M cneg = T::mor(two, T::eq(j, T::set1(1.0)));
    const D so{T::select(odd, c.hi, s.hi), T::select(odd, c.lo, s.lo)};
    const D co{T::select(odd, s.hi, c.hi), T::select(odd, s.lo, c.lo)};
    return {D{T::select(sneg, -so.hi, so.hi), T::select(sneg, -so.lo, so.lo)},
            D{T::select(cneg, -co.hi, co.hi), T::select(cneg, -co.lo, co.lo)}};
}

// (The callers have |hi| >= 1/16, so no product here underflows: two_prod is exact in every
// traits class, and the scalar and SIMD results agree bitwise.)
template <class T>
inline SinCos<T> sin_cos(const DDv<T>& x) {
    using V = typename T::V;
    using D = DDv<T>;
    // k = round(hi 2/pi); r = ((hi - k C1) - k C2) + (lo - k C3), pi/2 = C1 + C2 + C3 + d
    const V k = round_int<T>(x.hi * T::set1(kTwoOverPi));
    const V t = x.hi - k * T::set1(kPiHalf1);              // exact
    const D r1 = two_sum<T>(t, -(k * T::set1(kPiHalf2)));  // exact
    const D r2 = two_sum<T>(r1.hi, x.lo - k * T::set1(kPiHalf3));
    const D r{r2.hi, r2.lo + r1.lo};
    return sin_cos_reduced<T>(r, k - T::set1(4.0) * round_int<T>(T::set1(0.25) * k));
}

}  // namespace lanes
}  // namespace quatcalc
