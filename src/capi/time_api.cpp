// SPDX-License-Identifier: MIT
// extern "C" entry points of calculus over time: differentiation of sampled rotations,
// integration of angular velocity, trajectory handles. Check, convert, call.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <utility>

#include "../core/differentiation.hpp"
#include "../core/integration.hpp"
#include "../core/time_memory.hpp"
#include "../core/trajectory.hpp"
#include "entry.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

struct qc_trajectory {
    Trajectory impl;
};

namespace {

// A count whose arrays no vector can hold fails as an allocation (QC_ERR_NOMEM) before any
// array is read, not as a length error.
void refuse_huge(std::size_t n, std::size_t bytes_per_element) {
    if (n > static_cast<std::size_t>(PTRDIFF_MAX) / bytes_per_element) throw std::bad_alloc();
}

// Sample times: every t[i] finite; strictly increasing.
Args& check_times_finite(Args& a, const double* t, std::size_t n) {
    if (!a) return a;
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(t[i]))
            return a.fail_with(QC_ERR_NOT_FINITE, "argument 't' has t[%zu] = %.17g, not finite", i,
                               t[i]);
    return a;
}
Args& check_times_sorted(Args& a, const double* t, std::size_t n) {
    if (!a) return a;
    for (std::size_t i = 1; i < n; ++i)
        if (!(t[i] > t[i - 1]))
            return a.fail_with(
                QC_ERR_UNSORTED,
                "argument 't' is not strictly increasing: t[%zu] = %.17g, t[%zu] = %.17g", i - 1,
                t[i - 1], i, t[i]);
    return a;
}

// Sample arrays: reserve first (so a huge n fails with NOMEM before anything is read), then
// finiteness of t and q, strictly increasing t, unit q. Fills q_out with the quaternions.
Args& check_series(Args& a, const double* t, const double* q, std::size_t n, const char* qname,
                   TimeVector<Quat>& q_out) {
    if (!a) return a;
    refuse_huge(n, 64);
    q_out.reserve(n);
    check_times_finite(a, t, n);
    if (!a) return a;
    for (std::size_t i = 0; i < n; ++i)
        if (!all_finite(q + 4 * i, 4)) {
            char b[160];
            return a.fail_with(QC_ERR_NOT_FINITE, "argument '%s' has sample %zu = %s, not finite",
                               qname, i, format_values(b, sizeof b, q + 4 * i, 4));
        }
    check_times_sorted(a, t, n);
    if (!a) return a;
    for (std::size_t i = 0; i < n; ++i) {
        const Quat x = Quat::load(q + 4 * i);
        const double nn = norm(x);
        if (!within_unit_tolerance(nn)) {
            char b[160];
            return a.fail_with(
                QC_ERR_NOT_UNIT,
                "argument '%s' has sample %zu = %s of norm %.17g, not within %g of 1", qname, i,
                format_values(b, sizeof b, q + 4 * i, 4), nn, kUnitTolerance);
        }
        q_out.push_back(x);
    }
    return a;
}

Args& check_times(Args& a, const double* t, std::size_t n) {
    return check_times_sorted(check_times_finite(a, t, n), t, n);
}

// Copies computed rows into the caller's array after checking they are all finite.
qc_status store_rows(Args& a, const TimeVector<double>& r, double* out) {
    for (double x : r)
        if (!std::isfinite(x))
            return a.fail_with(QC_ERR_OVERFLOW, "the result overflows (is not finite)").status;
    if (!r.empty()) std::memmove(out, r.data(), r.size() * sizeof(double));
    return QC_OK;
}

// qc_angular_velocity (order 1) and qc_angular_acceleration (order 2).
qc_status differentiate_checked(Args& a, const double* t, const double* q, std::size_t n,
                                int32_t method, int32_t frame, double* out, int order) {
    a.ptr(t, "t").ptr(q, "q").ptr(out, order == 1 ? "omega" : "alpha");
    if (!a) return a.status;
    if (method < QC_DIFF_FORWARD || method > QC_DIFF_FOURTH)
        return a
            .fail_with(QC_ERR_INVALID_ARGUMENT, "argument 'method' = %d is not a QC_DIFF_* method",
                       static_cast<int>(method))
            .status;
    if (frame != QC_FRAME_BODY && frame != QC_FRAME_WORLD)
        return a
            .fail_with(QC_ERR_INVALID_ARGUMENT, "argument 'frame' = %d is not a QC_FRAME_* frame",
                       static_cast<int>(frame))
            .status;
    const DiffMethod m = static_cast<DiffMethod>(method);
    const std::size_t need = diff_min_samples(m, order);
    if (n < need)
        return a
            .fail_with(QC_ERR_TOO_FEW_SAMPLES,
                       "argument 'n' = %zu is below the %zu samples this method needs", n, need)
            .status;
    TimeVector<Quat> qs;
    check_series(a, t, q, n, "q", qs);
    if (!a) return a.status;
    const std::size_t j = first_step_at_pi(qs.data(), n);
    if (j < n)
        return a
            .fail_with(
                QC_ERR_DOMAIN,
                "argument 'q' has samples %zu and %zu pi radians apart (within %g): the direction "
                "of the step is undetermined (sample faster)",
                j, j + 1, kStepAtPiGap)
            .status;
    TimeVector<double> r(3 * n);
    differentiate(t, qs.data(), n, m, order, frame == QC_FRAME_WORLD,
                  [&](std::size_t i, const Vec3& v) {
                      r[3 * i] = v.x();
                      r[3 * i + 1] = v.y();
                      r[3 * i + 2] = v.z();
                  });
    return store_rows(a, r, out);
}

Args& check_method(Args& a, int32_t method) {
    if (a && (method < QC_INTEGRATE_ZOH || method > QC_INTEGRATE_MAGNUS4))
        a.fail_with(QC_ERR_INVALID_ARGUMENT,
                    "argument 'method' = %d is not a QC_INTEGRATE_* method",
                    static_cast<int>(method));
    return a;
}

// A trajectory in range for t under its policy (Error refuses outside).
Args& check_time_in_range(Args& a, const Trajectory& tr, double t) {
    if (a && tr.policy() == RangePolicy::Error && !tr.in_range(t))
        a.fail_with(QC_ERR_OUT_OF_RANGE, "argument 't' = %.17g is outside the range [%.17g, %.17g]",
                    t, tr.t_begin(), tr.t_end());
    return a;
}

bool motion_finite(const Motion& m) {
    return all_finite(m.q) && all_finite(m.w) && all_finite(m.a);
}

}  // namespace

extern "C" {

QC_API qc_status qc_angular_velocity(const double* t, const double* q, size_t n, int32_t method,
                                     int32_t frame, double* omega) {
    return entry(__func__, [&](Args& a) {
        return differentiate_checked(a, t, q, n, method, frame, omega, 1);
    });
}

QC_API qc_status qc_angular_acceleration(const double* t, const double* q, size_t n, int32_t method,
                                         int32_t frame, double* alpha) {
    return entry(__func__, [&](Args& a) {
        return differentiate_checked(a, t, q, n, method, frame, alpha, 2);
    });
}

QC_API qc_status qc_integrate_samples(const double* t, const double* omega, size_t n,
                                      const double q0[4], int32_t method, double* q) {
    return entry(__func__, [&](Args& a) {
        a.ptr(t, "t").ptr(omega, "omega").ptr(q0, "q0").ptr(q, "q");
        check_method(a, method);
        if (!a) return a.status;
        const std::size_t need = method == QC_INTEGRATE_MAGNUS4 ? 4 : 1;
        if (n < need)
            return a
                .fail_with(QC_ERR_TOO_FEW_SAMPLES,
                           "argument 'n' = %zu is below the %zu samples this method needs", n, need)
                .status;
        refuse_huge(n, 64);
        TimeVector<Vec3> w;
        w.reserve(n);
        TimeVector<double> r(4 * n);
        a.finite(q0, 4, "q0");
        check_times(a, t, n);
        if (!a) return a.status;
        for (std::size_t i = 0; i < n; ++i) {
            if (!all_finite(omega + 3 * i, 3)) {
                char b[120];
                return a
                    .fail_with(QC_ERR_NOT_FINITE,
                               "argument 'omega' has sample %zu = %s, not finite", i,
                               format_values(b, sizeof b, omega + 3 * i, 3))
                    .status;
            }
            w.emplace_back(omega[3 * i], omega[3 * i + 1], omega[3 * i + 2]);
        }
        Quat start;
        a.unit(q0, "q0", start);
        if (!a) return a.status;
        if (!integrate_samples(t, w.data(), n, normalized(start),
                               static_cast<IntegrationMethod>(method),
                               [&](std::size_t i, const Quat& x) { x.store(&r[4 * i]); }))
            return a
                .fail_with(QC_ERR_OVERFLOW,
                           "a step's rotation vector overflows (rates times spacing)")
                .status;
        return store_rows(a, r, q);
    });
}

QC_API qc_status qc_integrate_step(const double q0[4], const double w0[3], const double w1[3],
                                   double dt, int32_t method, double q1[4], double J_q0[9],
                                   double J_w0[9], double J_w1[9]) {
    return entry(__func__, [&](Args& a) {
        a.ptr(q0, "q0").ptr(w0, "w0").ptr(w1, "w1");
        a.finite(q0, 4, "q0").finite(w0, 3, "w0").finite(w1, 3, "w1").finite(dt, "dt");
        Quat x;
        a.unit(q0, "q0", x);
        check_method(a, method);
        if (a && method == QC_INTEGRATE_MAGNUS4)
            a.fail_with(QC_ERR_INVALID_ARGUMENT,
                        "QC_INTEGRATE_MAGNUS4 needs 4 samples; one step takes ZOH, "
                        "TRAPEZOID or CONING");
        a.any_output(q1 || J_q0 || J_w0 || J_w1, "q1, J_q0, J_w0, J_w1");
        if (!a) return a.status;
        const Vec3 v0 = load3(w0), v1 = load3(w1);
        const auto im = static_cast<IntegrationMethod>(method);
        if (!all_finite(step_increment(im, v0, v1, dt)))
            return a.fail_with(QC_ERR_OVERFLOW, "the step's rotation vector overflows").status;
        Mat3 Jq, J0, J1;
        const Quat r = integrate_step(normalized(x), v0, v1, dt, im, &Jq, &J0, &J1);
        return a.commit(Out(q1, r), Out(J_q0, Jq), Out(J_w0, J0), Out(J_w1, J1));
    });
}

}  // extern "C"
namespace {
// The user's rate function, called in the caller's floating-point environment (fpenv.hpp).
struct CallerRate {
    qc_rate_fn fn;
    void* user;
};
int32_t call_in_caller_env(double t, void* cr, double omega[3]) {
    const fpenv::CallerEnv env;
    const CallerRate* c = static_cast<const CallerRate*>(cr);
    return c->fn(t, c->user, omega);
}
}  // namespace
extern "C" {

QC_API qc_status qc_integrate_rate_fn(qc_rate_fn fn, void* user, const double q0[4], double t0,
                                      double t1, size_t steps, double tolerance, double q1[4],
                                      size_t* steps_taken) {
    RateResult res;
    const qc_status s = entry(__func__, [&](Args& a) {
        a.ptr(reinterpret_cast<const void*>(fn), "fn").ptr(q0, "q0").ptr(q1, "q1");
        a.finite(q0, 4, "q0").finite(t0, "t0").finite(t1, "t1").finite(tolerance, "tolerance");
        Quat x;
        a.unit(q0, "q0", x);
        if (a && tolerance < 0.0)
            a.fail_with(QC_ERR_INVALID_ARGUMENT, "argument 'tolerance' = %.17g is negative",
                        tolerance);
        if (a && (steps > 0) == (tolerance > 0.0))
            a.fail_with(QC_ERR_INVALID_ARGUMENT,
                        "give exactly one of 'steps' (= %zu) and 'tolerance' (= %.17g): fixed or "
                        "adaptive steps",
                        steps, tolerance);
        if (!a) return a.status;
        CallerRate cr{fn, user};
        const Quat r = integrate_callback(call_in_caller_env, &cr, normalized(x), t0, t1, steps,
                                          tolerance, kMaxAdaptiveSteps, res);
        switch (res.status) {
            case RateStatus::Ok: break;
            case RateStatus::CallbackFailed:
                return a
                    .fail_with(QC_ERR_CALLBACK, "the rate callback returned %d at t = %.17g",
                               res.callback_code, res.t_fail)
                    .status;
            case RateStatus::CallbackThrew:
                return a
                    .fail_with(QC_ERR_CALLBACK, "the rate callback threw at t = %.17g: %s",
                               res.t_fail, res.what)
                    .status;
            case RateStatus::NotFinite:
                return a
                    .fail_with(QC_ERR_NOT_FINITE,
                               "the rate callback returned a non-finite omega at t = %.17g",
                               res.t_fail)
                    .status;
            case RateStatus::Overflow:
                return a
                    .fail_with(QC_ERR_OVERFLOW, "the step's rotation vector overflows at t = %.17g",
                               res.t_fail)
                    .status;
            case RateStatus::NotConverged:
                return a
                    .fail_with(QC_ERR_NOT_CONVERGED,
                               "tolerance %.17g not reached: %zu steps, stopped at t = %.17g",
                               tolerance, res.steps, res.t_fail)
                    .status;
        }
        return a.commit(Out(q1, r));
    });
    if (steps_taken) *steps_taken = res.steps;
    return s;
}

QC_API qc_status qc_trajectory_create_ex(const double* t, const double* q, size_t n, int32_t kind,
                                         int32_t policy, qc_trajectory** out) {
    return entry(__func__, [&](Args& a) {
        a.ptr(t, "t").ptr(q, "q").ptr(out, "out");
        if (!a) return a.status;
        if (kind < QC_TRAJ_SLERP || kind > QC_TRAJ_BSPLINE)
            return a
                .fail_with(QC_ERR_INVALID_ARGUMENT, "argument 'kind' = %d is not a QC_TRAJ_* kind",
                           static_cast<int>(kind))
                .status;
        if (policy < QC_RANGE_ERROR || policy > QC_RANGE_EXTRAPOLATE)
            return a
                .fail_with(QC_ERR_INVALID_ARGUMENT,
                           "argument 'policy' = %d is not a QC_RANGE_* policy",
                           static_cast<int>(policy))
                .status;
        const TrajectoryKind k = static_cast<TrajectoryKind>(kind);
        if (n < Trajectory::min_samples(k))
            return a
                .fail_with(QC_ERR_TOO_FEW_SAMPLES,
                           "argument 'n' = %zu is below the %zu samples this kind needs", n,
                           Trajectory::min_samples(k))
                .status;
        // The handle and everything in it come from allocate_bytes (hookable); RAII frees all
        // of it on any failure below.
        struct Holder {
            qc_trajectory* p = nullptr;
            ~Holder() {
                if (p) {
                    p->~qc_trajectory();
                    release_bytes(p);
                }
            }
        } h;
        void* mem = allocate_bytes(sizeof(qc_trajectory));
        h.p = new (mem) qc_trajectory();
        TimeVector<Quat> qs;
        check_series(a, t, q, n, "q", qs);
        if (!a) return a.status;
        switch (h.p->impl.build(t, std::move(qs), k, static_cast<RangePolicy>(policy))) {
            case BuildStatus::Ok: break;
            case BuildStatus::TooFew:
                return a.fail_with(QC_ERR_TOO_FEW_SAMPLES, "too few samples").status;
            case BuildStatus::NotUniform:
                return a
                    .fail_with(
                        QC_ERR_INVALID_ARGUMENT,
                        "QC_TRAJ_BSPLINE needs uniformly spaced times (within 1e-9 of the spacing)")
                    .status;
            case BuildStatus::NotConverged:
                return a
                    .fail_with(QC_ERR_NOT_CONVERGED,
                               "the C2 spline's angular velocities did not converge (keyframes too "
                               "far apart)")
                    .status;
        }
        if (!motion_finite(h.p->impl.eval(h.p->impl.t_begin())) ||
            !motion_finite(h.p->impl.eval(h.p->impl.t_end())))
            return a
                .fail_with(QC_ERR_OVERFLOW,
                           "the trajectory's derivatives overflow (intervals too short)")
                .status;
        *out = h.p;
        h.p = nullptr;
        return QC_OK;
    });
}

QC_API qc_status qc_trajectory_create(const double* t, const double* q, size_t n, int32_t kind,
                                      qc_trajectory** out) {
    return qc_trajectory_create_ex(t, q, n, kind, QC_RANGE_ERROR, out);
}

QC_API void qc_trajectory_destroy(qc_trajectory* traj) {
    if (traj == nullptr) return;
    traj->~qc_trajectory();
    release_bytes(traj);
}

QC_API qc_status qc_trajectory_eval(const qc_trajectory* traj, double t, double q[4],
                                    double omega[3], double alpha[3]) {
    return entry(__func__, [&](Args& a) {
        a.ptr(traj, "traj").finite(t, "t").any_output(q || omega || alpha, "q, omega, alpha");
        if (!a) return a.status;
        check_time_in_range(a, traj->impl, t);
        if (!a) return a.status;
        const Motion m = traj->impl.eval(t);
        return a.commit(Out(q, m.q), Out(omega, m.w), Out(alpha, m.a));
    });
}

QC_API qc_status qc_trajectory_eval_many(const qc_trajectory* traj, const double* t, size_t m,
                                         double* q, double* omega, double* alpha) {
    return entry(__func__, [&](Args& a) {
        a.ptr(traj, "traj").ptr(t, "t").any_output(q || omega || alpha, "q, omega, alpha");
        if (!a) return a.status;
        const Trajectory& tr = traj->impl;
        for (std::size_t j = 0; j < m; ++j) {
            if (!std::isfinite(t[j]))
                return a
                    .fail_with(QC_ERR_NOT_FINITE, "argument 't' has t[%zu] = %.17g, not finite", j,
                               t[j])
                    .status;
            if (tr.policy() == RangePolicy::Error && !tr.in_range(t[j]))
                return a
                    .fail_with(QC_ERR_OUT_OF_RANGE,
                               "argument 't' has t[%zu] = %.17g outside the range [%.17g, %.17g]",
                               j, t[j], tr.t_begin(), tr.t_end())
                    .status;
        }
        // Results go to a buffer first: outputs may overlap t, and nothing is written on failure.
        refuse_huge(m, 128);
        TimeVector<Motion> r(m);
        for (std::size_t j = 0; j < m; ++j) {
            r[j] = tr.eval(t[j]);
            if (!motion_finite(r[j]))
                return a
                    .fail_with(QC_ERR_OVERFLOW, "the result at t[%zu] overflows (is not finite)", j)
                    .status;
        }
        for (std::size_t j = 0; j < m; ++j) {
            Out(q ? q + 4 * j : nullptr, r[j].q).write();
            Out(omega ? omega + 3 * j : nullptr, r[j].w).write();
            Out(alpha ? alpha + 3 * j : nullptr, r[j].a).write();
        }
        return QC_OK;
    });
}

QC_API qc_status qc_trajectory_range(const qc_trajectory* traj, double* t_begin, double* t_end) {
    return entry(__func__, [&](Args& a) {
        a.ptr(traj, "traj").ptr(t_begin, "t_begin").ptr(t_end, "t_end");
        if (!a) return a.status;
        *t_begin = traj->impl.t_begin();
        *t_end = traj->impl.t_end();
        return QC_OK;
    });
}

QC_API qc_status qc_trajectory_sample_count(const qc_trajectory* traj, size_t* n) {
    return entry(__func__, [&](Args& a) {
        a.ptr(traj, "traj").ptr(n, "n");
        if (!a) return a.status;
        *n = traj->impl.size();
        return QC_OK;
    });
}

QC_API qc_status qc_trajectory_info(const qc_trajectory* traj, int32_t* kind, int32_t* policy) {
    return entry(__func__, [&](Args& a) {
        a.ptr(traj, "traj").any_output(kind || policy, "kind, policy");
        if (!a) return a.status;
        if (kind) *kind = static_cast<int32_t>(traj->impl.kind());
        if (policy) *policy = static_cast<int32_t>(traj->impl.policy());
        return QC_OK;
    });
}

QC_API qc_status qc_trajectory_control_jacobians(const qc_trajectory* traj, double t, size_t* first,
                                                 double J[36]) {
    return entry(__func__, [&](Args& a) {
        a.ptr(traj, "traj").ptr(first, "first").ptr(J, "J").finite(t, "t");
        if (!a) return a.status;
        const Trajectory& tr = traj->impl;
        if (tr.kind() != TrajectoryKind::BSpline)
            return a.fail_with(QC_ERR_INVALID_ARGUMENT, "the trajectory is not a QC_TRAJ_BSPLINE")
                .status;
        if (!tr.in_range(t) && tr.policy() != RangePolicy::Clamp)
            return a
                .fail_with(QC_ERR_OUT_OF_RANGE,
                           "argument 't' = %.17g is outside the range [%.17g, %.17g]", t,
                           tr.t_begin(), tr.t_end())
                .status;
        std::size_t f = 0;
        Mat3 Jk[4];
        tr.control_jacobians(tr.clamp(t), f, Jk);
        Eigen::Matrix<double, 4, 9, Eigen::RowMajor> Jall;
        for (int k = 0; k < 4; ++k)
            Jall.row(k) = Eigen::Map<const Eigen::Matrix<double, 1, 9>>(Jk[k].data());
        const qc_status s = a.commit(Out(J, Jall));
        if (s == QC_OK) *first = f;
        return s;
    });
}

}  // extern "C"
