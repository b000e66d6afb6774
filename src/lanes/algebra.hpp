// SPDX-License-Identifier: MIT
// Quaternion algebra in lanes (eq. 3, 4, 6): the compensated product, the inverse and the
// normalisation given the norm, and the exponential of a pure quaternion with its regimes.
// Quaternions are arrays of four lanes values w, x, y, z.
#pragma once

#include "dd.hpp"
#include "tolerances.hpp"
#include "trig.hpp"

namespace quatcalc {
namespace lanes {

// A quaternion's components in lanes of T, as one value (regimes return it).
template <class T>
struct Quat4 {
    typename T::V w, x, y, z;
    static Quat4 select(typename T::M m, const Quat4& a, const Quat4& b) {
        return {T::select(m, a.w, b.w), T::select(m, a.x, b.x), T::select(m, a.y, b.y),
                T::select(m, a.z, b.z)};
    }
};

// The four factors of one side of compose_dd's 16 exact products. With Dekker's product each
// factor is split once and the splits are reused (8 splits instead of 32); with an FMA the
// factors are used as they are. Both products are exact, hence equal.
template <class T, bool split = T::kSplitProducts>
struct Factors4 {
    // The caller's array, or a copy for traits wider than 8 lanes (measured: a copy of
    // Pair<Avx2>'s vectors goes through memory, boxminus 197 -> 188 instructions without it;
    // Pair<Avx512>'s slerp is faster with it, 25 -> 22 ns).
    static constexpr bool kCopy = T::W > 8;
    const typename T::V* p;
    typename T::V c[kCopy ? 4 : 1];
    explicit Factors4(const typename T::V* a) : p(a) {
        if constexpr (kCopy)
            for (int i = 0; i < 4; ++i) c[i] = a[i];
    }
    const typename T::V& x(int i) const {
        if constexpr (kCopy) return c[i];
        return p[i];
    }
    // sg a_i b_j: the sign on the factor (negation is exact, so either place gives these bits)
    DDv<T> prod(int i, const Factors4& b, int j, int sg = 1) const {
        return two_prod<T>(sgn<T>(sg, x(i)), b.x(j));
    }
};
template <class T>
struct Factors4<T, true> {
    typename T::V x[4], h[4], l[4];
    explicit Factors4(const typename T::V* a) {
        for (int i = 0; i < 4; ++i) {
            x[i] = a[i];
            T::split(a[i], h[i], l[i]);
        }
    }
    DDv<T> prod(int i, const Factors4& b, int j, int sg = 1) const {
        DDv<T> r;
        T::two_prod_split(x[i], h[i], l[i], b.x[j], b.h[j], b.l[j], r.hi, r.lo);
        return {sgn<T>(sg, r.hi), sgn<T>(sg, r.lo)};
    }
};

// Eq. 3 in double-double: a (b + bl) = h + l for components a, b and an optional low part bl of
// b (nullptr: none). Every component's 4 products exact and summed with their errors (Dot2: a
// two_sum chain, the errors added in order); a_i bl_j enters the error term plainly (it is O(u)
// of the result); h + l is a fast_two_sum, so h is the once-rounded product. Error <= u |r_i| +
// 2 gamma_4^2 sum |terms| (+ O(u^2) from bl). Components below 2^995 (the split). h and l must
// not overlap a or b.
template <class T>
[[gnu::always_inline]] inline void compose_dd(const typename T::V* a, const typename T::V* b,
                                              const typename T::V* bl, typename T::V* h,
                                              typename T::V* l) {
    using V = typename T::V;
    const Factors4<T> fa(a), fb(b);
    // a_i0 b_j0 + s1 a_i1 b_j1 + s2 a_i2 b_j2 + s3 a_i3 b_j3
    auto dot4 = [&](int r, int i0, int j0, int i1, int j1, int s1, int i2, int j2, int s2, int i3,
                    int j3, int s3) {
        const DDv<T> s = sum4_dd<T>(fa.prod(i0, fb, j0), fa.prod(i1, fb, j1, s1),
                                    fa.prod(i2, fb, j2, s2), fa.prod(i3, fb, j3, s3));
        V e = s.lo;
        if (bl)
            e = e + (((a[i0] * bl[j0] + sgn<T>(s1, a[i1]) * bl[j1]) + sgn<T>(s2, a[i2]) * bl[j2]) +
                     sgn<T>(s3, a[i3]) * bl[j3]);
        const DDv<T> rr = fast_two_sum<T>(s.hi, e);
        h[r] = rr.hi;
        l[r] = rr.lo;
    };
    dot4(0, 0, 0, 1, 1, -1, 2, 2, -1, 3, 3, -1);
    dot4(1, 0, 1, 1, 0, 1, 2, 3, 1, 3, 2, -1);
    dot4(2, 0, 2, 2, 0, 1, 3, 1, 1, 1, 3, -1);
    dot4(3, 0, 3, 3, 0, 1, 1, 2, 1, 2, 1, -1);
}

// Eq. 3 rounded once per component (compose_dd's h). Kernels accept lanes whose factors are all
// in_product_range (products below 2^800: finite results).
template <class T>
[[gnu::always_inline]] inline void compose(const typename T::V* a, const typename T::V* b,
                                           typename T::V* out) {
    typename T::V l[4];
    compose_dd<T>(a, b, nullptr, out, l);
}

// Eq. 4: q^-1 = (q/|q|)^* / |q| and q/|q|, given n = |q| (the core's scaled norm; kernels take
// the plain norm in the direct range, where the two agree).
template <class T>
inline void inverse(const typename T::V* q, typename T::V n, typename T::V* out) {
    const typename T::V r = T::set1(1.0) / n;
    out[0] = (q[0] * r) * r;
    for (int i = 1; i < 4; ++i) out[i] = (-(q[i] * r)) * r;
}
// Whether q is within kUnitBand of unit norm.
template <class T>
inline typename T::M in_unit_band(const typename T::V* q) {
    const DDv<T> s = sum_squares<T, 4>(q);
    return T::le(T::abs((s.hi - T::set1(1.0)) + s.lo), T::set1(kUnitBand));
}
// q/|q| idempotently: q itself in the unit band; otherwise q/n, which is in the band unless n's
// rounding and the divisions' add up (measured in about 4% of random q), and there each
// component of q/|q| rounded once from |q| in double-double (within the band by its definition).
template <class T>
inline void normalize(const typename T::V* q, typename T::V n, typename T::V* out) {
    for (int i = 0; i < 4; ++i) out[i] = q[i] / n;
    const typename T::M keep = in_unit_band<T>(q);
    const typename T::M redo = T::mnot(T::mor(keep, in_unit_band<T>(out)));
    if (T::any(redo)) {
        const DDv<T> nn = dd_sqrt<T>(sum_squares<T, 4>(q));
        for (int i = 0; i < 4; ++i)
            out[i] = T::select(redo, dd_div<T>(DDv<T>{q[i], T::set1(0.0)}, nn).hi, out[i]);
    }
    for (int i = 0; i < 4; ++i) out[i] = T::select(keep, q[i], out[i]);
}

// qc_compose per lane: lanes whose factors are all in the exact-product range (products below
// 2^800: finite results). (The test first: faster, measured.)
template <class T>
inline typename T::M compose_checked(const typename T::V* a, const typename T::V* b,
                                     typename T::V* out) {
    const typename T::M ok = T::product_range8(a, b);
    compose<T>(a, b, out);
    return ok;
}

// qc_inverse and qc_normalize per lane: |q| by the plain norm where the core's scaled norm takes
// its direct branch; results finite.
// Lanes outside the direct range (left to the core) compute on [1, 0, 0, 0] instead, so that no
// square overflows and no 1/0 or 0 * inf is formed in a lane whose result is discarded.
template <class T, bool INV>
inline typename T::M inverse_checked(const typename T::V* q, typename T::V* out) {
    const typename T::V m = max_abs<T, 4>(q);
    const typename T::M direct =
        T::mand(T::gt(m, T::set1(kDirectMin)), T::lt(m, T::set1(kDirectMax)));
    typename T::V s[4];
    s[0] = T::select(direct, q[0], T::set1(1.0));
    for (int i = 1; i < 4; ++i) s[i] = T::select(direct, q[i], T::set1(0.0));
    const typename T::V n = plain_norm<T, 4>(s);
    if (INV)
        inverse<T>(s, n, out);
    else
        normalize<T>(s, n, out);
    // (normalize's exact squares and products: tiny components, whose products could underflow
    // and differ between Dekker's and the FMA's, are the core's)
    const typename T::M ok = INV ? direct : T::mand(direct, not_tiny<T, 4>(q));
    return T::mand(ok, finite<T, 4>(out));
}

// ---- exp([0, a]) = [cos h, sin(h)/h a], h = |a| (eq. 6 for a pure quaternion) --------------

// h < 1/16: sin(h)/h = 1 - h^2/6 + ... so that the vector part is a minus a small correction.
// Truncation h^10/11! < 2^-60 relative; h's rounding is harmless here (relative weight h^2/3 in
// the vector part).
template <class T>
inline Quat4<T> exp_pure_series(const typename T::V* a, typename T::V h0) {
    using V = typename T::V;
    const V one = T::set1(1.0);
    const V h2 = h0 * h0;
    const V c =
        h2 / T::set1(6.0) *
        (one - h2 / T::set1(20.0) * (one - h2 / T::set1(42.0) * (one - h2 / T::set1(72.0))));
    const V w = one - T::set1(0.5) * h2 *
                          (one - h2 / T::set1(12.0) *
                                     (one - h2 / T::set1(30.0) * (one - h2 / T::set1(56.0))));
    return {w, a[0] - c * a[0], a[1] - c * a[1], a[2] - c * a[2]};
}

// 1/16 <= h <= kTrigMax. h as a double-double: its rounding would pass to cos h at full size
// near h = pi/2 (d cos h = -sin h dh). Then sin and cos of h in double-double (sin_cos), sin(h)/h
// as a double-double multiplied exactly into each component: every component is rounded once
// from an error of ~0.02 u. (Squares of components below 2^-484 are inexact, negligibly.)
template <class T>
inline Quat4<T> exp_pure_dd(const typename T::V* a) {
    using V = typename T::V;
    using D = DDv<T>;
    // |a|^2 = S + Sl, S the plain sum, every error kept (relative O(u^2))
    const D S2 = sum_squares<T, 3>(a);
    const V S = S2.hi, Sl = S2.lo;
    // h = r0 + (S + Sl - r0^2) / (2 r0) (one Newton step; the quotient only needs O(u) relative
    // accuracy, so it is a product with y0 = 1/r0) and 1/h = y0 (1 + e), e = 1 - y0 h (1 - y0 r0
    // exact from two_prod), both within O(u^2)
    const V r0 = T::sqrt(S), y0 = T::set1(1.0) / r0;
    const D rr = two_prod<T>(r0, r0);
    const D h{r0, (((S - rr.hi) - rr.lo) + Sl) * (T::set1(0.5) * y0)};
    const D ry = two_prod<T>(r0, y0);
    const D inv{y0, y0 * (((T::set1(1.0) - ry.hi) - ry.lo) - h.lo * y0)};
    const SinCos<T> t = sin_cos<T>(h);
    const D s = mul_dd<T>(t.sin, inv);  // sin(h)/h
    auto comp = [&](V x) {
        const D p = two_prod<T>(s.hi, x);
        return p.hi + (p.lo + s.lo * x);
    };
    return {t.cos.hi + t.cos.lo, comp(a[0]), comp(a[1]), comp(a[2])};
}

// The regimes by h0 = |a| rounded (h0 <= kTrigMax): the series in the lanes of series (h0 <
// 1/16), else the double-double form. a = 0 gives the identity exactly (w = 1, each +-0 - 0 (+-0)
// is +0).
template <class T>
inline Quat4<T> exp_pure_regimes(const typename T::V* a, typename T::V h0, typename T::M series) {
    return choose<T, Quat4<T>>(
        series, T::mnot(series), [&] { return exp_pure_series<T>(a, h0); },
        [&] {
            // the series lanes (a = 0 among them) take a_0 = 1 here: |a| >= 1, no 1/|a| = 1/0
            const typename T::V b[3] = {T::select(series, T::set1(1.0), a[0]), a[1], a[2]};
            return exp_pure_dd<T>(b);
        });
}
template <class T>
inline Quat4<T> exp_pure(const typename T::V* a, typename T::V h0) {
    return exp_pure_regimes<T>(a, h0, T::lt(h0, T::set1(0.0625)));
}
// exp_pure for the kernels, from s = |a|^2 (plain sum): h0 = sqrt(s) is only needed where a
// lane may take the series, and h0 < 1/16 implies s < 2^-8 (sqrt is monotone and exact at
// 2^-8), so the square root waits for such a lane.
template <class T>
inline Quat4<T> exp_pure_sq(const typename T::V* a, typename T::V s) {
    typename T::M series = T::lt(s, T::set1(0x1p-8));
    typename T::V h0 = T::set1(0.0);
    if (T::any(series)) {
        h0 = T::sqrt(s);
        series = T::lt(h0, T::set1(0.0625));
    }
    return exp_pure_regimes<T>(a, h0, series);
}

// The kernels' s = |a|^2 by the plain sum with each |a_i| clamped at 2^25: a lane with a larger
// component fails s <= kTrigMax^2 anyway, and no square overflows; accepted lanes get
// sum_squares_plain's value bit for bit.
template <class T>
inline typename T::V sum_squares_clamped(const typename T::V* a) {
    const typename T::V big = T::set1(0x1p25);
    const typename T::V c[3] = {T::vmin(T::abs(a[0]), big), T::vmin(T::abs(a[1]), big),
                                T::vmin(T::abs(a[2]), big)};
    return sum_squares_plain<T, 3>(c);
}

// Kernels reproduce exp_pure of a where s = |a|^2 (plain sum) <= kTrigMax^2 (NaN, inf and
// overflowing squares compare false; a few lanes with h0 = kTrigMax exactly merely go scalar)
// and every a_i is 0 or of magnitude >= kProductMin (exact squares in both product forms).
template <class T>
inline typename T::M exp_pure_accepts(const typename T::V* a, typename T::V s) {
    return T::mand(T::le(s, T::set1(kTrigMax * kTrigMax)), not_tiny<T, 3>(a));
}

}  // namespace lanes
}  // namespace quatcalc
