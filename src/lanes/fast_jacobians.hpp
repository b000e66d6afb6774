// SPDX-License-Identifier: MIT
// The fast tier's value-and-Jacobian forms (qc_fast_compose_j, qc_fast_rotate_j,
// qc_fast_boxplus_j, qc_fast_boxminus_j) in lanes: the Jacobians of eq. 74-75, of R(q) v and of
// eq. 32-33 as the accurate qc_<op>_j define them, from the plain-double values and matrices of
// fast.hpp and fast_circle.hpp (IEEE operations in a fixed order: the same bits at every width).
// Each has a quick form (*_checked: the value, both Jacobians and the lanes a kernel may store,
// those whose single-element call succeeds with these values) and a full form for any input the C
// layer accepts.
#pragma once

#include "fast.hpp"
#include "fast_circle.hpp"
#include "jacobians.hpp"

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

// ---- (+) and (-) (eq. 32-33): J_r and J_r^-1 from the value's own trigonometry -------------
// J = diag I + c v v^T + p [v x] (jacobians.hpp's so3_series_matrix, each entry rounded about
// once) with coefficients in plain double. J_r (p = -a, c = b): a = (1 - cos t)/t^2 =
// sinc(h)^2 / 2 with h = t/2 (no cancellation at any t) and sin(t)/t = sinc(h) cos h, from
// Exp's fast_sin_cos of h; b = (t - sin t)/t^3 by jacobians.hpp's series below kDiagSwitch (the
// closed form cancels there), (1 - sin(t)/t)/t^2 beyond, the diagonal 1 - b t^2 or sin(t)/t.
// J_r^-1 (p = 1/2): c by jacobians.hpp's series (all terms positive, t <= pi: ~1 u), the
// diagonal 1 - c t^2 below kDiagSwitch and (t/2) cot(t/2) = k w / 2 beyond, from the Log's
// k = t/|qv| and w (cot(t/2) = w/|qv|): it tends to 0 at pi, where 1 - c t^2 would cancel.
static_assert(kFastSquareMin >= kProductMin, "so3_series_matrix takes 0 or >= kProductMin");

template <class T>
inline void fast_right_jacobian(const FastExpParts<T>& e, typename T::V* J) {
    using V = typename T::V;
    using L = Lane<T>;
    const V zero = T::set1(0.0), one = T::set1(1.0), t2 = e.t2;
    const V st = e.f.sinc * e.f.cos;
    const typename T::M series = T::lt(t2, T::set1(kDiagSwitch * kDiagSwitch));
    const typename T::M small = T::lt(t2, T::set1(kSmallSeries * kSmallSeries));
    const V b = choose<T, L>(
                    series, T::mnot(series),
                    [&] {
                        // (lanes of the closed form take 0: the series' powers would overflow)
                        const V z = T::select(series, t2, zero);
                        return choose<T, L>(
                            small, T::mand(series, T::mnot(small)),
                            [&] { return L{horner<T>(kExpSeriesB, 6, z)}; },
                            [&] { return L{horner<T>(kExpSeriesB, 12, z)}; });
                    },
                    [&] { return L{(one - st) / T::select(series, one, t2)}; })
                    .x;
    const V a = T::set1(0.5) * (e.f.sinc * e.f.sinc);
    so3_series_matrix<T>(
        e.v, SeriesCoefficients<T>{-a, b, T::select(series, one - b * t2, st), zero}, J);
}

// J_r^-1(d) for d = Log of a quaternion with parts g (|d| <= pi).
template <class T>
inline void fast_right_jacobian_inverse(const typename T::V* d, const FastLogParts<T>& g,
                                        typename T::V* J) {
    using V = typename T::V;
    using L = Lane<T>;
    const V zero = T::set1(0.0), one = T::set1(1.0);
    V x[3];
    fast_drop_tiny<T>(d, x);
    const V t2 = sum_squares_plain<T, 3>(x);
    const typename T::M small = T::lt(t2, T::set1(kSmallSeries * kSmallSeries));
    const V c = choose<T, L>(
                    small, T::mnot(small), [&] { return L{horner<T>(kLogSeries, 7, t2)}; },
                    [&] { return L{horner<T>(kLogSeries, 28, t2)}; })
                    .x;
    const typename T::M near = T::lt(t2, T::set1(kDiagSwitch * kDiagSwitch));
    const V diag = T::select(near, one - c * t2, T::set1(0.5) * (g.k * g.w));
    so3_series_matrix<T>(x, SeriesCoefficients<T>{T::set1(0.5), c, diag, zero}, J);
}

// q (+) v with J_q = R(Exp v)^T (fast_matrix of Exp v), J_v = J_r(v); the value is
// fast_boxplus's. The full form for max |v_i| < kTrigMax, the quick form for the lanes of
// fast_boxplus_ok.
template <class T>
inline void fast_boxplus_j(const typename T::V* q, const typename T::V* v, typename T::V* o,
                           typename T::V* Jq, typename T::V* Jv) {
    typename T::V e[4], R[9];
    const FastExpParts<T> x = fast_boxplus_parts<T>(q, v, o, e);
    fast_matrix<T>(e, R);
    transpose3<T>(R, Jq);
    fast_right_jacobian<T>(x, Jv);
}
template <class T>
inline typename T::M fast_boxplus_j_checked(const typename T::V* q, const typename T::V* v,
                                            typename T::V* o, typename T::V* Jq,
                                            typename T::V* Jv) {
    const typename T::M ok = fast_boxplus_ok<T>(q, v);
    if (!T::all(ok)) return ok;
    fast_boxplus_j<T>(q, v, o, Jq, Jv);
    return ok;
}

// d = q (-) p with J_q = J_r^-1(d), J_p = -J_r^-1(d)^T; the value is fast_boxminus's. The full
// form for any accepted q, p; the quick form for clearly unit ones.
template <class T>
inline void fast_boxminus_j(const typename T::V* q, const typename T::V* p, typename T::V* o,
                            typename T::V* Jq, typename T::V* Jp) {
    fast_right_jacobian_inverse<T>(o, fast_boxminus_parts<T>(q, p, o), Jq);
    transpose3<T>(Jq, Jp, true);
}
template <class T>
inline typename T::M fast_boxminus_j_checked(const typename T::V* q, const typename T::V* p,
                                             typename T::V* o, typename T::V* Jq,
                                             typename T::V* Jp) {
    const typename T::M ok = T::mand(clearly_unit<T>(q), clearly_unit<T>(p));
    if (!T::all(ok)) return ok;
    fast_boxminus_j<T>(q, p, o, Jq, Jp);
    return ok;
}

}  // namespace lanes
}  // namespace quatcalc
