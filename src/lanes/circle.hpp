// SPDX-License-Identifier: MIT
// The circle operators in lanes (eq. 32-35, 57): q (-) p = Log(p^-1 q) and SLERP carried in
// double-double from p^-1 q to the end, rounded once per output component, and q (+) v. The
// *_checked forms are what the C entry points do per element, for the lanes a kernel
// reproduces bitwise (their mask).
#pragma once

#include "algebra.hpp"
#include "dd.hpp"
#include "rotation.hpp"
#include "tolerances.hpp"
#include "trig.hpp"

namespace quatcalc {
namespace lanes {

// ---- Log of a double-double quaternion ---------------------------------------------------

// k of log_k_atan with the low parts, for hi canonical and |hi.v| in the direct range:
// |qv + lo.v| = |qv| + qv.lo.v/|qv| to first order, as a double-double (its error would pass to
// phi at weight sin theta; left unnormalised). rn = 1/hi from the square root serves both the
// first-order term and log_k_atan's divisions (dd_div_r corrects its quotient from an exact
// remainder, so any reciprocal within a few u keeps O(u^2)).
template <class T>
inline DDv<T> log_dd_k_atan(typename T::V w, typename T::V wl, typename T::V rw,
                            const typename T::V* v, const typename T::V* vl) {
    typename T::V rn;
    DDv<T> nv = dd_sqrt_r<T>(sum_squares<T, 3>(v), rn);
    nv.lo = nv.lo + dot3<T>(v, vl) * rn;
    return log_k_atan<T>(w, wl, rw, nv, rn);
}

// Log(hi + lo) as a double-double rotation vector d: hi is turned to the canonical sign (lo with
// it; flip says where), then k as in logmap carried on with the low parts, so that the only
// errors left are atan_ratio's (<= 0.015 u of the angle) and O(u^2); qv = 0 gives d = 0.
// Domain: hi's vector components 0 or with their largest in the direct range, |hi.w| below
// kDirectMax (the core takes logmap(hi) outside it).
template <class T>
inline void logmap_dd(typename T::V* hi, typename T::V* lo, DDv<T>* d, typename T::M& flip) {
    using V = typename T::V;
    flip = canonical_flip<T>(hi[0], hi[1], hi[2], hi[3]);
    for (int i = 0; i < 4; ++i) {
        hi[i] = T::select(flip, -hi[i], hi[i]);
        lo[i] = T::select(flip, -lo[i], lo[i]);
    }
    const V zero = T::set1(0.0);
    const typename T::M zv = T::eq(max_abs<T, 3>(hi + 1), zero);
    // (rw is used only where w > |qv|: no 1/0 or overflow at w = 0 or a subnormal w)
    const V one = T::set1(1.0);
    const V w = hi[0], wl = lo[0], rw = one / T::select(T::gt(w, T::set1(0x1p-1000)), w, one);
    const V nv0 = plain_norm<T, 3>(hi + 1);
    // (the series term's own errors are < 2^-14 u)
    const typename T::M ser = T::mand(log_series_regime<T>(w, nv0), T::mnot(zv));
    const typename T::M atan = T::mnot(T::mor(ser, zv));
    const DDv<T> k = choose<T, DDv<T>>(
        ser, atan, [&] { return log_k_series<T>(w, wl, rw, nv0); },
        [&] {
            // lanes that do not use this regime take the vector [1, 0, 0]: no 1/|qv| = 1/0 or
            // overflow there
            const V vh[3] = {T::select(atan, hi[1], one), T::select(atan, hi[2], zero),
                             T::select(atan, hi[3], zero)};
            const V vl[3] = {T::select(atan, lo[1], zero), T::select(atan, lo[2], zero),
                             T::select(atan, lo[3], zero)};
            return log_dd_k_atan<T>(w, wl, rw, vh, vl);
        });
    const DDv<T> z{zero, zero};
    for (int i = 0; i < 3; ++i) d[i] = DDv<T>::select(zv, z, dd_scale<T>(k, hi[i + 1], lo[i + 1]));
}

// q (-) p = Log(p^-1 q) (eq. 33) as a double-double: p^-1 q = h + l by compose_dd (for unit p the
// inverse is the conjugate, eq. 11), then logmap_dd. flip: the canonical flip of h, i.e. whether
// the geodesic from p that d describes ends at -q. Returns the lanes whose factors of h are in
// the exact-product range.
template <class T>
inline typename T::M boxminus_dd(const typename T::V* q, const typename T::V* p, DDv<T>* d,
                                 typename T::M& flip) {
    using V = typename T::V;
    const V pc[4] = {p[0], -p[1], -p[2], -p[3]};
    V h[4], l[4];
    compose_dd<T>(pc, q, nullptr, h, l);
    const typename T::M ok = not_tiny<T, 4>(h);
    logmap_dd<T>(h, l, d, flip);
    return ok;
}

// ---- Exp of a double-double rotation vector ---------------------------------------------------
// a + al = half the rotation vector (exact halving); Exp = [cos h, sin(h)/h (a + al)],
// h = |a + al|, with w + wl = cos h and s + sl = sin(h)/h double-doubles from one of two
// regimes; the vector part is then dd_scale(s, a_i, al_i), each component rounded once.
template <class T>
struct ExpDD {
    DDv<T> w, s;
    static ExpDD select(typename T::M m, const ExpDD& a, const ExpDD& b) {
        return {DDv<T>::select(m, a.w, b.w), DDv<T>::select(m, a.s, b.s)};
    }
};

// h0 = |a| (rounded) < 1/16: the series of cos h and sin(h)/h to h^8 (truncation h^10/11! <
// 2^-60); the rounding of h^2 (and al's effect on it) weighs h^2/6 < 2^-11, so the terms need no
// low parts beyond the leading 1 (the constants' reciprocals are rounded: the same weight).
template <class T>
inline ExpDD<T> exp_dd_series(typename T::V h0) {
    using V = typename T::V;
    auto c = [](double x) { return T::set1(x); };
    const V one = c(1.0);
    const V h2 = h0 * h0;
    const V sc =
        h2 * c(1.0 / 6.0) *
        (one - h2 * c(1.0 / 20.0) * (one - h2 * c(1.0 / 42.0) * (one - h2 * c(1.0 / 72.0))));
    const V wc =
        c(-0.5) * h2 *
        (one - h2 * c(1.0 / 12.0) * (one - h2 * c(1.0 / 30.0) * (one - h2 * c(1.0 / 56.0))));
    return {fast_two_sum<T>(one, wc), fast_two_sum<T>(one, -sc)};
}

// 1/16 <= |a| <= 2^20: h as a double-double (|a| in double-double plus a.al/|a|), sin and cos of
// it by sin_cos (h < 2^20 <= kTrigMax), sin(h)/h by dd_div_r with 1/h from the square root.
// Only the final roundings and O(2^-58) relative (sin_cos) are left.
template <class T>
inline ExpDD<T> exp_dd_trig(const typename T::V* a, const typename T::V* al) {
    typename T::V rh;
    DDv<T> h = dd_sqrt_r<T>(sum_squares<T, 3>(a), rh);
    h.lo = h.lo + dot3<T>(a, al) * rh;
    const SinCos<T> t = sin_cos<T>(h);
    return {fast_two_sum<T>(t.cos.hi, t.cos.lo),  // (sin_cos does not renormalise)
            dd_div_r<T>(t.sin, h, rh)};
}

// The result's components: hi + lo (w, x, y, z).
template <class T>
inline void exp_components(const ExpDD<T>& e, const typename T::V* a, const typename T::V* al,
                           typename T::V* hi, typename T::V* lo) {
    hi[0] = e.w.hi;
    lo[0] = e.w.lo;
    for (int i = 0; i < 3; ++i) {
        const DDv<T> r = dd_scale<T>(e.s, a[i], al[i]);
        hi[i + 1] = r.hi;
        lo[i + 1] = r.lo;
    }
}

// Exp(a + al) = hi + lo for the halved vector a + al with h0 = |a| rounded (the caller's norm):
// the series below 1/16, the trigonometric form above, the identity with low part [0, al] at
// h0 = 0. Only the final roundings and O(2^-58) relative (sin_cos) are left.
template <class T>
inline void expmap_dd(const typename T::V* a, const typename T::V* al, typename T::V h0,
                      typename T::V* hi, typename T::V* lo) {
    using V = typename T::V;
    const V zero = T::set1(0.0), one = T::set1(1.0);
    const typename T::M za = T::eq(h0, zero);
    const typename T::M ser = T::mand(T::lt(h0, T::set1(0.0625)), T::mnot(za));
    const typename T::M trig = T::mnot(T::mor(ser, za));
    const ExpDD<T> e = choose<T, ExpDD<T>>(
        ser, trig, [&] { return exp_dd_series<T>(h0); },
        [&] {
            // lanes that do not use this regime take a = [1, 0, 0]: no 1/|a| = 1/0 there
            const V th[3] = {T::select(trig, a[0], one), T::select(trig, a[1], zero),
                             T::select(trig, a[2], zero)};
            const V tl[3] = {T::select(trig, al[0], zero), T::select(trig, al[1], zero),
                             T::select(trig, al[2], zero)};
            return exp_dd_trig<T>(th, tl);
        });
    exp_components<T>(e, a, al, hi, lo);
    hi[0] = T::select(za, one, hi[0]);
    lo[0] = T::select(za, zero, lo[0]);
    for (int i = 1; i < 4; ++i) {
        hi[i] = T::select(za, zero, hi[i]);
        lo[i] = T::select(za, al[i - 1], lo[i]);
    }
}

// ---- SLERP (eq. 35) -------------------------------------------------------------------------

// Beyond this |s| the core evaluates base Exp(s d) plainly (lanes leave it to the core).
constexpr double kSlerpScaleMax = 0x1p18;

// Whether SLERP takes the second form q2' Exp((eta - 1) d) (eta > 1/2 and |d| >= 1; eta = 1
// returns q2' itself): d's own error then weighs |eta - 1| < 1/2 instead of eta. dd2 = |d|^2.
template <class T>
inline typename T::M slerp_from_end(typename T::V eta, typename T::V dd2) {
    const typename T::V one = T::set1(1.0);
    return T::mand(T::gt(eta, T::set1(0.5)), T::mor(T::eq(eta, one), T::ge(dd2, one)));
}

// The second form's scale correction c: q1 Exp(eta d) has q1's norm, q2' Exp((eta - 1) d) has
// q2's; (1 + c) rescales by |q1|/|q2| = 1 + (|q1|^2 - |q2|^2)/2 + O(u^2) (unit inputs are only
// unit to ~u, which would otherwise pass to the result in full). 0 unless |c| < 2^-20.
template <class T>
inline typename T::V slerp_rescale(const typename T::V* q1, const typename T::V* q2) {
    const DDv<T> n1 = sum_squares<T, 4>(q1), n2 = sum_squares<T, 4>(q2);
    const typename T::V c = T::set1(0.5) * ((n1.hi - n2.hi) + (n1.lo - n2.lo));
    return T::select(T::lt(T::abs(c), T::set1(0x1p-20)), c, T::set1(0.0));
}

// Eq. 35 given d = q2 (-) q1 as a double-double: q(eta) = q1 Exp(eta d) = q2' Exp((eta - 1) d),
// q2' = +-q2 the geodesic's end (flip_of() says where it is -q2; called only when a lane takes
// the second form). The plan: the base q1 or q2', the scale s = eta or eta - 1 (exact), the
// scale correction c, and the trivial lanes whose result is base itself (eta = 0 gives q1 and
// eta = 1 gives q2' bit for bit).
template <class T>
struct SlerpPlan {
    typename T::M from_end, trivial;
    typename T::V base[4];
    DDv<T> s;
    typename T::V c;
};
template <class T, class Flip>
inline SlerpPlan<T> slerp_plan(const typename T::V* q1, const typename T::V* q2, typename T::V eta,
                               const DDv<T>* d, Flip&& flip_of) {
    using V = typename T::V;
    SlerpPlan<T> P;
    const V zero = T::set1(0.0), one = T::set1(1.0);
    const V dh[3] = {d[0].hi, d[1].hi, d[2].hi};
    P.from_end = slerp_from_end<T>(eta, dot3<T>(dh, dh));
    P.trivial = T::mor(T::eq(eta, zero), T::mand(P.from_end, T::eq(eta, one)));
    typename T::M flip = P.from_end;
    if (T::any(P.from_end)) flip = flip_of();
    for (int i = 0; i < 4; ++i)
        P.base[i] = T::select(P.from_end, T::select(flip, -q2[i], q2[i]), q1[i]);
    const DDv<T> e1 = two_sum<T>(eta, -one);  // eta - 1 exactly
    P.s = DDv<T>{T::select(P.from_end, e1.hi, eta), T::select(P.from_end, e1.lo, zero)};
    P.c = zero;
    if (T::any(T::mand(P.from_end, T::mnot(P.trivial))))
        P.c = T::select(P.from_end, slerp_rescale<T>(q1, q2), zero);
    return P;
}

// (1 + c) base Exp(s d) rounded once per component, s and d double-doubles (|s| below
// kSlerpScaleMax): s d, Exp and the product carried in double-double (so the error left is that
// rounding, sin/cos's and |s d|/2 times d's relative error). norm3: the caller's |x| of the
// halved vector. Returns the lanes whose factors are in the exact-product range.
template <class T, class Norm>
inline typename T::M compose_exp_scaled(const typename T::V* base, const DDv<T>& s, const DDv<T>* d,
                                        typename T::V c, Norm&& norm3, typename T::V* out) {
    using V = typename T::V;
    const V half = T::set1(0.5);
    V ah[3], al[3];
    for (int i = 0; i < 3; ++i) {
        const DDv<T> r = dd_scale<T>(s, d[i].hi, d[i].lo);
        ah[i] = half * r.hi;  // the halving of Exp(v) = exp(v/2)
        al[i] = half * r.lo;
    }
    V eh[4], el[4], h[4], l[4];
    expmap_dd<T>(ah, al, norm3(ah), eh, el);
    const typename T::M ok = T::mand(not_tiny<T, 3>(ah), not_tiny<T, 4>(eh));
    compose_dd<T>(base, eh, el, h, l);
    for (int i = 0; i < 4; ++i) out[i] = round_scaled<T>(h[i], l[i], c);
    return ok;
}

// ---- What the C entry points do per element ------------------------------------------------

// qc_between: q1^-1 q2 = q1^* q2 of lanes whose inputs are unit to rounding (where the C layer
// uses them as they are) and in the exact-product range.
template <class T>
inline typename T::M between_checked(const typename T::V* q1, const typename T::V* q2,
                                     typename T::V* out) {
    const typename T::V c[4] = {q1[0], -q1[1], -q1[2], -q1[3]};
    const typename T::M ok = T::mand(unit_to_rounding<T>(q1), unit_to_rounding<T>(q2));
    return T::mand(ok, compose_checked<T>(c, q2, out));
}

// qc_boxminus: q (-) p of the rotations as_rotation(q), as_rotation(p), rounded.
template <class T>
inline typename T::M boxminus_checked(const typename T::V* q_in, const typename T::V* p_in,
                                      typename T::V* out) {
    using V = typename T::V;
    V q[4] = {q_in[0], q_in[1], q_in[2], q_in[3]}, p[4] = {p_in[0], p_in[1], p_in[2], p_in[3]};
    typename T::M ok = T::mand(as_rotation<T>(q), as_rotation<T>(p));
    ok = T::mand(ok, T::mand(not_tiny<T, 4>(q), not_tiny<T, 4>(p)));
    if (!T::all(ok)) return ok;
    DDv<T> d[3];
    typename T::M flip;
    ok = boxminus_dd<T>(q, p, d, flip);
    for (int i = 0; i < 3; ++i) out[i] = d[i].hi;
    return ok;
}

// qc_boxplus: q (+) v = as_rotation(q) Exp(v) (eq. 32), rounded once per component; e = Exp(v).
template <class T>
inline typename T::M boxplus_checked(const typename T::V* q_in, const typename T::V* v,
                                     typename T::V* out, typename T::V* e) {
    using V = typename T::V;
    V q[4] = {q_in[0], q_in[1], q_in[2], q_in[3]};
    typename T::M ok = T::mand(as_rotation<T>(q), not_tiny<T, 4>(q));
    const V half = T::set1(0.5);
    const V a[3] = {half * v[0], half * v[1], half * v[2]};
    const V s = sum_squares_clamped<T>(a);
    ok = T::mand(ok, exp_pure_accepts<T>(a, s));
    if (!T::all(ok)) return ok;
    const Quat4<T> r = exp_pure_sq<T>(a, s);
    e[0] = r.w;
    e[1] = r.x;
    e[2] = r.y;
    e[3] = r.z;
    compose<T>(q, e, out);
    return T::mand(not_tiny<T, 4>(e), finite<T, 4>(out));
}
template <class T>
inline typename T::M boxplus_checked(const typename T::V* q_in, const typename T::V* v,
                                     typename T::V* out) {
    typename T::V e[4];
    return boxplus_checked<T>(q_in, v, out, e);
}

// qc_slerp: d = q2 (-) q1 rounded (also to dv unless null), then the plan and
// compose_exp_scaled, for the rotations as_rotation(q1), as_rotation(q2) and a finite eta. Lanes
// with |s| below kProductMin (s d's products could underflow) or at or above kSlerpScaleMax (the
// core's plain form) are the core's.
template <class T>
inline typename T::M slerp_checked(const typename T::V* q1_in, const typename T::V* q2_in,
                                   typename T::V eta, typename T::V* out,
                                   typename T::V* dv = nullptr) {
    using V = typename T::V;
    V a[4] = {q1_in[0], q1_in[1], q1_in[2], q1_in[3]};
    V b[4] = {q2_in[0], q2_in[1], q2_in[2], q2_in[3]};
    const V zero = T::set1(0.0);
    typename T::M ok = T::eq(eta - eta, zero);
    ok = T::mand(ok, T::mand(as_rotation<T>(a), as_rotation<T>(b)));
    ok = T::mand(ok, T::mand(not_tiny<T, 4>(a), not_tiny<T, 4>(b)));
    if (!T::all(ok)) return ok;
    DDv<T> d[3];
    typename T::M flip;
    ok = boxminus_dd<T>(b, a, d, flip);
    if (!T::all(ok)) return ok;
    for (int i = 0; i < 3; ++i) d[i].lo = zero;  // the C layer's d is rounded
    if (dv != nullptr)
        for (int i = 0; i < 3; ++i) dv[i] = d[i].hi;
    const SlerpPlan<T> P = slerp_plan<T>(a, b, eta, d, [&] { return flip; });
    const V as = T::abs(P.s.hi);
    typename T::M good =
        T::mand(T::lt(as, T::set1(kSlerpScaleMax)), T::ge(as, T::set1(kProductMin)));
    // lanes the core redoes take s = 0 (the identity): no overflowing s d or sin/cos of it
    const DDv<T> s{T::select(good, P.s.hi, zero), T::select(good, P.s.lo, zero)};
    V o[4];
    good = T::mand(good, compose_exp_scaled<T>(
                             P.base, s, d, P.c, [](const V* x) { return plain_norm<T, 3>(x); }, o));
    for (int i = 0; i < 4; ++i) out[i] = T::select(P.trivial, P.base[i], o[i]);
    return T::mand(T::mor(good, P.trivial), finite<T, 4>(out));
}

}  // namespace lanes
}  // namespace quatcalc
