// SPDX-License-Identifier: MIT
// Trajectory construction and evaluation.
#include "trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "circle.hpp"
#include "jacobians.hpp"
#include "rotation.hpp"

namespace quatcalc {

namespace {

// a'(t)/t and b'(t)/t for J_r = I - a [x] + b [x]^2 (a, b of exp_coefficients):
//   a'/t = (t sin t - 2 (1 - cos t))/t^4,   b'/t = ((1 - cos t) t - 3 (t - sin t))/t^5,
// by their Taylor series below t = 1 (the closed forms cancel there), from
//   a = sum (-1)^k t^2k/(2k+2)!,   b = sum (-1)^k t^2k/(2k+3)!.
void exp_coefficient_slopes(double t, double& da, double& db) {
    if (t < 1.0) {
        const double t2 = t * t;
        da = db = 0.0;
        double p = 1.0;     // t^(2k-2)
        double fa = 24.0;   // (2k+2)! at k = 1
        double fb = 120.0;  // (2k+3)! at k = 1
        double sign = -1.0;
        for (int k = 1; k <= 12; ++k) {
            da += sign * 2.0 * k * p / fa;
            db += sign * 2.0 * k * p / fb;
            p *= t2;
            fa *= (2.0 * k + 3.0) * (2.0 * k + 4.0);
            fb *= (2.0 * k + 4.0) * (2.0 * k + 5.0);
            sign = -sign;
        }
        return;
    }
    const double s = std::sin(t), h = std::sin(0.5 * t);
    const double omc = 2.0 * h * h;  // 1 - cos t
    const double t2 = t * t;
    da = (t * s - 2.0 * omc) / (t2 * t2);
    db = (omc * t - 3.0 * (t - s)) / (t2 * t2 * t);
}

double dot_sign(const Quat& a, const Quat& b) { return dot(a, b) < 0.0 ? -1.0 : 1.0; }

}  // namespace

Mat3 right_jacobian_derivative(const Vec3& x, const Vec3& y) {
    const double th = norm(x);
    const ExpCoefficients k = exp_coefficients(th);
    double da = 0.0, db = 0.0;
    exp_coefficient_slopes(th, da, db);
    const double xy = x.dot(y);
    const Mat3 X = hat(x), Y = hat(y);
    return -(da * xy) * X - k.a * Y + (db * xy) * (X * X) + k.b * (Y * X + X * Y);
}

Motion boxplus_motion(const Motion& p, const Vec3& x, const Vec3& dx, const Vec3& ddx) {
    const Quat e = expmap(x);
    const Mat3 Jr = right_jacobian(x);
    const Vec3 nu = Jr * dx;
    const Vec3 wp = rotate_inverse(e, p.w);
    Motion m;
    m.q = compose(p.q, e);
    m.w = wp + nu;
    m.a = rotate_inverse(e, p.a) - nu.cross(wp) + Jr * ddx + right_jacobian_derivative(x, dx) * dx;
    return m;
}

BuildStatus Trajectory::build(const double* t, TimeVector<Quat>&& q, TrajectoryKind kind,
                              RangePolicy policy) {
    kind_ = kind;
    policy_ = policy;
    const std::size_t n = q.size();
    if (n < min_samples(kind)) return BuildStatus::TooFew;
    t_.assign(t, t + n);
    q_ = std::move(q);
    q_[0] = normalized(q_[0]);
    for (std::size_t i = 1; i < n; ++i) q_[i] = normalized(q_[i]) * dot_sign(q_[i - 1], q_[i]);
    d_.resize(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) d_[i] = boxminus(q_[i + 1], q_[i]);

    switch (kind) {
        case TrajectoryKind::Slerp: break;
        case TrajectoryKind::Squad:
            // Shoemake: s_i = q_i exp(-(log(q_i^-1 q_i+1) + log(q_i^-1 q_i-1))/4), i.e.
            // q_i (+) -(d_i - d_i-1)/4 in rotation vectors (Exp(v) = exp(v/2)); s = q at the ends.
            s_.resize(n);
            s_[0] = q_[0];
            s_[n - 1] = q_[n - 1];
            for (std::size_t i = 1; i + 1 < n; ++i) {
                const Vec3 back = boxminus(q_[i - 1], q_[i]);
                Quat s = boxplus(q_[i], -0.25 * (d_[i] + back));
                s_[i] = s * dot_sign(q_[i], s);
            }
            break;
        case TrajectoryKind::CubicC2:
            if (!solve_c2()) return BuildStatus::NotConverged;
            break;
        case TrajectoryKind::BSpline: {
            // Uniform knots only: the cumulative basis below is that of a uniform B-spline.
            const double dt = (t_[n - 1] - t_[0]) / static_cast<double>(n - 1);
            for (std::size_t i = 1; i + 1 < n; ++i)
                if (std::fabs(t_[i] - (t_[0] + dt * static_cast<double>(i))) > 1e-9 * dt)
                    return BuildStatus::NotUniform;
            break;
        }
    }
    begin_ = eval_inside(t_begin());
    end_ = eval_inside(t_end());
    return BuildStatus::Ok;
}

// C2 spline: on [t_i, t_i+1], q = q_i (+) r_i(tau), tau = t - t_i, r_i the cubic Hermite with
// r(0) = 0, r'(0) = w_i, r(h) = d_i, r'(h) = J_r^-1(d_i) w_i+1, so that omega = J_r(r) r' is w_i
// and w_i+1 at the knots (C1). C2 adds alpha_end(i-1) = alpha_start(i) at interior knots and
// alpha = 0 at both ends (natural spline), with
//   alpha_start(i) = r_i''(0) = 6 d_i/h_i^2 - (4 w_i + 2 M_i w_i+1)/h_i,           M_i =
//   J_r^-1(d_i) alpha_end(i) = J_r(d_i) r_i''(h_i) + (d/dt J_r) r_i'(h_i)
//                = (2 G_i w_i + 4 w_i+1)/h_i - 6 d_i/h_i^2 + Q_i,                   G_i = J_r(d_i)
// (G_i M_i = I, G_i d_i = d_i), Q_i = P_i(v_i) = right_jacobian_derivative(d_i, v_i) v_i,
// v_i = M_i w_i+1. Row k of F(w) = 0:
//   (2/h_k-1) G_k-1 w_k-1 + (4/h_k-1 + 4/h_k) w_k + (2/h_k) M_k w_k+1 + Q_k-1
//     - 6 d_k-1/h_k-1^2 - 6 d_k/h_k^2 = 0            (terms of a missing interval omitted),
// block tridiagonal, and Q_k-1 depends on w_k alone: Newton's method keeps that structure
// (dQ_k-1/dw_k = P'_k-1 M_k-1 joins the diagonal block). From w = 0 the first step solves the
// linear part (P is quadratic); each step is one block-Thomas sweep that keeps only the
// eliminated upper blocks (72 bytes a row) and the right side (24), so time and memory are
// linear in n; it converges quadratically (about 5 steps at 3 rad between keyframes, where the
// former fixed point over Q needed up to 200 and sometimes did not converge).
namespace {

// An interval's matrices from its scalar coefficients (computed once, 40 bytes): G = J_r(x) =
// (1 - b t^2) I + b x x^T - a [x], M = J_r^-1(x) = (1 - c t^2) I + c x x^T + 1/2 [x] (t = |x|;
// rounded plainly: the solve needs no last-bit accuracy, and the entries that cancel near pi
// carry absolute errors of a few u), and P(v) = right_jacobian_derivative(x, v) v with its
// derivative P'(v) (da, db of exp_coefficient_slopes):
//   P(v)  = s (-da p + db x x p) + b v x p,   s = x.v, p = x x v
//   P'(v) = (-da p + db x x p) x^T + s (-da [x] + db [x]^2) + b (-[p] + [v][x])
struct C2Coefficients {
    double a, b, c, da, db;
};
C2Coefficients c2_coefficients(const Vec3& x) {
    const double t = norm(x);
    const ExpCoefficients k = exp_coefficients(t);
    C2Coefficients r{k.a, k.b, log_coefficient(t, 0.0), 0.0, 0.0};
    exp_coefficient_slopes(t, r.da, r.db);
    return r;
}
struct C2Interval {
    Vec3 x;
    C2Coefficients k;
    Mat3 X, G, M;
    C2Interval(const Vec3& d, const C2Coefficients& c) : x(d), k(c), X(hat(d)) {
        const Mat3 xx = x * x.transpose();
        const double t2 = x.squaredNorm();
        G = (1.0 - k.b * t2) * Mat3::Identity() + k.b * xx - k.a * X;
        M = (1.0 - k.c * t2) * Mat3::Identity() + k.c * xx + 0.5 * X;
    }
    Vec3 P(const Vec3& v) const {
        const Vec3 p = x.cross(v);
        return x.dot(v) * (-k.da * p + k.db * x.cross(p)) + k.b * v.cross(p);
    }
    Mat3 dP(const Vec3& v) const {
        const Vec3 p = x.cross(v);
        return (-k.da * p + k.db * x.cross(p)) * x.transpose() +
               x.dot(v) * (-k.da * X + k.db * (X * X)) + k.b * (hat(v) * X - hat(p));
    }
};

}  // namespace

bool Trajectory::solve_c2() {
    const std::size_t n = t_.size();
    TimeVector<C2Coefficients> coef(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) coef[i] = c2_coefficients(d_[i]);
    TimeVector<Mat3> Up(n);  // eliminated upper blocks Cp_k^-1 U_k
    TimeVector<Vec3> y(n);   // right side, then the Newton step
    TimeVector<Vec3> w(n, Vec3::Zero());
    double scale = 0.0;
    for (std::size_t i = 0; i + 1 < n; ++i)
        scale = std::max(scale, norm(d_[i]) / (t_[i + 1] - t_[i]));
    const Mat3 I = Mat3::Identity();
    double last = INFINITY, best = INFINITY;
    for (int it = 0; it < 60; ++it) {
        // Forward sweep: row k's blocks and residual, eliminated against row k-1.
        C2Interval left(d_[0], coef[0]);  // interval k-1 at row k >= 1 (interval 0 at row 0)
        for (std::size_t k = 0; k < n; ++k) {
            Mat3 C = Mat3::Zero(), L = Mat3::Zero(), U = Mat3::Zero();
            Vec3 F = Vec3::Zero();
            if (k > 0) {
                const double h = t_[k] - t_[k - 1];
                const Vec3 v = left.M * w[k];
                L = (2.0 / h) * left.G;
                C += (4.0 / h) * I + left.dP(v) * left.M;
                F += L * w[k - 1] + (4.0 / h) * w[k] + left.P(v) - (6.0 / (h * h)) * d_[k - 1];
            }
            if (k + 1 < n) {
                if (k > 0) left = C2Interval(d_[k], coef[k]);
                const double h = t_[k + 1] - t_[k];
                U = (2.0 / h) * left.M;
                C += (4.0 / h) * I;
                F += (4.0 / h) * w[k] + U * w[k + 1] - (6.0 / (h * h)) * d_[k];
            }
            Vec3 r = -F;
            if (k > 0) {
                C -= L * Up[k - 1];
                r -= L * y[k - 1];
            }
            const Mat3 Ci = C.inverse();
            Up[k] = Ci * U;
            y[k] = Ci * r;
        }
        // Back substitution and the update.
        double change = norm(y[n - 1]);
        w[n - 1] += y[n - 1];
        for (std::size_t k = n - 1; k-- > 0;) {
            y[k] -= Up[k] * y[k + 1];
            change = std::max(change, norm(y[k]));
            w[k] += y[k];
        }
        if (!std::isfinite(change)) return false;
        // Done when the step is at rounding level: below 4e-16 scale; below 1e-13 scale and a
        // thousandth of the previous one (quadratic convergence: the next would be far below
        // rounding); or below 1e-12 scale and no smaller than half the smallest before (the
        // steps are rounding noise, which keyframes nanoseconds apart among seconds amplify
        // to ~1e-13 scale).
        if (it > 0 &&
            (change <= 4e-16 * scale || (change <= 1e-13 * scale && change <= 1e-3 * last) ||
             (change <= 1e-12 * scale && change >= 0.5 * best))) {
            w_.swap(w);
            return true;
        }
        last = change;
        best = std::min(best, change);
    }
    return false;
}

std::size_t Trajectory::segment(double t) const {
    std::size_t lo = 0, hi = t_.size() - 1;
    if (kind_ == TrajectoryKind::BSpline) {
        lo = 1;
        hi = t_.size() - 2;
    }
    // largest i in [lo, hi) with t_i <= t
    auto it = std::upper_bound(t_.begin() + lo, t_.begin() + hi, t);
    std::size_t i = static_cast<std::size_t>(it - t_.begin());
    return i == lo ? lo : i - 1;
}

Motion Trajectory::eval(double t) const {
    if (in_range(t)) return eval_inside(t);
    const bool before = t < t_begin();
    const Motion& e = before ? begin_ : end_;
    if (policy_ == RangePolicy::Extrapolate) {
        // constant angular velocity from the end: q_e (+) (t - t_e) omega_e
        Motion m;
        const Vec3 v = (t - (before ? t_begin() : t_end())) * e.w;
        // an overflowing rotation vector: a non-finite result, which the caller reports
        m.q = all_finite(v) ? boxplus(e.q, v) : Quat(NAN, 0.0, 0.0, 0.0);
        m.w = e.w;
        return m;
    }
    Motion m;  // clamp: at rest at the end
    m.q = e.q;
    return m;
}

Motion Trajectory::eval_inside(double t) const {
    const std::size_t i = segment(t);
    switch (kind_) {
        case TrajectoryKind::Slerp: {
            // eq. 35 with eta = (t - t_i)/h: body rate d_i/h, constant (Exp of a fixed direction)
            const double h = t_[i + 1] - t_[i];
            Motion m;
            m.q = slerp(q_[i], q_[i + 1], (t - t_[i]) / h);
            m.w = d_[i] / h;
            return m;
        }
        case TrajectoryKind::Squad: return eval_squad(i, t);
        case TrajectoryKind::CubicC2: {
            const double h = t_[i + 1] - t_[i], tau = t - t_[i];
            const Vec3 a = w_[i];
            const Vec3 v = right_jacobian_inverse(d_[i]) * w_[i + 1];
            const Vec3 b = (3.0 * d_[i] - (2.0 * a + v) * h) / (h * h);
            const Vec3 c = ((a + v) * h - 2.0 * d_[i]) / (h * h * h);
            const Vec3 r = tau * (a + tau * (b + tau * c));
            const Vec3 dr = a + tau * (2.0 * b + 3.0 * tau * c);
            const Vec3 ddr = 2.0 * b + 6.0 * tau * c;
            Motion p;
            p.q = q_[i];
            return boxplus_motion(p, r, dr, ddr);
        }
        case TrajectoryKind::BSpline: return eval_bspline(i, t);
    }
    return Motion();
}

// SQUAD(q_i, q_i+1, s_i, s_i+1; u) = slerp(a, b, e), a = slerp(q_i, q_i+1, u),
// b = slerp(s_i, s_i+1, u), e = 2 u (1 - u), u = (t - t_i)/h. The slerps follow the quaternions
// as stored, not the shortest rotation: b ends at s_i+1 itself (ds = 2 log(s_i^-1 s_i+1),
// |ds| < 2 pi) and c = 2 log(a^-1 b) is the quaternion logarithm, so q = a Exp(e c) is
// continuous in u. (Shortest-path slerps switch branch where the rotation from a to b crosses
// pi, which keyframes 1.8 rad apart already reach: q jumped by ~pi inside an interval.) The
// quaternion angle between a(u) and b(u) stays below pi while neighbouring keyframes are less
// than pi apart: the keyframes are aligned (q_i . q_i+1 >= 0) and s_i is within pi/4 of q_i, so
// a(u) is within u pi/2 + pi/4 + u D of b(u) through q_i, s_i and within
// (1 - u) (pi/2 + D) + pi/4 through q_i+1, s_i+1, D < pi the angle from s_i to s_i+1: the
// smaller of the two is below pi. At the knots c is the shortest logarithm (a = q_i, b = s_i
// with s_i . q_i >= 0), so omega there is Shoemake's (C1 on uniform spacing).
// Derivatives by the chain rule: a, b have constant body rates d/h; g = a^-1 b has rate
// w_g = w_b - R(g)^T w_a (eq. 58) and acceleration w_g x R(g)^T w_a; c' = J_r^-1(c) w_g,
// c'' = J_r^-1(c) (alpha_g - (d/dt J_r(c)) c') (J_r^-1 is finite for |c| < 2 pi); then
// q = a (+) e c.
Motion Trajectory::eval_squad(std::size_t i, double t) const {
    const double h = t_[i + 1] - t_[i], u = (t - t_[i]) / h;
    const Vec3 ds = 2.0 * log(between(s_[i], s_[i + 1])).v;
    Motion a;
    a.q = boxplus(q_[i], u * d_[i]);
    a.w = d_[i] / h;
    const Quat b = boxplus(s_[i], u * ds);
    const Vec3 wb = ds / h;
    const Quat g = between(a.q, b);
    const Vec3 c = 2.0 * log(g).v;
    const Vec3 wa_g = rotate_inverse(g, a.w);
    const Vec3 wg = wb - wa_g;
    const Vec3 ag = wg.cross(wa_g);
    const Mat3 Ji = right_jacobian_inverse(c);
    const Vec3 dc = Ji * wg;
    const Vec3 ddc = Ji * (ag - right_jacobian_derivative(c, dc) * dc);
    const double e = 2.0 * u * (1.0 - u), de = (2.0 - 4.0 * u) / h, dde = -4.0 / (h * h);
    return boxplus_motion(a, e * c, de * c + e * dc, dde * c + 2.0 * de * dc + e * ddc);
}

// Cumulative cubic B-spline (uniform knots, spacing dt): on [t_i, t_i+1], u = (t - t_i)/dt and
// controls p_j = q_i-1+j, j = 0..3,
//   q = p_0 Exp(l_1 d_1) Exp(l_2 d_2) Exp(l_3 d_3),   d_j = p_j (-) p_j-1,
//   l_1 = (5 + 3u - 3u^2 + u^3)/6,  l_2 = (1 + 3u + 3u^2 - 2u^3)/6,  l_3 = u^3/6
// (the cumulative basis). Body rate and acceleration by the recursion over the factors
// A_j = Exp(l_j d_j), nu_j = l_j' d_j:  w_j = R(A_j)^T w_j-1 + nu_j,
// alpha_j = R(A_j)^T alpha_j-1 + w_j x nu_j + l_j'' d_j.
Motion Trajectory::eval_bspline(std::size_t i, double t) const {
    const double dt = t_[i + 1] - t_[i], u = (t - t_[i]) / dt;
    const double l[4] = {1.0, (5.0 + 3.0 * u - 3.0 * u * u + u * u * u) / 6.0,
                         (1.0 + 3.0 * u + 3.0 * u * u - 2.0 * u * u * u) / 6.0, u * u * u / 6.0};
    const double dl[4] = {0.0, (3.0 - 6.0 * u + 3.0 * u * u) / (6.0 * dt),
                          (3.0 + 6.0 * u - 6.0 * u * u) / (6.0 * dt), u * u / (2.0 * dt)};
    const double ddl[4] = {0.0, (-6.0 + 6.0 * u) / (6.0 * dt * dt),
                           (6.0 - 12.0 * u) / (6.0 * dt * dt), u / (dt * dt)};
    Motion m;
    m.q = q_[i - 1];
    for (int j = 1; j <= 3; ++j) {
        const Vec3& d = d_[i - 2 + j];
        const Quat A = expmap(l[j] * d);
        const Vec3 nu = dl[j] * d;
        m.q = compose(m.q, A);
        m.w = rotate_inverse(A, m.w) + nu;
        m.a = rotate_inverse(A, m.a) + m.w.cross(nu) + ddl[j] * d;
    }
    return m;
}

// Jacobians of the B-spline's q(t) w.r.t. its 4 controls (eq. 67, chain rule eq. 83-85):
// perturbing A_j on the right moves q by R(P_j)^T, P_j = A_j+1 ... A_3; A_j = Exp(l_j d_j)
// gives J_r(l_j d_j) l_j; d_j = p_j (-) p_j-1 gives J_r^-1(d_j) for p_j and -J_l^-1(d_j) for
// p_j-1 (docs/math.md); p_0 also enters directly with R(A_1 A_2 A_3)^T.
void Trajectory::control_jacobians(double t, std::size_t& first, Mat3 J[4]) const {
    const std::size_t i = segment(t);
    const double u = (t - t_[i]) / (t_[i + 1] - t_[i]);
    const double l[4] = {1.0, (5.0 + 3.0 * u - 3.0 * u * u + u * u * u) / 6.0,
                         (1.0 + 3.0 * u + 3.0 * u * u - 2.0 * u * u * u) / 6.0, u * u * u / 6.0};
    first = i - 1;
    Quat A[4];
    Vec3 d[4];
    for (int j = 1; j <= 3; ++j) {
        d[j] = d_[i - 2 + j];
        A[j] = expmap(l[j] * d[j]);
    }
    Mat3 RP[4];  // RP[j] = R(P_j)^T
    Quat P = Quat::identity();
    for (int j = 3; j >= 0; --j) {
        RP[j] = to_matrix(P).transpose();
        if (j > 0) P = compose(A[j], P);
    }
    for (int k = 0; k < 4; ++k) J[k].setZero();
    J[0] = RP[0];
    for (int j = 1; j <= 3; ++j) {
        const Mat3 D = RP[j] * right_jacobian(l[j] * d[j]) * l[j];  // d(dq)/d(d_j)
        J[j] += D * right_jacobian_inverse(d[j]);
        J[j - 1] -= D * left_jacobian_inverse(d[j]);
    }
}

}  // namespace quatcalc
