// SPDX-License-Identifier: MIT
// extern "C" entry points of rotations (eq. 15-17): check, convert, call.
#include "../batch/table.hpp"
#include "../core/rotation.hpp"
#include "entry.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

extern "C" {

QC_API qc_status qc_expmap(const double v[3], double q[4]) {
    auto quick = [&]() noexcept {
        return v != nullptr && q != nullptr &&
               batch::one_elem(&batch::Kernels::expmap_one, v, nullptr, q);
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        a.ptr(v, "v").ptr(q, "q");
        if (!a) return a.status;
        if (batch::one_elem(&batch::Kernels::expmap_one, v, nullptr, q)) return QC_OK;
        a.finite(v, 3, "v");
        if (!a) return a.status;
        return a.commit(Out(q, expmap(load3(v))));
    });
}

QC_API qc_status qc_logmap(const double q[4], double v[3]) {
    auto quick = [&]() noexcept {
        return q != nullptr && v != nullptr &&
               batch::one_elem(&batch::Kernels::logmap_one, q, nullptr, v);
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(v, "v");
        if (!a) return a.status;
        if (batch::one_elem(&batch::Kernels::logmap_one, q, nullptr, v)) return QC_OK;
        a.finite(q, 4, "q").unit(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(v, logmap(x)));
    });
}

QC_API qc_status qc_from_axis_angle(const double axis[3], double angle, double q[4]) {
    return entry(__func__, [&](Args& a) {
        a.ptr(axis, "axis").ptr(q, "q").finite(axis, 3, "axis").finite(angle, "angle");
        if (!a) return a.status;
        const Vec3 u = load3(axis);
        if (u.isZero(0.0))
            return a.fail_with(QC_ERR_ZERO_AXIS, "argument 'axis' is the zero vector").status;
        return a.commit(Out(q, from_axis_angle(u, angle)));
    });
}

QC_API qc_status qc_to_axis_angle(const double q[4], double axis[3], double* angle) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(axis, "axis").ptr(angle, "angle").finite(q, 4, "q").unit(q, "q", x);
        if (!a) return a.status;
        Vec3 u;
        double th = 0.0;
        to_axis_angle(x, u, th);
        return a.commit(Out(axis, u), Out(angle, th));
    });
}

QC_API qc_status qc_to_matrix(const double q[4], double R[9]) {
    auto quick = [&]() noexcept {
        return q != nullptr && R != nullptr &&
               batch::one_elem(&batch::Kernels::to_matrix_one, q, nullptr, R);
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(R, "R");
        if (!a) return a.status;
        if (batch::one_elem(&batch::Kernels::to_matrix_one, q, nullptr, R)) return QC_OK;
        a.finite(q, 4, "q").unit(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(R, to_matrix(x)));
    });
}

QC_API qc_status qc_from_matrix(const double R[9], double q[4]) {
    auto quick = [&]() noexcept {
        return R != nullptr && q != nullptr &&
               batch::one_elem(&batch::Kernels::from_matrix_one, R, nullptr, q);
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        Mat3 M;
        a.ptr(R, "R").ptr(q, "q");
        if (!a) return a.status;
        if (batch::one_elem(&batch::Kernels::from_matrix_one, R, nullptr, q)) return QC_OK;
        a.finite(R, 9, "R").rotation(R, "R", M);
        if (!a) return a.status;
        return a.commit(Out(q, from_matrix(M)));
    });
}

QC_API qc_status qc_rotate(const double q[4], const double v[3], double out[3]) {
    auto quick = [&]() noexcept {
        if (q == nullptr || v == nullptr || out == nullptr) return false;
        const auto one = batch::active().rotate_one;
        return one != nullptr && one(q, v, out, false);
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(v, "v").ptr(out, "out");
        if (!a) return a.status;
        // the dispatch path's vector form (bitwise the core's result; declines before writing)
        const auto one = batch::active().rotate_one;
        if (one != nullptr && one(q, v, out, false)) return QC_OK;
        a.finite(q, 4, "q").finite(v, 3, "v").unit(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(out, rotate(x, load3(v))));
    });
}

QC_API qc_status qc_rotate_inverse(const double q[4], const double v[3], double out[3]) {
    auto quick = [&]() noexcept {
        if (q == nullptr || v == nullptr || out == nullptr) return false;
        const auto one = batch::active().rotate_one;
        return one != nullptr && one(q, v, out, true);
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(v, "v").ptr(out, "out");
        if (!a) return a.status;
        // the dispatch path's vector form (bitwise the core's result; declines before writing)
        const auto one = batch::active().rotate_one;
        if (one != nullptr && one(q, v, out, true)) return QC_OK;
        a.finite(q, 4, "q").finite(v, 3, "v").unit(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(out, rotate_inverse(x, load3(v))));
    });
}

QC_API qc_status qc_angular_distance(const double q[4], const double p[4], double* out) {
    return entry(__func__, [&](Args& a) {
        Quat x, y;
        a.ptr(q, "q").ptr(p, "p").ptr(out, "out").finite(q, 4, "q").finite(p, 4, "p");
        a.unit(q, "q", x).unit(p, "p", y);
        if (!a) return a.status;
        return a.commit(Out(out, angular_distance(x, y)));
    });
}

QC_API qc_status qc_rotation_equal(const double q[4], const double p[4], double tolerance,
                                   int32_t* out) {
    return entry(__func__, [&](Args& a) {
        Quat x, y;
        a.ptr(q, "q").ptr(p, "p").ptr(out, "out").finite(q, 4, "q").finite(p, 4, "p");
        a.finite(tolerance, "tolerance");
        if (a && tolerance < 0.0)
            a.fail_with(QC_ERR_INVALID_ARGUMENT, "argument 'tolerance' = %.17g is negative",
                        tolerance);
        a.unit(q, "q", x).unit(p, "p", y);
        if (!a) return a.status;
        *out = angular_distance(x, y) <= tolerance ? 1 : 0;
        return QC_OK;
    });
}

QC_API qc_status qc_canonicalize(const double q[4], double out[4]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(out, "out").finite(q, 4, "q").unit(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(out, canonical(x)));
    });
}

}  // extern "C"
