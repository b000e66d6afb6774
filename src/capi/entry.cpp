// SPDX-License-Identifier: MIT
#include "entry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace quatcalc {
namespace capi {
thread_local char t_message[640];
thread_local std::size_t t_body = 0;  // where the part after "fn: " starts

qc_status fail(const char* fn, qc_status code, const char* fmt, ...) {
    int k = std::snprintf(t_message, sizeof t_message, "%s: ", fn);
    if (k < 0) k = 0;
    t_body = std::min(static_cast<std::size_t>(k), sizeof t_message - 1);
    if (static_cast<std::size_t>(k) < sizeof t_message) {
        va_list ap;
        va_start(ap, fmt);
        std::vsnprintf(t_message + k, sizeof t_message - static_cast<std::size_t>(k), fmt, ap);
        va_end(ap);
    }
    return code;
}

const char* last_message() { return t_message; }
const char* last_message_body() { return t_message + t_body; }

const char* format_values(char* buf, std::size_t size, const double* p, int n) {
    std::size_t k = 0;
    buf[0] = '\0';
    for (int i = 0; i < n && k + 1 < size; ++i) {
        int w = std::snprintf(buf + k, size - k, "%s%.17g%s", i == 0 ? "[" : "", p[i],
                              i + 1 == n ? "]" : ", ");
        if (w < 0) break;
        k += static_cast<std::size_t>(w);
    }
    return buf;
}

Args& Args::unit(const double* q, const char* name, Quat& out) {
    if (status != QC_OK) return *this;
    const Quat v = Quat::load(q);
    const double n = norm(v);
    if (!within_unit_tolerance(n)) {
        char b[160];
        status = fail(fn, QC_ERR_NOT_UNIT, "argument '%s' = %s has norm %.17g, not within %g of 1",
                      name, format_values(b, sizeof b, q, 4), n, kUnitTolerance);
        return *this;
    }
    out = v;
    return *this;
}

Args& Args::rotation(const double* R, const char* name, Mat3& out) {
    if (status != QC_OK) return *this;
    const Mat3 M = Eigen::Map<const Mat3>(R);
    const double worst = (M.transpose() * M - Mat3::Identity()).cwiseAbs().maxCoeff();
    const double det = M.determinant();
    if (!(worst <= kRotationMatrixTolerance && det > 0.0)) {
        status = fail(fn, QC_ERR_NOT_ROTATION,
                      "argument '%s' is not a rotation: max |R^T R - I| = %.3g (tolerance %g), "
                      "det R = %.17g",
                      name, worst, kRotationMatrixTolerance, det);
        return *this;
    }
    out = M;
    return *this;
}

Args& Args::nonzero(const double* q, const char* name, Quat& out) {
    if (status != QC_OK) return *this;
    const Quat v = Quat::load(q);
    if (v.w == 0.0 && v.v.x() == 0.0 && v.v.y() == 0.0 && v.v.z() == 0.0) {
        status = fail(fn, QC_ERR_ZERO_QUATERNION, "argument '%s' is the zero quaternion", name);
        return *this;
    }
    out = v;
    return *this;
}

Args& Args::any_output(bool any, const char* names) {
    if (status == QC_OK && !any)
        status = fail(fn, QC_ERR_INVALID_ARGUMENT, "no output requested: %s are all NULL", names);
    return *this;
}

Args& Args::fail_with(qc_status code, const char* fmt, ...) {
    if (status != QC_OK) return *this;
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    std::vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    status = fail(fn, code, "%s", msg);
    return *this;
}

void Args::null_pointer(const char* name) {
    status = fail(fn, QC_ERR_NULL_POINTER, "argument '%s' is NULL", name);
}

void Args::not_finite(const double* p, int n, const char* name) {
    char b[200];
    status = fail(fn, QC_ERR_NOT_FINITE, "argument '%s' = %s is not finite", name,
                  format_values(b, sizeof b, p, n));
}

qc_status Args::overflow() {
    status = fail(fn, QC_ERR_OVERFLOW, "the result overflows (is not finite)");
    return status;
}

}  // namespace capi
}  // namespace quatcalc

using namespace quatcalc::capi;

extern "C" {

QC_API uint32_t qc_version_number(void) { return QC_VERSION_NUMBER; }
QC_API const char* qc_version_string(void) { return QC_VERSION_STRING; }

QC_API const char* qc_status_string(qc_status code) {
    switch (code) {
        case QC_OK: return "QC_OK: success";
        case QC_ERR_NULL_POINTER: return "QC_ERR_NULL_POINTER: a required pointer is NULL";
        case QC_ERR_NOT_FINITE: return "QC_ERR_NOT_FINITE: an input is NaN or infinite";
        case QC_ERR_ZERO_QUATERNION: return "QC_ERR_ZERO_QUATERNION: the zero quaternion";
        case QC_ERR_NOT_UNIT: return "QC_ERR_NOT_UNIT: quaternion is not unit";
        case QC_ERR_ZERO_AXIS: return "QC_ERR_ZERO_AXIS: axis of zero length";
        case QC_ERR_NOT_ROTATION: return "QC_ERR_NOT_ROTATION: matrix is not a rotation";
        case QC_ERR_OVERFLOW: return "QC_ERR_OVERFLOW: result not representable";
        case QC_ERR_INVALID_ARGUMENT: return "QC_ERR_INVALID_ARGUMENT: argument outside its set";
        case QC_ERR_DOMAIN: return "QC_ERR_DOMAIN: input outside the function's domain";
        case QC_ERR_TOO_FEW_SAMPLES: return "QC_ERR_TOO_FEW_SAMPLES: empty or too short series";
        case QC_ERR_UNSORTED: return "QC_ERR_UNSORTED: times not strictly increasing";
        case QC_ERR_OUT_OF_RANGE: return "QC_ERR_OUT_OF_RANGE: time outside the series";
        case QC_ERR_NOMEM: return "QC_ERR_NOMEM: out of memory";
        case QC_ERR_NOT_CONVERGED: return "QC_ERR_NOT_CONVERGED: tolerance not reached";
        case QC_ERR_INTERNAL: return "QC_ERR_INTERNAL: internal error";
        case QC_ERR_CALLBACK: return "QC_ERR_CALLBACK: a user callback reported failure";
        default: return "unknown status code";
    }
}

QC_API const char* qc_last_error_message(void) { return last_message(); }

QC_API double qc_unit_tolerance(void) { return quatcalc::lanes::kUnitTolerance; }
QC_API double qc_rotation_matrix_tolerance(void) {
    return quatcalc::lanes::kRotationMatrixTolerance;
}

}  // extern "C"
