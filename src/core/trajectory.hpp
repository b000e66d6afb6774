// SPDX-License-Identifier: MIT
// Rotation trajectories through timestamped keyframes: piecewise SLERP (section 3.1, eq. 35),
// SQUAD, a C2 interpolating cubic rotation spline and a cumulative cubic B-spline. Built once
// (arrays copied, signs aligned so that consecutive keyframes have q_i . q_{i+1} >= 0), then
// immutable: evaluation only reads, so concurrent evaluation is safe.
#pragma once

#include <cstddef>

#include "time_memory.hpp"
#include "types.hpp"

namespace quatcalc {

enum class TrajectoryKind { Slerp = 0, Squad = 1, CubicC2 = 2, BSpline = 3 };
enum class RangePolicy { Error = 0, Clamp = 1, Extrapolate = 2 };

// A point of a motion: attitude, body angular velocity, body angular acceleration.
struct Motion {
    Quat q;
    Vec3 w = Vec3::Zero();
    Vec3 a = Vec3::Zero();
};

// d/ds J_r(x + s y) at s = 0 (J_r of docs/math.md), the matrix whose product with x' gives the
// second-order term of d/dt (J_r(x) x').
Mat3 right_jacobian_derivative(const Vec3& x, const Vec3& y);

// p(t) (+) x(t), p's body motion and x's first two derivatives given:
//   omega = R(E)^T omega_p + J_r(x) x',  E = Exp(x)
//   alpha = R(E)^T alpha_p - nu x (R(E)^T omega_p) + J_r(x) x'' + (d/dt J_r(x)) x',  nu = J_r(x) x'
Motion boxplus_motion(const Motion& p, const Vec3& x, const Vec3& dx, const Vec3& ddx);

// Outcome of building a trajectory.
enum class BuildStatus { Ok, TooFew, NotUniform, NotConverged };

class Trajectory {
   public:
    // t[0..q.size()) strictly increasing and q unit (checked by the caller), at least
    // min_samples(kind) of them. Takes q over (normalised and sign-aligned in place).
    BuildStatus build(const double* t, TimeVector<Quat>&& q, TrajectoryKind kind,
                      RangePolicy policy);

    static std::size_t min_samples(TrajectoryKind k) {
        return k == TrajectoryKind::BSpline ? 4 : 2;
    }

    TrajectoryKind kind() const { return kind_; }
    RangePolicy policy() const { return policy_; }
    std::size_t size() const { return t_.size(); }
    double t_begin() const { return kind_ == TrajectoryKind::BSpline ? t_[1] : t_.front(); }
    double t_end() const {
        return kind_ == TrajectoryKind::BSpline ? t_[t_.size() - 2] : t_.back();
    }
    bool in_range(double t) const { return t >= t_begin() && t <= t_end(); }
    // t moved into the range (the Clamp policy's time).
    double clamp(double t) const { return t < t_begin() ? t_begin() : t > t_end() ? t_end() : t; }

    // The motion at t (the policy applied outside the range; Error is the caller's to check).
    Motion eval(double t) const;

    // B-spline only: q(t) (+) d_k perturbs control rotation first + k (k < 4); J[k] with
    // q(..., p_k (+) d, ...) (-) q = J[k] d + O(|d|^2). t inside the range.
    void control_jacobians(double t, std::size_t& first, Mat3 J[4]) const;

   private:
    Motion eval_inside(double t) const;
    std::size_t segment(double t) const;  // index i of the knot interval [t_i, t_i+1] holding t
    Motion eval_squad(std::size_t i, double t) const;
    Motion eval_bspline(std::size_t i, double t) const;
    bool solve_c2();

    TrajectoryKind kind_ = TrajectoryKind::Slerp;
    RangePolicy policy_ = RangePolicy::Error;
    TimeVector<double> t_;
    TimeVector<Quat> q_;
    TimeVector<Vec3> d_;  // d_i = q_i+1 (-) q_i
    TimeVector<Quat> s_;  // SQUAD inner control points
    TimeVector<Vec3> w_;  // C2: body angular velocity at the knots
    Motion begin_, end_;  // the motion at the ends of the range (clamp and extrapolation)
};

}  // namespace quatcalc
