// SPDX-License-Identifier: MIT
// Averages of rotations (docs/mean.md): the weighted chordal mean (Markley, Cheng, Crassidis and
// Oshman 2007) and the weighted geodesic (Karcher) mean by Gauss-Newton.
#pragma once

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <cstddef>

#include "../lanes/mean.hpp"
#include "circle.hpp"
#include "jacobians.hpp"
#include "numerics.hpp"
#include "rotation.hpp"
#include "types.hpp"

namespace quatcalc {
namespace mean {

// A top eigenvalue within this fraction of the next one: the chordal mean is not unique (e.g.
// equal weights on two rotations 180 degrees apart); QC_ERR_DOMAIN.
constexpr double kTieGap = 0x1p-40;

// max w_i (w_i >= 0, one positive): both means are invariant to a common scale of the weights,
// which are used as w_i / max w (no overflow for any finite weights).
inline double weight_max(std::size_t n, const double* w) {
    double m = 0.0;
    for (std::size_t i = 0; i < n; ++i) m = w[i] > m ? w[i] : m;
    return m;
}

// M = sum w_i q_i q_i^T / |q_i|^2, each q_i taken as q_i/|q_i| (the unit-tolerance contract),
// in lanes::scatter_add's interleaved partial sums (the batch kernels' order: they may do the
// first whole blocks of kReductionLanes elements, then scatter_elements the rest).
struct ScatterSums {
    double s[lanes::kScatterEntries][lanes::kReductionLanes] = {};
};
// Adds elements [from, n) one at a time, element i to partial sum i mod kReductionLanes.
inline void scatter_elements(ScatterSums& S, std::size_t from, std::size_t n, const double* q,
                             const double* w, double wm) {
    for (std::size_t i = from; i < n; ++i) {
        const std::size_t l = i % lanes::kReductionLanes;
        double acc[lanes::kScatterEntries];
        for (int k = 0; k < lanes::kScatterEntries; ++k) acc[k] = S.s[k][l];
        lanes::scatter_add<Scalar>(q + 4 * i, w[i], wm, acc);
        for (int k = 0; k < lanes::kScatterEntries; ++k) S.s[k][l] = acc[k];
    }
}
inline Eigen::Matrix4d scatter_matrix(const ScatterSums& S) {
    Eigen::Matrix4d M;
    int k = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = i; j < 4; ++j, ++k) M(i, j) = M(j, i) = lanes::tree_total<Scalar>(S.s[k]);
    return M;
}

struct Chordal {
    Quat q;
    double top = 0.0, next = 0.0;  // the two largest eigenvalues of M
    bool unique = false;           // top - next > kTieGap top: the eigenvector is determined
};

// The unit eigenvector of M's largest eigenvalue (Eigen's self-adjoint solver: tridiagonal QR,
// backward stable), canonical. It maximises sum w_i (q_i . q)^2, which is the rotation
// minimising sum w_i ||R(q) - R(q_i)||_F^2 (the chordal L2 mean); q and -q enter M alike.
inline Chordal chordal(const Eigen::Matrix4d& M) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(M);
    const Eigen::Vector4d v = es.eigenvectors().col(3);
    Chordal r;
    r.q = canonical(normalized(Quat(v[0], v[1], v[2], v[3])));
    r.top = es.eigenvalues()[3];
    r.next = es.eigenvalues()[2];
    r.unique = r.top - r.next > kTieGap * r.top;
    return r;
}

struct Karcher {
    Quat q;
    Mat3 cov = Mat3::Zero();
    int iterations = 0;
    double last_step = 0.0;
    bool converged = false;
};

// The rotation m minimising sum w_i |q_i (-) m|^2, from m0 (the chordal mean), by Gauss-Newton
// on the residuals r_i(d) = q_i (-) (m (+) d) = r_i - J_l^-1(r_i) d + O(|d|^2) (the Jacobian of
// (-) in its second argument): (sum w J^T J) d = sum w J^T r, m <- m (+) d, until |d| <= tol.
// cov = sum w_i r_i r_i^T / sum w_i at the mean (the dispersion, in m's body frame).
inline Karcher karcher(std::size_t n, const double* q, const double* w, const Quat& m0, double tol,
                       int max_iterations) {
    const double wm = weight_max(n, w);
    constexpr int kStall = 64;
    Karcher r;
    r.q = m0;
    double smallest = HUGE_VAL;
    int since = 0;
    for (int it = 1; it <= max_iterations; ++it) {
        Mat3 A = Mat3::Zero();
        Vec3 g = Vec3::Zero();
        for (std::size_t i = 0; i < n; ++i) {
            if (!(w[i] > 0.0)) continue;
            const Vec3 ri = boxminus(Quat::load(q + 4 * i), r.q);
            const Mat3 J = left_jacobian_inverse(ri);
            A.noalias() += (w[i] / wm) * (J.transpose() * J);
            g.noalias() += (w[i] / wm) * (J.transpose() * ri);
        }
        const Vec3 d = A.inverse() * g;
        const Quat prev = r.q;
        r.q = boxplus(r.q, d);
        r.iterations = it;
        r.last_step = norm(d);
        if (r.last_step <= tol) {
            r.converged = true;
            break;
        }
        // A step that leaves m unchanged repeats forever (the iteration is deterministic), and
        // near the minimum the steps shrink quadratically: kStall steps without a new smallest
        // step mean rounding has stopped the descent above tol. Either way: not converged.
        if (r.q.w == prev.w && r.q.v == prev.v) break;
        if (r.last_step < smallest) {
            smallest = r.last_step;
            since = 0;
        } else if (++since >= kStall) {
            break;
        }
    }
    double W = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!(w[i] > 0.0)) continue;
        const Vec3 ri = boxminus(Quat::load(q + 4 * i), r.q);
        r.cov.noalias() += (w[i] / wm) * (ri * ri.transpose());
        W += w[i] / wm;
    }
    r.cov /= W;
    r.q = canonical(r.q);
    return r;
}

}  // namespace mean
}  // namespace quatcalc
