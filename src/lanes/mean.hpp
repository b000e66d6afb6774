// SPDX-License-Identifier: MIT
// The chordal mean's scatter matrix M = sum w_i q_i q_i^T/|q_i|^2 in lanes (docs/mean.md), and
// the per-element check of both means. The scalar core (src/core/mean.hpp) and the batch
// kernels (src/batch/rodrigues_blocks.hpp) run the same sums in the same order.
#pragma once

#include <cfloat>

#include "dd.hpp"
#include "tolerances.hpp"

namespace quatcalc {
namespace lanes {

// M's upper triangle row by row (00 01 02 03 11 12 13 22 23 33), each entry in
// kReductionLanes interleaved partial sums (dd.hpp).
constexpr int kScatterEntries = 10;

// Adds element q (weight w, wm the largest weight) to the partial sums acc: s = (w/wm)/|q|^2,
// acc_jk += s (q_j q_k). A weight 0 adds zeros (+0 or -0 to a sum that starts at +0: no
// change), the same as leaving the element out.
template <class T>
inline void scatter_add(const typename T::V* q, typename T::V w, typename T::V wm,
                        typename T::V* acc) {
    using V = typename T::V;
    const V s = (w / wm) / sum_squares_plain<T, 4>(q);
    int k = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = i; j < 4; ++j, ++k) acc[k] = acc[k] + s * (q[i] * q[j]);
}

// An element both means accept without the C layer's full checks: q clearly unit (so finite
// and within the unit tolerance) and w finite and >= 0 (false for NaN).
template <class T>
inline typename T::M mean_element_ok(const typename T::V* q, typename T::V w) {
    return T::mand(clearly_unit<T>(q), T::mand(T::ge(w, T::set1(0.0)), T::le(w, T::set1(DBL_MAX))));
}

}  // namespace lanes
}  // namespace quatcalc
