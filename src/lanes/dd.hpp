// SPDX-License-Identifier: MIT
// The double-double vocabulary: error-free transformations and sums, products, quotients and
// square roots of unevaluated pairs hi + lo, in the lanes of a traits class T (traits.hpp).
// Exact only as long as the products are (factors below 2^995, products not below 2^-969) and
// evaluated without FP contraction and without -ffast-math.
#pragma once

#include "traits.hpp"

namespace quatcalc {
namespace lanes {

// A double-double hi + lo (|lo| <= ulp(hi)/2 after normalisation) in lanes of T.
template <class T>
struct DDv {
    typename T::V hi, lo;
    static DDv select(typename T::M m, const DDv& a, const DDv& b) {
        return {T::select(m, a.hi, b.hi), T::select(m, a.lo, b.lo)};
    }
};

// s x for a sign s = +1 or -1 fixed by the caller: exact (the same bits as s * x).
template <class T>
inline typename T::V sgn(int s, typename T::V x) {
    return s > 0 ? x : -x;
}

// s + e = a + b exactly (Knuth).
template <class T>
inline DDv<T> two_sum(typename T::V a, typename T::V b) {
    const typename T::V s = a + b;
    const typename T::V bb = s - a;
    return {s, (a - (s - bb)) + (b - bb)};
}
// s + e = a + b exactly for |a| >= |b| or a == 0 (Dekker).
template <class T>
inline DDv<T> fast_two_sum(typename T::V a, typename T::V b) {
    const typename T::V s = a + b;
    return {s, b - (s - a)};
}
template <class T>
[[gnu::always_inline]] inline DDv<T> two_prod(typename T::V a, typename T::V b) {
    DDv<T> r;
    T::two_prod(a, b, r.hi, r.lo);
    return r;
}
// Double-double sums, error O(u^2) relative to the sum of the magnitudes.
template <class T>
inline DDv<T> dd_add(const DDv<T>& x, const DDv<T>& y) {
    const DDv<T> s = two_sum<T>(x.hi, y.hi);
    return fast_two_sum<T>(s.hi, (s.lo + x.lo) + y.lo);
}
template <class T>
inline DDv<T> dd_add(const DDv<T>& x, typename T::V y) {
    const DDv<T> s = two_sum<T>(x.hi, y);
    return fast_two_sum<T>(s.hi, s.lo + x.lo);
}
template <class T>
inline DDv<T> neg(const DDv<T>& x) {
    return {-x.hi, -x.lo};
}
// x y for double-doubles (x.lo y.lo dropped), not renormalised: relative error O(u^2).
template <class T>
inline DDv<T> mul_dd(const DDv<T>& x, const DDv<T>& y) {
    const DDv<T> p = two_prod<T>(x.hi, y.hi);
    return {p.hi, p.lo + (x.hi * y.lo + x.lo * y.hi)};
}
// c + cl + x for a double x with |x| <= |c|, and c + x for a double-double x with |x.hi| <= |c|
// (c exact), not renormalised.
template <class T>
inline DDv<T> add_const(double c, double cl, typename T::V x) {
    const DDv<T> s = fast_two_sum<T>(T::set1(c), x);
    return {s.hi, s.lo + T::set1(cl)};
}
template <class T>
inline DDv<T> add_const(double c, const DDv<T>& x) {
    const DDv<T> s = fast_two_sum<T>(T::set1(c), x.hi);
    return {s.hi, s.lo + x.lo};
}
// x / y for double-doubles, relative error O(u^2).
template <class T>
inline DDv<T> dd_div(const DDv<T>& x, const DDv<T>& y) {
    const typename T::V q = x.hi / y.hi;
    const DDv<T> p = two_prod<T>(q, y.hi);
    const typename T::V r = ((((x.hi - p.hi) - p.lo) + x.lo) - q * y.lo) / y.hi;
    return fast_two_sum<T>(q, r);
}
// dd_div with ry = 1/y.hi (rounded) given: its two divisions become products with ry (q is then
// within ~2u of x/y, and the exactly formed remainder x - q y corrects it), so that a reciprocal
// known early takes the divisions off a critical path. Exact product: |x.hi| 0 or >= 2^-968.
template <class T>
inline DDv<T> dd_div_r(const DDv<T>& x, const DDv<T>& y, typename T::V ry) {
    const typename T::V q = x.hi * ry;
    const DDv<T> p = two_prod<T>(q, y.hi);
    const typename T::V r = ((((x.hi - p.hi) - p.lo) + x.lo) - q * y.lo) * ry;
    return fast_two_sum<T>(q, r);
}
// sqrt of a double-double (x.hi > 0), relative error O(u^2).
template <class T>
inline DDv<T> dd_sqrt(const DDv<T>& x) {
    const typename T::V r = T::sqrt(x.hi);
    const DDv<T> p = two_prod<T>(r, r);
    return fast_two_sum<T>(r, (((x.hi - p.hi) - p.lo) + x.lo) / (T::set1(2.0) * r));
}
// sqrt(x) for a double-double x (x.hi > 0) with r = 1/hi: hi = sqrt(x.hi) and one Newton step,
// its quotient by a product with r (it only needs O(u) relative accuracy): relative error
// O(u^2), one division for both. Not renormalised (|lo| <~ 1.5 ulp(hi)): the callers add a
// first-order term to lo and pass it on to functions that take unnormalised double-doubles.
template <class T>
inline DDv<T> dd_sqrt_r(const DDv<T>& x, typename T::V& r) {
    const typename T::V h = T::sqrt(x.hi);
    r = T::set1(1.0) / h;
    const DDv<T> p = two_prod<T>(h, h);
    return {h, (((x.hi - p.hi) - p.lo) + x.lo) * (T::set1(0.5) * r)};
}
// (k + kl)(x + xl) with k x exact and kl xl dropped, for a double-double k and a component x
// with its low part xl: relative error O(u^2). Its hi is the rounding of the whole (the final
// fast_two_sum is exact), so callers that want one double take hi.
template <class T>
inline DDv<T> dd_scale(const DDv<T>& k, typename T::V x, typename T::V xl) {
    const DDv<T> p = two_prod<T>(k.hi, x);
    return fast_two_sum<T>(p.hi, p.lo + (k.lo * x + k.hi * xl));
}
// (1 + c) (h + l) rounded once: h + (l + c h).
template <class T>
inline typename T::V round_scaled(typename T::V h, typename T::V l, typename T::V c) {
    return h + (l + c * h);
}

template <class T>
inline DDv<T> dd_const(double hi, double lo) {
    return {T::set1(hi), T::set1(lo)};
}
template <class T>
inline DDv<T> dd_sub(const DDv<T>& x, const DDv<T>& y) {
    return dd_add<T>(x, neg<T>(y));
}
// x y, normalised, relative error O(u^2).
template <class T>
inline DDv<T> dd_mul(const DDv<T>& x, const DDv<T>& y) {
    const DDv<T> p = mul_dd<T>(x, y);
    return fast_two_sum<T>(p.hi, p.lo);
}
template <class T>
inline typename T::M dd_less(const DDv<T>& x, const DDv<T>& y) {
    return T::mor(T::lt(x.hi, y.hi), T::mand(T::eq(x.hi, y.hi), T::lt(x.lo, y.lo)));
}
template <class T>
inline DDv<T> dd_abs(const DDv<T>& x) {
    return DDv<T>::select(T::lt(x.hi, T::set1(0.0)), neg<T>(x), x);
}
// sqrt(x^2 + y^2), x or y non-zero, relative error O(u^2), for operands whose squares neither
// overflow nor underflow (the core rescales by a power of two around it).
template <class T>
inline DDv<T> dd_hypot_direct(const DDv<T>& x, const DDv<T>& y) {
    return dd_sqrt<T>(dd_add<T>(dd_mul<T>(x, x), dd_mul<T>(y, y)));
}
// Dot2's sum of four exact products t_k = p_k + e_k (signs already applied): the high parts by a
// two_sum chain, every error added in order; hi + lo is the sum to O(u^2). lo is not normalised
// against hi.
template <class T>
inline DDv<T> sum4_dd(const DDv<T>& t0, const DDv<T>& t1, const DDv<T>& t2, const DDv<T>& t3) {
    DDv<T> s = two_sum<T>(t0.hi, t1.hi);
    typename T::V e = (s.lo + t0.lo) + t1.lo;
    s = two_sum<T>(s.hi, t2.hi);
    e = e + (s.lo + t2.lo);
    s = two_sum<T>(s.hi, t3.hi);
    e = e + (s.lo + t3.lo);
    return {s.hi, e};
}
// sum x_i^2 (N = 3 or 4) as an unnormalised double-double S + Sl: exact squares, their high
// parts summed in order by two_sums (S is the plain sum), every error kept in Sl: relative error
// O(u^2), |Sl| <~ 2 ulp(S). For |x_i| in [2^-450, 2^450] or 0 (squares exact).
template <class T, int N>
inline DDv<T> sum_squares(const typename T::V* x) {
    using V = typename T::V;
    DDv<T> p[N];
    for (int i = 0; i < N; ++i) p[i] = two_prod<T>(x[i], x[i]);
    const DDv<T> s1 = two_sum<T>(p[0].hi, p[1].hi), s2 = two_sum<T>(s1.hi, p[2].hi);
    if (N == 3) return {s2.hi, (s1.lo + s2.lo) + ((p[0].lo + p[1].lo) + p[2].lo)};
    const DDv<T> s3 = two_sum<T>(s2.hi, p[N - 1].hi);
    const V e = ((s1.lo + s2.lo) + s3.lo) + ((p[0].lo + p[1].lo) + (p[2].lo + p[N - 1].lo));
    return {s3.hi, e};
}
// The same sum normalised step by step: the exact squares accumulated by dd_add in order.
// Starting from x0^2's two_prod is dd_add({0, 0}, x0^2) exactly (its low part is never -0: an
// exact difference of zero rounds to +0).
template <class T, int N>
inline DDv<T> dd_sum_squares(const typename T::V* x) {
    DDv<T> s = two_prod<T>(x[0], x[0]);
    for (int i = 1; i < N; ++i) s = dd_add<T>(s, two_prod<T>(x[i], x[i]));
    return s;
}
// sum x_i^2 plainly in order (0 + x0^2 is x0^2 exactly).
template <class T, int N>
inline typename T::V sum_squares_plain(const typename T::V* x) {
    typename T::V s = x[0] * x[0];
    for (int i = 1; i < N; ++i) s = s + x[i] * x[i];
    return s;
}
// |x| by the plain sum: exact agreement with the core's scaled norms while the largest |x_i| is
// in (2^-450, 2^450) (kDirectMin, kDirectMax).
template <class T, int N>
inline typename T::V plain_norm(const typename T::V* x) {
    return T::sqrt(sum_squares_plain<T, N>(x));
}
template <class T>
inline typename T::V dot3(const typename T::V* x, const typename T::V* y) {
    return (x[0] * y[0] + x[1] * y[1]) + x[2] * y[2];
}
// max |x_i| by comparisons. Not NaN-propagating (vmax drops a NaN unless it is the last x_i):
// every caller either tests finiteness on its own (finite, in_product_range, clearly_unit,
// as_rotation, rotation_matrix_ok reject NaN lanes) or has finite operands, or its result mask
// includes finite() of the outputs (inverse_checked); docs/errors.md lists them.
template <class T, int N>
inline typename T::V max_abs(const typename T::V* x) {
    typename T::V m = T::abs(x[0]);
    for (int i = 1; i < N; ++i) m = T::vmax(m, T::abs(x[i]));
    return m;
}
// Reductions over the elements of a batch (the means' scatter, Wahba's profile) keep
// kReductionLanes interleaved partial sums, element i in partial sum i mod kReductionLanes in
// order of i, and add the partial sums in a fixed tree (tree_total): one summation order
// whichever code path does the elements (kReductionLanes lanes at once, or one at a time).
constexpr int kReductionLanes = 8;
template <class T>
inline typename T::V tree_total(const typename T::V* p) {
    return ((p[0] + p[1]) + (p[2] + p[3])) + ((p[4] + p[5]) + (p[6] + p[7]));
}
template <class T>
inline DDv<T> tree_total_dd(const DDv<T>* p) {
    return dd_add<T>(dd_add<T>(dd_add<T>(p[0], p[1]), dd_add<T>(p[2], p[3])),
                     dd_add<T>(dd_add<T>(p[4], p[5]), dd_add<T>(p[6], p[7])));
}

// The nearest integer to x (ties to even) for |x| < 2^51, by IEEE additions only. Only in
// round-to-nearest, which every entry point establishes (src/capi/fpenv.hpp): in a directed mode
// the two roundings give floor or ceil.
template <class T>
inline typename T::V round_int(typename T::V x) {
    const typename T::V m = T::set1(0x1.8p52);
    return (x + m) - m;
}

}  // namespace lanes
}  // namespace quatcalc
