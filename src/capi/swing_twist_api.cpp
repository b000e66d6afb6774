// SPDX-License-Identifier: MIT
// extern "C" entry points of the swing-twist decomposition: check, convert, call
// src/core/swing_twist.hpp.
#include "../core/swing_twist.hpp"
#include "elements.hpp"
#include "entry.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

namespace {

qc_status swing_twist_one(Args& a, const double* q, const double* axis, double* swing,
                          double* twist) {
    Quat x;
    a.ptr(q, "q").ptr(axis, "axis").ptr(swing, "swing").ptr(twist, "twist");
    a.finite(q, 4, "q").finite(axis, 3, "axis").unit(q, "q", x);
    if (a && load3(axis).isZero(0.0))
        a.fail_with(QC_ERR_ZERO_AXIS, "argument 'axis' is the zero vector");
    if (!a) return a.status;
    const swing_twist::Decomposition d = swing_twist::decompose(x, load3(axis));
    return a.commit(Out(swing, d.swing), Out(twist, d.twist));
}

}  // namespace

extern "C" {

QC_API qc_status qc_swing_twist(const double q[4], const double axis[3], double swing[4],
                                double twist[4]) {
    return entry(__func__, [&](Args& a) { return swing_twist_one(a, q, axis, swing, twist); });
}

QC_API qc_status qc_swing_twist_n(size_t n, const double* q, const double* axis, double* swing,
                                  double* twist, size_t* first_bad, size_t* n_bad) {
    const char* const fn = __func__;
    return guard(fn, [&] {
        return for_each_element(fn, n, first_bad, n_bad,
                                {in_n(q, "q", 4), in_n(axis, "axis", 3), out_n(swing, "swing", 4),
                                 out_n(twist, "twist", 4)},
                                [&](size_t i) {
                                    Args a(fn);
                                    return swing_twist_one(a, q + 4 * i, axis + 3 * i,
                                                           swing + 4 * i, twist + 4 * i);
                                });
    });
}

}  // extern "C"
