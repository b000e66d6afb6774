// SPDX-License-Identifier: MIT
// extern "C" entry points of random rotations (header section RANDOM). Check, convert, call
// src/core/random.hpp.
#include "../core/random.hpp"
#include "elements.hpp"
#include "guard.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

namespace {

qc_status uniform_one(const char* fn, const double* u, double* q) {
    Args a(fn);
    a.ptr(u, "u").ptr(q, "q").finite(u, 3, "u");
    for (int k = 0; k < 3 && a; ++k)
        if (!(u[k] >= 0.0 && u[k] <= 1.0))
            a.fail_with(QC_ERR_DOMAIN, "argument 'u[%d]' = %.17g is outside [0, 1]", k, u[k]);
    if (!a) return a.status;
    return a.store(random::shoemake(u[0], u[1], u[2]), q);
}

// The checks of the concentrated generator; loads mean/|mean|.
Args check_near(const char* fn, const double* mean, double sigma, const double* q, Quat& m) {
    Args a(fn);
    a.ptr(mean, "mean").ptr(q, "q").finite(mean, 4, "mean").finite(sigma, "sigma");
    if (a && sigma < 0.0)
        a.fail_with(QC_ERR_INVALID_ARGUMENT, "argument 'sigma' = %.17g is negative", sigma);
    a.unit(mean, "mean", m);
    if (a) m = normalized(m);
    return a;
}

}  // namespace

extern "C" {

QC_API qc_status qc_uniform_rotation(const double u[3], double q[4]) {
    static const char* const fn = "qc_uniform_rotation";
    return guard(fn, [&] { return uniform_one(fn, u, q); });
}

QC_API qc_status qc_uniform_rotation_n(size_t n, const double* u, double* q, size_t* first_bad,
                                       size_t* n_bad) {
    static const char* const fn = "qc_uniform_rotation_n";
    return guard(fn, [&] {
        return for_each_element(fn, n, first_bad, n_bad, {{u, "u"}, {q, "q"}},
                                [&](size_t i) { return uniform_one(fn, u + 3 * i, q + 4 * i); });
    });
}

QC_API qc_status qc_random_rotation(uint64_t seed, uint64_t index, double q[4]) {
    static const char* const fn = "qc_random_rotation";
    return guard(fn, [&] {
        Args a(fn);
        a.ptr(q, "q");
        if (!a) return a.status;
        return a.store(random::uniform_rotation(seed, index), q);
    });
}

QC_API qc_status qc_random_rotation_n(size_t n, uint64_t seed, uint64_t first, double* q) {
    static const char* const fn = "qc_random_rotation_n";
    return guard(fn, [&] {
        if (n == 0) return QC_OK;
        Args a(fn);
        a.ptr(q, "q");
        if (!a) return a.status;
        for (size_t i = 0; i < n; ++i) random::uniform_rotation(seed, first + i).store(q + 4 * i);
        return QC_OK;
    });
}

QC_API qc_status qc_random_rotation_near(uint64_t seed, uint64_t index, const double mean[4],
                                         double sigma, double q[4]) {
    static const char* const fn = "qc_random_rotation_near";
    return guard(fn, [&] {
        Quat m;
        Args a = check_near(fn, mean, sigma, q, m);
        if (!a) return a.status;
        return a.store(random::rotation_near(seed, index, m, sigma), q);
    });
}

QC_API qc_status qc_random_rotation_near_n(size_t n, uint64_t seed, uint64_t first,
                                           const double mean[4], double sigma, double* q) {
    static const char* const fn = "qc_random_rotation_near_n";
    return guard(fn, [&] {
        if (n == 0) return QC_OK;
        Quat m;
        Args a = check_near(fn, mean, sigma, q, m);
        if (!a) return a.status;
        for (size_t i = 0; i < n; ++i) {
            const Quat r = random::rotation_near(seed, first + i, m, sigma);
            if (!all_finite(r))
                return a.fail_with(QC_ERR_OVERFLOW, "element %zu is not finite", i).status;
            r.store(q + 4 * i);
        }
        return QC_OK;
    });
}

}  // extern "C"
