// Jacobians on SO(3) in the convention of eq. 67: f(q (+) d) (-) f(q) = J d + O(|d|^2).
// The right Jacobian of Exp and its inverse carry the series; everything else is built from
// them and R(q) with the plain chain rule (eq. 83-85). Formulas: MATH.md, "Formulas beyond the
// notes".
#pragma once

#include <cmath>

#include "circle.hpp"
#include "numerics.hpp"
#include "so3.hpp"
#include "types.hpp"

namespace quatcalc {

// Coefficients of J_r(v) = I - a [v x] + b [v x]^2 with
//   a = (1 - cos t)/t^2 = 2 sin^2(t/2)/t^2,   b = (t - sin t)/t^3.
struct ExpCoefficients {
    double a, b;
};
inline ExpCoefficients exp_coefficients(double t) {
    const double t2 = t * t;
    if (t < 0.125) {
        // Taylor series; the first neglected term is below 2^-60 relative at t = 0.125.
        const double a = 0.5 + t2 * (-1.0 / 24 + t2 * (1.0 / 720 + t2 * (-1.0 / 40320 + t2 * (1.0 / 3628800))));
        const double b = 1.0 / 6 + t2 * (-1.0 / 120 + t2 * (1.0 / 5040 + t2 * (-1.0 / 362880 + t2 * (1.0 / 39916800))));
        return {a, b};
    }
    const double s = std::sin(0.5 * t) / t;
    return {2.0 * s * s, (t - std::sin(t)) / (t2 * t)};
}

// c = 1/t^2 - (1 + cos t)/(2 t sin t) = 1/t^2 - cot(t/2)/(2 t), finite at t = pi;
// J_r^-1(v) = I + 1/2 [v x] + c [v x]^2. Singular at t = 2 pi k, k >= 1.
inline double log_coefficient(double t) {
    const double t2 = t * t;
    if (t < 0.125) return 1.0 / 12 + t2 * (1.0 / 720 + t2 * (1.0 / 30240 + t2 * (1.0 / 1209600)));
    return 1.0 / t2 - 0.5 / (t * std::tan(0.5 * t));
}

inline Mat3 right_jacobian(const Vec3& v) {
    const ExpCoefficients k = exp_coefficients(norm(v));
    const Mat3 V = hat(v);
    return Mat3::Identity() - k.a * V + k.b * (V * V);
}
inline Mat3 left_jacobian(const Vec3& v) { return right_jacobian(-v); }

inline Mat3 right_jacobian_inverse(const Vec3& v) {
    const double c = log_coefficient(norm(v));
    const Mat3 V = hat(v);
    return Mat3::Identity() + 0.5 * V + c * (V * V);
}
inline Mat3 left_jacobian_inverse(const Vec3& v) { return right_jacobian_inverse(-v); }

}  // namespace quatcalc
