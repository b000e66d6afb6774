// SPDX-License-Identifier: MIT
// The element loop of the batch API (batch_api.cpp's precheck, failure bookkeeping and message)
// for batch forms and array functions defined in other files: n = 0 succeeds at once, a NULL
// array with n > 0 fails before any element (*first_bad = 0, *n_bad = n), otherwise elem(i)
// runs for every i and the first failing element's status and message are reported with the
// failure count (header, batch section).
#pragma once

#include <cstddef>
#include <initializer_list>
#include <type_traits>
#include <utility>

#include "quatcalc.h"

namespace quatcalc {
namespace capi {

using ElementFn = qc_status (*)(void* ctx, std::size_t i);

// Defined in batch_api.cpp, next to the machinery it shares.
qc_status run_elements(const char* fn, std::size_t n, std::size_t* first_bad, std::size_t* n_bad,
                       std::initializer_list<std::pair<const void*, const char*>> arrays,
                       ElementFn elem, void* ctx);

// run_elements with a callable elem(i) -> qc_status.
template <class F>
inline qc_status for_each_element(const char* fn, std::size_t n, std::size_t* first_bad,
                                  std::size_t* n_bad,
                                  std::initializer_list<std::pair<const void*, const char*>> arrays,
                                  F&& elem) {
    using Fn = typename std::remove_reference<F>::type;
    return run_elements(
        fn, n, first_bad, n_bad, arrays,
        [](void* c, std::size_t i) { return (*static_cast<Fn*>(c))(i); },
        const_cast<void*>(static_cast<const void*>(&elem)));
}

}  // namespace capi
}  // namespace quatcalc
