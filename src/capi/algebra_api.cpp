// SPDX-License-Identifier: MIT
// extern "C" entry points of the general quaternion algebra (eq. 3-7): check, convert, call.
#include "../batch/table.hpp"
#include "../core/algebra.hpp"
#include "entry.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

extern "C" {

QC_API qc_status qc_compose(const double q[4], const double p[4], double out[4]) {
    auto quick = [&]() noexcept {
        if (q == nullptr || p == nullptr || out == nullptr) return false;
        const auto one = batch::active().compose_one;
        return one != nullptr && one(q, p, out);
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        a.ptr(q, "q").ptr(p, "p").ptr(out, "out");
        if (!a) return a.status;
        // the dispatch path's vector form when it has one: bitwise the core's result; it
        // declines (non-finite or extreme operands) before writing anything
        const auto one = batch::active().compose_one;
        if (one != nullptr && one(q, p, out)) return QC_OK;
        a.finite(q, 4, "q").finite(p, 4, "p");
        if (!a) return a.status;
        return a.commit(Out(out, compose(Quat::load(q), Quat::load(p))));
    });
}

QC_API qc_status qc_inverse(const double q[4], double out[4]) {
    auto quick = [&]() noexcept {
        return q != nullptr && out != nullptr &&
               batch::one_elem(&batch::Kernels::inverse_one, q, nullptr, out);
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(out, "out");
        if (!a) return a.status;
        if (batch::one_elem(&batch::Kernels::inverse_one, q, nullptr, out)) return QC_OK;
        a.finite(q, 4, "q").nonzero(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(out, inverse(x)));
    });
}

QC_API qc_status qc_conjugate(const double q[4], double out[4]) {
    return entry(__func__, [&](Args& a) {
        a.ptr(q, "q").ptr(out, "out").finite(q, 4, "q");
        if (!a) return a.status;
        return a.commit(Out(out, conjugate(Quat::load(q))));
    });
}

QC_API qc_status qc_norm(const double q[4], double* out) {
    return entry(__func__, [&](Args& a) {
        a.ptr(q, "q").ptr(out, "out").finite(q, 4, "q");
        if (!a) return a.status;
        return a.commit(Out(out, norm(Quat::load(q))));
    });
}

QC_API qc_status qc_normalize(const double q[4], double out[4]) {
    auto quick = [&]() noexcept {
        return q != nullptr && out != nullptr &&
               batch::one_elem(&batch::Kernels::normalize_one, q, nullptr, out);
    };
    return quick_entry(__func__, quick, [=](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(out, "out");
        if (!a) return a.status;
        if (batch::one_elem(&batch::Kernels::normalize_one, q, nullptr, out)) return QC_OK;
        a.finite(q, 4, "q").nonzero(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(out, normalized(x)));
    });
}

QC_API qc_status qc_log(const double q[4], double out[4]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(out, "out").finite(q, 4, "q").nonzero(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(out, quatcalc::log(x)));
    });
}

QC_API qc_status qc_exp(const double q[4], double out[4]) {
    return entry(__func__, [&](Args& a) {
        a.ptr(q, "q").ptr(out, "out").finite(q, 4, "q");
        if (!a) return a.status;
        return a.commit(Out(out, quatcalc::exp(Quat::load(q))));
    });
}

QC_API qc_status qc_pow(const double q[4], double t, double out[4]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(out, "out").finite(q, 4, "q").finite(t, "t").nonzero(q, "q", x);
        if (!a) return a.status;
        return a.commit(Out(out, quatcalc::pow(x, t)));
    });
}

QC_API qc_status qc_dot(const double q[4], const double p[4], double* out) {
    return entry(__func__, [&](Args& a) {
        a.ptr(q, "q").ptr(p, "p").ptr(out, "out").finite(q, 4, "q").finite(p, 4, "p");
        if (!a) return a.status;
        return a.commit(Out(out, dot(Quat::load(q), Quat::load(p))));
    });
}

}  // extern "C"
