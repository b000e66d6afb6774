// SPDX-License-Identifier: MIT
// extern "C" entry points of the raw-coordinate Jacobians (bridges to the four components):
// check, convert, call.
#include "../core/raw.hpp"
#include "entry.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

namespace {

// log is not differentiable on the negative real axis (the branch cut of eq. 5).
Args& differentiable_log(Args& a, const Quat& q, const char* name) {
    if (a && !raw_log_differentiable(q))
        a.fail_with(QC_ERR_DOMAIN,
                    "argument '%s' = [%.17g, 0, 0, 0] is on the negative real axis, where log "
                    "(eq. 5) is discontinuous and has no derivative",
                    name, q.w);
    return a;
}

}  // namespace

extern "C" {

QC_API qc_status qc_plus_jacobian_raw(const double q[4], double J[12]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(J, "J").finite(q, 4, "q").unit(q, "q", x);
        if (!a) return a.status;
        const Mat43 r = raw_plus_jacobian(x);
        return a.commit(Out(J, r));
    });
}

QC_API qc_status qc_minus_jacobian_raw(const double q[4], double J[12]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(J, "J").finite(q, 4, "q").unit(q, "q", x);
        if (!a) return a.status;
        const Mat34 r = raw_minus_jacobian(x);
        return a.commit(Out(J, r));
    });
}

QC_API qc_status qc_jacobian_compose_raw(const double q[4], const double p[4], double J_q[16],
                                         double J_p[16]) {
    return entry(__func__, [&](Args& a) {
        a.ptr(q, "q").ptr(p, "p").finite(q, 4, "q").finite(p, 4, "p");
        a.any_output(J_q != nullptr || J_p != nullptr, "J_q and J_p");
        if (!a) return a.status;
        const Mat4 jq = right_product_matrix(Quat::load(p));  // q p = Rm(p) q
        const Mat4 jp = left_product_matrix(Quat::load(q));   // q p = L(q) p
        return a.commit(Out(J_q, jq), Out(J_p, jp));
    });
}

QC_API qc_status qc_jacobian_log_raw(const double q[4], double J[16]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(J, "J").finite(q, 4, "q").nonzero(q, "q", x);
        differentiable_log(a, x, "q");
        if (!a) return a.status;
        const Mat4 r = raw_jacobian_log(x);
        return a.commit(Out(J, r));
    });
}

QC_API qc_status qc_jacobian_exp_raw(const double q[4], double J[16]) {
    return entry(__func__, [&](Args& a) {
        a.ptr(q, "q").ptr(J, "J").finite(q, 4, "q");
        if (!a) return a.status;
        const Mat4 r = raw_jacobian_exp(Quat::load(q));
        return a.commit(Out(J, r));
    });
}

QC_API qc_status qc_jacobian_pow_raw(const double q[4], double t, double J_q[16], double d_t[4]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").finite(q, 4, "q").finite(t, "t");
        a.any_output(J_q != nullptr || d_t != nullptr, "J_q and d_t").nonzero(q, "q", x);
        differentiable_log(a, x, "q");
        if (!a) return a.status;
        const PowRawJacobians r = raw_jacobian_pow(x, t);
        return a.commit(Out(J_q, r.J_q), Out(d_t, r.d_t));
    });
}

}  // extern "C"
