// SPDX-License-Identifier: MIT
// extern "C" entry points of Rodrigues parameters (header section RODRIGUES): modified Rodrigues
// parameters and Gibbs vectors. Check, convert, call src/core/rodrigues.hpp.
#include "../core/rodrigues.hpp"
#include "elements.hpp"
#include "guard.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

namespace {

inline Vec3 load3(const double* p) {
    return Vec3(p[0], p[1], p[2]);
}

void check_mode(Args& a, int32_t mode) {
    if (a && mode != QC_MRP_SHORTEST && mode != QC_MRP_AS_GIVEN)
        a.fail_with(QC_ERR_INVALID_ARGUMENT,
                    "argument 'mode' = %d is not QC_MRP_SHORTEST (0) or QC_MRP_AS_GIVEN (1)",
                    static_cast<int>(mode));
}

// The MRP of q in the set `mode`, or QC_ERR_DOMAIN for -1 as given.
qc_status mrp_of(Args& a, const Quat& q, int32_t mode, Vec3& s) {
    if (mode == QC_MRP_AS_GIVEN && q.w < 0.0 && q.v.isZero(0.0))
        return a
            .fail_with(QC_ERR_DOMAIN,
                       "q = -1 (a full turn with q0 < 0) has no MRP in the set QC_MRP_AS_GIVEN")
            .status;
    s = mode == QC_MRP_AS_GIVEN ? rodrigues::mrp_as_given(q) : rodrigues::mrp_shortest(q);
    return QC_OK;
}

qc_status to_mrp_one(const char* fn, const double* q, int32_t mode, double* sigma) {
    Args a(fn);
    Quat x;
    a.ptr(q, "q").ptr(sigma, "sigma").finite(q, 4, "q");
    check_mode(a, mode);
    a.unit(q, "q", x);
    if (!a) return a.status;
    Vec3 s;
    if (mrp_of(a, x, mode, s) != QC_OK) return a.status;
    return a.store(s, sigma);
}

qc_status from_mrp_one(const char* fn, const double* sigma, double* q) {
    Args a(fn);
    a.ptr(sigma, "sigma").ptr(q, "q").finite(sigma, 3, "sigma");
    if (!a) return a.status;
    return a.store(rodrigues::from_mrp(load3(sigma)), q);
}

qc_status mrp_shadow_one(const char* fn, const double* sigma, double* out) {
    Args a(fn);
    a.ptr(sigma, "sigma").ptr(out, "out").finite(sigma, 3, "sigma");
    if (!a) return a.status;
    const Vec3 s = load3(sigma);
    if (s.isZero(0.0))
        return a.fail_with(QC_ERR_DOMAIN, "argument 'sigma' is zero: its shadow is at infinity")
            .status;
    return a.store(rodrigues::mrp_shadow(s), out);
}

qc_status to_gibbs_one(const char* fn, const double* q, double* g) {
    Args a(fn);
    Quat x;
    a.ptr(q, "q").ptr(g, "g").finite(q, 4, "q").unit(q, "q", x);
    if (!a) return a.status;
    if (x.w == 0.0)
        return a.fail_with(QC_ERR_DOMAIN, "q0 = 0: a rotation by 180 degrees has no Gibbs vector")
            .status;
    return a.store(rodrigues::to_gibbs(x), g);
}

qc_status from_gibbs_one(const char* fn, const double* g, double* q) {
    Args a(fn);
    a.ptr(g, "g").ptr(q, "q").finite(g, 3, "g");
    if (!a) return a.status;
    return a.store(rodrigues::from_gibbs(load3(g)), q);
}

}  // namespace

extern "C" {

QC_API qc_status qc_to_mrp(const double q[4], int32_t mode, double sigma[3]) {
    static const char* const fn = "qc_to_mrp";
    return guard(fn, [&] { return to_mrp_one(fn, q, mode, sigma); });
}

QC_API qc_status qc_from_mrp(const double sigma[3], double q[4]) {
    static const char* const fn = "qc_from_mrp";
    return guard(fn, [&] { return from_mrp_one(fn, sigma, q); });
}

QC_API qc_status qc_mrp_shadow(const double sigma[3], double out[3]) {
    static const char* const fn = "qc_mrp_shadow";
    return guard(fn, [&] { return mrp_shadow_one(fn, sigma, out); });
}

QC_API qc_status qc_jacobian_to_mrp(const double q[4], int32_t mode, double J[9]) {
    static const char* const fn = "qc_jacobian_to_mrp";
    return guard(fn, [&] {
        Args a(fn);
        Quat x;
        a.ptr(q, "q").ptr(J, "J").finite(q, 4, "q");
        check_mode(a, mode);
        a.unit(q, "q", x);
        if (!a) return a.status;
        Vec3 s;
        if (mrp_of(a, x, mode, s) != QC_OK) return a.status;
        return a.store(Mat3(0.25 * rodrigues::mrp_b(s)), J);
    });
}

QC_API qc_status qc_jacobian_from_mrp(const double sigma[3], double J[9]) {
    static const char* const fn = "qc_jacobian_from_mrp";
    return guard(fn, [&] {
        Args a(fn);
        a.ptr(sigma, "sigma").ptr(J, "J").finite(sigma, 3, "sigma");
        if (!a) return a.status;
        return a.store(rodrigues::mrp_b_inverse_times_4(rodrigues::from_mrp(load3(sigma))), J);
    });
}

QC_API qc_status qc_mrp_rate_from_body_rate(const double sigma[3], const double omega[3],
                                            double sigma_dot[3]) {
    static const char* const fn = "qc_mrp_rate_from_body_rate";
    return guard(fn, [&] {
        Args a(fn);
        a.ptr(sigma, "sigma").ptr(omega, "omega").ptr(sigma_dot, "sigma_dot");
        a.finite(sigma, 3, "sigma").finite(omega, 3, "omega");
        if (!a) return a.status;
        return a.store(Vec3(0.25 * (rodrigues::mrp_b(load3(sigma)) * load3(omega))), sigma_dot);
    });
}

QC_API qc_status qc_body_rate_from_mrp_rate(const double sigma[3], const double sigma_dot[3],
                                            double omega[3]) {
    static const char* const fn = "qc_body_rate_from_mrp_rate";
    return guard(fn, [&] {
        Args a(fn);
        a.ptr(sigma, "sigma").ptr(sigma_dot, "sigma_dot").ptr(omega, "omega");
        a.finite(sigma, 3, "sigma").finite(sigma_dot, 3, "sigma_dot");
        if (!a) return a.status;
        const Mat3 J = rodrigues::mrp_b_inverse_times_4(rodrigues::from_mrp(load3(sigma)));
        return a.store(Vec3(J * load3(sigma_dot)), omega);
    });
}

QC_API qc_status qc_to_gibbs(const double q[4], double g[3]) {
    static const char* const fn = "qc_to_gibbs";
    return guard(fn, [&] { return to_gibbs_one(fn, q, g); });
}

QC_API qc_status qc_from_gibbs(const double g[3], double q[4]) {
    static const char* const fn = "qc_from_gibbs";
    return guard(fn, [&] { return from_gibbs_one(fn, g, q); });
}

QC_API qc_status qc_to_mrp_n(size_t n, const double* q, int32_t mode, double* sigma,
                             size_t* first_bad, size_t* n_bad) {
    static const char* const fn = "qc_to_mrp_n";
    return guard(fn, [&] {
        return for_each_element(
            fn, n, first_bad, n_bad, {{q, "q"}, {sigma, "sigma"}},
            [&](size_t i) { return to_mrp_one(fn, q + 4 * i, mode, sigma + 3 * i); });
    });
}

QC_API qc_status qc_from_mrp_n(size_t n, const double* sigma, double* q, size_t* first_bad,
                               size_t* n_bad) {
    static const char* const fn = "qc_from_mrp_n";
    return guard(fn, [&] {
        return for_each_element(
            fn, n, first_bad, n_bad, {{sigma, "sigma"}, {q, "q"}},
            [&](size_t i) { return from_mrp_one(fn, sigma + 3 * i, q + 4 * i); });
    });
}

QC_API qc_status qc_mrp_shadow_n(size_t n, const double* sigma, double* out, size_t* first_bad,
                                 size_t* n_bad) {
    static const char* const fn = "qc_mrp_shadow_n";
    return guard(fn, [&] {
        return for_each_element(
            fn, n, first_bad, n_bad, {{sigma, "sigma"}, {out, "out"}},
            [&](size_t i) { return mrp_shadow_one(fn, sigma + 3 * i, out + 3 * i); });
    });
}

QC_API qc_status qc_to_gibbs_n(size_t n, const double* q, double* g, size_t* first_bad,
                               size_t* n_bad) {
    static const char* const fn = "qc_to_gibbs_n";
    return guard(fn, [&] {
        return for_each_element(fn, n, first_bad, n_bad, {{q, "q"}, {g, "g"}},
                                [&](size_t i) { return to_gibbs_one(fn, q + 4 * i, g + 3 * i); });
    });
}

QC_API qc_status qc_from_gibbs_n(size_t n, const double* g, double* q, size_t* first_bad,
                                 size_t* n_bad) {
    static const char* const fn = "qc_from_gibbs_n";
    return guard(fn, [&] {
        return for_each_element(fn, n, first_bad, n_bad, {{g, "g"}, {q, "q"}},
                                [&](size_t i) { return from_gibbs_one(fn, g + 3 * i, q + 4 * i); });
    });
}

}  // extern "C"
