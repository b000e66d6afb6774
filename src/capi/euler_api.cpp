// SPDX-License-Identifier: MIT
// extern "C" entry points of Euler and Tait-Bryan angles (header section EULER): check,
// convert, call src/core/euler.hpp.
#include <cstdio>
#include <cstring>

#include "../core/euler.hpp"
#include "elements.hpp"
#include "guard.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

namespace {

inline Vec3 load3(const double* p) {
    return Vec3(p[0], p[1], p[2]);
}

void check_sequence(Args& a, int32_t seq) {
    if (a && !euler::valid_sequence(seq))
        a.fail_with(QC_ERR_INVALID_ARGUMENT,
                    "argument 'seq' = %d is not a QC_EULER_* sequence code (0 ... 23)",
                    static_cast<int>(seq));
}

void check_frame(Args& a, int32_t frame) {
    if (a && frame != QC_FRAME_BODY && frame != QC_FRAME_WORLD)
        a.fail_with(QC_ERR_INVALID_ARGUMENT,
                    "argument 'frame' = %d is not QC_FRAME_BODY (0) or QC_FRAME_WORLD (1)",
                    static_cast<int>(frame));
}

// The rotation of R by qc_from_matrix (its orthonormality test and nearest rotation); a
// failure is reported under fn's name with qc_from_matrix's sentence.
qc_status rotation_of(const char* fn, const double* R, Quat& q) {
    double c[4];
    const qc_status st = qc_from_matrix(R, c);
    if (st == QC_OK) {
        q = Quat::load(c);
        return QC_OK;
    }
    char msg[600];
    const char* m = qc_last_error_message();
    const char* colon = std::strstr(m, ": ");
    std::snprintf(msg, sizeof msg, "%s", colon != nullptr ? colon + 2 : m);
    return fail(fn, st, "%s", msg);
}

qc_status from_euler_one(const char* fn, int32_t seq, const double* angles, double* q) {
    Args a(fn);
    a.ptr(angles, "angles").ptr(q, "q").finite(angles, 3, "angles");
    check_sequence(a, seq);
    if (!a) return a.status;
    return a.store(euler::from_euler(seq, load3(angles)), q);
}

qc_status to_euler_one(const char* fn, int32_t seq, const double* q, double* angles,
                       int32_t* gimbal) {
    Args a(fn);
    Quat x;
    a.ptr(q, "q").ptr(angles, "angles").finite(q, 4, "q");
    check_sequence(a, seq);
    a.unit(q, "q", x);
    if (!a) return a.status;
    const euler::Angles r = euler::to_euler(seq, x);
    const qc_status st = a.store(r.t, angles);
    if (st == QC_OK && gimbal != nullptr) *gimbal = r.gimbal ? 1 : 0;
    return st;
}

qc_status matrix_from_euler_one(const char* fn, int32_t seq, const double* angles, double* R) {
    Args a(fn);
    a.ptr(angles, "angles").ptr(R, "R").finite(angles, 3, "angles");
    check_sequence(a, seq);
    if (!a) return a.status;
    return a.store(euler::matrix_from_euler(seq, load3(angles)), R);
}

qc_status matrix_to_euler_one(const char* fn, int32_t seq, const double* R, double* angles,
                              int32_t* gimbal) {
    Args a(fn);
    a.ptr(R, "R").ptr(angles, "angles").finite(R, 9, "R");
    check_sequence(a, seq);
    if (!a) return a.status;
    Quat x;
    const qc_status rs = rotation_of(fn, R, x);
    if (rs != QC_OK) return rs;
    const euler::Angles r = euler::to_euler(seq, x);
    const qc_status st = a.store(r.t, angles);
    if (st == QC_OK && gimbal != nullptr) *gimbal = r.gimbal ? 1 : 0;
    return st;
}

}  // namespace

extern "C" {

QC_API double qc_euler_gimbal_tolerance(void) {
    return euler::kGimbalTolerance;
}

QC_API qc_status qc_from_euler(int32_t seq, const double angles[3], double q[4]) {
    static const char* const fn = "qc_from_euler";
    return guard(fn, [&] { return from_euler_one(fn, seq, angles, q); });
}

QC_API qc_status qc_to_euler(int32_t seq, const double q[4], double angles[3], int32_t* gimbal) {
    static const char* const fn = "qc_to_euler";
    return guard(fn, [&] { return to_euler_one(fn, seq, q, angles, gimbal); });
}

QC_API qc_status qc_matrix_from_euler(int32_t seq, const double angles[3], double R[9]) {
    static const char* const fn = "qc_matrix_from_euler";
    return guard(fn, [&] { return matrix_from_euler_one(fn, seq, angles, R); });
}

QC_API qc_status qc_matrix_to_euler(int32_t seq, const double R[9], double angles[3],
                                    int32_t* gimbal) {
    static const char* const fn = "qc_matrix_to_euler";
    return guard(fn, [&] { return matrix_to_euler_one(fn, seq, R, angles, gimbal); });
}

QC_API qc_status qc_jacobian_from_euler(int32_t seq, const double angles[3], double J[9]) {
    static const char* const fn = "qc_jacobian_from_euler";
    return guard(fn, [&] {
        Args a(fn);
        a.ptr(angles, "angles").ptr(J, "J").finite(angles, 3, "angles");
        check_sequence(a, seq);
        if (!a) return a.status;
        return a.store(euler::rate_matrix(seq, load3(angles), false), J);
    });
}

QC_API qc_status qc_jacobian_to_euler(int32_t seq, const double q[4], double J[9]) {
    static const char* const fn = "qc_jacobian_to_euler";
    return guard(fn, [&] {
        Args a(fn);
        Quat x;
        a.ptr(q, "q").ptr(J, "J").finite(q, 4, "q");
        check_sequence(a, seq);
        a.unit(q, "q", x);
        if (!a) return a.status;
        const euler::Angles r = euler::to_euler(seq, x);
        if (r.gimbal)
            return a
                .fail_with(QC_ERR_DOMAIN,
                           "q is at gimbal lock (middle angle %.3g rad from its singular "
                           "value, tolerance %g): the angles have no derivative",
                           r.distance, euler::kGimbalTolerance)
                .status;
        return a.store(euler::inverse_by_columns(euler::rate_matrix(seq, r.t, false)), J);
    });
}

QC_API qc_status qc_angular_velocity_from_euler_rates(int32_t seq, int32_t frame,
                                                      const double angles[3], const double rates[3],
                                                      double omega[3]) {
    static const char* const fn = "qc_angular_velocity_from_euler_rates";
    return guard(fn, [&] {
        Args a(fn);
        a.ptr(angles, "angles").ptr(rates, "rates").ptr(omega, "omega");
        a.finite(angles, 3, "angles").finite(rates, 3, "rates");
        check_sequence(a, seq);
        check_frame(a, frame);
        if (!a) return a.status;
        const Mat3 M = euler::rate_matrix(seq, load3(angles), frame == QC_FRAME_WORLD);
        return a.store(Vec3(M * load3(rates)), omega);
    });
}

QC_API qc_status qc_euler_rates_from_angular_velocity(int32_t seq, int32_t frame,
                                                      const double angles[3], const double omega[3],
                                                      double rates[3]) {
    static const char* const fn = "qc_euler_rates_from_angular_velocity";
    return guard(fn, [&] {
        Args a(fn);
        a.ptr(angles, "angles").ptr(omega, "omega").ptr(rates, "rates");
        a.finite(angles, 3, "angles").finite(omega, 3, "omega");
        check_sequence(a, seq);
        check_frame(a, frame);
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
        return a.store(Vec3(euler::inverse_by_columns(M) * load3(omega)), rates);
    });
}

QC_API qc_status qc_from_euler_n(size_t n, int32_t seq, const double* angles, double* q,
                                 size_t* first_bad, size_t* n_bad) {
    static const char* const fn = "qc_from_euler_n";
    return guard(fn, [&] {
        return for_each_element(
            fn, n, first_bad, n_bad, {{angles, "angles"}, {q, "q"}},
            [&](size_t i) { return from_euler_one(fn, seq, angles + 3 * i, q + 4 * i); });
    });
}

QC_API qc_status qc_to_euler_n(size_t n, int32_t seq, const double* q, double* angles,
                               size_t* first_bad, size_t* n_bad) {
    static const char* const fn = "qc_to_euler_n";
    return guard(fn, [&] {
        return for_each_element(
            fn, n, first_bad, n_bad, {{q, "q"}, {angles, "angles"}},
            [&](size_t i) { return to_euler_one(fn, seq, q + 4 * i, angles + 3 * i, nullptr); });
    });
}

QC_API qc_status qc_matrix_from_euler_n(size_t n, int32_t seq, const double* angles, double* R,
                                        size_t* first_bad, size_t* n_bad) {
    static const char* const fn = "qc_matrix_from_euler_n";
    return guard(fn, [&] {
        return for_each_element(
            fn, n, first_bad, n_bad, {{angles, "angles"}, {R, "R"}},
            [&](size_t i) { return matrix_from_euler_one(fn, seq, angles + 3 * i, R + 9 * i); });
    });
}

QC_API qc_status qc_matrix_to_euler_n(size_t n, int32_t seq, const double* R, double* angles,
                                      size_t* first_bad, size_t* n_bad) {
    static const char* const fn = "qc_matrix_to_euler_n";
    return guard(fn, [&] {
        return for_each_element(
            fn, n, first_bad, n_bad, {{R, "R"}, {angles, "angles"}}, [&](size_t i) {
                return matrix_to_euler_one(fn, seq, R + 9 * i, angles + 3 * i, nullptr);
            });
    });
}

}  // extern "C"
