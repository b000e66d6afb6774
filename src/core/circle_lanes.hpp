// SPDX-License-Identifier: MIT
// circle.hpp's double-double pipeline (q1^-1 q2, its Log, Exp of a double-double vector, the
// compensated product with a low part, SLERP's scaling: eq. 32-35, 57) written once over the
// lanes traits (lanes.hpp), on trig.hpp's sin_cos and atan.hpp's Log regimes. The scalar core
// (circle.hpp, algebra.hpp's compose) instantiates it with lanes::Scalar and keeps every branch;
// the batch kernels (src/batch/simd_circle.hpp) instantiate it with their SIMD traits, compute
// every regime a block needs in every lane and select per lane as the core branches, so each
// stored lane is bitwise the core's result. Templates only, no Eigen (the ISA units include it).
// Operands are assumed in the range where lanes.hpp's exact products agree between the traits
// (components 0 or of magnitude >= 2^-400 where they are factors of two_prod); the scalar core's
// callers branch away from other ranges, the kernels leave such lanes to the core.
#pragma once

#include "atan.hpp"
#include "lanes.hpp"
#include "trig.hpp"

namespace quatcalc {
namespace lanes {

// s x for a sign s = +1 or -1 fixed by the caller: exact (the same bits as s * x).
template <class V>
inline V sgn(int s, const V& x) {
    return s > 0 ? x : -x;
}

// The four factors of one side of compose_dd's 16 exact products. Generic: I::two_prod (one FMA
// in the SIMD traits). Scalar: Dekker's product with each factor split once and the splits reused
// (8 splits instead of 32). Both are exact, hence equal.
template <class I>
struct Factors4 {
    typename I::V x[4];
    explicit Factors4(const typename I::V* a) {
        for (int i = 0; i < 4; ++i) x[i] = a[i];
    }
    DDv<I> prod(int i, const Factors4& b, int j) const { return two_prod<I>(x[i], b.x[j]); }
};
template <>
struct Factors4<Scalar> {
    double x[4], h[4], l[4];
    explicit Factors4(const double* a) {
        for (int i = 0; i < 4; ++i) {
            x[i] = a[i];
            Scalar::split(a[i], h[i], l[i]);
        }
    }
    DDv<Scalar> prod(int i, const Factors4& b, int j) const {
        DDv<Scalar> r;
        Scalar::two_prod_split(x[i], h[i], l[i], b.x[j], b.h[j], b.l[j], r.hi, r.lo);
        return r;
    }
};

// Eq. 3 in double-double: a (b + bl) = h + l for components a, b (w, x, y, z) and an optional low
// part bl of b (nullptr: none). Every component's 4 products exact and summed with their errors
// (Dot2: a two_sum chain, the errors added in order); a_i bl_j enters the error term plainly (it
// is O(u) of the result); h + l is a fast_two_sum, so h is the once-rounded product (algebra.hpp's
// compose). Error <= u |r_i| + 2 gamma_4^2 sum |terms| (+ O(u^2) from bl).
template <class I>
inline void compose_dd(const typename I::V* a, const typename I::V* b, const typename I::V* bl,
                       typename I::V* h, typename I::V* l) {
    using V = typename I::V;
    const Factors4<I> fa(a), fb(b);
    // a_i0 b_j0 + s1 a_i1 b_j1 + s2 a_i2 b_j2 + s3 a_i3 b_j3
    auto dot4 = [&](int r, int i0, int j0, int i1, int j1, int s1, int i2, int j2, int s2, int i3,
                    int j3, int s3) {
        auto signed_prod = [&](int i, int j, int sg) {
            const DDv<I> t = fa.prod(i, fb, j);
            return DDv<I>{sgn(sg, t.hi), sgn(sg, t.lo)};
        };
        const DDv<I> s = sum4_dd<I>(fa.prod(i0, fb, j0), signed_prod(i1, j1, s1),
                                    signed_prod(i2, j2, s2), signed_prod(i3, j3, s3));
        V e = s.lo;
        if (bl)
            e = e + (((a[i0] * bl[j0] + sgn(s1, a[i1]) * bl[j1]) + sgn(s2, a[i2]) * bl[j2]) +
                     sgn(s3, a[i3]) * bl[j3]);
        const DDv<I> rr = fast_two_sum<I>(s.hi, e);
        h[r] = rr.hi;
        l[r] = rr.lo;
    };
    dot4(0, 0, 0, 1, 1, -1, 2, 2, -1, 3, 3, -1);
    dot4(1, 0, 1, 1, 0, 1, 2, 3, 1, 3, 2, -1);
    dot4(2, 0, 2, 2, 0, 1, 3, 1, 1, 1, 3, -1);
    dot4(3, 0, 3, 3, 0, 1, 1, 2, 1, 2, 1, -1);
}

// numerics.hpp scaled_norm's direct branch (largest |x_i| in (2^-450, 2^450)): the squares
// summed in order (0 + x0^2 is x0^2 exactly), one sqrt. (The kernels' form of norm().)
template <class I, int N>
inline typename I::V plain_norm(const typename I::V* x) {
    typename I::V s = x[0] * x[0];
    for (int i = 1; i < N; ++i) s = s + x[i] * x[i];
    return I::sqrt(s);
}

template <class I>
inline typename I::V dot3(const typename I::V* x, const typename I::V* y) {
    return (x[0] * y[0] + x[1] * y[1]) + x[2] * y[2];
}

// sqrt(x) for a double-double x (x.hi > 0) with r = 1/hi: hi = sqrt(x.hi) and one Newton step,
// its quotient by a product with r (it only needs O(u) relative accuracy): relative error
// O(u^2), one division for both (lanes.hpp's dd_sqrt divides by 2 hi instead, and the callers
// here need 1/hi anyway). Not renormalised (|lo| <~ 1.5 ulp(hi)): the callers add a first-order
// term to lo and pass it to functions that take unnormalised double-doubles.
template <class I>
inline DDv<I> dd_sqrt_r(const DDv<I>& x, typename I::V& r) {
    const typename I::V h = I::sqrt(x.hi);
    r = I::set1(1.0) / h;
    const DDv<I> p = two_prod<I>(h, h);
    return {h, (((x.hi - p.hi) - p.lo) + x.lo) * (I::set1(0.5) * r)};
}

// (k + kl)(x + xl) with k x exact and kl xl dropped, for a double-double k and a component x
// with its low part xl: relative error O(u^2). (Log's v_i = k qv_i, Exp's sin(h)/h a_i, and
// the scaled vector eta d of SLERP.)
template <class I>
inline DDv<I> dd_scale(const DDv<I>& k, typename I::V x, typename I::V xl) {
    const DDv<I> p = two_prod<I>(k.hi, x);
    return fast_two_sum<I>(p.hi, p.lo + (k.lo * x + k.hi * xl));
}

// dd_scale rounded to one double: p.hi + t, t = p.lo + (k.lo x + k.hi xl). The same bits as
// hi + lo of dd_scale's result: its fast_two_sum is exact (|t| << |p.hi|, or p.hi = 0), so
// hi + lo is exactly p.hi + t and rounds to hi, the rounding of p.hi + t.
template <class I>
inline typename I::V dd_scale_round(const DDv<I>& k, typename I::V x, typename I::V xl) {
    const DDv<I> p = two_prod<I>(k.hi, x);
    return p.hi + (p.lo + (k.lo * x + k.hi * xl));
}

// ---- Log of a double-double quaternion (circle.hpp logmap_dd) -----------------------------
// For hi + lo with hi canonical (w >= 0; lo negated with it) and |v| = |hi.v| in the direct range:
// k = 2 phi/|qv| as in so3.hpp's logmap, carried on with the low parts. The small-angle regime
// is atan.hpp's log_k_series (at nv0 = |hi.v| rounded, rw = 1/w). Elsewhere this: |qv + lo.v| =
// |qv| + qv.lo.v/|qv| to first order, as a double-double (its error would pass to phi at weight
// sin theta; left unnormalised), then log_k_atan. rn = 1/hi from the square root serves both the
// first-order term and log_k_atan's divisions (dd_div_r corrects its quotient from an exact
// remainder, so any reciprocal within a few u keeps O(u^2)).
template <class I>
inline DDv<I> log_dd_k_atan(typename I::V w, typename I::V wl, typename I::V rw,
                            const typename I::V* v, const typename I::V* vl) {
    typename I::V rn;
    DDv<I> nv = dd_sqrt_r<I>(sum_squares<I, 3>(v), rn);
    nv.lo = nv.lo + dot3<I>(v, vl) * rn;
    return log_k_atan<I>(w, wl, rw, nv, rn);
}

// ---- Exp of a double-double rotation vector (circle.hpp expmap_dd) -------------------------
// a + al = half the rotation vector (exact halving); Exp = [cos h, sin(h)/h (a + al)], h = |a + al|,
// with w + wl = cos h and s + sl = sin(h)/h double-doubles from one of two regimes; the vector
// part is then dd_scale(s, a_i, al_i), each component rounded once (exp_components).
template <class I>
struct ExpDD {
    DDv<I> w, s;
};

// h0 = |a| (rounded) < 1/16: the series of cos h and sin(h)/h to h^8 (truncation h^10/11! <
// 2^-60); the rounding of h^2 (and al's effect on it) weighs h^2/6 < 2^-11, so the terms need no
// low parts beyond the leading 1 (the constants' reciprocals are rounded: the same weight).
template <class I>
inline ExpDD<I> exp_dd_series(typename I::V h0) {
    using V = typename I::V;
    auto c = [](double x) { return I::set1(x); };
    const V one = c(1.0);
    const V h2 = h0 * h0;
    const V sc = h2 * c(1.0 / 6.0) *
                 (one - h2 * c(1.0 / 20.0) * (one - h2 * c(1.0 / 42.0) * (one - h2 * c(1.0 / 72.0))));
    const V wc = c(-0.5) * h2 *
                 (one - h2 * c(1.0 / 12.0) * (one - h2 * c(1.0 / 30.0) * (one - h2 * c(1.0 / 56.0))));
    return {fast_two_sum<I>(one, wc), fast_two_sum<I>(one, -sc)};
}

// 1/16 <= |a| <= 2^20: h as a double-double (|a| in double-double plus a.al/|a|), sin and cos of
// it by trig.hpp (h < 2^20 <= kTrigMax), sin(h)/h by dd_div_r with 1/h from the square root.
// Only the final roundings and O(2^-58) relative (sin_cos) are left.
template <class I>
inline ExpDD<I> exp_dd_trig(const typename I::V* a, const typename I::V* al) {
    typename I::V rh;
    DDv<I> h = dd_sqrt_r<I>(sum_squares<I, 3>(a), rh);
    h.lo = h.lo + dot3<I>(a, al) * rh;
    const trig::SinCos<I> t = trig::sin_cos<I>(h);
    return {fast_two_sum<I>(t.cos.hi, t.cos.lo),  // (sin_cos does not renormalise)
            dd_div_r<I>(t.sin, h, rh)};
}

// The result's components: hi + lo (w, x, y, z).
template <class I>
inline void exp_components(const ExpDD<I>& e, const typename I::V* a, const typename I::V* al,
                           typename I::V* hi, typename I::V* lo) {
    hi[0] = e.w.hi;
    lo[0] = e.w.lo;
    for (int i = 0; i < 3; ++i) {
        const DDv<I> r = dd_scale<I>(e.s, a[i], al[i]);
        hi[i + 1] = r.hi;
        lo[i + 1] = r.lo;
    }
}

// ---- SLERP (circle.hpp slerp_given, compose_exp_scaled) ------------------------------------

// Whether slerp_given takes the second form q2' Exp((eta - 1) d) (eta > 1/2 and |d| >= 1; eta = 1
// returns q2' itself): d's own error then weighs |eta - 1| < 1/2 instead of eta. dd2 = |d|^2.
template <class I>
inline typename I::M slerp_from_end(typename I::V eta, typename I::V dd2) {
    const typename I::V one = I::set1(1.0);
    return I::mand(I::gt(eta, I::set1(0.5)), I::mor(I::eq(eta, one), I::ge(dd2, one)));
}

// The second form's scale correction c: q1 Exp(eta d) has q1's norm, q2' Exp((eta - 1) d) has
// q2's; (1 + c) rescales by |q1|/|q2| = 1 + (|q1|^2 - |q2|^2)/2 + O(u^2) (unit inputs are only
// unit to ~u, which would otherwise pass to the result in full). 0 unless |c| < 2^-20.
template <class I>
inline typename I::V slerp_rescale(const typename I::V* q1, const typename I::V* q2) {
    const DDv<I> n1 = sum_squares<I, 4>(q1), n2 = sum_squares<I, 4>(q2);
    const typename I::V c = I::set1(0.5) * ((n1.hi - n2.hi) + (n1.lo - n2.lo));
    return I::select(I::lt(I::abs(c), I::set1(0x1p-20)), c, I::set1(0.0));
}

// (1 + c) (h + l) rounded once: h + (l + c h).
template <class I>
inline typename I::V round_scaled(typename I::V h, typename I::V l, typename I::V c) {
    return h + (l + c * h);
}

}  // namespace lanes
}  // namespace quatcalc
