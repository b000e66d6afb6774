// Floating-point helpers shared by the whole core: finiteness, norms without overflow or
// underflow, and the threshold logic of small-angle series.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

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

// sqrt(sum x_i^2) without spurious overflow or underflow: squares are taken directly while the
// largest magnitude is in [2^-450, 2^450], otherwise after an exact power-of-two scaling.
template <int N>
inline double scaled_norm(const double* x) {
    double m = 0.0;
    for (int i = 0; i < N; ++i) m = std::fmax(m, std::fabs(x[i]));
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
inline double norm(const Quat& q) {
    const double c[4] = {q.w, q.v.x(), q.v.y(), q.v.z()};
    return scaled_norm<4>(c);
}

// [v x], the cross-product matrix: hat(v) u = v x u.
inline Mat3 hat(const Vec3& v) {
    Mat3 m;
    m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return m;
}
inline Vec3 vee(const Mat3& m) { return Vec3(m(2, 1), m(0, 2), m(1, 0)); }

}  // namespace quatcalc
