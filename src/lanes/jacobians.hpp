// SPDX-License-Identifier: MIT
// Jacobians on SO(3) in lanes, in the convention of eq. 67: the right Jacobian of Exp and its
// inverse (series and closed forms of their coefficients, the matrix rounded about once per
// entry), and the value-and-Jacobian forms of the operations (eq. 74-85) with their *_checked
// forms, which share the work between the value and its Jacobians. The formulas beyond the
// notes are in docs/jacobians.md. Matrices are 9 lanes values, row-major.
#pragma once

#include "algebra.hpp"
#include "circle.hpp"
#include "dd.hpp"
#include "rotation.hpp"
#include "tolerances.hpp"
#include "trig.hpp"

namespace quatcalc {
namespace lanes {

// sum_{i < n} c_i x^i
template <class T>
inline typename T::V horner(const double* c, int n, typename T::V x) {
    typename T::V s = T::set1(c[n - 1]);
    for (int i = n - 2; i >= 0; --i) s = T::set1(c[i]) + x * s;
    return s;
}

// |v| as t + tl: a double-double where 2^-20 < max |v_i| (below, the plain norm with tl = 0:
// the angle's rounding no longer matters). Why the low part: near pi the coefficients are
// sensitive to the angle (t a'/a = -2 at pi for J_r's a), so the ~1 u rounding of |v| alone
// would cost ~2 u. Components 0 or in [kProductMin, 2^400) (exact squares).
template <class T>
inline DDv<T> jacobian_angle(const typename T::V* v) {
    using V = typename T::V;
    const typename T::M dd = T::gt(max_abs<T, 3>(v), T::set1(0x1p-20));
    const DDv<T> plain{plain_norm<T, 3>(v), T::set1(0.0)};
    if (!T::any(dd)) return plain;
    // lanes of the plain norm take [1, 0, 0] here: no 0/0 in dd_sqrt at v = 0
    const V one = T::set1(1.0), zero = T::set1(0.0);
    const V u[3] = {T::select(dd, v[0], one), T::select(dd, v[1], zero), T::select(dd, v[2], zero)};
    return DDv<T>::select(dd, dd_sqrt<T>(dd_sum_squares<T, 3>(u)), plain);
}

// ---- coefficients of J_r(v) = I - a [v x] + b [v x]^2 -----------------------------------------
//   a = (1 - cos t)/t^2,   b = (t - sin t)/t^3,   and for t >= 2 also d = 1 - b t^2 = sin(t)/t.
//
// Thresholds (analysis): the closed form of b divides t - sin t ~ t^3/6 by t^3; sin t carries
// an absolute error ~u t, so b's relative error would be ~6u/t^2 (384 u at t = 0.125). Its
// weight in J_r is b t^2, an absolute ~u in J_r: enough to spoil a 2 u bound. Hence both
// coefficients use their Taylor series (alternating, term ratio t^2/((2k+3)(2k+4))) up to
// t = 2, where the series' condition number (cosh t - 1)/(1 - cos t) is < 2 and the closed
// form's cancellation t/(t - sin t) is < 1.9. The series lengths make the first neglected term
// < 2^-56 relative at t = 2 (a: 4^13/28! * 2, b: 4^12/27! * 6); below t = 1/8 six terms
// suffice (first neglected: t^12/14! * 2, t^12/15! * 6 < 2^-60).
constexpr double kExpSeriesA[13] = {1.0 / 2,
                                    -1.0 / 24,
                                    1.0 / 720,
                                    -1.0 / 40320,
                                    1.0 / 3628800,
                                    -1.0 / 479001600,
                                    1.0 / 87178291200.0,
                                    -1.0 / 20922789888000.0,
                                    1.0 / 6402373705728000.0,
                                    -1.0 / 2432902008176640000.0,
                                    1.0 / 1.1240007277776077e21,
                                    -1.0 / 6.2044840173323941e23,
                                    1.0 / 4.0329146112660565e26};
constexpr double kExpSeriesB[12] = {1.0 / 6,
                                    -1.0 / 120,
                                    1.0 / 5040,
                                    -1.0 / 362880,
                                    1.0 / 39916800,
                                    -1.0 / 6227020800.0,
                                    1.0 / 1307674368000.0,
                                    -1.0 / 355687428096000.0,
                                    1.0 / 121645100408832000.0,
                                    -1.0 / 5.109094217170944e19,
                                    1.0 / 2.585201673888498e22,
                                    -1.0 / 1.5511210043330986e25};
// Above this angle the diagonal of J_r uses d = sin(t)/t and that of J_r^-1 (t/2) cot(t/2),
// both accurate closed forms there; below, c t^2 <= 0.55 and 1 - c t^2 is benign.
constexpr double kDiagSwitch = 2.0;
constexpr double kSmallSeries = 0.125;

// The coefficients with the diagonal of J, diag + diag_lo = 1 - b t^2 (J_r) or 1 - c t^2
// (J_r^-1), and p, the coefficient of [v x].
template <class T>
struct SeriesCoefficients {
    typename T::V p, c, diag, diag_lo;
    static SeriesCoefficients select(typename T::M m, const SeriesCoefficients& x,
                                     const SeriesCoefficients& y) {
        return {T::select(m, x.p, y.p), T::select(m, x.c, y.c), T::select(m, x.diag, y.diag),
                T::select(m, x.diag_lo, y.diag_lo)};
    }
};

// 1 - c t^2 = hi + lo for t = t + tl (c t^2 <= 0.55).
template <class T>
inline DDv<T> one_minus_ct2(typename T::V c, const DDv<T>& t) {
    const DDv<T> t2 = two_prod<T>(t.hi, t.hi), P = two_prod<T>(c, t2.hi);
    const DDv<T> S = two_sum<T>(T::set1(1.0), -P.hi);
    return {S.hi, S.lo - P.lo - c * (t2.lo + T::set1(2.0) * t.hi * t.lo)};
}

// t < 2: the series of a and b with n terms, corrected to first order in t^2's exact low part
// by their derivatives (4 terms: the correction is ~u relative, so 1e-3 relative accuracy of the
// derivative is plenty).
template <class T>
inline SeriesCoefficients<T> exp_coefficients_series(const DDv<T>& t, int na, int nb) {
    using V = typename T::V;
    const double* ka = kExpSeriesA;
    const double* kb = kExpSeriesB;
    const DDv<T> tt = two_prod<T>(t.hi, t.hi);
    const V t2 = tt.hi, dt2 = tt.lo + T::set1(2.0) * t.hi * t.lo;
    auto c = [](double x) { return T::set1(x); };
    const V da = c(ka[1]) + t2 * (c(2 * ka[2]) + t2 * (c(3 * ka[3]) + t2 * c(4 * ka[4])));
    const V db = c(kb[1]) + t2 * (c(2 * kb[2]) + t2 * (c(3 * kb[3]) + t2 * c(4 * kb[4])));
    const V a = horner<T>(ka, na, t2) + da * dt2, b = horner<T>(kb, nb, t2) + db * dt2;
    const DDv<T> d = one_minus_ct2<T>(b, t);
    return {-a, b, d.hi, d.lo};
}

// t >= 2: 1 - cos t >= 1.41 and t - sin t >= 1.09, no cancellation left; quotients of
// double-double numerators and denominators with sin and cos of t + tl in double-double.
template <class T>
inline SeriesCoefficients<T> exp_coefficients_closed(const DDv<T>& t) {
    using V = typename T::V;
    const SinCos<T> sc = sin_cos<T>(t);
    const DDv<T> tt = two_prod<T>(t.hi, t.hi);
    const DDv<T> t2{tt.hi, tt.lo + T::set1(2.0) * t.hi * t.lo};
    const DDv<T> t3 = mul_dd<T>(t2, t);
    const DDv<T> n1 = two_sum<T>(T::set1(1.0), -sc.cos.hi);
    const DDv<T> n2 = two_sum<T>(t.hi, -sc.sin.hi);
    const DDv<T> a = dd_div<T>(DDv<T>{n1.hi, n1.lo - sc.cos.lo}, t2);
    const DDv<T> b = dd_div<T>(DDv<T>{n2.hi, n2.lo + (t.lo - sc.sin.lo)}, t3);
    const DDv<T> d = dd_div<T>(sc.sin, t);
    const V dh = d.hi + d.lo;
    return {-(a.hi + a.lo), b.hi + b.lo, dh, T::set1(0.0)};
}

// J_r's p = -a, c = b and diagonal 1 - b t^2, by the regimes of t (t <= kTrigMax).
template <class T>
inline SeriesCoefficients<T> exp_coefficients(const DDv<T>& t) {
    using R = SeriesCoefficients<T>;
    const typename T::M series = T::lt(t.hi, T::set1(kDiagSwitch));
    const typename T::M small = T::lt(t.hi, T::set1(kSmallSeries));
    return choose<T, R>(
        series, T::mnot(series),
        [&] {
            // lanes of the closed form take t = 0 here: the series' powers would overflow
            const DDv<T> u = DDv<T>::select(series, t, DDv<T>{T::set1(0.0), T::set1(0.0)});
            return choose<T, R>(
                small, T::mand(series, T::mnot(small)),
                [&] { return exp_coefficients_series<T>(u, 6, 6); },
                [&] { return exp_coefficients_series<T>(u, 13, 12); });
        },
        [&] {
            // lanes of the series take t = 2: sin_cos needs t >= 1/16
            const DDv<T> u = DDv<T>::select(series, DDv<T>{T::set1(2.0), T::set1(0.0)}, t);
            return exp_coefficients_closed<T>(u);
        });
}

// ---- coefficient of J_r^-1(v) = I + 1/2 [v x] + c [v x]^2 ---------------------------------------
// c = 1/t^2 - (1 + cos t)/(2 t sin t) = 1/t^2 - cot(t/2)/(2 t), finite at t = pi; singular at
// t = 2 pi k, k >= 1 (the callers keep away from those).
//
// Thresholds (analysis): c = sum_{n>=1} |B_2n|/(2n)! t^(2n-2) (from the Laurent series of
// x cot x), all terms positive, so Horner's rule is accurate to ~1 u for any t inside the radius
// 2 pi; the closed form subtracts two terms of size 1/t^2 from c ~ 1/12 (cancellation 12/t^2:
// 768 at t = 0.125, still 2.8 at t = 2, whose error c t^2 carries into J_r^-1 at ~1 u).
// So the series is used on [0, pi] (term ratio <= t^2/(4 pi^2) = 1/4; 28 terms make the first
// neglected one < 2^-56 relative at pi; 7 below t = 1/8, first neglected < 2^-60) and the closed
// form beyond pi. The diagonal 1 - c t^2 is (t/2) cot(t/2) from t = 2 on.
constexpr double kLogSeries[28] = {
    8.33333333333333287e-02, 1.38888888888888894e-03, 3.30687830687830710e-05,
    8.26719576719576754e-07, 2.08767569878681002e-08, 5.28419013868749322e-10,
    1.33825365306846789e-11, 3.38968029632258272e-13, 8.58606205627784517e-15,
    2.17486869855806192e-16, 5.50900282836022953e-18, 1.39544646858125223e-19,
    3.53470703962946728e-21, 8.95351742703754628e-23, 2.26795245233768293e-24,
    5.74479066887220246e-26, 1.45517247561486496e-27, 3.68599494066531029e-29,
    9.33673425709504507e-31, 2.36502241570062995e-32, 5.99067176248213414e-34,
    1.51745488446829032e-35, 3.84375812545418860e-37, 9.73635307264669126e-39,
    2.46624704420068111e-40, 6.24707674182074342e-42, 1.58240302446449140e-43,
    4.00827368594893575e-45};

// t <= pi: the series with n terms, corrected by dc/d(t^2) (12 terms of the differentiated
// series, term ratio <= 1/4: 1e-7 relative) times t^2's exact low part.
template <class T>
inline typename T::V log_coefficient_series(const DDv<T>& t, int n) {
    using V = typename T::V;
    const DDv<T> tt = two_prod<T>(t.hi, t.hi);
    const V t2 = tt.hi, dt2 = tt.lo + T::set1(2.0) * t.hi * t.lo;
    V dc = T::set1(12 * kLogSeries[12]);
    for (int k = 11; k >= 1; --k) dc = T::set1(k * kLogSeries[k]) + t2 * dc;
    return horner<T>(kLogSeries, n, t2) + dc * dt2;
}
// t > pi: 1/t^2 - cot(h)/(2 t), h = t/2, with its derivative times tl:
// c' = -2/t^3 + cot(h)/(2 t^2) + 1/(4 t sin^2 h).
template <class T>
inline typename T::V log_coefficient_closed(const DDv<T>& t) {
    using V = typename T::V;
    const V h = T::set1(0.5) * t.hi;
    const SinCos<T> sc = sin_cos<T>(DDv<T>{h, T::set1(0.0)});
    const V sh = sc.sin.hi + sc.sin.lo, ch = sc.cos.hi + sc.cos.lo, ct = ch / sh;
    const V tt = t.hi * t.hi;
    const V c0 = T::set1(1.0) / tt - T::set1(0.5) * ct / t.hi;
    const V d =
        -T::set1(2.0) / (tt * t.hi) + T::set1(0.5) * ct / tt + T::set1(0.25) / (t.hi * sh * sh);
    return c0 + d * t.lo;
}
// (t/2) cot(t/2) for t >= 2 (h cos h / sin h, h = (t + tl)/2, in double-double), rounded.
template <class T>
inline typename T::V log_diag(const DDv<T>& t) {
    const typename T::V half = T::set1(0.5);
    const DDv<T> h{half * t.hi, half * t.lo};
    const SinCos<T> sc = sin_cos<T>(h);
    const DDv<T> r = dd_div<T>(mul_dd<T>(h, sc.cos), sc.sin);
    return r.hi + r.lo;
}

// One lanes value as a regime's result (for choose).
template <class T>
struct Lane {
    typename T::V x;
    static Lane select(typename T::M m, const Lane& a, const Lane& b) {
        return {T::select(m, a.x, b.x)};
    }
};

// J_r^-1's p = 1/2, c and diagonal 1 - c t^2, by the regimes of t (t <= kTrigMax, away from
// 2 pi k). Lanes that do not use a regime evaluate it at a harmless angle (0 for the series,
// whose powers would overflow for large t; 4 for the closed form, which divides by sin(t/2)).
template <class T>
inline SeriesCoefficients<T> log_coefficients(const DDv<T>& t) {
    using V = typename T::V;
    using L = Lane<T>;
    const V zero = T::set1(0.0);
    const typename T::M series = T::le(t.hi, T::set1(kPi));
    const typename T::M small = T::lt(t.hi, T::set1(kSmallSeries));
    const V c = choose<T, L>(
                    series, T::mnot(series),
                    [&] {
                        const DDv<T> u = DDv<T>::select(series, t, DDv<T>{zero, zero});
                        return choose<T, L>(
                            small, T::mand(series, T::mnot(small)),
                            [&] { return L{log_coefficient_series<T>(u, 7)}; },
                            [&] { return L{log_coefficient_series<T>(u, 28)}; });
                    },
                    [&] {
                        const DDv<T> u = DDv<T>::select(series, DDv<T>{T::set1(4.0), zero}, t);
                        return L{log_coefficient_closed<T>(u)};
                    })
                    .x;
    const typename T::M near = T::lt(t.hi, T::set1(kDiagSwitch));
    const DDv<T> d = choose<T, DDv<T>>(
        near, T::mnot(near),
        [&] {
            const DDv<T> u = DDv<T>::select(near, t, DDv<T>{zero, zero});
            return one_minus_ct2<T>(T::select(near, c, zero), u);
        },
        [&] {
            const DDv<T> u = DDv<T>::select(near, DDv<T>{T::set1(2.0), zero}, t);
            return DDv<T>{log_diag<T>(u), zero};
        });
    return {T::set1(0.5), c, d.hi, d.lo};
}

// J = I + p [v x] + c [v x]^2 = diag I + c v v^T + p [v x], with diag = 1 - c t^2 given (near
// t = pi, 1 - c t^2 of J_r and J_r^-1 tends to 0, so it is not formed from the cancelled
// difference of two O(1) numbers). Each entry is evaluated with error-free products and rounded
// about once: near pi ||J||_F ~ 1.3 while its entries are O(1), so the ~1.5 roundings per entry
// of the plain formula alone would approach 2 u normwise. Components 0 or in [kProductMin,
// 2^400).
template <class T>
inline void so3_series_matrix(const typename T::V* x, const SeriesCoefficients<T>& k,
                              typename T::V* J) {
    // c x_i x_j as hi + lo
    auto cxx = [&](int i, int j) {
        const DDv<T> P = two_prod<T>(x[i], x[j]), r = two_prod<T>(k.c, P.hi);
        return DDv<T>{r.hi, r.lo + k.c * P.lo};
    };
    // hi + lo + s p x_k, rounded once
    auto add_px = [&](const DDv<T>& h, int sg, int j) {
        const DDv<T> P = two_prod<T>(sgn<T>(sg, k.p), x[j]), S = two_sum<T>(h.hi, P.hi);
        return S.hi + (S.lo + h.lo + P.lo);
    };
    for (int i = 0; i < 3; ++i) {
        const DDv<T> h = cxx(i, i), S = two_sum<T>(k.diag, h.hi);
        J[4 * i] = S.hi + (S.lo + h.lo + k.diag_lo);
    }
    const DDv<T> c01 = cxx(0, 1), c02 = cxx(0, 2), c12 = cxx(1, 2);
    J[1] = add_px(c01, -1, 2);
    J[3] = add_px(c01, 1, 2);
    J[2] = add_px(c02, 1, 1);
    J[6] = add_px(c02, -1, 1);
    J[5] = add_px(c12, -1, 0);
    J[7] = add_px(c12, 1, 0);
}

// J_r(v) and J_r^-1(v) given t = |v| (jacobian_angle), t <= kTrigMax; J_r^-1 away from 2 pi k.
template <class T>
inline void right_jacobian(const typename T::V* v, const DDv<T>& t, typename T::V* J) {
    so3_series_matrix<T>(v, exp_coefficients<T>(t), J);
}
template <class T>
inline void right_jacobian_inverse(const typename T::V* v, const DDv<T>& t, typename T::V* J) {
    so3_series_matrix<T>(v, log_coefficients<T>(t), J);
}

// ---- small matrix helpers (exact moves) ------------------------------------------------------

template <class T>
inline void transpose3(const typename T::V* A, typename T::V* B, bool negate = false) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) B[3 * j + i] = negate ? -A[3 * i + j] : A[3 * i + j];
}
template <class T>
inline void identity3(typename T::V* J) {
    for (int i = 0; i < 9; ++i) J[i] = T::set1(i % 4 == 0 ? 1.0 : 0.0);
}
// [v x]
template <class T>
inline void hat3(const typename T::V* v, typename T::V* J) {
    const typename T::V z = T::set1(0.0);
    J[0] = z, J[1] = -v[2], J[2] = v[1];
    J[3] = v[2], J[4] = z, J[5] = -v[0];
    J[6] = -v[1], J[7] = v[0], J[8] = z;
}
// C = s A B (s = 1: A B) in the fixed order of the core's chain rules: entry (i, j) is
// p_0 + (p_1 + p_2), p_k = (s A_ik) B_kj.
template <class T>
inline void mul3(typename T::V s, const typename T::V* A, const typename T::V* B,
                 typename T::V* C) {
    for (int i = 0; i < 3; ++i) {
        const typename T::V a0 = s * A[3 * i], a1 = s * A[3 * i + 1], a2 = s * A[3 * i + 2];
        for (int j = 0; j < 3; ++j) C[3 * i + j] = a0 * B[j] + (a1 * B[3 + j] + a2 * B[6 + j]);
    }
}

// Eq. 35's Jacobians from R = R(Exp(eta d)), Jr = J_r(eta d) and Ri = J_r^-1(d):
// J_q1 = R^T - (eta Jr) J_l^-1(d) with J_l^-1(d) = Ri^T (bitwise: so3_series_matrix of -d),
// J_q2 = (eta Jr) Ri.
template <class T>
inline void slerp_jacobians(const typename T::V* R, const typename T::V* Jr,
                            const typename T::V* Ri, typename T::V eta, typename T::V* J1,
                            typename T::V* J2) {
    typename T::V Li[9], P[9];
    transpose3<T>(Ri, Li);
    mul3<T>(eta, Jr, Li, P);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) J1[3 * i + j] = R[3 * j + i] - P[3 * i + j];
    mul3<T>(eta, Jr, Ri, J2);
}

// -R [v x], each entry a difference of two exact products rounded once: row i is
// (R_i2 v_y - R_i1 v_z, R_i0 v_z - R_i2 v_x, R_i1 v_x - R_i0 v_y). Factors in the exact-product
// range.
template <class T>
inline void minus_r_hat(const typename T::V* R, const typename T::V* v, typename T::V* J) {
    for (int i = 0; i < 3; ++i) {
        const typename T::V* r = R + 3 * i;
        auto e = [](const DDv<T>& d) { return d.hi + d.lo; };
        J[3 * i] = e(rodrigues_cross<T>(r[2], v[1], r[1], v[2]));
        J[3 * i + 1] = e(rodrigues_cross<T>(r[0], v[2], r[2], v[0]));
        J[3 * i + 2] = e(rodrigues_cross<T>(r[1], v[0], r[0], v[1]));
    }
}

// ---- What the combined C entry points (qc_<op>_j) do per element ---------------------------
// Each writes the value and every Jacobian of the operation (the C layer stores the ones asked
// for) and returns the lanes it reproduces bitwise. Quaternion inputs are the rotations
// as_rotation(q); J_r and J_r^-1 take lanes whose vector components are 0 or not below
// kProductMin (exact products) and whose angle is at most kTrigMax.

template <class T>
inline typename T::M jacobian_vector_ok(const typename T::V* v, const DDv<T>& t) {
    return T::mand(not_tiny<T, 3>(v), T::le(t.hi, T::set1(kTrigMax)));
}

// q1 q2 (eq. 74-75): J_q1 = R(q2)^T, J_q2 = I.
template <class T>
inline typename T::M compose_j_checked(const typename T::V* a, const typename T::V* b,
                                       typename T::V* out, typename T::V* J1, typename T::V* J2) {
    using V = typename T::V;
    V q[4] = {a[0], a[1], a[2], a[3]}, p[4] = {b[0], b[1], b[2], b[3]};
    typename T::M ok = T::mand(as_rotation<T>(q), as_rotation<T>(p));
    if (!T::all(ok)) return ok;
    V R[9];
    ok = T::mand(compose_checked<T>(q, p, out), to_matrix_checked<T>(p, R));
    transpose3<T>(R, J1);
    identity3<T>(J2);
    return ok;
}

// q1^-1 q2 (eq. 82, 85): J_q1 = -R(q1^-1 q2)^T, J_q2 = I.
template <class T>
inline typename T::M between_j_checked(const typename T::V* a, const typename T::V* b,
                                       typename T::V* out, typename T::V* J1, typename T::V* J2) {
    using V = typename T::V;
    V q[4] = {a[0], -a[1], -a[2], -a[3]}, p[4] = {b[0], b[1], b[2], b[3]};
    typename T::M ok = T::mand(as_rotation<T>(q), as_rotation<T>(p));
    if (!T::all(ok)) return ok;
    V R[9];
    ok = compose_checked<T>(q, p, out);
    ok = T::mand(ok, to_matrix_checked<T>(out, R));
    transpose3<T>(R, J1, true);
    identity3<T>(J2);
    return ok;
}

// q^-1 = q^* (eq. 80): J = -R(q). (J2 unused.)
template <class T>
inline typename T::M inverse_j_checked(const typename T::V* a, const typename T::V*,
                                       typename T::V* out, typename T::V* J, typename T::V*) {
    using V = typename T::V;
    V q[4] = {a[0], a[1], a[2], a[3]};
    typename T::M ok = as_rotation<T>(q);
    if (!T::all(ok)) return ok;
    V R[9];
    ok = to_matrix_checked<T>(q, R);
    out[0] = q[0];
    for (int i = 1; i < 4; ++i) out[i] = -q[i];
    for (int i = 0; i < 9; ++i) J[i] = -R[i];
    return ok;
}

// R(q) v: J_q = -R [v x], J_v = R. INV: R(q)^T v, J_q = [(R^T v) x], J_v = R^T.
template <class T, bool INV>
inline typename T::M rotate_j_checked(const typename T::V* a, const typename T::V* v,
                                      typename T::V* out, typename T::V* Jq, typename T::V* Jv) {
    using V = typename T::V;
    V q[4] = {a[0], a[1], a[2], a[3]};
    typename T::M ok = as_rotation<T>(q);
    if (!T::all(ok)) return ok;
    ok = rotate_checked<T, INV>(q, v, out);
    if (!T::all(ok)) return ok;
    V R[9];
    ok = T::mand(ok, to_matrix_checked<T>(q, R));
    if (INV) {
        hat3<T>(out, Jq);
        transpose3<T>(R, Jv);
    } else {
        minus_r_hat<T>(R, v, Jq);
        for (int i = 0; i < 9; ++i) Jv[i] = R[i];
        ok = T::mand(ok, in_product_range<T, 9>(R));
    }
    return ok;
}

// Exp(v): J = J_r(v). (J2 unused.)
template <class T>
inline typename T::M expmap_j_checked(const typename T::V* v, const typename T::V*,
                                      typename T::V* out, typename T::V* J, typename T::V*) {
    typename T::M ok = expmap_checked<T>(v, out);
    if (!T::all(ok)) return ok;
    const DDv<T> t = jacobian_angle<T>(v);
    ok = T::mand(ok, jacobian_vector_ok<T>(v, t));
    if (!T::all(ok)) return ok;
    right_jacobian<T>(v, t, J);
    return ok;
}

// Log(q): J = J_r^-1(Log q) (|Log q| <= pi: never singular). (J2 unused.)
template <class T>
inline typename T::M logmap_j_checked(const typename T::V* a, const typename T::V*,
                                      typename T::V* out, typename T::V* J, typename T::V*) {
    using V = typename T::V;
    V q[4] = {a[0], a[1], a[2], a[3]};
    typename T::M ok = as_rotation<T>(q);
    if (!T::all(ok)) return ok;
    ok = logmap_checked<T>(q, out);
    if (!T::all(ok)) return ok;
    const DDv<T> t = jacobian_angle<T>(out);
    ok = T::mand(ok, jacobian_vector_ok<T>(out, t));
    if (!T::all(ok)) return ok;
    right_jacobian_inverse<T>(out, t, J);
    return ok;
}

// q (+) v = q Exp(v): J_q = R(Exp v)^T, J_v = J_r(v).
template <class T>
inline typename T::M boxplus_j_checked(const typename T::V* q, const typename T::V* v,
                                       typename T::V* out, typename T::V* Jq, typename T::V* Jv) {
    using V = typename T::V;
    V e[4], R[9];
    typename T::M ok = boxplus_checked<T>(q, v, out, e);
    if (!T::all(ok)) return ok;
    const DDv<T> t = jacobian_angle<T>(v);
    ok = T::mand(ok, T::mand(jacobian_vector_ok<T>(v, t), to_matrix_checked<T>(e, R)));
    if (!T::all(ok)) return ok;
    transpose3<T>(R, Jq);
    right_jacobian<T>(v, t, Jv);
    return ok;
}

// d = q (-) p = Log(p^-1 q): J_q = J_r^-1(d), J_p = -J_l^-1(d) = -J_r^-1(d)^T.
template <class T>
inline typename T::M boxminus_j_checked(const typename T::V* q, const typename T::V* p,
                                        typename T::V* out, typename T::V* Jq, typename T::V* Jp) {
    typename T::M ok = boxminus_checked<T>(q, p, out);
    if (!T::all(ok)) return ok;
    const DDv<T> t = jacobian_angle<T>(out);
    ok = T::mand(ok, jacobian_vector_ok<T>(out, t));
    if (!T::all(ok)) return ok;
    right_jacobian_inverse<T>(out, t, Jq);
    transpose3<T>(Jq, Jp, true);
    return ok;
}

// qc_slerp_j: the value of qc_slerp, d = q2 (-) q1 (rounded) and eq. 35's Jacobians
// (slerp_jacobians) at w = eta d. Lanes whose w or d J_r does not take (jacobian_vector_ok) are
// the core's.
template <class T>
inline typename T::M slerp_j_checked(const typename T::V* q1, const typename T::V* q2,
                                     typename T::V eta, typename T::V* out, typename T::V* J1,
                                     typename T::V* J2, typename T::V* d) {
    using V = typename T::V;
    typename T::M ok = slerp_checked<T>(q1, q2, eta, out, d);
    if (!T::all(ok)) return ok;
    const V w[3] = {eta * d[0], eta * d[1], eta * d[2]};
    V e[4];
    ok = expmap_checked<T>(w, e);
    if (!T::all(ok)) return ok;
    // (after Exp's acceptance: the angles square w's and d's components)
    const DDv<T> tw = jacobian_angle<T>(w), td = jacobian_angle<T>(d);
    ok = T::mand(jacobian_vector_ok<T>(w, tw), jacobian_vector_ok<T>(d, td));
    if (!T::all(ok)) return ok;
    V R[9], Jr[9], Ri[9];
    ok = to_matrix_checked<T>(e, R);
    right_jacobian<T>(w, tw, Jr);
    right_jacobian_inverse<T>(d, td, Ri);
    slerp_jacobians<T>(R, Jr, Ri, eta, J1, J2);
    return T::mand(ok, T::mand(finite<T, 9>(J1), finite<T, 9>(J2)));
}

// qc_pow_unit_j: q^t = Exp(t v), v = Log q (eq. 14), of the rotation as_rotation(q) and a
// finite t: J_q = t J_r(t v) J_r^-1(v) (mul3), d_t = v.
template <class T>
inline typename T::M pow_unit_j_checked(const typename T::V* a, typename T::V t, typename T::V* out,
                                        typename T::V* J, typename T::V* v) {
    using V = typename T::V;
    V q[4] = {a[0], a[1], a[2], a[3]};
    typename T::M ok = T::mand(T::eq(t - t, T::set1(0.0)), as_rotation<T>(q));
    if (!T::all(ok)) return ok;
    ok = logmap_checked<T>(q, v);
    if (!T::all(ok)) return ok;
    const V tv[3] = {t * v[0], t * v[1], t * v[2]};
    ok = expmap_checked<T>(tv, out);
    if (!T::all(ok)) return ok;
    const DDv<T> ttv = jacobian_angle<T>(tv), tv0 = jacobian_angle<T>(v);
    ok = T::mand(jacobian_vector_ok<T>(tv, ttv), jacobian_vector_ok<T>(v, tv0));
    if (!T::all(ok)) return ok;
    V Jr[9], Ri[9];
    right_jacobian<T>(tv, ttv, Jr);
    right_jacobian_inverse<T>(v, tv0, Ri);
    mul3<T>(t, Jr, Ri, J);
    return finite<T, 9>(J);
}

}  // namespace lanes
}  // namespace quatcalc
