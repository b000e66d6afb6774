// SPDX-License-Identifier: MIT
// Rotations from vectors (docs/alignment.md): the shortest arc taking one direction to another,
// and Wahba's problem (weighted Kabsch): the rotation R minimising
//   L(R) = 1/2 sum_i w_i |b_i - R a_i|^2.
#pragma once

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <cstddef>

#include "../lanes/alignment.hpp"
#include "circle.hpp"
#include "numerics.hpp"
#include "rotation.hpp"
#include "types.hpp"

namespace quatcalc {
namespace alignment {

// v scaled by a power of two (exact) so that its largest component is in [1/2, 1): directions
// and products without overflow or underflow. v != 0.
inline Vec3 scaled_direction(const Vec3& v) {
    int e = 0;
    std::frexp(max_abs(v.data(), 3), &e);
    return Vec3(std::ldexp(v.x(), -e), std::ldexp(v.y(), -e), std::ldexp(v.z(), -e));
}

// The axis used for exactly opposite directions: a x e_m / |a x e_m|, e_m the coordinate axis
// of a's smallest component in magnitude (the first of equal ones), so never parallel to a.
inline Vec3 perpendicular_axis(const Vec3& a) {
    int m = 0;
    for (int i = 1; i < 3; ++i)
        if (std::fabs(a[i]) < std::fabs(a[m])) m = i;
    return unit_vector(a.cross(Vec3::Unit(m)));
}

// The shortest-arc rotation taking the direction of a to that of b (a, b != 0, any lengths):
// q = [|a||b| + a.b, a x b] / norm, canonical (q0 >= 0). The cross and dot products are exact
// products summed in double-double, so the vector part keeps its relative accuracy for nearly
// parallel vectors; for an obtuse angle q0 is formed without cancellation as
// |a x b|^2 / (|a||b| - a.b). Exactly parallel: the identity; exactly opposite: the half turn
// about perpendicular_axis(a).
inline Quat shortest_arc(const Vec3& a_in, const Vec3& b_in) {
    const Vec3 a = scaled_direction(a_in), b = scaled_direction(b_in);
    auto cross = [&](int i, int j) {  // a_i b_j - a_j b_i as a double-double
        const DD m = two_prod(a[j], b[i]);
        return dd_sub(two_prod(a[i], b[j]), m);
    };
    const DD cx = cross(1, 2), cy = cross(2, 0), cz = cross(0, 1);
    const DD dot =
        dd_add(dd_add(two_prod(a.x(), b.x()), two_prod(a.y(), b.y())), two_prod(a.z(), b.z()));
    const Vec3 c(cx.hi + cx.lo, cy.hi + cy.lo, cz.hi + cz.lo);
    if (c.isZero(0.0)) {
        if (dot.hi > 0.0) return Quat::identity();
        return Quat(0.0, perpendicular_axis(a));
    }
    const DD na = dd_norm<3>(a.data()), nb = dd_norm<3>(b.data());
    const DD ab = dd_mul(na, nb);  // |a||b|, in [1/4, 3] after the scaling
    // the components scaled by 2^-e so that the largest is about 1 (exact): for an acute
    // angle q0 ~ |a||b| already is; for an obtuse one a x b may be tiny (nearly opposite
    // vectors) and q0 = |a x b|^2/(|a||b| - a.b) tinier still
    int e = 0;
    if (dot.hi < 0.0)
        std::frexp(std::fmax(std::fabs(cx.hi), std::fmax(std::fabs(cy.hi), std::fabs(cz.hi))), &e);
    const DD sx = dd_ldexp(cx, -e), sy = dd_ldexp(cy, -e), sz = dd_ldexp(cz, -e);
    const DD c2 = dd_add(dd_add(dd_mul(sx, sx), dd_mul(sy, sy)), dd_mul(sz, sz));
    const DD w = dot.hi >= 0.0 ? dd_add(ab, dot) : dd_ldexp(dd_div(c2, dd_sub(ab, dot)), e);
    // the normalisation in double-double too: each component is then rounded once
    const DD n = dd_sqrt(dd_add(dd_mul(w, w), c2));
    auto comp = [&](const DD& x) { return dd_round(dd_div(x, n)); };
    return Quat(comp(w), comp(sx), comp(sy), comp(sz));
}

// Wahba's problem for pairs (a_i, b_i) with weights w_i >= 0, R(q) a_i ~ b_i.
struct WahbaResult {
    Quat q;
    double loss = 0.0;        // L(R(q))
    Mat3 cov = Mat3::Zero();  // (tr(M) I - sym M)^-1, M = R^T B (valid when unique)
    bool unique = false;
    std::size_t effective = 0;  // pairs with w > 0 and both vectors non-zero
};

// B = sum w_i b_i a_i^T, each entry summed in double-double from exact products (w_i b_r as a
// double-double, times a_c with O(u^2) error): B is the data's to O(u^2), which is what the
// rotation about the dominant direction of a nearly collinear set depends on.
struct Profile {
    DD B[3][3] = {};
    std::size_t effective = 0;  // pairs with w > 0 and both vectors non-zero
    std::size_t last = 0;       // index of the last effective pair
};

// B's entries (row-major) in lanes::profile_add's interleaved partial sums (hi and lo parts
// apart, as the batch kernels load them), with the count and the last index of the pairs that
// count.
struct ProfileSums {
    double hi[9][lanes::kReductionLanes] = {}, lo[9][lanes::kReductionLanes] = {};
    std::size_t effective = 0, last = 0;
};

// Adds pairs [from, to) one at a time (pair i to partial sum i mod kReductionLanes), the data
// scaled by 2^-ea, 2^-eb, 2^-ew.
inline void profile_elements(ProfileSums& S, std::size_t from, std::size_t to, const double* a,
                             const double* b, const double* w, int ea, int eb, int ew) {
    for (std::size_t i = from; i < to; ++i) {
        const std::size_t l = i % lanes::kReductionLanes;
        // (the scales fit the pairs with w > 0 only: the others are not scaled)
        double ai[3] = {0.0, 0.0, 0.0}, bi[3] = {0.0, 0.0, 0.0}, wi = 0.0;
        if (w[i] > 0.0) {
            for (int k = 0; k < 3; ++k) {
                ai[k] = std::ldexp(a[3 * i + k], -ea);
                bi[k] = std::ldexp(b[3 * i + k], -eb);
            }
            wi = std::ldexp(w[i], -ew);
        }
        if (lanes::profile_keep<Scalar>(ai, bi, wi)) {
            ++S.effective;
            S.last = i;
        }
        DD B[9];
        for (int k = 0; k < 9; ++k) B[k] = DD{S.hi[k][l], S.lo[k][l]};
        lanes::profile_add<Scalar>(ai, bi, wi, B);
        for (int k = 0; k < 9; ++k) S.hi[k][l] = B[k].hi, S.lo[k][l] = B[k].lo;
    }
}

inline Profile profile_total(const ProfileSums& S) {
    Profile P;
    for (int k = 0; k < 9; ++k) {
        DD p[lanes::kReductionLanes];
        for (int l = 0; l < lanes::kReductionLanes; ++l) p[l] = DD{S.hi[k][l], S.lo[k][l]};
        P.B[k / 3][k % 3] = lanes::tree_total_dd<Scalar>(p);
    }
    P.effective = S.effective;
    P.last = S.last;
    return P;
}

// A singular value sum sigma2 + d sigma3 (the eigen-gap of Davenport's matrix, the smallest
// eigenvalue of the Hessian) at or below this fraction of sigma1 is rounding noise of B: the
// rotation about the dominant direction is then not determined (collinear or single-pair sets).
constexpr double kDegenerateGap = 0x1p-45;

// The Hessian H = tr(M) I - sym(M) and gradient h = vee(M - M^T) of -tr(R(q (+) d)^T B) at d = 0,
// M = R(q)^T B with M in double-double (B exact to O(u^2), R(q) rounded): h is formed from the
// difference of two nearly equal entries and keeps its accuracy at the optimum.
inline void newton_terms(const Profile& P, const Quat& q, Mat3& H, Vec3& h) {
    const Mat3 R = to_matrix(q);
    DD M[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            DD s{0.0, 0.0};
            for (int k = 0; k < 3; ++k) {
                const DD p = two_prod(R(k, i), P.B[k][j].hi);
                s = dd_add(s, DD{p.hi, p.lo + R(k, i) * P.B[k][j].lo});
            }
            M[i][j] = s;
        }
    auto diff = [&](int i, int j, int k, int l) {  // M_ij - M_kl
        const DD d = dd_sub(M[i][j], M[k][l]);
        return d.hi + d.lo;
    };
    h = Vec3(diff(2, 1, 1, 2), diff(0, 2, 2, 0), diff(1, 0, 0, 1));
    Mat3 Ms;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            Ms(i, j) = 0.5 * ((M[i][j].hi + M[i][j].lo) + (M[j][i].hi + M[j][i].lo));
    H = Ms.trace() * Mat3::Identity() - Ms;
}

// The solution: the SVD of B (Eigen's two-sided Jacobi SVD: backward stable, the small singular
// values that fix the rotation about the dominant direction of a nearly collinear set are
// accurate to u sigma1 absolute; no characteristic polynomial), R = U diag(1, 1, d) V^T with
// d = det(U V^T), then two Newton steps on the optimality condition (M = R^T B symmetric)
// evaluated in double-double, which remove the SVD's rounding (its error grows like
// u sigma1/gap for nearly degenerate sets; after the steps only O(u) is left).
// Degenerate (gap <= kDegenerateGap sigma1): the minimal rotation, the shortest arc from V's
// first column to U's (for a single effective pair, shortest_arc of that pair itself).
inline WahbaResult solve(const Profile& P, const double* a, const double* b) {
    WahbaResult r;
    if (P.effective == 1) {
        const std::size_t i = P.last;
        r.q = shortest_arc(Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]),
                           Vec3(b[3 * i], b[3 * i + 1], b[3 * i + 2]));
        return r;
    }
    Eigen::Matrix3d B;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) B(i, j) = P.B[i][j].hi + P.B[i][j].lo;
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix3d U = svd.matrixU(), V = svd.matrixV();
    const Eigen::Vector3d s = svd.singularValues();
    const double d = U.determinant() * V.determinant() < 0.0 ? -1.0 : 1.0;
    const double gap = s[1] + d * s[2];
    if (!(gap > kDegenerateGap * s[0])) {
        r.q = shortest_arc(V.col(0), U.col(0));
        return r;
    }
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    D(2, 2) = d;
    const Mat3 R0 = U * D * V.transpose();
    r.q = from_matrix(R0);
    Mat3 H;
    Vec3 h;
    for (int it = 0; it < 2; ++it) {
        newton_terms(P, r.q, H, h);
        r.q = boxplus(r.q, H.inverse() * h);
    }
    newton_terms(P, r.q, H, h);
    r.cov = H.inverse();
    r.q = canonical(r.q);
    r.unique = true;
    return r;
}

// L(R(q)) = 1/2 sum w_i |b_i - R(q) a_i|^2, summed directly (no cancellation of the formula
// 1/2 sum w (|a|^2 + |b|^2) - tr(R^T B) for small residuals).
inline double loss(std::size_t n, const double* a, const double* b, const double* w,
                   const Quat& q) {
    double s = 0.0, c = 0.0;  // Kahan-Babuska sum
    for (std::size_t i = 0; i < n; ++i) {
        if (!(w[i] > 0.0)) continue;
        const Vec3 r = Vec3(b[3 * i], b[3 * i + 1], b[3 * i + 2]) -
                       rotate(q, Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]));
        const double t = 0.5 * w[i] * r.squaredNorm();
        const double u = s + t;
        c += std::fabs(s) >= std::fabs(t) ? (s - u) + t : (t - u) + s;
        s = u;
    }
    return s + c;
}

// Wahba's problem over n pairs (finite a_i, b_i; finite w_i >= 0). The a_i, the b_i and the
// weights are first scaled by common powers of two (exact; the rotation does not depend on
// them), so that B's products neither overflow nor underflow; the covariance is scaled back.
// The loss (of the unscaled data) only when want_loss. effective = 0: no usable pair, q not set.
// blocks(i, ea, eb, ew, S) may add whole blocks of kReductionLanes pairs from i (a batch
// kernel: the same sums) and returns the first pair it did not add (i: none).
template <class Blocks>
inline WahbaResult wahba(std::size_t n, const double* a, const double* b, const double* w,
                         bool want_loss, Blocks&& blocks) {
    double wmax = 0.0, amax = 0.0, bmax = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!(w[i] > 0.0)) continue;
        wmax = w[i] > wmax ? w[i] : wmax;
        const double ma = max_abs(a + 3 * i, 3), mb = max_abs(b + 3 * i, 3);
        amax = ma > amax ? ma : amax;
        bmax = mb > bmax ? mb : bmax;
    }
    const int ea = exponent_of(amax), eb = exponent_of(bmax), ew = exponent_of(wmax);
    ProfileSums S;
    for (std::size_t i = 0; i < n;) {
        i = blocks(i, ea, eb, ew, S);
        const std::size_t end = i + lanes::kReductionLanes < n ? i + lanes::kReductionLanes : n;
        profile_elements(S, i, end, a, b, w, ea, eb, ew);
        i = end;
    }
    const Profile P = profile_total(S);
    WahbaResult r;
    if (P.effective == 0) return r;
    r = solve(P, a, b);
    r.effective = P.effective;
    if (r.unique)
        for (int k = 0; k < 9; ++k) r.cov.data()[k] = std::ldexp(r.cov.data()[k], -(ea + eb + ew));
    if (want_loss) r.loss = loss(n, a, b, w, r.q);
    return r;
}

}  // namespace alignment
}  // namespace quatcalc
