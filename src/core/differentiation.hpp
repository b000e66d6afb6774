// SPDX-License-Identifier: MIT
// Differentiation of sampled rotations (eq. 39-41). At each sample i the neighbours are mapped
// to the tangent space of q_i, x_j = q_j (-) q_i = Log(q_i^-1 q_j) (eq. 33), a curve with
// x(t_i) = 0. As q(t) = q_i (+) x(t) and J_r(0) = I, the body rate is omega_i = x'(t_i)
// (eq. 40-41); the acceleration is alpha_i = x''(t_i), because the term (d/dt J_r(x)) x' of
// d/dt (J_r(x) x') is -1/2 x' x x' = 0 at x = 0. x' and x'' come from finite-difference weights
// for arbitrary (non-uniform) abscissae. (-) takes the shortest branch, so the sign of each q_j
// does not matter. World-frame values are R(q_i) times the body ones (for alpha too:
// d/dt (R omega) = R (omega x omega + omega') = R omega').
#pragma once

#include <cstddef>

#include "circle.hpp"
#include "rotation.hpp"
#include "types.hpp"

namespace quatcalc {

enum class DiffMethod { Forward = 0, Backward = 1, Central = 2, Fourth = 3 };

// Fornberg's algorithm (Math. Comp. 51, 1988): weights w[d][k] of the d-th derivative (d <= 2)
// at z from values at x[0..m-1]: f^(d)(z) ~ sum_k w[d][k] f(x[k]).
inline void fd_weights(double z, const double* x, int m, double w[3][8]) {
    for (int d = 0; d < 3; ++d)
        for (int k = 0; k < m; ++k) w[d][k] = 0.0;
    double c1 = 1.0, c4 = x[0] - z;
    w[0][0] = 1.0;
    for (int i = 1; i < m; ++i) {
        const int mn = i < 2 ? i : 2;
        double c2 = 1.0;
        const double c5 = c4;
        c4 = x[i] - z;
        for (int j = 0; j < i; ++j) {
            const double c3 = x[i] - x[j];
            c2 *= c3;
            if (j == i - 1) {
                for (int k = mn; k >= 1; --k) w[k][i] = c1 * (k * w[k - 1][i - 1] - c5 * w[k][i - 1]) / c2;
                w[0][i] = -c1 * c5 * w[0][i - 1] / c2;
            }
            for (int k = mn; k >= 1; --k) w[k][j] = (c4 * w[k][j] - k * w[k - 1][j]) / c3;
            w[0][j] = c4 * w[0][j] / c3;
        }
        c1 = c2;
    }
}

// Samples needed by a method for the derivative of order `order` (1: omega, 2: alpha).
inline std::size_t diff_min_samples(DiffMethod m, int order) {
    switch (m) {
        case DiffMethod::Forward:
        case DiffMethod::Backward: return order == 1 ? 2 : 3;
        case DiffMethod::Central: return order == 1 ? 3 : 4;
        case DiffMethod::Fourth: return order == 1 ? 5 : 6;
    }
    return 0;
}

// The stencil [first, first + size) of sample i, shifted inside [0, n) at the ends.
//   omega: forward {i, i+1} (order 1), backward {i-1, i} (order 1), central {i-1, i, i+1}
//          (order 2, also non-uniform), fourth {i-2..i+2} (order 4).
//   alpha: forward {i..i+2}, backward {i-2..i} (order 1); central {i-1, i, i+1} inside (order 2
//          on uniform or smoothly varying spacing), 4 points at the ends (order 2); fourth
//          {i-2..i+2} inside (order 4 on uniform or smoothly varying spacing), 6 at the ends.
inline void diff_stencil(DiffMethod m, int order, std::size_t i, std::size_t n, std::size_t& first,
                         std::size_t& size) {
    std::ptrdiff_t lo = 0;
    switch (m) {
        case DiffMethod::Forward: size = order + 1; lo = static_cast<std::ptrdiff_t>(i); break;
        case DiffMethod::Backward: size = order + 1; lo = static_cast<std::ptrdiff_t>(i) - order; break;
        case DiffMethod::Central: size = 3; lo = static_cast<std::ptrdiff_t>(i) - 1; break;
        case DiffMethod::Fourth: size = 5; lo = static_cast<std::ptrdiff_t>(i) - 2; break;
    }
    const bool edge = lo < 0 || lo + static_cast<std::ptrdiff_t>(size) > static_cast<std::ptrdiff_t>(n);
    // One-sided second derivatives lose an order; one more point restores it.
    if (edge && order == 2 && (m == DiffMethod::Central || m == DiffMethod::Fourth)) ++size;
    if (lo < 0) lo = 0;
    if (lo + static_cast<std::ptrdiff_t>(size) > static_cast<std::ptrdiff_t>(n))
        lo = static_cast<std::ptrdiff_t>(n) - static_cast<std::ptrdiff_t>(size);
    first = static_cast<std::size_t>(lo);
}

// d^order/dt^order of q at sample i (order 1: body omega, order 2: body alpha).
inline Vec3 diff_at(const double* t, const Quat* q, std::size_t n, std::size_t i, DiffMethod m,
                    int order) {
    std::size_t first = 0, size = 0;
    diff_stencil(m, order, i, n, first, size);
    double x[8] = {0.0}, w[3][8];
    for (std::size_t k = 0; k < size; ++k) x[k] = t[first + k];
    fd_weights(t[i], x, static_cast<int>(size), w);
    Vec3 r = Vec3::Zero();
    for (std::size_t k = 0; k < size; ++k) {
        const std::size_t j = first + k;
        if (j != i) r += w[order][k] * boxminus(q[j], q[i]);  // x_i = 0 contributes nothing
    }
    return r;
}

// out[i] = derivative at every sample, body frame or (world) R(q_i) times it.
template <class Out>
inline void differentiate(const double* t, const Quat* q, std::size_t n, DiffMethod m, int order,
                          bool world, Out&& out) {
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 b = diff_at(t, q, n, i, m, order);
        out(i, world ? rotate(q[i], b) : b);
    }
}

}  // namespace quatcalc
