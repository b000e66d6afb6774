// SPDX-License-Identifier: MIT
// Integration of body angular velocity (eq. 42-45). Every step composes with Exp of a rotation
// vector, q_{k+1} = q_k (+) Phi_k (eq. 42-43 with docs/math.md's erratum), so |q| is kept by
// construction (Exp is unit to rounding) and nothing is renormalised: drift stays visible.
//   ZOH        Phi = dt w0                                   eq. 45, order 1
//   trapezoid  Phi = dt (w0 + w1)/2                          order 2
//   coning     Phi = dt (w0 + w1)/2 + dt^2/12 (w0 x w1)      docs/math.md (Magnus with the
//              commutator of a linearly varying rate), order 2
//   Magnus-4   Phi = h/2 (wa + wb) + sqrt(3)/12 h^2 (wa x wb), wa, wb the rates at the Gauss
//              points t0 + (1/2 -+ sqrt(3)/6) h, order 4. For samples, the rates there come from
//              the cubic through the 4 samples around the step.
// Sign of the commutator: for qdot = 1/2 q [0, omega] (right multiplication, eq. 41) the Magnus
// series is Phi = int w + 1/2 int_t0^t1 (int_t0^s w) x w(s) ds + ..., which gives + dt^2/12 w0 x w1
// for a linear rate, as in docs/math.md.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>

#include "circle.hpp"
#include "jacobians.hpp"
#include "rotation.hpp"
#include "types.hpp"

namespace quatcalc {

enum class IntegrationMethod { Zoh = 0, Trapezoid = 1, Coning = 2, Magnus4 = 3 };

constexpr double kSqrt3 = 1.7320508075688772935;
constexpr double kGaussLo = 0.5 - kSqrt3 / 6.0;  // Gauss-Legendre nodes on [0, 1]
constexpr double kGaussHi = 0.5 + kSqrt3 / 6.0;

// One step's rotation vector from the rates at its ends (two-sample methods).
inline Vec3 step_increment(IntegrationMethod m, const Vec3& w0, const Vec3& w1, double dt) {
    switch (m) {
        case IntegrationMethod::Zoh: return dt * w0;
        case IntegrationMethod::Trapezoid: return (0.5 * dt) * (w0 + w1);
        default: return (0.5 * dt) * (w0 + w1) + (dt * dt / 12.0) * w0.cross(w1);
    }
}

// d Phi / d w0 and d Phi / d w1 of step_increment.
inline void step_increment_jacobians(IntegrationMethod m, const Vec3& w0, const Vec3& w1, double dt,
                                     Mat3& D0, Mat3& D1) {
    const Mat3 I = Mat3::Identity();
    switch (m) {
        case IntegrationMethod::Zoh:
            D0 = dt * I;
            D1.setZero();
            return;
        case IntegrationMethod::Trapezoid: D0 = D1 = (0.5 * dt) * I; return;
        default:
            // w0 x w1 = -[w1 x] w0 = [w0 x] w1
            D0 = (0.5 * dt) * I - (dt * dt / 12.0) * hat(w1);
            D1 = (0.5 * dt) * I + (dt * dt / 12.0) * hat(w0);
    }
}

// Magnus-4 increment from the rates at the two Gauss points of a step of length h = 2 hh,
// from the half step so that neither h nor h^2 overflows where h w does not.
inline Vec3 magnus4_increment_half(const Vec3& wa, const Vec3& wb, double hh) {
    return (hh * wa + hh * wb) + (kSqrt3 / 3.0) * (hh * wa).cross(hh * wb);
}
inline Vec3 magnus4_increment(const Vec3& wa, const Vec3& wb, double h) {
    return magnus4_increment_half(wa, wb, 0.5 * h);
}
// The same order-4 Magnus increment on Simpson's nodes (rates at the ends and the middle):
// h/6 (w0 + 4 wm + w1) + h^2/12 w0 x w1, from the half step hh.
inline Vec3 simpson4_increment_half(const Vec3& w0, const Vec3& wm, const Vec3& w1, double hh) {
    return (hh / 3.0) * (w0 + 4.0 * wm + w1) + (1.0 / 3.0) * (hh * w0).cross(hh * w1);
}

// Value at s of the Lagrange polynomial through (x[k], y[k]), k < 4.
inline Vec3 lagrange4(const double* x, const Vec3* y, double s) {
    Vec3 r = Vec3::Zero();
    for (int k = 0; k < 4; ++k) {
        double l = 1.0;
        for (int j = 0; j < 4; ++j)
            if (j != k) l *= (s - x[j]) / (x[k] - x[j]);
        r += l * y[k];
    }
    return r;
}

// Attitudes at all sample times from body rates w[i] at t[i]: q[0] = q0, then one step per
// interval. Magnus-4 needs n >= 4 (cubic through samples i-1..i+2, window shifted at the ends).
// False when an increment is not finite (rates times spacing overflow): Exp is then not
// applied, as its result would mean nothing.
template <class Out>
inline bool integrate_samples(const double* t, const Vec3* w, std::size_t n, const Quat& q0,
                              IntegrationMethod m, Out&& out) {
    Quat q = q0;
    out(0, q);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double h = t[i + 1] - t[i];
        Vec3 phi;
        if (m == IntegrationMethod::Magnus4) {
            std::size_t f = i == 0 ? 0 : i - 1;
            if (f + 4 > n) f = n - 4;
            const Vec3 wa = lagrange4(t + f, w + f, t[i] + kGaussLo * h);
            const Vec3 wb = lagrange4(t + f, w + f, t[i] + kGaussHi * h);
            phi = magnus4_increment(wa, wb, h);
        } else {
            phi = step_increment(m, w[i], w[i + 1], h);
        }
        if (!all_finite(phi)) return false;
        q = boxplus(q, phi);
        out(i + 1, q);
    }
    return true;
}

// One step q1 = q0 (+) Phi(w0, w1, dt) and what an error-state filter propagates:
//   J_q0 = R(Exp Phi)^T (the (+) rule of docs/math.md), J_wk = J_r(Phi) dPhi/dwk.
inline Quat integrate_step(const Quat& q0, const Vec3& w0, const Vec3& w1, double dt,
                           IntegrationMethod m, Mat3* Jq, Mat3* J0, Mat3* J1) {
    const Vec3 phi = step_increment(m, w0, w1, dt);
    const Quat e = expmap(phi);
    if (Jq) *Jq = to_matrix(e).transpose();
    if (J0 || J1) {
        Mat3 D0, D1;
        step_increment_jacobians(m, w0, w1, dt, D0, D1);
        const Mat3 Jr = right_jacobian(phi);
        if (J0) *J0 = Jr * D0;
        if (J1) *J1 = Jr * D1;
    }
    return compose(q0, e);
}

// Rate callback: returns 0 on success; anything else stops the integration.
using RateFn = std::int32_t (*)(double t, void* user, double omega[3]);

enum class RateStatus { Ok, CallbackFailed, CallbackThrew, NotFinite, NotConverged, Overflow };

struct RateResult {
    RateStatus status = RateStatus::Ok;
    int callback_code = 0;
    double t_fail = 0.0;
    std::size_t steps = 0;
    char what[96] = {0};  // what() of a std::exception the callback threw
};

// Evaluates the callback into w; false (with r filled) on failure, an exception (the cause is
// the callback's, not the library's: caught here), or non-finite output. omega starts as NaN so
// that a component the callback does not write is reported, not taken as 0.
inline bool call_rate(RateFn fn, void* user, double t, Vec3& w, RateResult& r) {
    double o[3] = {NAN, NAN, NAN};
    int c = 0;
    try {
        c = fn(t, user, o);
    } catch (const std::exception& e) {
        r.status = RateStatus::CallbackThrew;
        r.t_fail = t;
        std::snprintf(r.what, sizeof r.what, "%s", e.what());
        return false;
    } catch (...) {
        r.status = RateStatus::CallbackThrew;
        r.t_fail = t;
        std::snprintf(r.what, sizeof r.what, "%s", "an exception not derived from std::exception");
        return false;
    }
    if (c != 0) {
        r.status = RateStatus::CallbackFailed;
        r.callback_code = c;
        r.t_fail = t;
        return false;
    }
    if (!(std::isfinite(o[0]) && std::isfinite(o[1]) && std::isfinite(o[2]))) {
        r.status = RateStatus::NotFinite;
        r.t_fail = t;
        return false;
    }
    w = Vec3(o[0], o[1], o[2]);
    return true;
}

// Time at the half offset sh from t0 (t = t0 + 2 sh), kept inside [t0, t1]: the sum of two
// halves cannot overflow where t0 + 2 sh would, and is never NaN.
struct TimeSpan {
    double t0, t1, half;  // half = (t1 - t0)/2, finite for any finite t0, t1
    TimeSpan(double a, double b) : t0(a), t1(b), half(0.5 * b - 0.5 * a) {}
    double at(double sh) const {
        const double t = (t0 + sh) + sh, lo = t0 < t1 ? t0 : t1, hi = t0 < t1 ? t1 : t0;
        return t < lo ? lo : (t > hi ? hi : t);
    }
};

// Magnus-4 increment of the step at half offset sh, half length hh, from the callback.
inline bool magnus4_callback_step(RateFn fn, void* user, const TimeSpan& span, double sh, double hh,
                                  Vec3& phi, RateResult& r) {
    Vec3 wa, wb;
    if (!call_rate(fn, user, span.at(sh + kGaussLo * hh), wa, r) ||
        !call_rate(fn, user, span.at(sh + kGaussHi * hh), wb, r))
        return false;
    phi = magnus4_increment_half(wa, wb, hh);
    if (!all_finite(phi)) {
        r.status = RateStatus::Overflow;
        r.t_fail = span.at(sh);
        return false;
    }
    return true;
}

// The accepted steps of an adaptive integration before it reports NotConverged.
constexpr std::size_t kMaxAdaptiveSteps = 10000000;

// q(t1) from q(t0) = q0 and omega(t) from the callback, Magnus-4 with `steps` equal steps, or
// (steps == 0) adaptive. Times are offsets from t0 in halves (TimeSpan), so that no span of
// finite times overflows and a span far below ulp(t0) still has steps (the callback then sees
// t rounded, as with fixed steps). Adaptive: a step of length h (at most |t1 - t0|/16) is
// accepted when its error estimate is at most tol |h| / |t1 - t0|. The estimate is the larger
// of |(two half steps) (-) (one step)| / 15 (step doubling, order 4) and |(two half steps) (-)
// (Magnus-4 on Simpson's nodes)|: the second samples the step's ends, so a change of omega
// anywhere inside the step shows (the Gauss points alone can all miss it: a rate step in the
// last tenth of a step gave an estimate of exactly 0). The two half steps are kept. h then
// changes by 0.9 (allowed/err)^(1/5) within [1/5, 4]. More than max_steps accepted steps (or
// 4 max_steps attempts), a step too small to advance, or a non-finite estimate is NotConverged.
inline Quat integrate_callback(RateFn fn, void* user, const Quat& q0, double t0, double t1,
                               std::size_t steps, double tol, std::size_t max_steps,
                               RateResult& r) {
    Quat q = q0;
    if (t1 == t0) return q;
    const TimeSpan span(t0, t1);
    const double S = span.half;  // signed
    if (steps > 0) {
        const double hh = S / static_cast<double>(steps);
        for (std::size_t k = 0; k < steps; ++k) {
            const double sh = S * (static_cast<double>(k) / static_cast<double>(steps));
            Vec3 phi;
            if (!magnus4_callback_step(fn, user, span, sh, hh, phi, r)) return q;
            q = boxplus(q, phi);
            ++r.steps;
        }
        return q;
    }
    const double dir = S > 0 ? 1.0 : -1.0, hmax = S / 16.0;
    double sh = 0.0, hh = hmax;
    std::size_t attempts = 0;
    while (dir * (S - sh) > 0.0) {
        if (dir * (sh + hh - S) > 0.0) hh = S - sh;
        if (sh + 0.5 * hh == sh) {
            r.status = RateStatus::NotConverged;
            r.t_fail = span.at(sh);
            return q;
        }
        Vec3 full, a, b, w0, wm, w1;
        if (!magnus4_callback_step(fn, user, span, sh, hh, full, r) ||
            !magnus4_callback_step(fn, user, span, sh, 0.5 * hh, a, r) ||
            !magnus4_callback_step(fn, user, span, sh + 0.5 * hh, 0.5 * hh, b, r) ||
            !call_rate(fn, user, span.at(sh), w0, r) ||
            !call_rate(fn, user, span.at(sh + 0.5 * hh), wm, r) ||
            !call_rate(fn, user, span.at(sh + hh), w1, r))
            return q;
        const Vec3 simpson = simpson4_increment_half(w0, wm, w1, hh);
        if (!all_finite(simpson)) {
            r.status = RateStatus::Overflow;
            r.t_fail = span.at(sh);
            return q;
        }
        const Quat two = compose(expmap(a), expmap(b));
        const double err = std::max(norm(boxminus(two, expmap(full))) / 15.0,
                                    norm(boxminus(two, expmap(simpson))));
        const double allowed = tol * std::fabs(hh / S);
        // A non-finite estimate (rates so large that Phi overflows) or endless rejections
        // would never end the loop.
        if (!std::isfinite(err) || ++attempts > 4 * max_steps) {
            r.status = RateStatus::NotConverged;
            r.t_fail = span.at(sh);
            return q;
        }
        if (err <= allowed) {
            q = compose(q, two);
            sh = (dir * (S - (sh + hh)) <= 0.0) ? S : sh + hh;
            if (++r.steps > max_steps) {
                r.status = RateStatus::NotConverged;
                r.t_fail = span.at(sh);
                return q;
            }
        }
        const double f = err == 0.0 ? 4.0 : 0.9 * std::pow(allowed / err, 0.2);
        hh *= f < 0.2 ? 0.2 : (f > 4.0 ? 4.0 : f);
        if (dir * (hh - hmax) > 0.0) hh = hmax;
    }
    return q;
}

}  // namespace quatcalc
