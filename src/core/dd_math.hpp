// SPDX-License-Identifier: MIT
// Double-double products, hypot and atan2 for the conversions to angles (euler.hpp): their
// results carry a low part, so that a sum or difference of two angles (Euler's first and third
// angles are half-sums of atan2 results) is rounded once, from an error far below an ulp.
// Built on numerics.hpp's error-free transformations and atan.hpp's atan_ratio.
#pragma once

#include <cmath>

#include "atan.hpp"
#include "numerics.hpp"

namespace quatcalc {
namespace dd {

// pi, pi/2 and 2 pi as double-doubles (hi the rounded value, lo the next 53 bits).
constexpr DD kPi{3.141592653589793116, 1.2246467991473532e-16};
constexpr DD kHalfPi{1.5707963267948966192, 6.123233995736766e-17};
constexpr DD kTwoPi{6.283185307179586232, 2.4492935982947064e-16};

inline DD neg(const DD& x) {
    return {-x.hi, -x.lo};
}
inline DD sub(const DD& x, const DD& y) {
    return dd_add(x, neg(y));
}
// x y, normalised, relative error O(u^2) (products exact while |x.hi y.hi| >= 2^-969; below
// that the error is absolute, under 2^-1074).
inline DD mul(const DD& x, const DD& y) {
    const DD p = two_prod(x.hi, y.hi);
    return fast_two_sum(p.hi, p.lo + (x.hi * y.lo + x.lo * y.hi));
}
inline DD scale(const DD& x, int e) {
    return {std::ldexp(x.hi, e), std::ldexp(x.lo, e)};
}
inline bool less(const DD& x, const DD& y) {
    return x.hi < y.hi || (x.hi == y.hi && x.lo < y.lo);
}
inline DD abs(const DD& x) {
    return x.hi < 0.0 ? neg(x) : x;
}

// The exponent e with 2^(e-1) <= m < 2^e (m > 0 finite), for exact rescaling.
inline int exponent_of(double m) {
    int e = 0;
    std::frexp(m, &e);
    return e;
}

// sqrt(x^2 + y^2) for double-doubles, relative error O(u^2). Rescaled by a power of two so
// that the squares neither overflow nor underflow.
inline DD hypot(const DD& x, const DD& y) {
    const double m = std::fabs(x.hi) > std::fabs(y.hi) ? std::fabs(x.hi) : std::fabs(y.hi);
    if (m == 0.0) return {0.0, 0.0};
    const int e = exponent_of(m);
    const DD a = scale(x, -e), b = scale(y, -e);
    const DD s = dd_add(mul(a, a), mul(b, b));
    return scale(dd_sqrt(s), e);
}

// atan2(y, x) in (-pi, pi] for double-doubles not both zero, as a double-double with error
// O(u^2) plus atan_ratio's <= 0.015 u of the result. The operands are rescaled together (the
// angle does not change) so that the larger is in [1/2, 1), where atan_ratio's products are
// exact; the octant is folded onto 0 <= y <= x and unfolded with pi/2 and pi in double-double.
// Signed zeros as std::atan2: atan2(-0, x < 0) = -pi.
inline DD atan2(const DD& y_in, const DD& x_in) {
    using S = lanes::Scalar;
    const double m =
        std::fabs(y_in.hi) > std::fabs(x_in.hi) ? std::fabs(y_in.hi) : std::fabs(x_in.hi);
    if (m == 0.0) return {std::atan2(y_in.hi, x_in.hi), 0.0};
    const int e = exponent_of(m);
    const DD y = abs(scale(y_in, -e)), x = abs(scale(x_in, -e));
    DD a;
    if (!less(x, y)) {
        a = lanes::atan_ratio<S>(y.hi, y.lo, x.hi, x.lo, 1.0 / x.hi, false);
    } else {
        a = lanes::atan_ratio<S>(x.hi, x.lo, y.hi, y.lo, 1.0 / y.hi, true);
    }
    if (std::signbit(x_in.hi)) a = sub(kPi, a);
    return std::signbit(y_in.hi) ? neg(a) : a;
}

// x reduced to (-pi, pi] by adding a multiple of 2 pi (exact in double-double for |x| < 4 pi).
inline DD wrap_pi(DD x) {
    while (less(kPi, x)) x = sub(x, kTwoPi);
    while (!less(neg(kPi), x)) x = dd_add(x, kTwoPi);
    return x;
}

inline double round(const DD& x) {
    return x.hi + x.lo;
}

}  // namespace dd
}  // namespace quatcalc
