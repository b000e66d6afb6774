// SPDX-License-Identifier: MIT
// The fast tier's value-and-Jacobian forms (qc_fast_compose_j, qc_fast_rotate_j) in lanes: the
// Jacobians of eq. 74-75 and of R(q) v as the accurate qc_compose_j / qc_rotate_j define them,
// from the plain-double value and matrix of fast.hpp (IEEE operations in a fixed order: the same
// bits at every width). Each has a quick form (*_checked: the value, both Jacobians and the
// lanes a kernel may store, those whose single-element call succeeds with these values) and a
// full form for any input the C layer accepts.
#pragma once

#include "fast.hpp"

namespace quatcalc {
namespace lanes {

// q1 q2 of rotations (used as they are): J_q1 = R(b)^T (eq. 74; fast_matrix, transposed),
// J_q2 = I (eq. 75). Returns the squared norms' fast_as_is mask.
template <class T>
inline typename T::M fast_compose_j_checked(const typename T::V* a, const typename T::V* b,
                                            typename T::V* o, typename T::V* J1,
                                            typename T::V* J2) {
    using V = typename T::V;
    V R[9];
    fast_compose<T>(a, b, o);
    const typename T::M as_is =
        T::mand(fast_as_is<T>(sum_squares_plain<T, 4>(a)), fast_as_is<T>(fast_matrix<T>(b, R)));
    const V zero = T::set1(0.0), one = T::set1(1.0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            J1[3 * j + i] = R[3 * i + j];
            J2[3 * i + j] = i == j ? one : zero;
        }
    return as_is;
}
// The full form: of the rotations as_rotation(a), as_rotation(b) (q or q/|q|, as the accurate
// qc_compose_j takes them).
template <class T>
inline void fast_compose_j(const typename T::V* a, const typename T::V* b, typename T::V* o,
                           typename T::V* J1, typename T::V* J2) {
    typename T::V ra[4], rb[4];
    fast_rotation<T>(a, ra);
    fast_rotation<T>(b, rb);
    fast_compose_j_checked<T>(ra, rb, o, J1, J2);
}

// R v with J_q = -R [v x], J_v = R for R = fast_matrix of q (the value is fast_rotate's). Row i
// of -R [v x] is (R_i2 v_y - R_i1 v_z, R_i0 v_z - R_i2 v_x, R_i1 v_x - R_i0 v_y), two products
// and one difference per entry. A huge v may overflow the value or J_q: those lanes are left
// to the C layer (QC_ERR_OVERFLOW).
template <class T>
inline typename T::M fast_rotate_j_checked(const typename T::V* q, const typename T::V* v,
                                           typename T::V* o, typename T::V* Jq, typename T::V* Jv) {
    const typename T::M as_is = fast_to_matrix_checked<T>(q, Jv);
    fast_apply<T, false>(Jv, v, o);
    for (int i = 0; i < 3; ++i) {
        const typename T::V* r = Jv + 3 * i;
        Jq[3 * i] = r[2] * v[1] - r[1] * v[2];
        Jq[3 * i + 1] = r[0] * v[2] - r[2] * v[0];
        Jq[3 * i + 2] = r[1] * v[0] - r[0] * v[1];
    }
    return T::mand(as_is, T::mand(finite<T, 3>(o), finite<T, 9>(Jq)));
}
// The full form: of the rotation as_rotation(q).
template <class T>
inline void fast_rotate_j(const typename T::V* q, const typename T::V* v, typename T::V* o,
                          typename T::V* Jq, typename T::V* Jv) {
    typename T::V r[4];
    fast_rotation<T>(q, r);
    fast_rotate_j_checked<T>(r, v, o, Jq, Jv);
}

}  // namespace lanes
}  // namespace quatcalc
