// SPDX-License-Identifier: MIT
// sin and cos together of a double-double argument x = hi + lo, |hi| <= kTrigMax, and the two
// regimes of algebra.hpp's exp_pure built on them (at the end). Generic over the lanes traits
// (lanes.hpp), so that the scalar core and the SIMD batch kernels evaluate them with the same
// IEEE operations (no libm: glibc's sin/cos are neither vectorisable nor reproducible by a
// kernel). Results are double-doubles hi + lo, not renormalised (|lo| <= ~2 ulp(hi)): every
// caller adds lo to something or rounds hi + lo, and the batch kernel's speed is bound by the
// number of additions.
//
// Error (u = 2^-53), f = sin x or cos x: |hi + lo - f| <= 0.017 u |f| + 2^-83, measured
// against __float128 on 6e6 arguments of either sign in [1/16, 2^24] (log-uniform) and next to
// multiples of pi/2 (max 0.0159 u relative, 2^-84 absolute in the reduction); hi + lo rounded
// to double is then within 0.508 ulp of f (measured 0.5071 where |f| > 2^-20; smaller |f| have
// the absolute bound). tests/algebra/test_expmap_sweep.c checks exp_pure built on them.
//
// 1. Reduction (Cody-Waite): k = round(hi 2/pi), r = x - k pi/2 with pi/2 = C1 + C2 + C3 + d,
//    |d| < 2^-114. C1 and C2 have 29 significant bits and k < 2^24 (|hi| <= 2^24), so k C1 and
//    k C2 are exact. hi - k C1 is exact: for k != 0, |hi| >= 2^e >= 1/2 and hi, k C1 are
//    multiples of ulp(hi) = 2^(e-52) <= 2^-29 (C1 is one of 2^-26), with a difference below
//    pi/4 + 2^-27 < 2^(e+1). (hi - k C1) - k C2 is an exact two_sum; lo - k C3 (< 2^-29) is
//    rounded, an error below 2^-53 (|lo| + |k C3|) <= ~2^-106 |hi| + 2^-88, i.e. below the
//    uncertainty of hi + lo itself, and joins by a two_sum. Error: that plus k |d| < 2^-90,
//    absolute. |r| <= pi/4 + 2^-27 (the excess where hi 2/pi rounds across a half-integer).
// 2. sin r = r + r z P(z), P = -1/6 + z T(z); cos r = 1 + z (-1/2 + z (1/24 + z U(z))),
//    z = r^2 (double-double). Taylor through r^17 and r^18: the truncation, r^19/19! and
//    r^20/20! at |r| = pi/4, is below 2^-63 of sin r and 2^-67 of cos r, negligible. T and U
//    are evaluated in double (relative weight in the result <= 0.0032 and 5e-4, so their
//    few-u errors cost ~0.01 u and ~0.002 u), the -1/6, 1/24, -1/2 and 1 steps in
//    double-double (each a fast_two_sum: the constant dominates).
// 3. Quadrant: sin x and cos x are +-sin r or +-cos r by k mod 4 (selects).
#pragma once

#include "lanes.hpp"

namespace quatcalc {
namespace trig {

// The bound B on |hi|: k C1, k C2 stay exact for k < 2^24.
constexpr double kTrigMax = 0x1p24;

template <class I>
struct SinCos {
    lanes::DDv<I> sin, cos;
};

// x y for double-doubles (x.lo y.lo dropped), not renormalised: relative error O(u^2).
template <class I>
inline lanes::DDv<I> mul_dd(const lanes::DDv<I>& x, const lanes::DDv<I>& y) {
    const lanes::DDv<I> p = lanes::two_prod<I>(x.hi, y.hi);
    return {p.hi, p.lo + (x.hi * y.lo + x.lo * y.hi)};
}
// c + cl + x for a double x with |x| <= |c|, and c + x for a double-double x with |x.hi| <= |c|
// (c exact), not renormalised.
template <class I>
inline lanes::DDv<I> add_const(double c, double cl, typename I::V x) {
    const lanes::DDv<I> s = lanes::fast_two_sum<I>(I::set1(c), x);
    return {s.hi, s.lo + I::set1(cl)};
}
template <class I>
inline lanes::DDv<I> add_const(double c, const lanes::DDv<I>& x) {
    const lanes::DDv<I> s = lanes::fast_two_sum<I>(I::set1(c), x.hi);
    return {s.hi, s.lo + x.lo};
}

// (The callers have |hi| >= 1/16, so no product here underflows: lanes.hpp's two_prod is exact
// in every traits class, and the scalar and SIMD results agree bitwise.)
template <class I>
inline SinCos<I> sin_cos(const lanes::DDv<I>& x) {
    using V = typename I::V;
    using D = lanes::DDv<I>;
    // k = round(hi 2/pi); r = ((hi - k C1) - k C2) + (lo - k C3), pi/2 = C1 + C2 + C3 + d
    const V k = lanes::round_int<I>(x.hi * I::set1(0x1.45f306dc9c883p-1));
    const V t = x.hi - k * I::set1(0x1.921fb54p+0);                 // exact
    const D r1 = lanes::two_sum<I>(t, -(k * I::set1(0x1.10b4612p-30)));  // exact
    const D r2 = lanes::two_sum<I>(r1.hi, x.lo - k * I::set1(-0x1.676733ae8fe48p-60));
    const D r{r2.hi, r2.lo + r1.lo};

    const D p = lanes::two_prod<I>(r.hi, r.hi);
    const D z{p.hi, p.lo + I::set1(2.0) * (r.hi * r.lo)};  // r^2
    const V zh = z.hi;

    // sin r = r + r (z P), P = -1/6 + z T, T = 1/5! - z/7! + ... + z^6/17! (rounded coefficients)
    V T = I::set1(0x1.952c77030ad4ap-49);
    T = I::set1(-0x1.ae7f3e733b81fp-41) + zh * T;
    T = I::set1(0x1.6124613a86d09p-33) + zh * T;
    T = I::set1(-0x1.ae64567f544e4p-26) + zh * T;
    T = I::set1(0x1.71de3a556c734p-19) + zh * T;
    T = I::set1(-0x1.a01a01a01a01ap-13) + zh * T;
    T = I::set1(0x1.1111111111111p-7) + zh * T;
    const D P = add_const<I>(-0x1.5555555555555p-3, -0x1.5555555555555p-57, zh * T);
    const D rzp = mul_dd<I>(r, mul_dd<I>(z, P));  // |r z P| <= 0.103 |r|
    const D s0 = lanes::fast_two_sum<I>(r.hi, rzp.hi);
    const D s{s0.hi, s0.lo + (r.lo + rzp.lo)};

    // cos r = 1 + z (-1/2 + z Q), Q = 1/24 + z U, U = -1/6! + z/8! - ... - z^6/18!
    V U = I::set1(-0x1.6827863b97d97p-53);
    U = I::set1(0x1.ae7f3e733b81fp-45) + zh * U;
    U = I::set1(-0x1.93974a8c07c9dp-37) + zh * U;
    U = I::set1(0x1.1eed8eff8d898p-29) + zh * U;
    U = I::set1(-0x1.27e4fb7789f5cp-22) + zh * U;
    U = I::set1(0x1.a01a01a01a01ap-16) + zh * U;
    U = I::set1(-0x1.6c16c16c16c17p-10) + zh * U;
    const D Q = add_const<I>(0x1.5555555555555p-5, 0x1.5555555555555p-59, zh * U);
    const D Pc = add_const<I>(-0.5, mul_dd<I>(z, Q));
    const D c = add_const<I>(1.0, mul_dd<I>(z, Pc));

    // x = r + j pi/2, j = k mod 4 in {-2, ..., 2}: sin x = sin r, cos r, -sin r, -cos r for
    // j = 0, 1, +-2, -1; cos x = cos r, -sin r, -cos r, sin r.
    const V j = k - I::set1(4.0) * lanes::round_int<I>(I::set1(0.25) * k);
    const V aj = I::abs(j);
    const typename I::M odd = I::eq(aj, I::set1(1.0)), two = I::eq(aj, I::set1(2.0));
    const typename I::M sneg = I::mor(two, I::eq(j, I::set1(-1.0)));
    const typename I::M cneg = I::mor(two, I::eq(j, I::set1(1.0)));
    const D so{I::select(odd, c.hi, s.hi), I::select(odd, c.lo, s.lo)};
    const D co{I::select(odd, s.hi, c.hi), I::select(odd, s.lo, c.lo)};
    return {D{I::select(sneg, -so.hi, so.hi), I::select(sneg, -so.lo, so.lo)},
            D{I::select(cneg, -co.hi, co.hi), I::select(cneg, -co.lo, co.lo)}};
}

// ---- The regimes of algebra.hpp's exp_pure (eq. 6 for a pure quaternion a), generic so that the
// batch kernel (src/batch/simd_expmap.hpp) evaluates them with the core's own code. Templates
// only, no Eigen: the ISA-specific translation units include this file.

// A quaternion's components in lanes of I (the batch kernels' view of a Quat).
template <class I>
struct Quat4 {
    typename I::V w, x, y, z;
};

// exp_pure's series regime, h0 = |a| < 1/16 (a plain norm): sin(h)/h = 1 - h^2/6 + ... so that
// the vector part is a minus a small correction. Truncation h^10/11! < 2^-60 relative; h's
// rounding is harmless here (relative weight h^2/3 in the vector part).
template <class I>
inline Quat4<I> exp_pure_series(typename I::V ax, typename I::V ay, typename I::V az,
                                typename I::V h0) {
    using V = typename I::V;
    const V one = I::set1(1.0);
    const V h2 = h0 * h0;
    const V c = h2 / I::set1(6.0) *
                (one - h2 / I::set1(20.0) * (one - h2 / I::set1(42.0) * (one - h2 / I::set1(72.0))));
    const V w = one - I::set1(0.5) * h2 *
                          (one - h2 / I::set1(12.0) *
                                     (one - h2 / I::set1(30.0) * (one - h2 / I::set1(56.0))));
    return {w, ax - c * ax, ay - c * ay, az - c * az};
}

// exp_pure's double-double regime, 1/16 <= h = |a| <= kTrigMax. h as a double-double: its
// rounding would pass to cos h at full size near h = pi/2 (d cos h = -sin h dh). Then sin and
// cos of h in double-double (sin_cos), sin(h)/h as a double-double multiplied exactly into each
// component: every component is rounded once from an error of ~0.02 u. (A component below
// 2^-484 has an inexact, negligible square; the batch kernel leaves such lanes to the core.)
template <class I>
inline Quat4<I> exp_pure_dd(typename I::V ax, typename I::V ay, typename I::V az) {
    using V = typename I::V;
    using D = lanes::DDv<I>;
    // |a|^2 = S + Sl: exact squares, their high parts summed by two_sum (S is the plain
    // ((ax^2 + ay^2) + az^2)), every error kept (relative O(u^2))
    const D px = lanes::two_prod<I>(ax, ax), py = lanes::two_prod<I>(ay, ay);
    const D pz = lanes::two_prod<I>(az, az);
    const D s1 = lanes::two_sum<I>(px.hi, py.hi), s2 = lanes::two_sum<I>(s1.hi, pz.hi);
    const V S = s2.hi, Sl = (s1.lo + s2.lo) + ((px.lo + py.lo) + pz.lo);
    // h = r0 + (S + Sl - r0^2) / (2 r0) (one Newton step; the quotient only needs O(u)
    // relative accuracy, so it is a product with y0 = 1/r0) and 1/h = y0 (1 + e),
    // e = 1 - y0 h (1 - y0 r0 exact from two_prod), both within O(u^2)
    const V r0 = I::sqrt(S), y0 = I::set1(1.0) / r0;
    const D rr = lanes::two_prod<I>(r0, r0);
    const D h{r0, (((S - rr.hi) - rr.lo) + Sl) * (I::set1(0.5) * y0)};
    const D ry = lanes::two_prod<I>(r0, y0);
    const D inv{y0, y0 * (((I::set1(1.0) - ry.hi) - ry.lo) - h.lo * y0)};
    const SinCos<I> t = sin_cos<I>(h);
    const D s = mul_dd<I>(t.sin, inv);  // sin(h)/h
    auto comp = [&](V x) {
        const D p = lanes::two_prod<I>(s.hi, x);
        return p.hi + (p.lo + s.lo * x);
    };
    return {t.cos.hi + t.cos.lo, comp(ax), comp(ay), comp(az)};
}

}  // namespace trig
}  // namespace quatcalc
