// SPDX-License-Identifier: MIT
// extern "C" entry points of the general quaternion algebra (eq. 3-7): check, convert, call.
#include "../batch/kernels.hpp"
#include "../core/algebra.hpp"
#include "guard.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

extern "C" {

QC_API qc_status qc_compose(const double q[4], const double p[4], double out[4]) {
    return guard("qc_compose", [&] {
        Args a("qc_compose");
        a.ptr(q, "q").ptr(p, "p").ptr(out, "out");
        if (!a) return a.status;
        // the dispatch path's vector form when it has one: bitwise the core's result; it
        // declines (non-finite or extreme operands) before writing anything
        const auto one = batch::active().compose_one;
        if (one != nullptr && one(q, p, out)) return QC_OK;
        a.finite(q, 4, "q").finite(p, 4, "p");
        if (!a) return a.status;
        return a.store(compose(Quat::load(q), Quat::load(p)), out);
    });
}

QC_API qc_status qc_inverse(const double q[4], double out[4]) {
    return guard("qc_inverse", [&] {
        Args a("qc_inverse");
        Quat x;
        a.ptr(q, "q").ptr(out, "out").finite(q, 4, "q").nonzero(q, "q", x);
        if (!a) return a.status;
        return a.store(inverse(x), out);
    });
}

QC_API qc_status qc_conjugate(const double q[4], double out[4]) {
    return guard("qc_conjugate", [&] {
        Args a("qc_conjugate");
        a.ptr(q, "q").ptr(out, "out").finite(q, 4, "q");
        if (!a) return a.status;
        return a.store(conjugate(Quat::load(q)), out);
    });
}

QC_API qc_status qc_norm(const double q[4], double* out) {
    return guard("qc_norm", [&] {
        Args a("qc_norm");
        a.ptr(q, "q").ptr(out, "out").finite(q, 4, "q");
        if (!a) return a.status;
        return a.store(norm(Quat::load(q)), out);
    });
}

QC_API qc_status qc_normalize(const double q[4], double out[4]) {
    return guard("qc_normalize", [&] {
        Args a("qc_normalize");
        Quat x;
        a.ptr(q, "q").ptr(out, "out").finite(q, 4, "q").nonzero(q, "q", x);
        if (!a) return a.status;
        return a.store(normalized(x), out);
    });
}

QC_API qc_status qc_log(const double q[4], double out[4]) {
    return guard("qc_log", [&] {
        Args a("qc_log");
        Quat x;
        a.ptr(q, "q").ptr(out, "out").finite(q, 4, "q").nonzero(q, "q", x);
        if (!a) return a.status;
        return a.store(quatcalc::log(x), out);
    });
}

QC_API qc_status qc_exp(const double q[4], double out[4]) {
    return guard("qc_exp", [&] {
        Args a("qc_exp");
        a.ptr(q, "q").ptr(out, "out").finite(q, 4, "q");
        if (!a) return a.status;
        return a.store(quatcalc::exp(Quat::load(q)), out);
    });
}

QC_API qc_status qc_pow(const double q[4], double t, double out[4]) {
    return guard("qc_pow", [&] {
        Args a("qc_pow");
        Quat x;
        a.ptr(q, "q").ptr(out, "out").finite(q, 4, "q").finite(t, "t").nonzero(q, "q", x);
        if (!a) return a.status;
        return a.store(quatcalc::pow(x, t), out);
    });
}

QC_API qc_status qc_dot(const double q[4], const double p[4], double* out) {
    return guard("qc_dot", [&] {
        Args a("qc_dot");
        a.ptr(q, "q").ptr(p, "p").ptr(out, "out").finite(q, 4, "q").finite(p, 4, "p");
        if (!a) return a.status;
        return a.store(dot(Quat::load(q), Quat::load(p)), out);
    });
}

}  // extern "C"
