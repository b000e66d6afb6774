// SPDX-License-Identifier: MIT
// extern "C" entry points of Euler and Tait-Bryan angles: check, convert, call
// src/core/euler.hpp.
#include "../batch/table.hpp"
#include "../core/euler.hpp"
#include "batch_entry.hpp"
#include "elements.hpp"
#include "entry.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

namespace {

Args& check_sequence(Args& a, int32_t seq) {
    if (a && !euler::valid_sequence(seq))
        a.fail_with(QC_ERR_INVALID_ARGUMENT,
                    "argument 'seq' = %d is not a QC_EULER_* sequence code (0 ... 23)",
                    static_cast<int>(seq));
    return a;
}

Args& check_frame(Args& a, int32_t frame) {
    if (a && frame != QC_FRAME_BODY && frame != QC_FRAME_WORLD)
        a.fail_with(QC_ERR_INVALID_ARGUMENT,
                    "argument 'frame' = %d is not QC_FRAME_BODY (0) or QC_FRAME_WORLD (1)",
                    static_cast<int>(frame));
    return a;
}

// The angles and the gimbal flag (an optional output, written only with the angles).
qc_status commit_angles(Args& a, const euler::Angles& r, double* angles, int32_t* gimbal) {
    const qc_status st = a.commit(Out(angles, r.t));
    if (st == QC_OK && gimbal != nullptr) *gimbal = r.gimbal ? 1 : 0;
    return st;
}

qc_status from_euler_one(Args& a, int32_t seq, const double* angles, double* q) {
    a.ptr(angles, "angles").ptr(q, "q").finite(angles, 3, "angles");
    check_sequence(a, seq);
    if (!a) return a.status;
    return a.commit(Out(q, euler::from_euler(seq, load3(angles))));
}

qc_status to_euler_one(Args& a, int32_t seq, const double* q, double* angles, int32_t* gimbal) {
    Quat x;
    a.ptr(q, "q").ptr(angles, "angles").finite(q, 4, "q");
    check_sequence(a, seq).unit(q, "q", x);
    if (!a) return a.status;
    return commit_angles(a, euler::to_euler(seq, x), angles, gimbal);
}

qc_status matrix_from_euler_one(Args& a, int32_t seq, const double* angles, double* R) {
    a.ptr(angles, "angles").ptr(R, "R").finite(angles, 3, "angles");
    check_sequence(a, seq);
    if (!a) return a.status;
    return a.commit(Out(R, euler::matrix_from_euler(seq, load3(angles))));
}

qc_status matrix_to_euler_one(Args& a, int32_t seq, const double* R, double* angles,
                              int32_t* gimbal) {
    Mat3 M;
    a.ptr(R, "R").ptr(angles, "angles").finite(R, 9, "R");
    check_sequence(a, seq).rotation(R, "R", M);
    if (!a) return a.status;
    return commit_angles(a, euler::to_euler(seq, from_matrix(M)), angles, gimbal);
}

// A batch form: the batch checks, whole valid blocks through the active path's kernel k (none
// for an invalid seq: every element then fails as the single call does), the rest through
// one(Args&, x, y), the single call's body.
template <class One>
qc_status euler_batch(const char* fn, size_t n, int32_t seq, const double* x, const char* nx,
                      size_t kx, double* y, const char* ny, size_t ky, size_t* first_bad,
                      size_t* n_bad, batch::EulerKernel batch::Kernels::*slot, One one) {
    using namespace batch_entry;
    return guard(fn, [&] {
        qc_status st;
        const std::initializer_list<Span> arrays{in_n(x, nx, kx), out_n(y, ny, ky)};
        if (precheck(fn, n, first_bad, n_bad, arrays, &st)) return st;
        if (overlapping(fn, n, first_bad, n_bad, arrays, &st)) return st;
        const batch::Kernels& K = batch::active();
        const batch::EulerKernel k = euler::valid_sequence(seq) ? K.*slot : nullptr;
        return run_blocks(
            fn, n, first_bad, n_bad, k != nullptr, K.width,
            [&](std::size_t i) { return k(i, n, seq, x, y); },
            [&](std::size_t i) {
                Args a(fn);
                return one(a, x + kx * i, y + ky * i);
            });
    });
}

}  // namespace

extern "C" {

QC_API double qc_euler_gimbal_tolerance(void) { return euler::kGimbalTolerance; }

QC_API qc_status qc_from_euler(int32_t seq, const double angles[3], double q[4]) {
    return entry(__func__, [&](Args& a) { return from_euler_one(a, seq, angles, q); });
}

QC_API qc_status qc_to_euler(int32_t seq, const double q[4], double angles[3], int32_t* gimbal) {
    return entry(__func__, [&](Args& a) { return to_euler_one(a, seq, q, angles, gimbal); });
}

QC_API qc_status qc_matrix_from_euler(int32_t seq, const double angles[3], double R[9]) {
    return entry(__func__, [&](Args& a) { return matrix_from_euler_one(a, seq, angles, R); });
}

QC_API qc_status qc_matrix_to_euler(int32_t seq, const double R[9], double angles[3],
                                    int32_t* gimbal) {
    return entry(__func__, [&](Args& a) { return matrix_to_euler_one(a, seq, R, angles, gimbal); });
}

QC_API qc_status qc_jacobian_from_euler(int32_t seq, const double angles[3], double J[9]) {
    return entry(__func__, [&](Args& a) {
        a.ptr(angles, "angles").ptr(J, "J").finite(angles, 3, "angles");
        check_sequence(a, seq);
        if (!a) return a.status;
        return a.commit(Out(J, euler::rate_matrix(seq, load3(angles), false)));
    });
}

QC_API qc_status qc_jacobian_to_euler(int32_t seq, const double q[4], double J[9]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(J, "J").finite(q, 4, "q");
        check_sequence(a, seq).unit(q, "q", x);
        if (!a) return a.status;
        const euler::Angles r = euler::to_euler(seq, x);
        if (r.gimbal)
            return a
                .fail_with(QC_ERR_DOMAIN,
                           "q is at gimbal lock (middle angle %.3g rad from its singular "
                           "value, tolerance %g): the angles have no derivative",
                           r.distance, euler::kGimbalTolerance)
                .status;
        return a.commit(Out(J, euler::inverse_by_columns(euler::rate_matrix(seq, r.t, false))));
    });
}

QC_API qc_status qc_angular_velocity_from_euler_rates(int32_t seq, int32_t frame,
                                                      const double angles[3], const double rates[3],
                                                      double omega[3]) {
    return entry(__func__, [&](Args& a) {
        a.ptr(angles, "angles").ptr(rates, "rates").ptr(omega, "omega");
        a.finite(angles, 3, "angles").finite(rates, 3, "rates");
        check_frame(check_sequence(a, seq), frame);
        if (!a) return a.status;
        const Mat3 M = euler::rate_matrix(seq, load3(angles), frame == QC_FRAME_WORLD);
        return a.commit(Out(omega, Vec3(M * load3(rates))));
    });
}

QC_API qc_status qc_euler_rates_from_angular_velocity(int32_t seq, int32_t frame,
                                                      const double angles[3], const double omega[3],
                                                      double rates[3]) {
    return entry(__func__, [&](Args& a) {
        a.ptr(angles, "angles").ptr(omega, "omega").ptr(rates, "rates");
        a.finite(angles, 3, "angles").finite(omega, 3, "omega");
        check_frame(check_sequence(a, seq), frame);
        if (!a) return a.status;
        const Vec3 t = load3(angles);
        if (euler::angles_at_gimbal(seq, t))
            return a
                .fail_with(QC_ERR_DOMAIN,
                           "the angles are at gimbal lock (angles[1] = %.17g within %g rad "
                           "of its singular value): the rates are not determined",
                           t[1], euler::kGimbalTolerance)
                .status;
        const Mat3 M = euler::rate_matrix(seq, t, frame == QC_FRAME_WORLD);
        return a.commit(Out(rates, Vec3(euler::inverse_by_columns(M) * load3(omega))));
    });
}

QC_API qc_status qc_from_euler_n(size_t n, int32_t seq, const double* angles, double* q,
                                 size_t* first_bad, size_t* n_bad) {
    return euler_batch(__func__, n, seq, angles, "angles", 3, q, "q", 4, first_bad, n_bad,
                       &batch::Kernels::from_euler_n, [&](Args& a, const double* x, double* y) {
                           return from_euler_one(a, seq, x, y);
                       });
}

QC_API qc_status qc_to_euler_n(size_t n, int32_t seq, const double* q, double* angles,
                               size_t* first_bad, size_t* n_bad) {
    return euler_batch(__func__, n, seq, q, "q", 4, angles, "angles", 3, first_bad, n_bad,
                       &batch::Kernels::to_euler_n, [&](Args& a, const double* x, double* y) {
                           return to_euler_one(a, seq, x, y, nullptr);
                       });
}

QC_API qc_status qc_matrix_from_euler_n(size_t n, int32_t seq, const double* angles, double* R,
                                        size_t* first_bad, size_t* n_bad) {
    return euler_batch(
        __func__, n, seq, angles, "angles", 3, R, "R", 9, first_bad, n_bad,
        &batch::Kernels::matrix_from_euler_n,
        [&](Args& a, const double* x, double* y) { return matrix_from_euler_one(a, seq, x, y); });
}

QC_API qc_status qc_matrix_to_euler_n(size_t n, int32_t seq, const double* R, double* angles,
                                      size_t* first_bad, size_t* n_bad) {
    return euler_batch(__func__, n, seq, R, "R", 9, angles, "angles", 3, first_bad, n_bad,
                       &batch::Kernels::matrix_to_euler_n,
                       [&](Args& a, const double* x, double* y) {
                           return matrix_to_euler_one(a, seq, x, y, nullptr);
                       });
}

}  // extern "C"
