// SPDX-License-Identifier: MIT
// Floating-point helpers of the core: finiteness, norms without overflow or underflow, the
// double-double vocabulary of src/lanes at width 1, and hat/vee.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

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

// [v x], the cross-product matrix: hat(v) u = v x u.
inline Mat3 hat(const Vec3& v) {
    Mat3 m;
    m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return m;
}
inline Vec3 vee(const Mat3& m) { return Vec3(m(2, 1), m(0, 2), m(1, 0)); }

}  // namespace quatcalc
