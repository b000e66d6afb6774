// SPDX-License-Identifier: MIT
// Jacobians on SO(3) in the convention of eq. 67: f(q (+) d) (-) f(q) = J d + O(|d|^2), plain
// differences for vector-valued f. The right Jacobian of Exp and its inverse carry the series;
// everything else is built from them and R(q) with the plain chain rule (eq. 83-85); the
// formulas beyond the notes are in docs/jacobians.md.
//
// Every operation X has X_j(inputs, J pointers...) returning the value and writing the
// Jacobians whose pointer is non-null (shared intermediates computed once).
#pragma once

#include <cmath>

#include "circle.hpp"
#include "numerics.hpp"
#include "rotation.hpp"
#include "types.hpp"

namespace quatcalc {

namespace detail {
// sum_{i < n} c_i x^i (n <= N)
template <int N>
inline double horner(const double (&c)[N], double x, int n = N) {
    double s = c[n - 1];
    for (int i = n - 2; i >= 0; --i) s = c[i] + x * s;
    return s;
}
}  // namespace detail

// Coefficients of J_r(v) = I - a [v x] + b [v x]^2 with
//   a = (1 - cos t)/t^2 = 2 sin^2(t/2)/t^2,   b = (t - sin t)/t^3,
// and, for t >= 2 (see so3_series_matrix), d = 1 - b t^2 = sin(t)/t.
//
// Thresholds (analysis): the closed form of b divides t - sin t ~ t^3/6 by t^3; sin t carries
// an absolute error ~u t, so b's relative error is ~6u/t^2 (384 u at t = 0.125). Its weight in
// J_r is b t^2, so that becomes an absolute ~u in J_r: enough to spoil a 2 u bound. Hence both
// coefficients use their Taylor series (alternating, with term ratio t^2/((2k+3)(2k+4))) up to
// t = 2, where the series' condition number (cosh t - 1)/(1 - cos t) is < 2 and the closed
// form's cancellation t/(t - sin t) is < 1.9. The series lengths make the first neglected term
// < 2^-56 relative at t = 2 (a: 4^13/28! * 2, b: 4^12/27! * 6).
struct ExpCoefficients {
    double a, b, d;
};
inline ExpCoefficients exp_coefficients(double t, double tl) {
    if (t < 2.0) {
        // a = sum (-1)^k t^2k / (2k+2)!,  b = sum (-1)^k t^2k / (2k+3)!
        static constexpr double ka[] = {1.0 / 2,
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
        static constexpr double kb[] = {1.0 / 6,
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
        const DD tt = two_prod(t, t);
        const double t2 = tt.hi, e2 = tt.lo;
        // exact t^2 = t2 + dt2; first-order correction with the series' derivatives (4 terms:
        // the correction is ~u relative, so 1e-3 relative accuracy of the derivative is plenty)
        const double dt2 = e2 + 2.0 * t * tl;
        const double da = ka[1] + t2 * (2 * ka[2] + t2 * (3 * ka[3] + t2 * 4 * ka[4]));
        const double db = kb[1] + t2 * (2 * kb[2] + t2 * (3 * kb[3] + t2 * 4 * kb[4]));
        // below t = 1/8 six terms suffice (first neglected: t^12/14! * 2, t^12/15! * 6 < 2^-60)
        const int na = t < 0.125 ? 6 : 13, nb = t < 0.125 ? 6 : 12;
        return {detail::horner(ka, t2, na) + da * dt2, detail::horner(kb, t2, nb) + db * dt2, 0.0};
    }
    // t >= 2: 1 - cos t >= 1.41 and t - sin t >= 1.09, no cancellation left.
    const double sn = std::sin(t), cs = std::cos(t);
    const DD tt = two_prod(t, t);
    const double t2 = tt.hi, e2 = tt.lo;
    // quotients of exact numerators and denominators (as hi + lo, t = t + tl):
    //   a = (1 - cos t)/t^2, b = (t - sin t)/t^3, d = sin(t)/t, with sin, cos of t + tl to
    //   first order (sin t + cos t tl, cos t - sin t tl).
    const DD na = two_sum(1.0, -cs), nb = two_sum(t, -sn), t3 = two_prod(t2, t);
    const double a = div_rounded(na.hi, na.lo + sn * tl, t2, e2 + 2.0 * t * tl);
    const double b =
        div_rounded(nb.hi, nb.lo + (1.0 - cs) * tl, t3.hi, t3.lo + e2 * t + 3.0 * t2 * tl);
    const double d = div_rounded(sn, cs * tl, t, tl);
    return {a, b, d};
}
inline ExpCoefficients exp_coefficients(double t) { return exp_coefficients(t, 0.0); }

// c = 1/t^2 - (1 + cos t)/(2 t sin t) = 1/t^2 - cot(t/2)/(2 t), finite at t = pi;
// J_r^-1(v) = I + 1/2 [v x] + c [v x]^2. Singular at t = 2 pi k, k >= 1.
//
// Thresholds (analysis): c = sum_{n>=1} |B_2n|/(2n)! t^(2n-2) (from the Laurent series of
// x cot x), all terms positive, so Horner's rule is accurate to ~1 u for any t inside the radius
// 2 pi; the closed form subtracts two terms of size 1/t^2 from c ~ 1/12 (cancellation 12/t^2:
// 768 at t = 0.125, still 2.8 at t = 2, whose error c t^2 carries into J_r^-1 at ~1 u).
// So the series is used on [0, pi] (term ratio <= t^2/(4 pi^2) = 1/4; 28 terms make the first
// neglected one < 2^-56 relative at pi) and the closed form, exact enough there, beyond pi.
// log_diag returns 1 - c t^2 = (t/2) cot(t/2) for t >= 2 (see so3_series_matrix).
inline double log_coefficient(double t, double tl) {
    if (t <= kPi) {
        static constexpr double kc[] = {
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
        const DD tt = two_prod(t, t);
        const double t2 = tt.hi, dt2 = tt.lo + 2.0 * t * tl;
        // dc/d(t^2) by 12 terms of the differentiated series (term ratio <= 1/4: 1e-7 relative)
        double dc = 12 * kc[12];
        for (int n = 11; n >= 1; --n) dc = n * kc[n] + t2 * dc;
        // term ratio <= t^2/(4 pi^2): 7 terms below t = 1/8 (first neglected < 2^-60 relative)
        return detail::horner(kc, t2, t < 0.125 ? 7 : 28) + dc * dt2;
    }
    const double h = 0.5 * t, ct = 1.0 / std::tan(h), sh = std::sin(h);
    const double c0 = 1.0 / (t * t) - 0.5 * ct / t;
    // c' = -2/t^3 + cot(t/2)/(2 t^2) + 1/(4 t sin^2(t/2))
    return c0 + (-2.0 / (t * t * t) + 0.5 * ct / (t * t) + 0.25 / (t * sh * sh)) * tl;
}
inline double log_diag(double t, double tl) {
    // h cos h / sin h with h = (t + tl)/2: numerator h cos h exact (+ its first-order term),
    // one rounded quotient.
    const double h = 0.5 * t, hl = 0.5 * tl, sh = std::sin(h), ch = std::cos(h);
    const DD n = two_prod(h, ch);
    return div_rounded(n.hi, n.lo + (ch - h * sh) * hl, sh, ch * hl);
}

// J_r^-1 is singular where |v| = 2 pi k, k >= 1 (J_r has a zero eigenvalue pair there). True
// within a relative 1e-12 of such a point, where ||J_r^-1|| ~ |v|/| |v| - 2 pi k | > 1e12 and
// carries no meaningful digits for the caller. Hence also for every |v| > ~3e12, where the
// multiples of 2 pi are closer together than 2e-12 |v|.
inline bool log_coefficient_singular(double t) {
    // (std::round, not nearbyint: independent of the rounding mode; at a tie both neighbours
    // are pi away, not singular)
    const double k = std::round(t / (2.0 * kPi));
    return k >= 1.0 && std::fabs(t - 2.0 * kPi * k) <= 1e-12 * t;
}

// J = I + p [v x] + c [v x]^2 = diag I + c v v^T + p [v x], with diag = 1 - c t^2 given by the
// caller (near t = pi, 1 - c t^2 of J_r and J_r^-1 tends to 0, so it is not formed from the
// cancelled difference of two O(1) numbers). Each entry is evaluated with error-free products
// and rounded about once: near pi ||J||_F ~ 1.3 while its entries are O(1), so the ~1.5
// roundings per entry of the plain formula alone would approach 2 u normwise.
inline Mat3 so3_series_matrix(const Vec3& v, double p, double c, double diag, double diag_lo) {
    const double x[3] = {v.x(), v.y(), v.z()};
    // c x_i x_j as hi + lo
    auto cxx = [&](int i, int j) {
        const DD P = two_prod(x[i], x[j]), r = two_prod(c, P.hi);
        return DD{r.hi, r.lo + c * P.lo};
    };
    // hi + lo + s p x_k, rounded once
    auto add_px = [&](const DD& h, double sgn, int k) {
        const DD P = two_prod(sgn * p, x[k]), S = two_sum(h.hi, P.hi);
        return S.hi + (S.lo + h.lo + P.lo);
    };
    Mat3 J;
    for (int i = 0; i < 3; ++i) {
        const DD h = cxx(i, i), S = two_sum(diag, h.hi);
        J(i, i) = S.hi + (S.lo + h.lo + diag_lo);
    }
    const DD c01 = cxx(0, 1), c02 = cxx(0, 2), c12 = cxx(1, 2);
    J(0, 1) = add_px(c01, -1.0, 2);
    J(1, 0) = add_px(c01, 1.0, 2);
    J(0, 2) = add_px(c02, 1.0, 1);
    J(2, 0) = add_px(c02, -1.0, 1);
    J(1, 2) = add_px(c12, -1.0, 0);
    J(2, 1) = add_px(c12, 1.0, 0);
    return J;
}

// 1 - c t^2 = hi + lo for t = g.t + g.tl (for t < 2, where c t^2 <= 0.55).
inline void one_minus_ct2(double c, const Angle& g, double& hi, double& lo) {
    const DD t2 = two_prod(g.t, g.t), P = two_prod(c, t2.hi), S = two_sum(1.0, -P.hi);
    hi = S.hi;
    lo = S.lo - P.lo - c * (t2.lo + 2.0 * g.t * g.tl);
}

// Above t = 2 the diagonal uses 1 - b t^2 = sin(t)/t (J_r) and 1 - c t^2 = (t/2) cot(t/2)
// (J_r^-1), both accurate closed forms there; below, c t^2 <= 0.55 and 1 - c (..) is benign.
constexpr double kDiagSwitch = 2.0;

// Beyond |v| = 1e150 the entries of c v v^T would overflow before c's 1/t^2 compensates: the
// same matrices from the unit axis u = v/t, J = diag I + (c t^2) u u^T + (p t) [u x].
constexpr double kHugeAngle = 1e150;

inline Mat3 right_jacobian(const Vec3& v) {
    const Angle g = angle_of(v);
    if (g.t > kHugeAngle) {
        const double t = g.t, d = std::sin(t) / t;
        return so3_series_matrix(v / t, -(1.0 - std::cos(t)) / t, 1.0 - d, d, 0.0);
    }
    const ExpCoefficients k = exp_coefficients(g.t, g.tl);
    double d = k.d, dl = 0.0;
    if (g.t < kDiagSwitch) one_minus_ct2(k.b, g, d, dl);
    return so3_series_matrix(v, -k.a, k.b, d, dl);
}
// J_l(v) = J_r(-v) = J_r(v)^T = R(Exp v) J_r(v).
inline Mat3 left_jacobian(const Vec3& v) { return right_jacobian(-v); }

inline Mat3 right_jacobian_inverse(const Vec3& v) {
    const Angle g = angle_of(v);
    if (g.t > kHugeAngle) {
        const double t = g.t, d = log_diag(t, 0.0);
        return so3_series_matrix(v / t, 0.5 * t, 1.0 - d, d, 0.0);
    }
    const double c = log_coefficient(g.t, g.tl);
    double d = 0.0, dl = 0.0;
    if (g.t < kDiagSwitch)
        one_minus_ct2(c, g, d, dl);
    else
        d = log_diag(g.t, g.tl);
    return so3_series_matrix(v, 0.5, c, d, dl);
}
inline Mat3 left_jacobian_inverse(const Vec3& v) { return right_jacobian_inverse(-v); }

// vee of the skew part (M - M^T)/2: the exact inverse of hat on skew matrices, and the
// nearest skew matrix's vector otherwise.
inline Vec3 vee_skew(const Mat3& m) {
    return Vec3(0.5 * (m(2, 1) - m(1, 2)), 0.5 * (m(0, 2) - m(2, 0)), 0.5 * (m(1, 0) - m(0, 1)));
}

// ---- Jacobians of the operations ------------------------------------------------------------

// q1 q2 (eq. 74-75): J_q1 = R(q2)^T, J_q2 = I.
inline Quat compose_j(const Quat& q1, const Quat& q2, Mat3* J1, Mat3* J2) {
    if (J1) *J1 = to_matrix(q2).transpose();
    if (J2) *J2 = Mat3::Identity();
    return compose(q1, q2);
}
// q^-1 (eq. 80): J = -R(q).
inline Quat inverse_j(const Quat& q, Mat3* J) {
    if (J) *J = -to_matrix(q);
    return conjugate(q);
}
// q1^-1 q2 (eq. 82, 85): J_q1 = -R(q1^-1 q2)^T, J_q2 = I.
inline Quat between_j(const Quat& q1, const Quat& q2, Mat3* J1, Mat3* J2) {
    const Quat b = between(q1, q2);
    if (J1) *J1 = -to_matrix(b).transpose();
    if (J2) *J2 = Mat3::Identity();
    return b;
}
// R(q) v: J_q = -R [v x], J_v = R.
inline Vec3 rotate_j(const Quat& q, const Vec3& v, Mat3* Jq, Mat3* Jv) {
    if (Jq || Jv) {
        const Mat3 R = to_matrix(q);
        if (Jq) *Jq = -R * hat(v);
        if (Jv) *Jv = R;
    }
    return rotate(q, v);
}
// R(q)^T v: J_q = [(R^T v) x], J_v = R^T.
inline Vec3 rotate_inverse_j(const Quat& q, const Vec3& v, Mat3* Jq, Mat3* Jv) {
    const Vec3 r = rotate_inverse(q, v);
    if (Jq) *Jq = hat(r);
    if (Jv) *Jv = to_matrix(q).transpose();
    return r;
}
// Exp(v): J = J_r(v).
inline Quat expmap_j(const Vec3& v, Mat3* J) {
    if (J) *J = right_jacobian(v);
    return expmap(v);
}
// Log(q): J = J_r^-1(Log q) (|Log q| <= pi: never singular).
inline Vec3 logmap_j(const Quat& q, Mat3* J) {
    const Vec3 v = logmap(q);
    if (J) *J = right_jacobian_inverse(v);
    return v;
}
// q (+) v = q Exp(v): J_q = R(Exp v)^T, J_v = J_r(v).
inline Quat boxplus_j(const Quat& q, const Vec3& v, Mat3* Jq, Mat3* Jv) {
    const Quat e = expmap(v);
    if (Jq) *Jq = to_matrix(e).transpose();
    if (Jv) *Jv = right_jacobian(v);
    return compose(q, e);
}
// d = q (-) p = Log(p^-1 q): J_q = J_r^-1(d), J_p = -J_l^-1(d).
inline Vec3 boxminus_j(const Quat& q, const Quat& p, Mat3* Jq, Mat3* Jp) {
    const Vec3 d = boxminus(q, p);
    if (Jq) *Jq = right_jacobian_inverse(d);
    if (Jp) *Jp = -left_jacobian_inverse(d);
    return d;
}
// q(eta) = q1 Exp(eta d), d = q2 (-) q1 (eq. 35):
//   J_q1 = R(Exp(eta d))^T - eta J_r(eta d) J_l^-1(d),  J_q2 = eta J_r(eta d) J_r^-1(d),
//   d/deta = d (the geodesic's constant body rate).
inline Quat slerp_j(const Quat& q1, const Quat& q2, double eta, Mat3* J1, Mat3* J2, Vec3* deta) {
    const Vec3 d = boxminus(q2, q1);
    if (J1 || J2) {
        const Vec3 w = eta * d;
        const Mat3 Jw = eta * right_jacobian(w);
        if (J1) *J1 = to_matrix(expmap(w)).transpose() - Jw * left_jacobian_inverse(d);
        if (J2) *J2 = Jw * right_jacobian_inverse(d);
    }
    if (deta) *deta = d;
    return slerp_given(q1, q2, eta, d);
}
// q^t = Exp(t v), v = Log q (eq. 14): J_q = t J_r(t v) J_r^-1(v), d/dt = v.
inline Quat pow_unit_j(const Quat& q, double t, Mat3* Jq, Vec3* dt) {
    const Vec3 v = logmap(q);
    const Vec3 tv = t * v;
    if (Jq) *Jq = t * (right_jacobian(tv) * right_jacobian_inverse(v));
    if (dt) *dt = v;
    return expmap(tv);
}

}  // namespace quatcalc
