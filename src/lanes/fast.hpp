// SPDX-License-Identifier: MIT
// The fast tier in lanes: the plain-double formulas of the qc_fast_* functions (no compensated
// sums, no exact products). Every operation is an IEEE +, -, *, / or sqrt in a fixed order, so
// the width-1 instance (the single-element functions and the scalar remainder of a batch) and
// the SIMD instances give the same bits for every input, without the range limits of the
// accurate kernels. Quaternions are arrays w, x, y, z of lanes values, vectors x, y, z,
// matrices row-major. Each operation has a *_checked form: the operation and the mask of the
// lanes a kernel may store (the ones whose single-element call succeeds with that value); the
// single-element calls run it first and the argument checks only where it declines.
#pragma once

#include "dd.hpp"
#include "tolerances.hpp"

namespace quatcalc {
namespace lanes {

// Eq. 3 rounded plainly: each component a sum of four products, left to right.
template <class T>
[[gnu::always_inline]] inline void fast_compose(const typename T::V* a, const typename T::V* b,
                                                typename T::V* o) {
    o[0] = ((a[0] * b[0] - a[1] * b[1]) - a[2] * b[2]) - a[3] * b[3];
    o[1] = ((a[0] * b[1] + a[1] * b[0]) + a[2] * b[3]) - a[3] * b[2];
    o[2] = ((a[0] * b[2] + a[2] * b[0]) + a[3] * b[1]) - a[1] * b[3];
    o[3] = ((a[0] * b[3] + a[3] * b[0]) + a[1] * b[2]) - a[2] * b[1];
}

// The rotation a fast function uses for an accepted q: as_rotation's q or q/|q| (the same
// convention as the accurate tier), copied.
template <class T>
[[gnu::always_inline]] inline void fast_rotation(const typename T::V* q, typename T::V* r) {
    for (int i = 0; i < 4; ++i) r[i] = q[i];
    as_rotation<T>(r);
}

// Eq. 16 for r = q or q/|q| from fast_rotation, as the matrix of r/|r|: with n = |r|^2, whose
// defect d = n - 1 is a few u, 1/n = h = 2 - n to O(d^2) (~1e-30; 2 - n is exact), rather than
// taking r as exactly unit (which adds about 2 u to every entry). The diagonal is
// (w^2 + x^2 - y^2 - z^2)/n and its like: every rounding at the magnitude of the result or of
// 1, where 1 - 2 (y^2 + z^2) would round terms of up to 2 near a half turn. Returns |r|^2 in
// sum_squares_plain's order (as_rotation's bits, for fast_as_is) from the same squares.
template <class T>
[[gnu::always_inline]] inline typename T::V fast_matrix(const typename T::V* r, typename T::V* R) {
    using V = typename T::V;
    const V w = r[0], x = r[1], y = r[2], z = r[3];
    const V ww = w * w, xx = x * x, yy = y * y, zz = z * z;
    const V wx2 = ww + xx, yz2 = yy + zz;
    const V h = T::set1(2.0) - (wx2 + yz2), s = h + h;
    const V wx = w * x, wy = w * y, wz = w * z, xy = x * y, xz = x * z, yz = y * z;
    R[0] = (wx2 - yz2) * h;
    R[1] = s * (xy - wz);
    R[2] = s * (xz + wy);
    R[3] = s * (xy + wz);
    R[4] = ((ww + yy) - (xx + zz)) * h;
    R[5] = s * (yz - wx);
    R[6] = s * (xz - wy);
    R[7] = s * (yz + wx);
    R[8] = ((ww + zz) - (xx + yy)) * h;
    return (wx2 + yy) + zz;
}

// The lanes whose q as_rotation keeps as it is, given n = |q|^2 in sum_squares_plain's order:
// the quick forms (*_checked) compute on q directly, without the square root, and leave the
// other lanes (q/|q|, or not a rotation) to the C layer. Also false for a non-finite q.
template <class T>
[[gnu::always_inline]] inline typename T::M fast_as_is(typename T::V n) {
    return T::le(T::abs(n - T::set1(1.0)), T::set1(kSquaredUnitToRounding));
}

// R v (INV: R^T v), each component a dot product of three, left to right.
template <class T, bool INV>
[[gnu::always_inline]] inline void fast_apply(const typename T::V* R, const typename T::V* v,
                                              typename T::V* o) {
    for (int i = 0; i < 3; ++i) {
        const int a = INV ? i : 3 * i, st = INV ? 3 : 1;
        o[i] = (R[a] * v[0] + R[a + st] * v[1]) + R[a + 2 * st] * v[2];
    }
}

// ---- the operations and their kernels' masks -------------------------------------------------
// A non-finite q fails clearly_unit (NaN compares false, inf squares to inf), and a non-finite
// component of v reaches every component of R v: the masks need no finiteness test of inputs.

// qc_fast_compose: the single-element call succeeds exactly when the product is finite (a
// non-finite input reaches every component through a product with each component of the
// other factor).
template <class T>
inline typename T::M fast_compose_checked(const typename T::V* a, const typename T::V* b,
                                          typename T::V* o) {
    fast_compose<T>(a, b, o);
    return finite<T, 4>(o);
}

// qc_fast_between: (a/|a|)^* (b/|b|) for the rotations a and b, as a^* b (1 - e) with
// e = (d_a + d_b)/2, d = |r|^2 - 1 (exact subtraction; O(d^2) dropped): the correction for
// inputs off the unit sphere by their rounding, which would otherwise add up to 2 u. na, nb:
// the squared norms of ra, rb.
template <class T>
[[gnu::always_inline]] inline void fast_between_of(const typename T::V* ra, const typename T::V* rb,
                                                   typename T::V na, typename T::V nb,
                                                   typename T::V* o) {
    using V = typename T::V;
    const V one = T::set1(1.0);
    const V e = ((na - one) + (nb - one)) * T::set1(0.5);
    const V c[4] = {ra[0], -ra[1], -ra[2], -ra[3]};
    fast_compose<T>(c, rb, o);
    for (int i = 0; i < 4; ++i) o[i] = o[i] - o[i] * e;
}
template <class T>
inline void fast_between(const typename T::V* a, const typename T::V* b, typename T::V* o) {
    typename T::V ra[4], rb[4];
    fast_rotation<T>(a, ra);
    fast_rotation<T>(b, rb);
    fast_between_of<T>(ra, rb, sum_squares_plain<T, 4>(ra), sum_squares_plain<T, 4>(rb), o);
}
template <class T>
inline typename T::M fast_between_checked(const typename T::V* a, const typename T::V* b,
                                          typename T::V* o) {
    const typename T::V na = sum_squares_plain<T, 4>(a), nb = sum_squares_plain<T, 4>(b);
    fast_between_of<T>(a, b, na, nb, o);
    return T::mand(fast_as_is<T>(na), fast_as_is<T>(nb));
}

// qc_fast_to_matrix: the full form, for any q the C layer accepts, and the quick form (a
// rotation's matrix is finite: no test of R).
template <class T>
inline void fast_to_matrix(const typename T::V* q, typename T::V* R) {
    typename T::V r[4];
    fast_rotation<T>(q, r);
    fast_matrix<T>(r, R);
}
template <class T>
inline typename T::M fast_to_matrix_checked(const typename T::V* q, typename T::V* R) {
    return fast_as_is<T>(fast_matrix<T>(q, R));
}

// qc_fast_rotate / qc_fast_rotate_inverse: through the matrix, so that the broadcast forms,
// which build it once, give the same bits as the single-element call.
template <class T, bool INV>
inline void fast_rotate(const typename T::V* q, const typename T::V* v, typename T::V* o) {
    typename T::V R[9];
    fast_to_matrix<T>(q, R);
    fast_apply<T, INV>(R, v, o);
}
template <class T, bool INV>
inline typename T::M fast_rotate_checked(const typename T::V* q, const typename T::V* v,
                                         typename T::V* o) {
    typename T::V R[9];
    const typename T::M as_is = fast_to_matrix_checked<T>(q, R);
    fast_apply<T, INV>(R, v, o);
    return T::mand(as_is, finite<T, 3>(o));
}
// The broadcast forms: R from fast_to_matrix of the one q, built before the loop.
template <class T, bool INV>
inline typename T::M fast_apply_checked(const typename T::V* R, const typename T::V* v,
                                        typename T::V* o) {
    fast_apply<T, INV>(R, v, o);
    return finite<T, 3>(o);
}

// qc_fast_normalize: q times 1/|q| (one division instead of four), by the plain norm in the
// direct range of norms (the C layer computes other lanes another way).
template <class T>
inline typename T::M fast_normalize_direct(const typename T::V* q) {
    const typename T::V m = max_abs<T, 4>(q);
    return T::mand(T::gt(m, T::set1(kDirectMin)), T::lt(m, T::set1(kDirectMax)));
}
template <class T>
inline void fast_normalize(const typename T::V* q, typename T::V* o) {
    const typename T::V r = T::set1(1.0) / plain_norm<T, 4>(q);
    for (int i = 0; i < 4; ++i) o[i] = q[i] * r;
}
template <class T>
inline typename T::M fast_normalize_checked(const typename T::V* q, typename T::V* o) {
    const typename T::M ok = T::mand(finite<T, 4>(q), fast_normalize_direct<T>(q));
    // lanes outside the direct range (left to the C layer) compute on [1, 0, 0, 0]: no square
    // overflows and no 1/0 is formed
    typename T::V s[4];
    s[0] = T::select(ok, q[0], T::set1(1.0));
    for (int i = 1; i < 4; ++i) s[i] = T::select(ok, q[i], T::set1(0.0));
    fast_normalize<T>(s, o);
    return ok;
}

}  // namespace lanes
}  // namespace quatcalc
