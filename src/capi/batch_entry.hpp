// SPDX-License-Identifier: MIT
// The batch entry points' machinery, shared by both tiers (batch_api.cpp, fast_api.cpp): the
// common argument checks (n = 0, NULL arrays, partial overlap), the failure bookkeeping, and the
// loop that lets a kernel take whole valid blocks and runs the single-element code on the rest.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <initializer_list>

#include "../batch/table.hpp"
#include "elements.hpp"
#include "entry.hpp"

namespace quatcalc {
namespace capi {
namespace batch_entry {

using quatcalc::batch::Kernel;
// Bookkeeping of failing elements: the first one's status and message, and the count.
struct Failures {
    const char* fn;
    std::size_t first = 0, count = 0;
    qc_status status = QC_OK;
    char msg[640];

    explicit Failures(const char* f) : fn(f) { msg[0] = '\0'; }
    [[gnu::cold]] void record(std::size_t i, qc_status st) {
        if (count++ != 0) return;
        first = i;
        status = st;
        // the element's message without its function's name
        std::snprintf(msg, sizeof msg, "%s", last_message_body());
    }
    qc_status finish(std::size_t n, std::size_t* first_bad, std::size_t* n_bad) const {
        if (first_bad != nullptr) *first_bad = count != 0 ? first : n;
        if (n_bad != nullptr) *n_bad = count;
        if (count == 0) return QC_OK;
        return fail(fn, status, "element %zu (first of %zu failing): %s", first, count, msg);
    }
};

// The common argument checks: n = 0 succeeds at once; a NULL array with n > 0 fails before
// anything is computed. Returns true when the call is over (*st says how).
inline bool precheck(const char* fn, std::size_t n, std::size_t* first_bad, std::size_t* n_bad,
                     std::initializer_list<Span> arrays, qc_status* st) {
    *st = QC_OK;
    if (n == 0) {
        if (first_bad != nullptr) *first_bad = 0;
        if (n_bad != nullptr) *n_bad = 0;
        return true;
    }
    Args a(fn);
    for (const Span& p : arrays)
        if (!p.optional) a.ptr(p.p, p.name);
    if (a) return false;
    if (first_bad != nullptr) *first_bad = 0;
    if (n_bad != nullptr) *n_bad = n;
    *st = a.status;
    return true;
}

// Partially overlapping arrays (header: BATCH) fail before any element is computed: an output
// and another array whose byte ranges intersect, unless both are exactly the same memory of
// the same shape (in-place use). Returns true when the call is over (*st says how).
inline bool overlapping(const char* fn, std::size_t n, std::size_t* first_bad, std::size_t* n_bad,
                        std::initializer_list<Span> arrays, qc_status* st) {
    const auto end = [n](const Span& s) {
        const std::uintptr_t b = reinterpret_cast<std::uintptr_t>(s.p);
        const std::size_t m = s.per_n ? n : 1, most = (UINTPTR_MAX - b) / (sizeof(double) * s.k);
        return m >= most ? UINTPTR_MAX : b + m * sizeof(double) * s.k;
    };
    for (const Span* x = arrays.begin(); x != arrays.end(); ++x) {
        for (const Span* y = x + 1; y != arrays.end(); ++y) {
            if ((!x->out && !y->out) || x->p == nullptr || y->p == nullptr) continue;
            const std::uintptr_t xb = reinterpret_cast<std::uintptr_t>(x->p),
                                 yb = reinterpret_cast<std::uintptr_t>(y->p);
            if (xb == yb && x->k == y->k && x->per_n == y->per_n) continue;
            if (xb < end(*y) && yb < end(*x)) {
                if (first_bad != nullptr) *first_bad = 0;
                if (n_bad != nullptr) *n_bad = n;
                *st = fail(fn, QC_ERR_INVALID_ARGUMENT,
                           "arguments '%s' and '%s' overlap partially (an output may only be "
                           "exactly the same memory as an input of the same shape)",
                           x->name, y->name);
                return true;
            }
        }
    }
    return false;
}

// Runs elem(i) -> qc_status for every i in [0, n), letting the kernel (if has_kernel: step(i)
// runs it from i and returns the first index it did not store) take whole valid blocks first;
// the scalar core then does one block of `width` elements and the kernel resumes.
template <class Step, class Elem>
inline qc_status run_blocks(const char* fn, std::size_t n, std::size_t* first_bad,
                            std::size_t* n_bad, bool has_kernel, std::size_t width, Step&& step,
                            Elem&& elem) {
    Failures f(fn);
    std::size_t i = 0;
    while (i < n) {
        if (has_kernel) i = step(i);
        const std::size_t end = has_kernel ? std::min(n, i + width) : n;
        for (; i < end; ++i) {
            const qc_status s = elem(i);
            if (s != QC_OK) f.record(i, s);
        }
    }
    return f.finish(n, first_bad, n_bad);
}

// run_blocks with a Kernel k (may be null) on arrays a, b -> out.
template <class Elem>
inline qc_status run(const char* fn, std::size_t n, std::size_t* first_bad, std::size_t* n_bad,
                     Kernel k, std::size_t width, const double* a, const double* b, double* out,
                     Elem&& elem) {
    return run_blocks(
        fn, n, first_bad, n_bad, k != nullptr, width,
        [&](std::size_t i) { return k(i, n, a, b, out); }, elem);
}

template <class Elem>
inline qc_status run_scalar(const char* fn, std::size_t n, std::size_t* first_bad,
                            std::size_t* n_bad, Elem&& elem) {
    return run(fn, n, first_bad, n_bad, nullptr, 1, nullptr, nullptr, nullptr, elem);
}

// Jacobian pairs need at least one output; fails with Args' message otherwise.
inline bool no_output(const char* fn, const void* a, const void* b, const char* names,
                      qc_status* st, std::size_t n, std::size_t* first_bad, std::size_t* n_bad) {
    Args g(fn);
    g.any_output(a != nullptr || b != nullptr, names);
    if (g) return false;
    if (first_bad != nullptr) *first_bad = 0;
    if (n_bad != nullptr) *n_bad = n;
    *st = g.status;
    return true;
}

// A whole batch entry point whose arrays are all required: under guard, precheck and the
// overlap test of `arrays` (in order; they name the arguments in messages), then run().
template <class Elem>
inline qc_status batch_call(const char* fn, std::size_t n, std::size_t* first_bad,
                            std::size_t* n_bad, std::initializer_list<Span> arrays, Kernel k,
                            std::size_t width, const double* a, const double* b, double* out,
                            Elem&& elem) {
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad, arrays, &st)) return st;
        if (overlapping(fn, n, first_bad, n_bad, arrays, &st)) return st;
        return run(fn, n, first_bad, n_bad, k, width, a, b, out, elem);
    });
}

// The value-and-Jacobian forms qc_<op>_j_n: a (wa per element), b (wb, 0 for unary
// operations), out (wo) required; J1, J2 (9 per element) optional. Whole valid blocks go
// through the kernel k, every other element through elem(i), the single-element qc_<op>_j
// (both tiers).
struct JArg {
    const double* p;
    const char* name;
    std::size_t w;
};
template <class Elem>
inline qc_status jacobian_batch(const char* fn, size_t n, JArg a, JArg b, double* out,
                                const char* nout, std::size_t wo, double* J1, const char* n1,
                                double* J2, const char* n2, quatcalc::batch::JKernel k,
                                std::size_t width, size_t* first_bad, size_t* n_bad, Elem&& elem) {
    return guard(fn, [&] {
        qc_status st;
        const bool unary = b.w == 0;
        if (precheck(fn, n, first_bad, n_bad,
                     {{a.p, a.name}, {unary ? a.p : b.p, unary ? a.name : b.name}, {out, nout}},
                     &st))
            return st;
        if (overlapping(
                fn, n, first_bad, n_bad,
                {in_n(a.p, a.name, a.w), in_n(unary ? nullptr : b.p, b.name, unary ? 1 : b.w),
                 out_n(out, nout, wo), out_n(J1, n1, 9), out_n(J2, n2, 9)},
                &st))
            return st;
        return run_blocks(
            fn, n, first_bad, n_bad, k != nullptr, width,
            [&](std::size_t i) { return k(i, n, a.p, b.p, out, J1, J2); }, elem);
    });
}
// Element i of an optional per-element output (NULL stays NULL): a 3x3 matrix, a 3-vector.
inline double* row9(double* J, std::size_t i) { return J != nullptr ? J + 9 * i : nullptr; }
inline double* row3(double* d, std::size_t i) { return d != nullptr ? d + 3 * i : nullptr; }

// The SLERP batch forms (qc_slerp_n, qc_slerp_n_scalar and the fast tier's): eta an n-array,
// or eta1 for every element (eta null); kernel k (may be null) for whole blocks, single(q1, q2,
// eta, out) for every other element.
template <class Single>
inline qc_status slerp_batch(const char* fn, std::size_t n, const double* q1, const double* q2,
                             const double* eta, double eta1, double* out, std::size_t* first_bad,
                             std::size_t* n_bad, quatcalc::batch::SlerpKernel k, std::size_t width,
                             Single&& single) {
    return guard(fn, [&] {
        qc_status st;
        if (precheck(fn, n, first_bad, n_bad,
                     {{q1, "q1"}, {q2, "q2"}, {eta == nullptr ? &eta1 : eta, "eta"}, {out, "out"}},
                     &st))
            return st;
        if (overlapping(
                fn, n, first_bad, n_bad,
                {in_n(q1, "q1", 4), in_n(q2, "q2", 4), in_n(eta, "eta", 1), out_n(out, "out", 4)},
                &st))
            return st;
        return run_blocks(
            fn, n, first_bad, n_bad, k != nullptr, width,
            [&](std::size_t i) { return k(i, n, q1, q2, eta, eta1, out); },
            [&](std::size_t i) {
                return single(q1 + 4 * i, q2 + 4 * i, eta == nullptr ? eta1 : eta[i], out + 4 * i);
            });
    });
}
// eta NULL with n > 0 in the array forms: an error, not "use the scalar".
inline qc_status null_eta(const char* fn, std::size_t n, std::size_t* first_bad,
                          std::size_t* n_bad) {
    return guard(fn, [&] {
        qc_status st;
        precheck(fn, n, first_bad, n_bad, {{nullptr, "eta"}}, &st);
        return st;
    });
}

}  // namespace batch_entry
}  // namespace capi
}  // namespace quatcalc
