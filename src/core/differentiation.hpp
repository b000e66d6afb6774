// SPDX-License-Identifier: MIT
// Differentiation of sampled rotations (eq. 39-41). At each sample i the neighbours are mapped
// to the tangent space of q_i, x_j = q_j (-) q_i = Log(q_i^-1 q_j) (eq. 33), a curve with
// x(t_i) = 0. As q(t) = q_i (+) x(t) and J_r(0) = I, the body rate is omega_i = x'(t_i)
// (eq. 40-41); the acceleration is alpha_i = x''(t_i), because the term (d/dt J_r(x)) x' of
// d/dt (J_r(x) x') is -1/2 x' x x' = 0 at x = 0. x' and x'' come from finite-difference weights
// for arbitrary (non-uniform) abscissae. The sign of each q_j does not matter. World-frame
// values are R(q_i) times the body ones (for alpha too: d/dt (R omega) = R (omega x omega +
// omega') = R omega').
//
// Unwrapping: a stencil spans up to 5 steps, so x(t) leaves the ball |x| <= pi where Log's
// shortest branch lives as soon as the rate exceeds pi/5 per sample. The x_j are therefore the
// branch of Log(q_i^-1 q_j) continuous along the samples: walking outward from i, each is the
// logarithm nearest the linear extrapolation of the two before it (x_i+-1 is the shortest
// one: a single step below pi). Every logarithm of a rotation lies on the line of its shortest
// one, y + 2 pi m y/|y|; when y is collinear with the prediction p to rounding (a constant rate,
// the motion for which a stencil spanning more than a full turn means anything) the line is
// taken along p, whose direction stays exact where y's does not (|y| -> 0 at whole turns).
// This is exact for any constant rate below pi per step; beyond pi a step is indistinguishable
// from 2 pi minus it the other way. A step within kStepAtPiGap of pi has no determined
// direction (the sign of w of q_j^-1 q_j+1 is below its rounding): first_step_at_pi finds it.
#pragma once

#include <cmath>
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
                for (int k = mn; k >= 1; --k)
                    w[k][i] = c1 * (k * w[k - 1][i - 1] - c5 * w[k][i - 1]) / c2;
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
        case DiffMethod::Forward:
            size = order + 1;
            lo = static_cast<std::ptrdiff_t>(i);
            break;
        case DiffMethod::Backward:
            size = order + 1;
            lo = static_cast<std::ptrdiff_t>(i) - order;
            break;
        case DiffMethod::Central:
            size = 3;
            lo = static_cast<std::ptrdiff_t>(i) - 1;
            break;
        case DiffMethod::Fourth:
            size = 5;
            lo = static_cast<std::ptrdiff_t>(i) - 2;
            break;
    }
    const bool edge =
        lo < 0 || lo + static_cast<std::ptrdiff_t>(size) > static_cast<std::ptrdiff_t>(n);
    // One-sided second derivatives lose an order; one more point restores it.
    if (edge && order == 2 && (m == DiffMethod::Central || m == DiffMethod::Fourth)) ++size;
    if (lo < 0) lo = 0;
    if (lo + static_cast<std::ptrdiff_t>(size) > static_cast<std::ptrdiff_t>(n))
        lo = static_cast<std::ptrdiff_t>(n) - static_cast<std::ptrdiff_t>(size);
    first = static_cast<std::size_t>(lo);
}

// How close to pi a step between consecutive samples may come: closer, w of q_j^-1 q_j+1
// (about half the gap) is within 2^11 u of 0, where rounding of the inputs decides its sign and
// so the direction of the step.
constexpr double kStepAtPiGap = 0x1p-40;
// Collinearity of a logarithm with its prediction, relative to 1 + |prediction|: 64 u.
constexpr double kLiftCollinear = 0x1p-46;

// The first j with q_j, q_j+1 within kStepAtPiGap of pi apart, or n if there is none.
inline std::size_t first_step_at_pi(const Quat* q, std::size_t n) {
    for (std::size_t j = 0; j + 1 < n; ++j)
        if (norm(boxminus(q[j + 1], q[j])) >= kPi - kStepAtPiGap) return j;
    return n;
}

// The logarithm y + 2 pi m y/|y| (m integer) of the rotation whose shortest one is y, nearest
// to the prediction p (see the top of the file).
inline Vec3 lift_log(const Vec3& y, const Vec3& p) {
    const double rho = norm(p);
    if (rho == 0.0) return y;
    const Vec3 pu = p / rho;
    const double twopi = 2.0 * kPi;
    if (norm(y.cross(pu)) <= kLiftCollinear * (1.0 + rho)) {
        const double s = y.dot(pu);  // +-|y|: y along the line of p
        const double m = std::round((rho - s) / twopi);
        return m == 0.0 ? y : (s + twopi * m) * pu;
    }
    const double th = norm(y);
    const Vec3 yu = y / th;
    const double m = std::round((p.dot(yu) - th) / twopi);
    return m == 0.0 ? y : (th + twopi * m) * yu;
}

// x_k = the unwrapped q_first+k (-) q_i for k < size (x at i is 0): outward from i on both
// sides, each the logarithm nearest the extrapolation of the previous two.
inline void unwrapped_logs(const double* t, const Quat* q, std::size_t i, std::size_t first,
                           std::size_t size, Vec3* x) {
    const std::size_t c = i - first;
    x[c] = Vec3::Zero();
    for (int dir = -1; dir <= 1; dir += 2) {
        for (std::size_t s = 1;; ++s) {
            const std::ptrdiff_t k =
                static_cast<std::ptrdiff_t>(c) + dir * static_cast<std::ptrdiff_t>(s);
            if (k < 0 || k >= static_cast<std::ptrdiff_t>(size)) break;
            const Vec3 y = boxminus(q[first + k], q[i]);
            if (s == 1) {
                x[k] = y;
                continue;
            }
            const std::ptrdiff_t k1 = k - dir, k2 = k - 2 * dir;
            const double r = (t[first + k] - t[first + k1]) / (t[first + k1] - t[first + k2]);
            x[k] = lift_log(y, x[k1] + r * (x[k1] - x[k2]));
        }
    }
}

// Fallback stencils when the method's own amplifies rounding too much (clustered stamps):
// level 1 of FOURTH is CENTRAL's stencil; the last level of FOURTH and CENTRAL is the
// lowest-order one, for omega {i, nearer neighbour}, for alpha {i-1, i, i+1} shifted inside.
// Each is a window inside the method's own (level 0), so the unwrapped x of level 0 serve all.
inline int diff_levels(DiffMethod m) {
    return m == DiffMethod::Fourth ? 3 : (m == DiffMethod::Central ? 2 : 1);
}
inline void diff_fallback_stencil(DiffMethod m, int level, int order, const double* t,
                                  std::size_t i, std::size_t n, std::size_t& first,
                                  std::size_t& size) {
    if (level == 0 || (level == 1 && m == DiffMethod::Fourth)) {
        diff_stencil(level == 0 ? m : DiffMethod::Central, order, i, n, first, size);
        return;
    }
    size = static_cast<std::size_t>(order) + 1;
    if (order == 1) {
        const bool fwd = i == 0 || (i + 1 < n && t[i + 1] - t[i] <= t[i] - t[i - 1]);
        first = fwd ? i : i - 1;
        return;
    }
    first = i == 0 ? 0 : (i + 1 >= n ? n - 3 : i - 1);
}

// Rounding errors e_k of the x_k reach the derivative as sum_k |w_k| max |e_k|. The
// amplification of a stencil is that sum in units of the lowest-order difference on the
// nearest samples: sum_k |w_k| l_1 (omega), sum_k |w_k| l_1 l_2 (alpha), l_1 <= l_2 the two
// smallest |t_k - t_i|. On even spacing it is 1 to 107 (FOURTH's alpha at the ends); over
// stamps nudged nanoseconds apart among millisecond gaps it reaches 1e5 to 1e40 (docs/time.md
// has the measurements). A stencil
// above kMaxAmplification gives way to the next level; the last level is used as it is (its
// amplification is at most 2 for omega, 4 for alpha inside; only a one-sided second difference
// {0, a, a + b} can exceed, with 4 + 4 a/b).
constexpr double kMaxAmplification = 1024.0;
inline double stencil_amplification(const double* z, std::size_t size, double ti, const double* w,
                                    int order) {
    double sum = 0.0, l1 = INFINITY, l2 = INFINITY;
    for (std::size_t k = 0; k < size; ++k) {
        sum += std::fabs(w[k]);
        const double l = std::fabs(z[k] - ti);
        if (l == 0.0) continue;
        if (l < l1) {
            l2 = l1;
            l1 = l;
        } else if (l < l2) {
            l2 = l;
        }
    }
    return order == 1 ? sum * l1 : sum * l1 * l2;
}

// d^order/dt^order of q at sample i (order 1: body omega, order 2: body alpha).
inline Vec3 diff_at(const double* t, const Quat* q, std::size_t n, std::size_t i, DiffMethod m,
                    int order) {
    std::size_t first = 0, size = 0;
    diff_stencil(m, order, i, n, first, size);
    Vec3 x[8];
    unwrapped_logs(t, q, i, first, size, x);
    const int levels = diff_levels(m);
    for (int level = 0;; ++level) {
        std::size_t f = first, s = size;
        if (level > 0) diff_fallback_stencil(m, level, order, t, i, n, f, s);
        double z[8] = {0.0}, w[3][8];
        for (std::size_t k = 0; k < s; ++k) z[k] = t[f + k];
        fd_weights(t[i], z, static_cast<int>(s), w);
        if (level + 1 < levels &&
            stencil_amplification(z, s, t[i], w[order], order) > kMaxAmplification)
            continue;
        Vec3 r = Vec3::Zero();
        for (std::size_t k = 0; k < s; ++k)
            if (f + k != i) r += w[order][k] * x[f + k - first];  // x_i = 0 contributes nothing
        return r;
    }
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
