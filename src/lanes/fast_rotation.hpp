// SPDX-License-Identifier: MIT
// The fast tier's rotations from matrices in lanes (qc_fast_from_matrix): the accurate tier's
// method (rotation.hpp: Shepperd's column of M, corrected to first order for the defect
// E = R^T R - I, power iteration beyond kMatrixFirstOrder) in plain double arithmetic, so that
// every traits gives the same bits for every input.
#pragma once

#include "rotation.hpp"

namespace quatcalc {
namespace lanes {

// E = R^T R - I plainly, upper triangle as gram_defect: within ~1.5 u of E (absolute).
template <class T>
inline void fast_gram_defect(const typename T::V* R, typename T::V* e) {
    int n = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j) {
            const typename T::V s = (R[i] * R[j] + R[3 + i] * R[3 + j]) + R[6 + i] * R[6 + j];
            e[n++] = i == j ? s - T::set1(1.0) : s;
        }
}

// c / |c| by one reciprocal.
template <class T>
inline void fast_unit4(const typename T::V* c, typename T::V* q) {
    const typename T::V r = T::set1(1.0) / plain_norm<T, 4>(c);
    for (int i = 0; i < 4; ++i) q[i] = c[i] * r;
}

// The quaternion (canonical, unit to a few u) of the rotation nearest to R, given
// e = fast_gram_defect(R) with max |E| <= kRotationMatrixTolerance: Shepperd's column of
// M(R - R E/2) normalised; where max |E| > kMatrixFirstOrder two power-iteration steps on M(R)
// follow (from the corrected estimate, whose error is O(E^2), two steps leave rounding only).
template <class T>
inline void fast_nearest_rotation(const typename T::V* R, const typename T::V* e,
                                  typename T::V* q) {
    using V = typename T::V;
    const V h = T::set1(0.5), one = T::set1(1.0);
    const V E[9] = {e[0], e[1], e[2], e[1], e[3], e[4], e[2], e[4], e[5]};
    V Y[9], d[4], o[6];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            Y[3 * i + j] = R[3 * i + j] - h * ((R[3 * i] * E[j] + R[3 * i + 1] * E[3 + j]) +
                                               R[3 * i + 2] * E[6 + j]);
    matrix_m_linear<T>(Y, d, o);
    for (int i = 0; i < 4; ++i) d[i] = one + d[i];
    // column k of the largest diagonal (the first of equal ones)
    V c[4], best = d[0];
    for (int i = 0; i < 4; ++i) c[i] = m_entry<T>(d, o, i, 0);
    for (int k = 1; k < 4; ++k) {
        const typename T::M take = T::gt(d[k], best);
        best = T::select(take, d[k], best);
        for (int i = 0; i < 4; ++i) c[i] = T::select(take, m_entry<T>(d, o, i, k), c[i]);
    }
    fast_unit4<T>(c, q);
    const typename T::M more = T::gt(max_abs<T, 6>(e), T::set1(kMatrixFirstOrder));
    if (T::any(more)) {
        matrix_m_linear<T>(R, d, o);
        for (int i = 0; i < 4; ++i) d[i] = one + d[i];
        for (int it = 0; it < 2; ++it) {
            V t[4], s[4];
            for (int i = 0; i < 4; ++i)
                t[i] = ((m_entry<T>(d, o, i, 0) * q[0] + m_entry<T>(d, o, i, 1) * q[1]) +
                        m_entry<T>(d, o, i, 2) * q[2]) +
                       m_entry<T>(d, o, i, 3) * q[3];
            fast_unit4<T>(t, s);
            for (int i = 0; i < 4; ++i) q[i] = T::select(more, s[i], q[i]);
        }
    }
    const typename T::M flip = canonical_flip<T>(q[0], q[1], q[2], q[3]);
    for (int i = 0; i < 4; ++i) q[i] = T::select(flip, -q[i], q[i]);
}

// qc_fast_from_matrix per lane: the lanes that pass the check with the plain E (a non-finite
// entry makes E non-finite and fails it), and their quaternion.
template <class T>
inline typename T::M fast_from_matrix_checked(const typename T::V* R, typename T::V* q) {
    typename T::V e[6];
    fast_gram_defect<T>(R, e);
    const typename T::M ok = rotation_matrix_ok<T>(e, det3<T>(R));
    if (!T::all(ok)) return ok;
    fast_nearest_rotation<T>(R, e, q);
    return ok;
}

}  // namespace lanes
}  // namespace quatcalc
