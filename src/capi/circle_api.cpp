// SPDX-License-Identifier: MIT
// extern "C" entry points of the circle operators, SLERP and the power of a rotation (section 3
// of the notes): check, convert (as_rotation), call.
#include "../batch/table.hpp"
#include "../core/circle.hpp"
#include "entry.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

extern "C" {

QC_API qc_status qc_boxplus(const double q[4], const double v[3], double out[4]) {
    auto quick = [&]() noexcept {
        return q != nullptr && v != nullptr && out != nullptr &&
               batch::one_elem(&batch::Kernels::boxplus_one, q, v, out);
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(v, "v").ptr(out, "out");
        if (!a) return a.status;
        if (batch::one_elem(&batch::Kernels::boxplus_one, q, v, out)) return QC_OK;
        a.finite(q, 4, "q").finite(v, 3, "v").unit(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(out, boxplus(as_rotation(x), load3(v))));
    });
}

QC_API qc_status qc_boxminus(const double q[4], const double p[4], double out[3]) {
    auto quick = [&]() noexcept {
        return q != nullptr && p != nullptr && out != nullptr &&
               batch::one_elem(&batch::Kernels::boxminus_one, q, p, out);
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        Quat x, y;
        a.ptr(q, "q").ptr(p, "p").ptr(out, "out");
        if (!a) return a.status;
        if (batch::one_elem(&batch::Kernels::boxminus_one, q, p, out)) return QC_OK;
        a.finite(q, 4, "q").finite(p, 4, "p").unit(q, "q", x).unit(p, "p", y);
        if (!a) return a.status;
        return a.commit(Out(out, boxminus(as_rotation(x), as_rotation(y))));
    });
}

QC_API qc_status qc_between(const double q1[4], const double q2[4], double out[4]) {
    auto quick = [&]() noexcept {
        return q1 != nullptr && q2 != nullptr && out != nullptr &&
               batch::one_elem(&batch::Kernels::between_one, q1, q2, out);
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        Quat x, y;
        a.ptr(q1, "q1").ptr(q2, "q2").ptr(out, "out");
        if (!a) return a.status;
        if (batch::one_elem(&batch::Kernels::between_one, q1, q2, out)) return QC_OK;
        a.finite(q1, 4, "q1").finite(q2, 4, "q2").unit(q1, "q1", x).unit(q2, "q2", y);
        if (!a) return a.status;
        return a.commit(Out(out, between(as_rotation(x), as_rotation(y))));
    });
}

QC_API qc_status qc_slerp(const double q1[4], const double q2[4], double eta, double out[4]) {
    auto quick = [&]() noexcept {
        return q1 != nullptr && q2 != nullptr && out != nullptr &&
               batch::one_slerp(q1, q2, eta, out);
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        Quat x, y;
        a.ptr(q1, "q1").ptr(q2, "q2").ptr(out, "out");
        if (!a) return a.status;
        if (batch::one_slerp(q1, q2, eta, out)) return QC_OK;
        a.finite(q1, 4, "q1").finite(q2, 4, "q2").finite(eta, "eta");
        a.unit(q1, "q1", x).unit(q2, "q2", y);
        if (!a) return a.status;
        const Quat r1 = as_rotation(x), r2 = as_rotation(y);
        // d rounded, as the Jacobian form has it
        return a.commit(Out(out, slerp_given(r1, r2, eta, boxminus(r2, r1))));
    });
}

QC_API qc_status qc_pow_unit(const double q[4], double t, double out[4]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(out, "out").finite(q, 4, "q").finite(t, "t").unit(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(out, pow_unit(as_rotation(x), t)));
    });
}

}  // extern "C"
