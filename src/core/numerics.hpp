// SPDX-License-Identifier: MIT
// Floating-point helpers of the core: finiteness, norms without overflow or underflow, the
// double-double vocabulary of src/lanes at width 1, and hat/vee.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "../lanes/atan.hpp"
#include "../lanes/dd.hpp"
#include "../lanes/tolerances.hpp"
#include "types.hpp"

namespace quatcalc {

using lanes::kDirectMax;
using lanes::kDirectMin;
using lanes::kRotationMatrixTolerance;
using lanes::kUnitTolerance;
using lanes::Scalar;

inline bool is_finite(double x) { return std::isfinite(x); }
inline bool all_finite(const double* p, int n) {
    // One pass with bit tests: cheap enough for the single-element hot path.
    uint64_t bad = 0;
    for (int i = 0; i < n; ++i) {
        uint64_t b;
        std::memcpy(&b, p + i, sizeof b);
        bad |= static_cast<uint64_t>(((b >> 52) & 0x7ff) == 0x7ff);
    }
    return bad == 0;
}
inline bool all_finite(const Vec3& v) { return all_finite(v.data(), 3); }
inline bool all_finite(const Quat& q) { return is_finite(q.w) && all_finite(q.v); }

// max |x_i| by plain comparisons (std::fmax is a libm call at -O2; inputs here are finite).
inline double max_abs(const double* x, int n) {
    double m = 0.0;
    for (int i = 0; i < n; ++i) {
        const double a = std::fabs(x[i]);
        m = a > m ? a : m;
    }
    return m;
}
// The C layer's acceptance of a rotation quaternion of norm n.
inline bool within_unit_tolerance(double n) { return lanes::unit_norm_ok<Scalar>(n); }
inline bool in_direct_range(double m) { return m > kDirectMin && m < kDirectMax; }

// sqrt(sum x_i^2) without spurious overflow or underflow: the plain norm while the largest
// magnitude is in the direct range, otherwise after an exact power-of-two scaling.
template <int N>
inline double scaled_norm(const double* x) {
    const double m = max_abs(x, N);
    if (in_direct_range(m)) return lanes::plain_norm<Scalar, N>(x);
    if (m == 0.0 || !std::isfinite(m)) return m;
    int e = 0;
    std::frexp(m, &e);
    double s = 0.0;
    for (int i = 0; i < N; ++i) {
        double y = std::ldexp(x[i], -e);
        s += y * y;
    }
    return std::ldexp(std::sqrt(s), e);
}

inline double norm(const Vec3& v) { return scaled_norm<3>(v.data()); }

// v/|v| for any finite non-zero v. A norm that is subnormal (or near it) has lost bits, so
// v is first scaled by an exact power of two; above DBL_MAX likewise downwards.
inline Vec3 unit_vector(const Vec3& v) {
    const double n = norm(v);
    if (n < 0x1p-500) {
        const Vec3 r = v * 0x1p600;
        return r / norm(r);
    }
    if (!std::isfinite(n)) {
        const Vec3 r = v * 0x1p-600;
        return r / norm(r);
    }
    return v / n;
}
inline double norm(const Quat& q) {
    const double c[4] = {q.w, q.v.x(), q.v.y(), q.v.z()};
    return scaled_norm<4>(c);
}

// ---- Double-double arithmetic at width 1 ----------------------------------------------------
// Used only where one rounding more would cost the accuracy goals of the rotation maps
// (docs/rotation.md). Exact products need |a|, |b| <= 2^995 and a product that does not
// underflow; callers keep their operands in that range.
using DD = lanes::DDv<Scalar>;  // value hi + lo, |lo| <= ulp(hi)/2

inline DD two_sum(double a, double b) { return lanes::two_sum<Scalar>(a, b); }
// |a| >= |b| (or a == 0).
inline DD fast_two_sum(double a, double b) { return lanes::fast_two_sum<Scalar>(a, b); }
inline DD two_prod(double a, double b) { return lanes::two_prod<Scalar>(a, b); }
// A factor with its Veltkamp split, for products that reuse it.
struct Split {
    double x, hi, lo;
};
inline Split split(double a) {
    Split r{a, 0.0, 0.0};
    Scalar::split(a, r.hi, r.lo);
    return r;
}
inline DD two_prod(const Split& a, const Split& b) {
    DD r;
    Scalar::two_prod_split(a.x, a.hi, a.lo, b.x, b.hi, b.lo, r.hi, r.lo);
    return r;
}
inline DD dd_add(const DD& x, const DD& y) { return lanes::dd_add<Scalar>(x, y); }
inline DD dd_add(const DD& x, double y) { return lanes::dd_add<Scalar>(x, y); }
inline DD dd_div(const DD& x, const DD& y) { return lanes::dd_div<Scalar>(x, y); }
// (n + nl) / (d + dl) rounded about once.
inline double div_rounded(double n, double nl, double d, double dl) {
    const DD r = dd_div(DD{n, nl}, DD{d, dl});
    return r.hi + r.lo;
}
inline DD dd_sqrt(const DD& x) { return lanes::dd_sqrt<Scalar>(x); }
// |x| as a double-double (relative error O(u^2)), for N = 3 or 4 components with the largest
// magnitude in the direct range; other ranges are scaled by an exact power of two.
template <int N>
inline DD dd_norm(const double* x) {
    const double m = max_abs(x, N);
    if (m == 0.0) return {0.0, 0.0};
    if (in_direct_range(m)) return dd_sqrt(lanes::dd_sum_squares<Scalar, N>(x));
    int e = 0;
    std::frexp(m, &e);
    double y[N];
    for (int i = 0; i < N; ++i) y[i] = std::ldexp(x[i], -e);
    const DD r = dd_sqrt(lanes::dd_sum_squares<Scalar, N>(y));
    return {std::ldexp(r.hi, e), std::ldexp(r.lo, e)};
}

// ---- Double-double angles at width 1 ----------------------------------------------------------
// For the conversions to and from angles (euler.hpp, random.hpp) and the shortest arc
// (alignment.hpp): their results keep a low part, so that a sum or difference of two angles
// (Euler's first and third angles are half-sums of atan2 results) is rounded once.

// pi, pi/2 and 2 pi as double-doubles (hi the rounded value, lo the next 53 bits).
constexpr DD kPiDD{lanes::kPiHi, lanes::kPiLo};
constexpr DD kHalfPiDD{lanes::kHalfPiHi, lanes::kHalfPiLo};
constexpr DD kTwoPiDD{lanes::kTwoPiHi, lanes::kTwoPiLo};

inline DD dd_neg(const DD& x) { return lanes::neg<Scalar>(x); }
inline DD dd_sub(const DD& x, const DD& y) { return lanes::dd_sub<Scalar>(x, y); }
// x y, normalised, relative error O(u^2) (products exact while |x.hi y.hi| >= 2^-969; below
// that the error is absolute, under 2^-1074).
inline DD dd_mul(const DD& x, const DD& y) { return lanes::dd_mul<Scalar>(x, y); }
inline double dd_round(const DD& x) { return x.hi + x.lo; }
// x 2^e (exact while neither part underflows).
inline DD dd_ldexp(const DD& x, int e) { return {std::ldexp(x.hi, e), std::ldexp(x.lo, e)}; }
inline bool dd_less(const DD& x, const DD& y) { return lanes::dd_less<Scalar>(x, y); }
inline DD dd_abs(const DD& x) { return lanes::dd_abs<Scalar>(x); }

// The exponent e with 2^(e-1) <= m < 2^e (m > 0 finite; 0 for m = 0), for exact rescaling.
inline int exponent_of(double m) {
    int e = 0;
    if (m > 0.0) std::frexp(m, &e);
    return e;
}

// sqrt(x^2 + y^2) for double-doubles, relative error O(u^2). Rescaled by a power of two so
// that the squares neither overflow nor underflow.
inline DD dd_hypot(const DD& x, const DD& y) {
    const double m = std::fabs(x.hi) > std::fabs(y.hi) ? std::fabs(x.hi) : std::fabs(y.hi);
    if (m == 0.0) return {0.0, 0.0};
    const int e = exponent_of(m);
    return dd_ldexp(lanes::dd_hypot_direct<Scalar>(dd_ldexp(x, -e), dd_ldexp(y, -e)), e);
}

// atan2(y, x) in (-pi, pi] for double-doubles not both zero, as a double-double with error
// O(u^2) plus atan_ratio's <= 0.015 u of the result. The operands are rescaled together (the
// angle does not change) so that the larger is in [1/2, 1), where atan_ratio's products are
// exact. Signed zeros as std::atan2: atan2(-0, x < 0) = -pi.
inline DD dd_atan2(const DD& y_in, const DD& x_in) {
    const double m =
        std::fabs(y_in.hi) > std::fabs(x_in.hi) ? std::fabs(y_in.hi) : std::fabs(x_in.hi);
    if (m == 0.0) return {std::atan2(y_in.hi, x_in.hi), 0.0};
    const int e = exponent_of(m);
    return lanes::dd_atan2_direct<Scalar>(dd_ldexp(y_in, -e), dd_ldexp(x_in, -e),
                                          std::signbit(x_in.hi), std::signbit(y_in.hi));
}

// x reduced to (-pi, pi] by adding a multiple of 2 pi, for |x| < 4 pi (exact in double-double).
inline DD dd_wrap_pi(const DD& x) { return lanes::dd_wrap_pi<Scalar>(x); }

// [v x], the cross-product matrix: hat(v) u = v x u.
inline Mat3 hat(const Vec3& v) {
    Mat3 m;
    m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return m;
}
inline Vec3 vee(const Mat3& m) { return Vec3(m(2, 1), m(0, 2), m(1, 0)); }

}  // namespace quatcalc
