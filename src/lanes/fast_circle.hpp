// SPDX-License-Identifier: MIT
// The fast tier's transcendental half in lanes: sin, cos and sin(x)/x, atan2 of a ratio, and
// from them Exp, Log, (+), (-) and SLERP, in plain double arithmetic (polynomials and IEEE
// operations in a fixed order, no libm), so that the width-1 instance and the SIMD instances
// give the same bits. The accurate tier's Cody-Waite constants (trig.hpp), series tails
// (trig.hpp, atan.hpp) and arctangent table (atan.hpp) are reused without their low parts.
// Quaternions are arrays w, x, y, z of lanes values, vectors x, y, z. The *_checked forms
// return the lanes a kernel stores (the single-element call takes this formula and succeeds);
// they decline a block without computing it when a lane is outside their range.
#pragma once

#include "atan.hpp"
#include "fast.hpp"
#include "rotation.hpp"
#include "tolerances.hpp"
#include "trig.hpp"

namespace quatcalc {
namespace lanes {

template <class T>
struct FastTrig {
    typename T::V sin, cos, sinc;  // sin x, cos x, sin(x)/x
};

// sin, cos and sin(x)/x of x + xl in plain double, |x| < kTrigMax, xl a low part of x (a few
// ulp at most) or 0. Reduction r = x - k pi/2 (k = round(2x/pi)) with trig.hpp's constants:
// k C1 and k C2 are exact, x - k C1 is exact (trig.hpp), so r has one rounding (0.5 ulp(r),
// |r| <= pi/4 + 2^-27). Then the Taylor series of trig.hpp in z = r^2 with plain tails:
// sin r = r + r (z P), P = -1/6 + z Sp; sin(r)/r = 1 + z P; cos r = 1 - z/2 + z^2 (1/24 +
// z U), its leading 1 - z/2 with the rounding error put back ((1 - c) - z/2 is exact). Each of
// sin r, cos r within about 0.6 ulp of 1. The quadrant by selects; sin(x)/x is 1 + z P for
// k = 0 (relative accuracy down to the smallest x) and sin x / (x + xl) otherwise.
template <class T>
[[gnu::always_inline]] inline FastTrig<T> fast_sin_cos(typename T::V x, typename T::V xl) {
    using V = typename T::V;
    auto c = [](double a) { return T::set1(a); };
    const V k = round_int<T>(x * c(kTwoOverPi));
    const V t = x - k * c(kPiHalf1);  // exact
    const V r = t + (xl - (k * c(kPiHalf2) + k * c(kPiHalf3)));
    const V z = r * r;
    const V zP = z * (c(-0x1.5555555555555p-3) + z * sin_tail<T>(z));
    const V s = r + r * zP;
    const V hz = c(0.5) * z, one = c(1.0);
    const V w = one - hz;
    const V co = w + (((one - w) - hz) + (z * z) * (c(0x1.5555555555555p-5) + z * cos_tail<T>(z)));
    // x = r + j pi/2, j = k mod 4 in {-2, ..., 2}, as in sin_cos
    const V j = k - c(4.0) * round_int<T>(c(0.25) * k);
    const V aj = T::abs(j);
    const typename T::M odd = T::eq(aj, one), two = T::eq(aj, c(2.0));
    const typename T::M sneg = T::mor(two, T::eq(j, c(-1.0)));
    const typename T::M cneg = T::mor(two, T::eq(j, one));
    const V so = T::select(odd, co, s), cs = T::select(odd, s, co);
    FastTrig<T> o;
    o.sin = T::select(sneg, -so, so);
    o.cos = T::select(cneg, -cs, cs);
    const typename T::M k0 = T::eq(k, c(0.0));
    // (k = 0 lanes divide by 1: no 0/0 at x = 0)
    o.sinc = T::select(k0, one + zP, o.sin / T::select(k0, one, x + xl));
    return o;
}

// atan(y/x), or pi/2 - atan(y/x) in the lanes of co, for 0 <= y <= x, x > 0, in plain double:
// atan_ratio's reduction (atan.hpp) to r = (y - x Tj)/(x + y Tj), |r| <= 0.1716, with
// y - x Tj exact (Sterbenz) and Tj a power of two or 0, then r + r z p(z) (z = r^2) and the
// table constant atan(Tj) (or pi/2 - atan(Tj)) with its low part added to the small term.
// Error: about 1 u of |r| (<= 0.29 of the angle) from the quotient and 0.5 ulp of the sum.
template <class T>
[[gnu::always_inline]] inline typename T::V fast_atan_ratio(typename T::V y, typename T::V x,
                                                            typename T::M co) {
    using V = typename T::V;
    V j = T::set1(0.0) - T::exponent((y / x) * T::set1(1.4142135623730951));
    j = T::vmax(T::vmin(j, T::set1(9.0)), T::set1(0.0));
    const V Tj = T::lookup16(kAtanT, j);
    const V r = (y - x * Tj) / (x + y * Tj);
    const V z = r * r;
    const V a = r + r * (z * atan_tail<T>(z));
    const V ch = T::select(co, T::lookup16(kAtanCoHi, j), T::lookup16(kAtanHi, j));
    const V cl = T::select(co, T::lookup16(kAtanCoLo, j), T::lookup16(kAtanLo, j));
    return ch + (T::select(co, -a, a) + cl);
}

// ---- Exp (eq. 13, 15) ---------------------------------------------------------------------

// Components below this are left out of |v|^2 (their squares, < 2^-800, are below its last
// bit), so that no exact square underflows and every traits class forms the same sum.
constexpr double kFastSquareMin = 0x1p-400;
// x with the components below kFastSquareMin set to 0.
template <class T>
[[gnu::always_inline]] inline void fast_drop_tiny(const typename T::V* x, typename T::V* o) {
    for (int i = 0; i < 3; ++i)
        o[i] = T::select(T::lt(T::abs(x[i]), T::set1(kFastSquareMin)), T::set1(0.0), x[i]);
}

// q = Exp(v) = [cos h, sin(h)/h v/2], h = |v|/2, for max |v_i| < kTrigMax. The weight of h's
// error in q is 1, and a plainly rounded |v| is off by up to about 1.5 u of h (6 u at h = 4):
// h is taken from exact squares (sum_squares, as a double-double) and one Newton correction
// of the square root, so that only fast_sin_cos's roundings and the final products are left.
//
// What J_r(v) takes from it (fast_right_jacobian): the trig of h, |v|^2 and v with the
// components left out of |v|^2 set to 0.
template <class T>
struct FastExpParts {
    FastTrig<T> f;
    typename T::V t2, v[3];
};
template <class T>
[[gnu::always_inline]] inline FastExpParts<T> fast_expmap_parts(const typename T::V* v,
                                                                typename T::V* q) {
    using V = typename T::V;
    const V zero = T::set1(0.0), one = T::set1(1.0), half = T::set1(0.5);
    V a[3];
    fast_drop_tiny<T>(v, a);
    const DDv<T> S = sum_squares<T, 3>(a);
    const typename T::M nz = T::gt(S.hi, zero);
    const V s = T::select(nz, S.hi, one);  // (v = 0 takes 1: no 0/0 below)
    const V H = T::sqrt(s);
    const DDv<T> p = two_prod<T>(H, H);
    const V h = T::select(nz, half * H, zero);
    const V hl = T::select(nz, (((s - p.hi) - p.lo) + S.lo) / (T::set1(4.0) * H), zero);
    const FastTrig<T> f = fast_sin_cos<T>(h, hl);
    q[0] = f.cos;
    for (int i = 0; i < 3; ++i) q[i + 1] = f.sinc * (half * v[i]);
    return {f, S.hi, {a[0], a[1], a[2]}};
}
template <class T>
[[gnu::always_inline]] inline void fast_expmap(const typename T::V* v, typename T::V* q) {
    fast_expmap_parts<T>(v, q);
}
template <class T>
inline typename T::M fast_expmap_checked(const typename T::V* v, typename T::V* q) {
    // (vmax drops NaNs: the finiteness test is its own)
    const typename T::M ok = T::mand(finite<T, 3>(v), T::lt(max_abs<T, 3>(v), T::set1(kTrigMax)));
    if (!T::all(ok)) return ok;
    fast_expmap<T>(v, q);
    return ok;
}

// ---- Log ----------------------------------------------------------------------------------

// v = Log(q) = k qv for q canonical (canonical_flip), k = 2 phi/|qv|, phi = atan2(|qv|, w): for
// |qv| < w/128 (log_series_regime) k = (2 + 2 z p(z))/w with z = |qv|^2/w^2 (atan(t)/t =
// 1 + z p, atan.hpp's tail), which needs no |qv| and keeps relative accuracy for the smallest
// angles (whose squares underflow); elsewhere phi by fast_atan_ratio of min(|qv|, w) over
// max(|qv|, w). Scale-invariant: q need not be unit. Returns k and the canonical w (for
// J_r^-1(v), fast_right_jacobian_inverse: (phi) cot(phi) = k w / 2).
template <class T>
struct FastLogParts {
    typename T::V k, w;
};
template <class T>
[[gnu::always_inline]] inline FastLogParts<T> fast_logmap_parts(const typename T::V* q_in,
                                                                typename T::V* v) {
    using V = typename T::V;
    const typename T::M flip = canonical_flip<T>(q_in[0], q_in[1], q_in[2], q_in[3]);
    V q[4];
    for (int i = 0; i < 4; ++i) q[i] = T::select(flip, -q_in[i], q_in[i]);
    const V one = T::set1(1.0), w = q[0];
    const V s = sum_squares_plain<T, 3>(q + 1), nv = T::sqrt(s);
    const typename T::M ser = log_series_regime<T>(w, nv);
    V k = one;
    if (!T::all(ser)) {
        // (series lanes take |qv| = 1: no 0/0)
        const V n = T::select(ser, one, nv);
        const V phi = fast_atan_ratio<T>(T::vmin(n, w), T::vmax(n, w), T::gt(n, w));
        k = (phi + phi) / n;
    }
    if (T::any(ser)) {
        const V ws = T::select(ser, w, one);  // (w > 0 there; other lanes take 1)
        const V z = s / (ws * ws);
        k = T::select(ser, (T::set1(2.0) + (z + z) * atan_tail<T>(z)) / ws, k);
    }
    for (int i = 0; i < 3; ++i) v[i] = k * q[i + 1];
    return {k, w};
}
template <class T>
[[gnu::always_inline]] inline void fast_logmap(const typename T::V* q, typename T::V* v) {
    fast_logmap_parts<T>(q, v);
}
// Lanes whose q is clearly unit (every unit test of the C layer accepts them).
template <class T>
inline typename T::M fast_logmap_checked(const typename T::V* q, typename T::V* v) {
    const typename T::M ok = clearly_unit<T>(q);
    if (!T::all(ok)) return ok;
    fast_logmap<T>(q, v);
    return ok;
}

// ---- (+) and (-) (eq. 32, 33) ----------------------------------------------------------------

// q (+) v = r Exp(v), r the rotation of q (fast_rotation), times 1 - d/2 with d = |r|^2 - 1
// (exact subtraction): the product of r/|r| to O(d^2), as in fast_between. max |v_i| <
// kTrigMax. Also writes e = Exp(v) and returns its parts (for qc_fast_boxplus_j).
template <class T>
[[gnu::always_inline]] inline FastExpParts<T> fast_boxplus_parts(const typename T::V* q,
                                                                 const typename T::V* v,
                                                                 typename T::V* o,
                                                                 typename T::V* e) {
    using V = typename T::V;
    V r[4];
    fast_rotation<T>(q, r);
    const FastExpParts<T> x = fast_expmap_parts<T>(v, e);
    fast_compose<T>(r, e, o);
    const V hd = (sum_squares_plain<T, 4>(r) - T::set1(1.0)) * T::set1(0.5);
    for (int i = 0; i < 4; ++i) o[i] = o[i] - o[i] * hd;
    return x;
}
template <class T>
[[gnu::always_inline]] inline void fast_boxplus(const typename T::V* q, const typename T::V* v,
                                                typename T::V* o) {
    typename T::V e[4];
    fast_boxplus_parts<T>(q, v, o, e);
}
// The lanes the quick forms of (+) compute (q clearly unit, max |v_i| < kTrigMax).
template <class T>
inline typename T::M fast_boxplus_ok(const typename T::V* q, const typename T::V* v) {
    const typename T::M ok = T::mand(clearly_unit<T>(q), finite<T, 3>(v));
    return T::mand(ok, T::lt(max_abs<T, 3>(v), T::set1(kTrigMax)));
}
template <class T>
inline typename T::M fast_boxplus_checked(const typename T::V* q, const typename T::V* v,
                                          typename T::V* o) {
    const typename T::M ok = fast_boxplus_ok<T>(q, v);
    if (!T::all(ok)) return ok;
    fast_boxplus<T>(q, v, o);
    return ok;
}

// q (-) p = Log(p^* q): Log is scale-invariant, so neither input is normalised.
// Returns the Log's parts (for qc_fast_boxminus_j).
template <class T>
[[gnu::always_inline]] inline FastLogParts<T> fast_boxminus_parts(const typename T::V* q,
                                                                  const typename T::V* p,
                                                                  typename T::V* o) {
    const typename T::V pc[4] = {p[0], -p[1], -p[2], -p[3]};
    typename T::V r[4];
    fast_compose<T>(pc, q, r);
    return fast_logmap_parts<T>(r, o);
}
template <class T>
[[gnu::always_inline]] inline void fast_boxminus(const typename T::V* q, const typename T::V* p,
                                                 typename T::V* o) {
    fast_boxminus_parts<T>(q, p, o);
}
template <class T>
inline typename T::M fast_boxminus_checked(const typename T::V* q, const typename T::V* p,
                                           typename T::V* o) {
    const typename T::M ok = T::mand(clearly_unit<T>(q), clearly_unit<T>(p));
    if (!T::all(ok)) return ok;
    fast_boxminus<T>(q, p, o);
    return ok;
}

// ---- SLERP (eq. 35-37) ----------------------------------------------------------------------

// |eta| below this takes the fast formula (then |eta| Omega < kTrigMax); beyond, the accurate.
constexpr double kFastEtaMax = 0x1p20;

// slerp(q1, q2, eta) on the shortest geodesic as a r1 + b r2 (the same curve as q1 (+) eta
// (q2 (-) q1), eq. 35): r1, r2 the rotations of q1, q2 (fast_rotation), r2 turned to the sign
// nearer r1 (dot >= 0; at a dot of exactly 0 boxminus's sign rule, on the vector part of
// r1^* r2), Omega = 2 atan2(|r1 - r2|, |r1 + r2|) in [0, pi/2] the angle between them (accurate
// at every angle, unlike acos of the dot), a = (1 - eta) S((1 - eta) Omega) / S(Omega),
// b = eta S(eta Omega) / S(Omega) with S(x) = sin(x)/x (no 0/0 at Omega = 0), each scaled by
// 1 - d/2 (d = |r|^2 - 1: r/|r| to O(d^2)), the sum brought back to unit norm to first order.
// eta = 0 and eta = 1 return r1 and the signed r2 exactly. |eta| < kFastEtaMax.
template <class T>
[[gnu::always_inline]] inline void fast_slerp(const typename T::V* q1, const typename T::V* q2,
                                              typename T::V eta, typename T::V* o) {
    using V = typename T::V;
    const V zero = T::set1(0.0), one = T::set1(1.0), half = T::set1(0.5);
    V r1[4], r2[4];
    fast_rotation<T>(q1, r1);
    fast_rotation<T>(q2, r2);
    const V dot = ((r1[0] * r2[0] + r1[1] * r2[1]) + r1[2] * r2[2]) + r1[3] * r2[3];
    typename T::M flip = T::lt(dot, zero);
    const typename T::M tie = T::eq(dot, zero);
    if (T::any(tie)) {
        const V c[4] = {r1[0], -r1[1], -r1[2], -r1[3]};
        V t[4];
        fast_compose<T>(c, r2, t);
        flip = T::mor(flip, T::mand(tie, canonical_flip<T>(zero, t[1], t[2], t[3])));
    }
    V dm[4], dp[4];
    for (int i = 0; i < 4; ++i) {
        r2[i] = T::select(flip, -r2[i], r2[i]);
        dm[i] = r1[i] - r2[i];
        dp[i] = r1[i] + r2[i];
    }
    const V h = fast_atan_ratio<T>(plain_norm<T, 4>(dm), plain_norm<T, 4>(dp), T::lt(one, zero));
    const V om = h + h, e1 = one - eta;
    const V rs = one / fast_sin_cos<T>(om, zero).sinc;
    const V hd1 = half * (sum_squares_plain<T, 4>(r1) - one);
    const V hd2 = half * (sum_squares_plain<T, 4>(r2) - one);
    const V sa = (e1 * fast_sin_cos<T>(e1 * om, zero).sinc) * rs;
    const V sb = (eta * fast_sin_cos<T>(eta * om, zero).sinc) * rs;
    const V a = sa - sa * hd1, b = sb - sb * hd2;
    V x[4];
    for (int i = 0; i < 4; ++i) x[i] = a * r1[i] + b * r2[i];
    // the roundings of a and b (a few u of each, up to |eta| + 1 in size) leave x off the unit
    // sphere more than off the geodesic: x (1 - e/2), e = |x|^2 - 1, takes the norm's part out
    const V he = half * (sum_squares_plain<T, 4>(x) - one);
    const typename T::M at0 = T::eq(eta, zero), at1 = T::eq(eta, one);
    for (int i = 0; i < 4; ++i)
        o[i] = T::select(at0, r1[i], T::select(at1, r2[i], x[i] - x[i] * he));
}
template <class T>
inline typename T::M fast_slerp_checked(const typename T::V* q1, const typename T::V* q2,
                                        typename T::V eta, typename T::V* o) {
    typename T::M ok = T::mand(clearly_unit<T>(q1), clearly_unit<T>(q2));
    ok = T::mand(ok, T::lt(T::abs(eta), T::set1(kFastEtaMax)));
    if (!T::all(ok)) return ok;
    fast_slerp<T>(q1, q2, eta, o);
    return ok;
}

}  // namespace lanes
}  // namespace quatcalc
