// SPDX-License-Identifier: MIT
// The element loop of the batch API (batch_api.cpp's checks, failure bookkeeping and message)
// for batch forms and array functions defined in other files: n = 0 succeeds at once, a NULL
// array with n > 0 or an output overlapping another array partially fails before any element
// (*first_bad = 0, *n_bad = n), otherwise elem(i) runs for every i and the first failing
// element's status and message are reported with the failure count (header, batch section).
#pragma once

#include <cstddef>
#include <initializer_list>
#include <type_traits>

#include "entry.hpp"
#include "quatcalc.h"

namespace quatcalc {
namespace capi {

// An array argument of a function over n elements: k doubles, per element (n k in all) when
// per_n; out when the function writes it; optional when NULL is allowed (not wanted).
struct Span {
    const void* p;
    const char* name;
    std::size_t k = 0;
    bool per_n = false, out = false, optional = false;
};
inline Span in_n(const void* p, const char* name, std::size_t k) {
    return {p, name, k, true, false, false};
}
inline Span in_1(const void* p, const char* name, std::size_t k) {
    return {p, name, k, false, false, false};
}
inline Span out_n(const void* p, const char* name, std::size_t k) {
    return {p, name, k, true, true, false};
}
inline Span out_1(const void* p, const char* name, std::size_t k) {
    return {p, name, k, false, true, false};
}
inline Span opt_out_1(const void* p, const char* name, std::size_t k) {
    return {p, name, k, false, true, true};
}

using ElementFn = qc_status (*)(void* ctx, std::size_t i);

// Defined in batch_api.cpp, next to the machinery it shares.
qc_status run_elements(const char* fn, std::size_t n, std::size_t* first_bad, std::size_t* n_bad,
                       std::initializer_list<Span> arrays, ElementFn elem, void* ctx);

// run_elements with a callable elem(i) -> qc_status.
template <class F>
inline qc_status for_each_element(const char* fn, std::size_t n, std::size_t* first_bad,
                                  std::size_t* n_bad, std::initializer_list<Span> arrays,
                                  F&& elem) {
    using Fn = typename std::remove_reference<F>::type;
    return run_elements(
        fn, n, first_bad, n_bad, arrays,
        [](void* c, std::size_t i) { return (*static_cast<Fn*>(c))(i); },
        const_cast<void*>(static_cast<const void*>(&elem)));
}

// The batch form qc_<op>_n of a single-element body one(Args&, x, y) from input x (kx doubles
// per element) to output y (ky doubles per element).
template <class One>
inline qc_status over_elements(const char* fn, std::size_t n, const double* x, const char* nx,
                               std::size_t kx, double* y, const char* ny, std::size_t ky,
                               std::size_t* first_bad, std::size_t* n_bad, One one) {
    return guard(fn, [&] {
        return for_each_element(fn, n, first_bad, n_bad, {in_n(x, nx, kx), out_n(y, ny, ky)},
                                [&](std::size_t i) {
                                    Args a(fn);
                                    return one(a, x + kx * i, y + ky * i);
                                });
    });
}

}  // namespace capi
}  // namespace quatcalc
