// SPDX-License-Identifier: MIT
// extern "C" entry points of rotation averages: check, convert, call src/core/mean.hpp.
#include "../batch/table.hpp"
#include "../core/mean.hpp"
#include "batch_entry.hpp"
#include "elements.hpp"
#include "entry.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;
using namespace quatcalc::capi::batch_entry;

namespace {

constexpr int32_t kMaxIterations = 1000000;

// The element checks of both means (as a batch: every element, the first failure reported;
// the outputs out and cov, which may be NULL, take part in the overlap test), then n = 0 / no
// positive weight. QC_OK when the arrays are usable.
qc_status check_rotations(const char* fn, size_t n, const double* q, const double* w,
                          const double* out, const double* cov, size_t* first_bad, size_t* n_bad) {
    const batch::Kernels& K = batch::active();
    const std::initializer_list<Span> arrays = {in_n(q, "q", 4), in_n(w, "w", 1),
                                                out_1(out, "out", 4), opt_out_1(cov, "cov", 9)};
    qc_status st;
    if (!precheck(fn, n, first_bad, n_bad, arrays, &st) &&
        !overlapping(fn, n, first_bad, n_bad, arrays, &st))
        // whole blocks the kernel accepts pass every check below
        st = run(fn, n, first_bad, n_bad, K.mean_ok_n, K.width, q, w, nullptr, [&](size_t i) {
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

// M of both means: the kernel's whole blocks, the core the rest (the same sums in every path).
Eigen::Matrix4d scatter(size_t n, const double* q, const double* w) {
    const batch::Kernels& K = batch::active();
    const double wm = mean::weight_max(n, w);
    mean::ScatterSums S;
    std::size_t done = 0;
    if (K.scatter_n != nullptr) {
        const std::size_t blocks = n / lanes::kReductionLanes;
        K.scatter_n(blocks, q, w, wm, &S.s[0][0]);
        done = blocks * lanes::kReductionLanes;
    }
    mean::scatter_elements(S, done, n, q, w, wm);
    return mean::scatter_matrix(S);
}

Args& check_unique(Args& a, const mean::Chordal& c) {
    if (a && !c.unique)
        a.fail_with(QC_ERR_DOMAIN,
                    "no unique mean: the two largest eigenvalues of sum w q q^T agree "
                    "(%.17g, %.17g)",
                    c.top, c.next);
    return a;
}

}  // namespace

extern "C" {

QC_API qc_status qc_mean_chordal(size_t n, const double* q, const double* w, double out[4],
                                 size_t* first_bad, size_t* n_bad) {
    const char* const fn = __func__;
    return guard(fn, [&] {
        const qc_status st = check_rotations(fn, n, q, w, out, nullptr, first_bad, n_bad);
        if (st != QC_OK) return st;
        Args a(fn);
        const mean::Chordal c = mean::chordal(scatter(n, q, w));
        if (!check_unique(a, c)) return a.status;
        return a.commit(Out(out, c.q));
    });
}

QC_API qc_status qc_mean_karcher(size_t n, const double* q, const double* w, double tolerance,
                                 int32_t max_iterations, double out[4], double cov[9],
                                 size_t* first_bad, size_t* n_bad) {
    const char* const fn = __func__;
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
        const qc_status st = check_rotations(fn, n, q, w, out, cov, first_bad, n_bad);
        if (st != QC_OK) return st;
        if (!(tolerance > 0.0))
            a.fail_with(QC_ERR_INVALID_ARGUMENT, "argument 'tolerance' = %.17g is not positive",
                        tolerance);
        if (a && (max_iterations < 1 || max_iterations > kMaxIterations))
            a.fail_with(QC_ERR_INVALID_ARGUMENT,
                        "argument 'max_iterations' = %d is outside 1 ... %d",
                        static_cast<int>(max_iterations), static_cast<int>(kMaxIterations));
        if (!a) return every_element(a.status);
        const mean::Chordal c = mean::chordal(scatter(n, q, w));
        if (!check_unique(a, c)) return a.status;
        const mean::Karcher k = mean::karcher(n, q, w, c.q, tolerance, max_iterations);
        if (!k.converged)
            return a
                .fail_with(QC_ERR_NOT_CONVERGED,
                           "the step is still %.3g rad after %d iterations (tolerance %g)",
                           k.last_step, k.iterations, tolerance)
                .status;
        return a.commit(Out(out, k.q), Out(cov, k.cov));
    });
}

}  // extern "C"
