// SPDX-License-Identifier: MIT
// Wahba's profile B = sum w_i b_i a_i^T in lanes (docs/alignment.md), and the element check of
// qc_align_vectors. The scalar core (src/core/alignment.hpp) and the batch kernels
// (src/batch/rodrigues_blocks.hpp) run the same sums in the same order: each entry in
// double-double, kReductionLanes interleaved partial sums (dd.hpp).
#pragma once

#include <cfloat>

#include "dd.hpp"
#include "tolerances.hpp"

namespace quatcalc {
namespace lanes {

// The exact products of profile_add agree in every traits while each factor is 0 or at least
// this in magnitude (w b_r >= 2^-600, w b_r a_c >= 2^-900: no product or error term below
// 2^-969); the scaled data are below 1.
constexpr double kProfileMin = 0x1p-300;

// Every x_i is 0 or at least m in magnitude.
template <class T, int N>
inline typename T::M zero_or_at_least(const typename T::V* x, double m) {
    const typename T::V zero = T::set1(0.0), bound = T::set1(m);
    typename T::M ok = T::mor(T::eq(x[0], zero), T::ge(T::abs(x[0]), bound));
    for (int i = 1; i < N; ++i)
        ok = T::mand(ok, T::mor(T::eq(x[i], zero), T::ge(T::abs(x[i]), bound)));
    return ok;
}

// Adds pair (a, b) with weight w (scaled data; w = 0 for a pair that does not count) to the
// partial sums B (row-major, 9 entries): B_rc += (w b_r) a_c with w b_r an exact product and
// its product with a_c exact but for wb.lo a_c (O(u^2) relative).
template <class T>
inline void profile_add(const typename T::V* a, const typename T::V* b, typename T::V w,
                        DDv<T>* B) {
    for (int r = 0; r < 3; ++r) {
        const DDv<T> wb = two_prod<T>(w, b[r]);
        for (int c = 0; c < 3; ++c) {
            const DDv<T> t = two_prod<T>(wb.hi, a[c]);
            B[3 * r + c] = dd_add<T>(B[3 * r + c], DDv<T>{t.hi, t.lo + wb.lo * a[c]});
        }
    }
}

// Whether a pair (scaled) counts: w > 0, a and b non-zero. A pair that does not is set to zeros
// (profile_add's products of it are then exact zeros in every traits, whatever its vectors).
template <class T>
inline typename T::M profile_keep(typename T::V* a, typename T::V* b, typename T::V& w) {
    const typename T::V zero = T::set1(0.0);
    const typename T::M counts = T::mand(
        T::gt(w, zero), T::mand(T::gt(max_abs<T, 3>(a), zero), T::gt(max_abs<T, 3>(b), zero)));
    for (int k = 0; k < 3; ++k) {
        a[k] = T::select(counts, a[k], zero);
        b[k] = T::select(counts, b[k], zero);
    }
    w = T::select(counts, w, zero);
    return counts;
}

// Lanes a kernel adds as the core does: every factor of profile_add 0 or >= kProfileMin (after
// profile_keep: a pair that does not count is all zeros).
template <class T>
inline typename T::M profile_exact(const typename T::V* a, const typename T::V* b,
                                   typename T::V w) {
    const typename T::V zero = T::set1(0.0);
    const typename T::M none = T::eq(w, zero);
    typename T::M ok = T::ge(w, T::set1(kProfileMin));
    ok = T::mand(ok, zero_or_at_least<T, 3>(a, kProfileMin));
    ok = T::mand(ok, zero_or_at_least<T, 3>(b, kProfileMin));
    return T::mor(none, ok);
}

// An element qc_align_vectors accepts without the C layer's full checks: a and b finite, w
// finite and >= 0 (false for NaN).
template <class T>
inline typename T::M align_element_ok(const typename T::V* a, const typename T::V* b,
                                      typename T::V w) {
    const typename T::M fw = T::mand(T::ge(w, T::set1(0.0)), T::le(w, T::set1(DBL_MAX)));
    return T::mand(fw, T::mand(finite<T, 3>(a), finite<T, 3>(b)));
}

}  // namespace lanes
}  // namespace quatcalc
