// SPDX-License-Identifier: MIT
// extern "C" entry points of the swing-twist decomposition (header section SWING_TWIST). Check,
// convert, call src/core/swing_twist.hpp.
#include "../core/swing_twist.hpp"
#include "elements.hpp"
#include "guard.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

namespace {

qc_status swing_twist_one(const char* fn, const double* q, const double* axis, double* swing,
                          double* twist) {
    Args a(fn);
    Quat x;
    a.ptr(q, "q").ptr(axis, "axis").ptr(swing, "swing").ptr(twist, "twist");
    a.finite(q, 4, "q").finite(axis, 3, "axis").unit(q, "q", x);
    if (!a) return a.status;
    const Vec3 u(axis[0], axis[1], axis[2]);
    if (u.isZero(0.0))
        return a.fail_with(QC_ERR_ZERO_AXIS, "argument 'axis' is the zero vector").status;
    const swing_twist::Decomposition d = swing_twist::decompose(x, u);
    if (!all_finite(d.swing) || !all_finite(d.twist))
        return a.fail_with(QC_ERR_OVERFLOW, "the result is not finite").status;
    d.swing.store(swing);
    d.twist.store(twist);
    return QC_OK;
}

}  // namespace

extern "C" {

QC_API qc_status qc_swing_twist(const double q[4], const double axis[3], double swing[4],
                                double twist[4]) {
    static const char* const fn = "qc_swing_twist";
    return guard(fn, [&] { return swing_twist_one(fn, q, axis, swing, twist); });
}

QC_API qc_status qc_swing_twist_n(size_t n, const double* q, const double* axis, double* swing,
                                  double* twist, size_t* first_bad, size_t* n_bad) {
    static const char* const fn = "qc_swing_twist_n";
    return guard(fn, [&] {
        return for_each_element(
            fn, n, first_bad, n_bad, {{q, "q"}, {axis, "axis"}, {swing, "swing"}, {twist, "twist"}},
            [&](size_t i) {
                return swing_twist_one(fn, q + 4 * i, axis + 3 * i, swing + 4 * i, twist + 4 * i);
            });
    });
}

}  // extern "C"
