// SPDX-License-Identifier: MIT
// extern "C" entry points of rotations from vectors (header section ALIGNMENT): the shortest arc
// and Wahba's problem. Check, convert, call src/core/alignment.hpp.
#include <cmath>

#include "../core/alignment.hpp"
#include "elements.hpp"
#include "guard.hpp"

using namespace quatcalc;
using namespace quatcalc::capi;

namespace {

inline Vec3 load3(const double* p) {
    return Vec3(p[0], p[1], p[2]);
}

qc_status between_one(const char* fn, const double* a, const double* b, double* q) {
    Args g(fn);
    g.ptr(a, "a").ptr(b, "b").ptr(q, "q").finite(a, 3, "a").finite(b, 3, "b");
    if (!g) return g.status;
    const Vec3 u = load3(a), v = load3(b);
    if (u.isZero(0.0))
        return g.fail_with(QC_ERR_ZERO_AXIS, "argument 'a' is the zero vector").status;
    if (v.isZero(0.0))
        return g.fail_with(QC_ERR_ZERO_AXIS, "argument 'b' is the zero vector").status;
    return g.store(alignment::shortest_arc(u, v), q);
}

// The exponent e with 2^(e-1) <= m < 2^e (0 for m = 0).
int exponent_of(double m) {
    int e = 0;
    if (m > 0.0) std::frexp(m, &e);
    return e;
}

}  // namespace

extern "C" {

QC_API qc_status qc_rotation_between_vectors(const double a[3], const double b[3], double q[4]) {
    static const char* const fn = "qc_rotation_between_vectors";
    return guard(fn, [&] { return between_one(fn, a, b, q); });
}

QC_API qc_status qc_rotation_between_vectors_n(size_t n, const double* a, const double* b,
                                               double* q, size_t* first_bad, size_t* n_bad) {
    static const char* const fn = "qc_rotation_between_vectors_n";
    return guard(fn, [&] {
        return for_each_element(
            fn, n, first_bad, n_bad, {{a, "a"}, {b, "b"}, {q, "q"}},
            [&](size_t i) { return between_one(fn, a + 3 * i, b + 3 * i, q + 4 * i); });
    });
}

QC_API qc_status qc_align_vectors(size_t n, const double* a, const double* b, const double* w,
                                  double q[4], double* loss, double cov[9], int32_t* unique,
                                  size_t* first_bad, size_t* n_bad) {
    static const char* const fn = "qc_align_vectors";
    return guard(fn, [&] {
        const qc_status st = for_each_element(
            fn, n, first_bad, n_bad, {{a, "a"}, {b, "b"}, {w, "w"}, {q, "q"}}, [&](size_t i) {
                Args g(fn);
                g.finite(a + 3 * i, 3, "a").finite(b + 3 * i, 3, "b").finite(w[i], "w");
                if (g && w[i] < 0.0)
                    g.fail_with(QC_ERR_INVALID_ARGUMENT, "argument 'w' = %.17g is negative", w[i]);
                return g.status;
            });
        if (st != QC_OK) return st;
        Args g(fn);
        if (n == 0) return g.fail_with(QC_ERR_TOO_FEW_SAMPLES, "no pairs (n = 0)").status;
        // Common power-of-two scales (exact) of the a_i, the b_i and the weights: the rotation
        // does not depend on them, and B's products neither overflow nor underflow.
        double wmax = 0.0, amax = 0.0, bmax = 0.0;
        for (size_t i = 0; i < n; ++i) {
            if (!(w[i] > 0.0)) continue;
            wmax = w[i] > wmax ? w[i] : wmax;
            const double ma = max_abs(a + 3 * i, 3), mb = max_abs(b + 3 * i, 3);
            amax = ma > amax ? ma : amax;
            bmax = mb > bmax ? mb : bmax;
        }
        const int ea = exponent_of(amax), eb = exponent_of(bmax), ew = exponent_of(wmax);
        alignment::Profile P;
        for (size_t i = 0; i < n; ++i) {
            if (!(w[i] > 0.0)) continue;
            const Vec3 ai(std::ldexp(a[3 * i], -ea), std::ldexp(a[3 * i + 1], -ea),
                          std::ldexp(a[3 * i + 2], -ea));
            const Vec3 bi(std::ldexp(b[3 * i], -eb), std::ldexp(b[3 * i + 1], -eb),
                          std::ldexp(b[3 * i + 2], -eb));
            alignment::accumulate(P, i, std::ldexp(w[i], -ew), ai, bi);
        }
        if (P.effective == 0)
            return g
                .fail_with(QC_ERR_TOO_FEW_SAMPLES,
                           "no pair with a positive weight and two non-zero vectors")
                .status;
        const alignment::WahbaResult r = alignment::solve(P, a, b);
        if (cov != nullptr && !r.unique)
            return g
                .fail_with(QC_ERR_DOMAIN,
                           "the set is degenerate (%s): the rotation about its direction is "
                           "free, so the covariance is infinite",
                           P.effective == 1 ? "a single pair" : "collinear")
                .status;
        double L = 0.0;
        if (loss != nullptr) {
            L = alignment::loss(n, a, b, w, r.q);
            if (!std::isfinite(L)) return g.fail_with(QC_ERR_OVERFLOW, "the loss overflows").status;
        }
        Mat3 C = Mat3::Zero();
        if (cov != nullptr) {
            for (int k = 0; k < 9; ++k) C.data()[k] = std::ldexp(r.cov.data()[k], -(ea + eb + ew));
            if (!all_finite(C.data(), 9))
                return g.fail_with(QC_ERR_OVERFLOW, "the covariance is not representable").status;
        }
        if (g.store(r.q, q) != QC_OK) return g.status;
        if (loss != nullptr) *loss = L;
        if (cov != nullptr) g.store(C, cov);
        if (unique != nullptr) *unique = r.unique ? 1 : 0;
        return QC_OK;
    });
}

}  // extern "C"
