// SPDX-License-Identifier: MIT
#include "entry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "../lanes/rotation.hpp"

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
    // the kernels' check at width 1 (lanes::rotation_matrix_ok)
    double e[6];
    lanes::gram_defect<lanes::Scalar>(R, e);
    const double det = lanes::det3<lanes::Scalar>(R);
    if (!lanes::rotation_matrix_ok<lanes::Scalar>(e, det)) {
        double worst = 0.0;
        for (const double x : e)
            if (!(std::fabs(x) <= worst)) worst = std::fabs(x);  // (NaN stays)
        status = fail(fn, QC_ERR_NOT_ROTATION,
                      "argument '%s' is not a rotation: max |R^T R - I| = %.3g (tolerance %g), "
                      "det R = %.17g",
                      name, worst, kRotationMatrixTolerance, det);
        return *this;
    }
    out = Eigen::Map<const Mat3>(R);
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
