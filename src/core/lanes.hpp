// SPDX-License-Identifier: MIT
// The value type the core's numerics are written over. A "lanes" traits class I supplies
// I::V (one double, or a SIMD vector of I::W doubles), I::M (a lane mask) and a few
// primitives; generic code uses +, -, *, / on I::V and the I:: functions below, and nothing else.
// The core instantiates it with Scalar (this file); the batch kernels (src/batch/isa_*.hpp) with
// their SIMD traits. Every lane then performs exactly the scalar core's IEEE operations in the
// same order (the library is built with -ffp-contract=off: no contraction), so the batch results
// are bitwise those of the single-element functions. The one primitive that differs is the exact
// product: Dekker's split here, one FMA in the SIMD traits; both are exact, hence equal, while
// the factors are below 2^995 and the product does not underflow (|a b| >= 2^-969).
//
// A traits class provides:
//   V, M, W                       value, mask, lanes
//   set1(x)                       broadcast
//   sqrt, abs, vmax, vmin         IEEE sqrt, |x|, max/min of non-NaN values
//   lt, le, gt, ge, eq            ordered comparisons -> M (false for NaN)
//   mand, mor, mnot, any, all     mask logic
//   select(m, a, b)               m ? a : b per lane
//   two_prod(a, b, p, e)          p + e = a b exactly (see above)
//   exp2i(k)                      2^k for integer-valued k in [-1022, 1023]
//   exponent(x)                   floor(log2 |x|) for normal non-zero x (integer-valued)
//   lookup16(t, k)                t[k] for integer-valued k in [0, 16), t a 16-entry table
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace quatcalc {
namespace lanes {

struct Scalar {
    using V = double;
    using M = bool;
    static constexpr int W = 1;

    static V set1(double x) { return x; }
    static V sqrt(V x) { return std::sqrt(x); }
    static V abs(V x) { return std::fabs(x); }
    static V vmax(V a, V b) { return a > b ? a : b; }
    static V vmin(V a, V b) { return a < b ? a : b; }
    static M lt(V a, V b) { return a < b; }
    static M le(V a, V b) { return a <= b; }
    static M gt(V a, V b) { return a > b; }
    static M ge(V a, V b) { return a >= b; }
    static M eq(V a, V b) { return a == b; }
    static M mand(M a, M b) { return a && b; }
    static M mor(M a, M b) { return a || b; }
    static M mnot(M a) { return !a; }
    static bool any(M m) { return m; }
    static bool all(M m) { return m; }
    static V select(M m, V a, V b) { return m ? a : b; }

    // Veltkamp split: a = hi + lo with hi of 26 bits (|a| <= 2^995).
    static void split(V a, V& hi, V& lo) {
        const double c = 134217729.0 * a;  // 2^27 + 1
        hi = c - (c - a);
        lo = a - hi;
    }
    // Dekker's product with the splits of a and b given (reused across products).
    static void two_prod_split(V a, V ah, V al, V b, V bh, V bl, V& p, V& e) {
        p = a * b;
        e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    }
    static void two_prod(V a, V b, V& p, V& e) {
        double ah, al, bh, bl;
        split(a, ah, al);
        split(b, bh, bl);
        two_prod_split(a, ah, al, b, bh, bl, p, e);
    }
    static V exp2i(V k) {
        const uint64_t bits = static_cast<uint64_t>(static_cast<int64_t>(k) + 1023) << 52;
        double r;
        std::memcpy(&r, &bits, sizeof r);
        return r;
    }
    static V exponent(V x) {
        uint64_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        return static_cast<double>(static_cast<int>((bits >> 52) & 0x7ff) - 1023);
    }
    static V lookup16(const double* t, V k) { return t[static_cast<int>(k)]; }
};

// A double-double hi + lo (|lo| <= ulp(hi)/2 after normalisation) in lanes of I.
template <class I>
struct DDv {
    typename I::V hi, lo;
};

// s + e = a + b exactly (Knuth).
template <class I>
inline DDv<I> two_sum(typename I::V a, typename I::V b) {
    const typename I::V s = a + b;
    const typename I::V bb = s - a;
    return {s, (a - (s - bb)) + (b - bb)};
}
// s + e = a + b exactly for |a| >= |b| or a == 0 (Dekker).
template <class I>
inline DDv<I> fast_two_sum(typename I::V a, typename I::V b) {
    const typename I::V s = a + b;
    return {s, b - (s - a)};
}
template <class I>
inline DDv<I> two_prod(typename I::V a, typename I::V b) {
    DDv<I> r;
    I::two_prod(a, b, r.hi, r.lo);
    return r;
}
// Double-double sums, error O(u^2) relative to the sum of the magnitudes.
template <class I>
inline DDv<I> dd_add(const DDv<I>& x, const DDv<I>& y) {
    const DDv<I> s = two_sum<I>(x.hi, y.hi);
    return fast_two_sum<I>(s.hi, (s.lo + x.lo) + y.lo);
}
template <class I>
inline DDv<I> dd_add(const DDv<I>& x, typename I::V y) {
    const DDv<I> s = two_sum<I>(x.hi, y);
    return fast_two_sum<I>(s.hi, s.lo + x.lo);
}
template <class I>
inline DDv<I> neg(const DDv<I>& x) {
    return {-x.hi, -x.lo};
}
// x / y for double-doubles, relative error O(u^2).
template <class I>
inline DDv<I> dd_div(const DDv<I>& x, const DDv<I>& y) {
    const typename I::V q = x.hi / y.hi;
    const DDv<I> p = two_prod<I>(q, y.hi);
    const typename I::V r = ((((x.hi - p.hi) - p.lo) + x.lo) - q * y.lo) / y.hi;
    return fast_two_sum<I>(q, r);
}
// sqrt of a double-double (x.hi > 0), relative error O(u^2).
template <class I>
inline DDv<I> dd_sqrt(const DDv<I>& x) {
    const typename I::V r = I::sqrt(x.hi);
    const DDv<I> p = two_prod<I>(r, r);
    return fast_two_sum<I>(r, (((x.hi - p.hi) - p.lo) + x.lo) / (I::set1(2.0) * r));
}
// Dot2's sum of four exact products t_k = p_k + e_k (signs already applied): the high parts by a
// two_sum chain, every error added in order; hi + lo is the sum to O(u^2) (eq. 3's components,
// circle_lanes.hpp compose_dd). lo is not normalised against hi.
template <class I>
inline DDv<I> sum4_dd(const DDv<I>& t0, const DDv<I>& t1, const DDv<I>& t2, const DDv<I>& t3) {
    DDv<I> s = two_sum<I>(t0.hi, t1.hi);
    typename I::V e = (s.lo + t0.lo) + t1.lo;
    s = two_sum<I>(s.hi, t2.hi);
    e = e + (s.lo + t2.lo);
    s = two_sum<I>(s.hi, t3.hi);
    e = e + (s.lo + t3.lo);
    return {s.hi, e};
}
// sum x_i^2 (N = 3 or 4) as an unnormalised double-double S + Sl: exact squares, their high
// parts summed in order by two_sums (S is the plain sum), every error kept in Sl: relative error
// O(u^2), |Sl| <~ 2 ulp(S). For |x_i| in [2^-450, 2^450] or 0 (squares exact).
template <class I, int N>
inline DDv<I> sum_squares(const typename I::V* x) {
    using V = typename I::V;
    DDv<I> p[N];
    for (int i = 0; i < N; ++i) p[i] = two_prod<I>(x[i], x[i]);
    const DDv<I> s1 = two_sum<I>(p[0].hi, p[1].hi), s2 = two_sum<I>(s1.hi, p[2].hi);
    if (N == 3) return {s2.hi, (s1.lo + s2.lo) + ((p[0].lo + p[1].lo) + p[2].lo)};
    const DDv<I> s3 = two_sum<I>(s2.hi, p[N - 1].hi);
    const V e = ((s1.lo + s2.lo) + s3.lo) + ((p[0].lo + p[1].lo) + (p[2].lo + p[N - 1].lo));
    return {s3.hi, e};
}
// The same sum normalised step by step: the exact squares accumulated by dd_add in order
// (numerics.hpp dd_norm's sum). Starting from x0^2's two_prod is dd_add({0, 0}, x0^2) exactly
// (its low part is never -0: an exact difference of zero rounds to +0).
template <class I, int N>
inline DDv<I> dd_sum_squares(const typename I::V* x) {
    DDv<I> s = two_prod<I>(x[0], x[0]);
    for (int i = 1; i < N; ++i) s = dd_add<I>(s, two_prod<I>(x[i], x[i]));
    return s;
}
// The nearest integer to x (ties to even) for |x| < 2^51, by IEEE additions only (the same in
// every lane type; no libm). Only in round-to-nearest, which every entry point establishes
// (src/capi/fpenv.hpp): in a directed mode the two roundings give floor or ceil.
template <class I>
inline typename I::V round_int(typename I::V x) {
    const typename I::V m = I::set1(0x1.8p52);
    return (x + m) - m;
}

}  // namespace lanes
}  // namespace quatcalc
