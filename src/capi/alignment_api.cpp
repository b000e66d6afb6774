// SPDX-License-Identifier: MIT
// extern "C" entry points of rotations from vectors: the shortest arc and Wahba's problem.
// Check, convert, call src/core/alignment.hpp.
#include <algorithm>
#include <cstdlib>

#include "../batch/table.hpp"
#include "../core/alignment.hpp"
#include "batch_entry.hpp"
#include "elements.hpp"
#include "entry.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;
using namespace quatcalc::capi::batch_entry;

namespace {

Args& check_nonzero(Args& a, const double* v, const char* name) {
    if (a && load3(v).isZero(0.0))
        a.fail_with(QC_ERR_ZERO_AXIS, "argument '%s' is the zero vector", name);
    return a;
}

qc_status between_one(Args& g, const double* a, const double* b, double* q) {
    g.ptr(a, "a").ptr(b, "b").ptr(q, "q").finite(a, 3, "a").finite(b, 3, "b");
    check_nonzero(check_nonzero(g, a, "a"), b, "b");
    if (!g) return g.status;
    return g.commit(Out(q, alignment::shortest_arc(load3(a), load3(b))));
}

}  // namespace

extern "C" {

QC_API qc_status qc_rotation_between_vectors(const double a[3], const double b[3], double q[4]) {
    return entry(__func__, [&](Args& g) { return between_one(g, a, b, q); });
}

QC_API qc_status qc_rotation_between_vectors_n(size_t n, const double* a, const double* b,
                                               double* q, size_t* first_bad, size_t* n_bad) {
    const char* const fn = __func__;
    return guard(fn, [&] {
        return for_each_element(fn, n, first_bad, n_bad,
                                {in_n(a, "a", 3), in_n(b, "b", 3), out_n(q, "q", 4)},
                                [&](size_t i) {
                                    Args g(fn);
                                    return between_one(g, a + 3 * i, b + 3 * i, q + 4 * i);
                                });
    });
}

QC_API qc_status qc_align_vectors(size_t n, const double* a, const double* b, const double* w,
                                  double q[4], double* loss, double cov[9], int32_t* unique,
                                  size_t* first_bad, size_t* n_bad) {
    const char* const fn = __func__;
    return guard(fn, [&] {
        const batch::Kernels& K = batch::active();
        const std::initializer_list<Span> arrays = {in_n(a, "a", 3),
                                                    in_n(b, "b", 3),
                                                    in_n(w, "w", 1),
                                                    out_1(q, "q", 4),
                                                    opt_out_1(loss, "loss", 1),
                                                    opt_out_1(cov, "cov", 9)};
        qc_status st;
        if (!precheck(fn, n, first_bad, n_bad, arrays, &st) &&
            !overlapping(fn, n, first_bad, n_bad, arrays, &st))
            // whole blocks the kernel accepts pass every check below
            st = run_blocks(
                fn, n, first_bad, n_bad, K.align_ok_n != nullptr, K.width,
                [&](size_t i) { return K.align_ok_n(i, n, a, b, w); },
                [&](size_t i) {
                    Args g(fn);
                    g.finite(a + 3 * i, 3, "a").finite(b + 3 * i, 3, "b").finite(w[i], "w");
                    if (g && w[i] < 0.0)
                        g.fail_with(QC_ERR_INVALID_ARGUMENT, "argument 'w' = %.17g is negative",
                                    w[i]);
                    return g.status;
                });
        if (st != QC_OK) return st;
        Args g(fn);
        if (n == 0) return g.fail_with(QC_ERR_TOO_FEW_SAMPLES, "no pairs (n = 0)").status;
        // the kernel's blocks while every scale is a normal power of two (then the product
        // by it is the core's ldexp)
        auto blocks = [&](size_t i, int ea, int eb, int ew, alignment::ProfileSums& S) {
            const int e = std::max(std::abs(ea), std::max(std::abs(eb), std::abs(ew)));
            if (K.profile_n == nullptr || e > 1000) return i;
            const double scale[3] = {std::ldexp(1.0, -ea), std::ldexp(1.0, -eb),
                                     std::ldexp(1.0, -ew)};
            return K.profile_n(i, n, a, b, w, scale, &S.hi[0][0], &S.lo[0][0], &S.effective,
                               &S.last);
        };
        const alignment::WahbaResult r = alignment::wahba(n, a, b, w, loss != nullptr, blocks);
        if (r.effective == 0)
            return g
                .fail_with(QC_ERR_TOO_FEW_SAMPLES,
                           "no pair with a positive weight and two non-zero vectors")
                .status;
        if (cov != nullptr && !r.unique)
            return g
                .fail_with(QC_ERR_DOMAIN,
                           "the set is degenerate (%s): the rotation about its direction is "
                           "free, so the covariance is infinite",
                           r.effective == 1 ? "a single pair" : "collinear")
                .status;
        const qc_status cs = g.commit(Out(q, r.q), Out(loss, r.loss), Out(cov, r.cov));
        if (cs == QC_OK && unique != nullptr) *unique = r.unique ? 1 : 0;
        return cs;
    });
}

}  // extern "C"
