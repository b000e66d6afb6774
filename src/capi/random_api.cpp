// SPDX-License-Identifier: MIT
// extern "C" entry points of random rotations: check, convert, call src/core/random.hpp.
#include "../core/random.hpp"
#include "elements.hpp"
#include "entry.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

namespace {

qc_status uniform_one(Args& a, const double* u, double* q) {
    a.ptr(u, "u").ptr(q, "q").finite(u, 3, "u");
    for (int k = 0; k < 3 && a; ++k)
        if (!(u[k] >= 0.0 && u[k] <= 1.0))
            a.fail_with(QC_ERR_DOMAIN, "argument 'u[%d]' = %.17g is outside [0, 1]", k, u[k]);
    if (!a) return a.status;
    return a.commit(Out(q, random::shoemake(u[0], u[1], u[2])));
}

// The checks of the concentrated generator; loads mean/|mean|.
Args& check_near(Args& a, const double* mean, double sigma, const double* q, Quat& m) {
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
    return entry(__func__, [&](Args& a) { return uniform_one(a, u, q); });
}

QC_API qc_status qc_uniform_rotation_n(size_t n, const double* u, double* q, size_t* first_bad,
                                       size_t* n_bad) {
    return over_elements(__func__, n, u, "u", 3, q, "q", 4, first_bad, n_bad, uniform_one);
}

QC_API qc_status qc_random_rotation(uint64_t seed, uint64_t index, double q[4]) {
    return entry(__func__, [&](Args& a) {
        a.ptr(q, "q");
        if (!a) return a.status;
        return a.commit(Out(q, random::uniform_rotation(seed, index)));
    });
}

QC_API qc_status qc_random_rotation_n(size_t n, uint64_t seed, uint64_t first, double* q) {
    return entry(__func__, [&](Args& a) {
        if (n == 0) return QC_OK;
        a.ptr(q, "q");
        if (!a) return a.status;
        for (size_t i = 0; i < n; ++i) random::uniform_rotation(seed, first + i).store(q + 4 * i);
        return QC_OK;
    });
}

QC_API qc_status qc_random_rotation_near(uint64_t seed, uint64_t index, const double mean[4],
                                         double sigma, double q[4]) {
    return entry(__func__, [&](Args& a) {
        Quat m;
        check_near(a, mean, sigma, q, m);
        if (!a) return a.status;
        return a.commit(Out(q, random::rotation_near(seed, index, m, sigma)));
    });
}

QC_API qc_status qc_random_rotation_near_n(size_t n, uint64_t seed, uint64_t first,
                                           const double mean[4], double sigma, double* q) {
    return entry(__func__, [&](Args& a) {
        if (n == 0) return QC_OK;
        Quat m;
        check_near(a, mean, sigma, q, m);
        if (!a) return a.status;
        // Beyond kNearSigmaFinite an element may overflow: all are checked before any is written.
        if (!(sigma <= random::kNearSigmaFinite))
            for (size_t i = 0; i < n; ++i)
                if (!all_finite(random::rotation_near(seed, first + i, m, sigma)))
                    return a.fail_with(QC_ERR_OVERFLOW, "element %zu is not finite", i).status;
        for (size_t i = 0; i < n; ++i)
            random::rotation_near(seed, first + i, m, sigma).store(q + 4 * i);
        return QC_OK;
    });
}

}  // extern "C"
