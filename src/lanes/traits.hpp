// SPDX-License-Identifier: MIT
// The lanes traits interface and its width-1 instance. Every function of the lanes room is a
// template over a traits class T that supplies T::V (one double, or a vector of T::W doubles),
// T::M (a lane mask) and the primitives below; generic code uses +, -, *, / on T::V and these,
// nothing else. The scalar core instantiates the templates with Scalar (this file), the batch
// kernels with their SIMD traits, so every lane performs the same IEEE
// operations in the same order (the library is built with -ffp-contract=off). The one primitive
// that differs is the exact product: Dekker's split here, one FMA in the SIMD traits; both are
// exact, hence equal, while the factors are below 2^995 and the product does not underflow.
//
// A traits class provides:
//   V, M, W                       value, mask, lanes
//   kSplitProducts                whether two_prod is Dekker's (splits worth reusing)
//   set1(x)                       broadcast
//   sqrt, abs, vmax, vmin         IEEE sqrt, |x|, max/min (a > b ? a : b, a < b ? a : b: b
//                                 where either is NaN, as maxpd/minpd; a NaN in a is dropped)
//   lt, le, gt, ge, eq            ordered comparisons -> M (false for NaN)
//   mand, mor, mnot, any, all     mask logic
//   select(m, a, b)               m ? a : b per lane
//   range(x, lo, hi)              x == 0 or lo <= |x| < hi (false for NaN)
//   two_prod(a, b, p, e)          p + e = a b exactly (see above)
//   exponent(x)                   floor(log2 |x|) for normal non-zero x (integer-valued)
//   lookup16(t, k)                t[k] for integer-valued k in [0, 16), t a 16-entry table
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace quatcalc {
namespace lanes {

// Width 1. Unit is a tag that keeps instantiations of different translation units apart: the
// core uses CoreUnit; an ISA unit that needs a width-1 form declares its own tag with internal
// linkage, so no inline function compiled for one instruction set is shared with another.
template <class Unit>
struct ScalarTraits {
    using V = double;
    using M = bool;
    static constexpr int W = 1;
    static constexpr bool kSplitProducts = true;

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
    static M range(V x, double lo, double hi) {
        const double a = std::fabs(x);
        return (a >= lo && a < hi) || a == 0.0;
    }

    // Veltkamp split: a = hi + lo with hi of 26 bits (|a| <= 2^995).
    [[gnu::always_inline]] static void split(V a, V& hi, V& lo) {
        const double c = 134217729.0 * a;  // 2^27 + 1
        hi = c - (c - a);
        lo = a - hi;
    }
    // Dekker's product with the splits of a and b given (reused across products).
    [[gnu::always_inline]] static void two_prod_split(V a, V ah, V al, V b, V bh, V bl, V& p,
                                                      V& e) {
        p = a * b;
        e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    }
    [[gnu::always_inline]] static void two_prod(V a, V b, V& p, V& e) {
        double ah, al, bh, bl;
        split(a, ah, al);
        split(b, bh, bl);
        two_prod_split(a, ah, al, b, bh, bl, p, e);
    }
    static V exponent(V x) {
        uint64_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        return static_cast<double>(static_cast<int>((bits >> 52) & 0x7ff) - 1023);
    }
    static V lookup16(const double* t, V k) { return t[static_cast<int>(k)]; }
};

struct CoreUnit;
using Scalar = ScalarTraits<CoreUnit>;

// The value of regime a in the lanes of ma and of regime b in the others, each regime
// evaluated only when a lane needs it (b's lanes are mb: lanes in neither mask get a value not to
// be used). For width 1 this is the scalar core's branch; for SIMD both regimes and a select.
// R provides R::select(m, x, y).
template <class T, class R, class A, class B>
inline R choose(typename T::M ma, typename T::M mb, A&& a, B&& b) {
    const bool need_a = T::any(ma), need_b = T::any(mb);
    R r{};
    if (need_b) r = b();
    if (need_a) r = R::select(ma, a(), r);
    return r;
}

}  // namespace lanes
}  // namespace quatcalc
