// SPDX-License-Identifier: MIT
// Floating-point helpers shared by the whole core: finiteness, norms without overflow or
// underflow, and the threshold logic of small-angle series.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "lanes.hpp"
#include "types.hpp"

namespace quatcalc {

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

// sqrt(sum x_i^2) without spurious overflow or underflow: squares are taken directly while the
// largest magnitude is in [2^-450, 2^450], otherwise after an exact power-of-two scaling.
template <int N>
inline double scaled_norm(const double* x) {
    const double m = max_abs(x, N);
    if (m > 0x1p-450 && m < 0x1p450) {
        double s = 0.0;
        for (int i = 0; i < N; ++i) s += x[i] * x[i];
        return std::sqrt(s);
    }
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

// ---- Error-free transformations (double-double arithmetic) ------------------------------
// The library is built for baseline x86-64, where std::fma is a libm call; Dekker's product
// (Veltkamp split) is exact without FMA hardware for |a|, |b| <= 2^995 whose product does not
// underflow (callers keep their operands in that range). They need exact IEEE evaluation:
// no FP contraction into FMA (the build sets -ffp-contract=off; a fused c - a in split()
// would break it) and no -ffast-math. Used only where one rounding more
// would cost the accuracy goals of the rotation maps (docs/accuracy.md).
using DD = lanes::DDv<lanes::Scalar>;  // value hi + lo, |lo| <= ulp(hi)/2

// The scalar forms of lanes.hpp's error-free transformations (one definition for the core
// and the batch kernels).
inline DD two_sum(double a, double b) { return lanes::two_sum<lanes::Scalar>(a, b); }
// |a| >= |b| (or a == 0).
inline DD fast_two_sum(double a, double b) { return lanes::fast_two_sum<lanes::Scalar>(a, b); }
inline DD split(double a) {
    DD r;
    lanes::Scalar::split(a, r.hi, r.lo);
    return r;
}
// p + e = a b exactly, with the splits of a and b given (reused across products).
inline DD two_prod(double a, const DD& sa, double b, const DD& sb) {
    DD r;
    lanes::Scalar::two_prod_split(a, sa.hi, sa.lo, b, sb.hi, sb.lo, r.hi, r.lo);
    return r;
}
inline DD two_prod(double a, double b) { return lanes::two_prod<lanes::Scalar>(a, b); }

// Double-double sums, error O(u^2) relative to the sum of the magnitudes.
inline DD dd_add(const DD& x, const DD& y) { return lanes::dd_add<lanes::Scalar>(x, y); }
inline DD dd_add(const DD& x, double y) { return lanes::dd_add<lanes::Scalar>(x, y); }
// x / y for double-doubles, relative error O(u^2).
inline DD dd_div(const DD& x, const DD& y) { return lanes::dd_div<lanes::Scalar>(x, y); }
// sqrt of a double-double (x.hi > 0), relative error O(u^2).
inline DD dd_sqrt(const DD& x) { return lanes::dd_sqrt<lanes::Scalar>(x); }
// sum of x_i^2 as a double-double, for |x_i| in [2^-450, 2^450] or 0 (squares exact).
template <int N>
inline DD dd_sum_squares(const double* x) {
    return lanes::dd_sum_squares<lanes::Scalar, N>(x);
}
// |x| as a double-double (relative error O(u^2)), for N = 3 or 4 components with the largest
// magnitude m in [2^-450, 2^450]; other ranges are scaled by an exact power of two.
template <int N>
inline DD dd_norm(const double* x) {
    const double m = max_abs(x, N);
    if (m == 0.0) return {0.0, 0.0};
    if (m > 0x1p-450 && m < 0x1p450) return dd_sqrt(dd_sum_squares<N>(x));
    int e = 0;
    std::frexp(m, &e);
    double y[N];
    for (int i = 0; i < N; ++i) y[i] = std::ldexp(x[i], -e);
    const DD r = dd_sqrt(dd_sum_squares<N>(y));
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
