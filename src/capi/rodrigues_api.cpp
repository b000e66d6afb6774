// SPDX-License-Identifier: MIT
// extern "C" entry points of Rodrigues parameters: modified Rodrigues parameters and Gibbs
// vectors. Check, convert, call src/core/rodrigues.hpp.
#include "../batch/table.hpp"
#include "../core/rodrigues.hpp"
#include "batch_entry.hpp"
#include "elements.hpp"
#include "entry.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;
using namespace quatcalc::capi::batch_entry;

namespace {

Args& check_mode(Args& a, int32_t mode) {
    if (a && mode != QC_MRP_SHORTEST && mode != QC_MRP_AS_GIVEN)
        a.fail_with(QC_ERR_INVALID_ARGUMENT,
                    "argument 'mode' = %d is not QC_MRP_SHORTEST (0) or QC_MRP_AS_GIVEN (1)",
                    static_cast<int>(mode));
    return a;
}

// -1 has no MRP in the set QC_MRP_AS_GIVEN.
Args& check_mrp_domain(Args& a, const Quat& q, int32_t mode) {
    if (a && mode == QC_MRP_AS_GIVEN && q.w < 0.0 && q.v.isZero(0.0))
        a.fail_with(QC_ERR_DOMAIN,
                    "q = -1 (a full turn with q0 < 0) has no MRP in the set QC_MRP_AS_GIVEN");
    return a;
}

Vec3 mrp_of(const Quat& q, int32_t mode) {
    return mode == QC_MRP_AS_GIVEN ? rodrigues::mrp_as_given(q) : rodrigues::mrp_shortest(q);
}

qc_status to_mrp_one(Args& a, const double* q, int32_t mode, double* sigma) {
    Quat x;
    a.ptr(q, "q").ptr(sigma, "sigma").finite(q, 4, "q");
    check_mode(a, mode).unit(q, "q", x);
    check_mrp_domain(a, x, mode);
    if (!a) return a.status;
    return a.commit(Out(sigma, mrp_of(x, mode)));
}

qc_status from_mrp_one(Args& a, const double* sigma, double* q) {
    a.ptr(sigma, "sigma").ptr(q, "q").finite(sigma, 3, "sigma");
    if (!a) return a.status;
    return a.commit(Out(q, rodrigues::from_mrp(load3(sigma))));
}

qc_status mrp_shadow_one(Args& a, const double* sigma, double* out) {
    a.ptr(sigma, "sigma").ptr(out, "out").finite(sigma, 3, "sigma");
    if (a && load3(sigma).isZero(0.0))
        a.fail_with(QC_ERR_DOMAIN, "argument 'sigma' is zero: its shadow is at infinity");
    if (!a) return a.status;
    return a.commit(Out(out, rodrigues::mrp_shadow(load3(sigma))));
}

qc_status to_gibbs_one(Args& a, const double* q, double* g) {
    Quat x;
    a.ptr(q, "q").ptr(g, "g").finite(q, 4, "q").unit(q, "q", x);
    if (a && x.w == 0.0)
        a.fail_with(QC_ERR_DOMAIN, "q0 = 0: a rotation by 180 degrees has no Gibbs vector");
    if (!a) return a.status;
    return a.commit(Out(g, rodrigues::to_gibbs(x)));
}

qc_status from_gibbs_one(Args& a, const double* g, double* q) {
    a.ptr(g, "g").ptr(q, "q").finite(g, 3, "g");
    if (!a) return a.status;
    return a.commit(Out(q, rodrigues::from_gibbs(load3(g))));
}

}  // namespace

extern "C" {

QC_API qc_status qc_to_mrp(const double q[4], int32_t mode, double sigma[3]) {
    return entry(__func__, [&](Args& a) { return to_mrp_one(a, q, mode, sigma); });
}

QC_API qc_status qc_from_mrp(const double sigma[3], double q[4]) {
    return entry(__func__, [&](Args& a) { return from_mrp_one(a, sigma, q); });
}

QC_API qc_status qc_mrp_shadow(const double sigma[3], double out[3]) {
    return entry(__func__, [&](Args& a) { return mrp_shadow_one(a, sigma, out); });
}

QC_API qc_status qc_jacobian_to_mrp(const double q[4], int32_t mode, double J[9]) {
    return entry(__func__, [&](Args& a) {
        Quat x;
        a.ptr(q, "q").ptr(J, "J").finite(q, 4, "q");
        check_mode(a, mode).unit(q, "q", x);
        check_mrp_domain(a, x, mode);
        if (!a) return a.status;
        return a.commit(Out(J, Mat3(0.25 * rodrigues::mrp_b(mrp_of(x, mode)))));
    });
}

QC_API qc_status qc_jacobian_from_mrp(const double sigma[3], double J[9]) {
    return entry(__func__, [&](Args& a) {
        a.ptr(sigma, "sigma").ptr(J, "J").finite(sigma, 3, "sigma");
        if (!a) return a.status;
        return a.commit(
            Out(J, rodrigues::mrp_b_inverse_times_4(rodrigues::from_mrp(load3(sigma)))));
    });
}

QC_API qc_status qc_mrp_rate_from_body_rate(const double sigma[3], const double omega[3],
                                            double sigma_dot[3]) {
    return entry(__func__, [&](Args& a) {
        a.ptr(sigma, "sigma").ptr(omega, "omega").ptr(sigma_dot, "sigma_dot");
        a.finite(sigma, 3, "sigma").finite(omega, 3, "omega");
        if (!a) return a.status;
        return a.commit(
            Out(sigma_dot, Vec3(0.25 * (rodrigues::mrp_b(load3(sigma)) * load3(omega)))));
    });
}

QC_API qc_status qc_body_rate_from_mrp_rate(const double sigma[3], const double sigma_dot[3],
                                            double omega[3]) {
    return entry(__func__, [&](Args& a) {
        a.ptr(sigma, "sigma").ptr(sigma_dot, "sigma_dot").ptr(omega, "omega");
        a.finite(sigma, 3, "sigma").finite(sigma_dot, 3, "sigma_dot");
        if (!a) return a.status;
        const Mat3 J = rodrigues::mrp_b_inverse_times_4(rodrigues::from_mrp(load3(sigma)));
        return a.commit(Out(omega, Vec3(J * load3(sigma_dot))));
    });
}

QC_API qc_status qc_to_gibbs(const double q[4], double g[3]) {
    return entry(__func__, [&](Args& a) { return to_gibbs_one(a, q, g); });
}

QC_API qc_status qc_from_gibbs(const double g[3], double q[4]) {
    return entry(__func__, [&](Args& a) { return from_gibbs_one(a, g, q); });
}

// The batch forms: whole valid blocks through the dispatch path's kernel (bitwise the core's
// results), every other element through the single-element body.
QC_API qc_status qc_to_mrp_n(size_t n, const double* q, int32_t mode, double* sigma,
                             size_t* first_bad, size_t* n_bad) {
    const char* const fn = __func__;
    const batch::Kernels& K = batch::active();
    // (an unknown mode fails in every element)
    const batch::Kernel k = mode == QC_MRP_SHORTEST   ? K.to_mrp_n
                            : mode == QC_MRP_AS_GIVEN ? K.to_mrp_given_n
                                                      : nullptr;
    return batch_call(fn, n, first_bad, n_bad, {in_n(q, "q", 4), out_n(sigma, "sigma", 3)}, k,
                      K.width, q, nullptr, sigma, [&](std::size_t i) {
                          Args a(fn);
                          return to_mrp_one(a, q + 4 * i, mode, sigma + 3 * i);
                      });
}

QC_API qc_status qc_from_mrp_n(size_t n, const double* sigma, double* q, size_t* first_bad,
                               size_t* n_bad) {
    const char* const fn = __func__;
    const batch::Kernels& K = batch::active();
    return batch_call(fn, n, first_bad, n_bad, {in_n(sigma, "sigma", 3), out_n(q, "q", 4)},
                      K.from_mrp_n, K.width, sigma, nullptr, q, [&](std::size_t i) {
                          Args a(fn);
                          return from_mrp_one(a, sigma + 3 * i, q + 4 * i);
                      });
}

QC_API qc_status qc_mrp_shadow_n(size_t n, const double* sigma, double* out, size_t* first_bad,
                                 size_t* n_bad) {
    const char* const fn = __func__;
    const batch::Kernels& K = batch::active();
    return batch_call(fn, n, first_bad, n_bad, {in_n(sigma, "sigma", 3), out_n(out, "out", 3)},
                      K.mrp_shadow_n, K.width, sigma, nullptr, out, [&](std::size_t i) {
                          Args a(fn);
                          return mrp_shadow_one(a, sigma + 3 * i, out + 3 * i);
                      });
}

QC_API qc_status qc_to_gibbs_n(size_t n, const double* q, double* g, size_t* first_bad,
                               size_t* n_bad) {
    const char* const fn = __func__;
    const batch::Kernels& K = batch::active();
    return batch_call(fn, n, first_bad, n_bad, {in_n(q, "q", 4), out_n(g, "g", 3)}, K.to_gibbs_n,
                      K.width, q, nullptr, g, [&](std::size_t i) {
                          Args a(fn);
                          return to_gibbs_one(a, q + 4 * i, g + 3 * i);
                      });
}

QC_API qc_status qc_from_gibbs_n(size_t n, const double* g, double* q, size_t* first_bad,
                                 size_t* n_bad) {
    const char* const fn = __func__;
    const batch::Kernels& K = batch::active();
    return batch_call(fn, n, first_bad, n_bad, {in_n(g, "g", 3), out_n(q, "q", 4)}, K.from_gibbs_n,
                      K.width, g, nullptr, q, [&](std::size_t i) {
                          Args a(fn);
                          return from_gibbs_one(a, g + 3 * i, q + 4 * i);
                      });
}

}  // extern "C"
