// SPDX-License-Identifier: MIT
// extern "C" entry points of rotation averages (header section MEAN). Check, convert, call
// src/core/mean.hpp.
#include "../core/mean.hpp"
#include "elements.hpp"
#include "guard.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

namespace {

constexpr int32_t kMaxIterations = 1000000;

// The element checks of both means (as a batch: every element, the first failure reported),
// then n = 0 / no positive weight. QC_OK when the arrays are usable.
qc_status check_rotations(const char* fn, size_t n, const double* q, const double* w,
                          const double* out, size_t* first_bad, size_t* n_bad) {
    const qc_status st = for_each_element(
        fn, n, first_bad, n_bad, {{q, "q"}, {w, "w"}, {out, "out"}}, [&](size_t i) {
            Args a(fn);
            Quat x;
            a.finite(q + 4 * i, 4, "q").finite(w[i], "w").unit(q + 4 * i, "q", x);
            if (a && w[i] < 0.0)
                a.fail_with(QC_ERR_INVALID_ARGUMENT, "argument 'w' = %.17g is negative", w[i]);
            return a.status;
        });
    if (st != QC_OK) return st;
    Args a(fn);
    if (n == 0) return a.fail_with(QC_ERR_TOO_FEW_SAMPLES, "no rotations (n = 0)").status;
    for (size_t i = 0; i < n; ++i)
        if (w[i] > 0.0) return QC_OK;
    return a.fail_with(QC_ERR_TOO_FEW_SAMPLES, "no rotation has a positive weight").status;
}

qc_status chordal(const char* fn, size_t n, const double* q, const double* w, mean::Chordal& c) {
    c = mean::chordal(mean::scatter(n, q, w));
    if (!(c.top - c.next > mean::kTieGap * c.top))
        return fail(fn, QC_ERR_DOMAIN,
                    "no unique mean: the two largest eigenvalues of sum w q q^T agree "
                    "(%.17g, %.17g)",
                    c.top, c.next);
    return QC_OK;
}

}  // namespace

extern "C" {

QC_API qc_status qc_mean_chordal(size_t n, const double* q, const double* w, double out[4],
                                 size_t* first_bad, size_t* n_bad) {
    static const char* const fn = "qc_mean_chordal";
    return guard(fn, [&] {
        qc_status st = check_rotations(fn, n, q, w, out, first_bad, n_bad);
        if (st != QC_OK) return st;
        mean::Chordal c;
        if ((st = chordal(fn, n, q, w, c)) != QC_OK) return st;
        return Args(fn).store(c.q, out);
    });
}

QC_API qc_status qc_mean_karcher(size_t n, const double* q, const double* w, double tolerance,
                                 int32_t max_iterations, double out[4], double cov[9],
                                 size_t* first_bad, size_t* n_bad) {
    static const char* const fn = "qc_mean_karcher";
    return guard(fn, [&] {
        // A bad scalar argument fails every element (as a bad broadcast operand of a batch).
        auto every_element = [&](qc_status s) {
            if (first_bad != nullptr) *first_bad = 0;
            if (n_bad != nullptr) *n_bad = n;
            return s;
        };
        Args a(fn);
        a.ptr(out, "out");
        if (n > 0) a.ptr(q, "q").ptr(w, "w");
        a.finite(tolerance, "tolerance");
        if (!a) return every_element(a.status);
        qc_status st = check_rotations(fn, n, q, w, out, first_bad, n_bad);
        if (st != QC_OK) return st;
        if (!(tolerance > 0.0))
            a.fail_with(QC_ERR_INVALID_ARGUMENT, "argument 'tolerance' = %.17g is not positive",
                        tolerance);
        if (a && (max_iterations < 1 || max_iterations > kMaxIterations))
            a.fail_with(QC_ERR_INVALID_ARGUMENT,
                        "argument 'max_iterations' = %d is outside 1 ... %d",
                        static_cast<int>(max_iterations), static_cast<int>(kMaxIterations));
        if (!a) return every_element(a.status);
        mean::Chordal c;
        if ((st = chordal(fn, n, q, w, c)) != QC_OK) return st;
        const mean::Karcher k = mean::karcher(n, q, w, c.q, tolerance, max_iterations);
        if (!k.converged)
            return a
                .fail_with(QC_ERR_NOT_CONVERGED,
                           "the step is still %.3g rad after %d iterations (tolerance %g)",
                           k.last_step, k.iterations, tolerance)
                .status;
        if (!all_finite(k.q) || !all_finite(k.cov.data(), 9))
            return a.fail_with(QC_ERR_OVERFLOW, "the mean or its dispersion is not finite").status;
        a.store(k.q, out);
        if (cov != nullptr) a.store(k.cov, cov);
        return QC_OK;
    });
}

}  // extern "C"
