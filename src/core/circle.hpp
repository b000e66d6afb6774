// The circle operators of section 3 (eq. 32-33) and what is built from them: the difference
// q1^-1 q2 (eq. 57), SLERP as linear interpolation in SO(3) (eq. 35-37) and the power of a
// rotation (eq. 14). Unit quaternions in, shortest branch throughout.
//
// Accuracy: everything rests on compose (each component rounded ~once, even under
// cancellation: q (-) p of nearby rotations is the small vector part of p^-1 q, which a plain
// product would get only to ~u/|q (-) p| relative) and on expmap/logmap (so3.hpp).
#pragma once

#include <cmath>

#include "algebra.hpp"
#include "numerics.hpp"
#include "so3.hpp"
#include "types.hpp"

namespace quatcalc {

namespace detail {
// Out-parameter forms of numerics.hpp's error-free transformations (used by jacobians.hpp).
inline void two_prod(double a, double b, double& p, double& e) {
    const DD r = quatcalc::two_prod(a, b);
    p = r.hi;
    e = r.lo;
}
inline void two_sum(double a, double b, double& s, double& e) {
    const DD r = quatcalc::two_sum(a, b);
    s = r.hi;
    e = r.lo;
}
// (n + nl) / (d + dl) rounded about once.
inline double div_dd(double n, double nl, double d, double dl) {
    const DD r = dd_div(DD{n, nl}, DD{d, dl});
    return r.hi + r.lo;
}
}  // namespace detail

// |v| as an unevaluated sum t + tl (|tl| <~ u t). Functions of the angle are evaluated at t and
// corrected to first order by their derivative times tl. Why: near pi the Jacobian
// coefficients are sensitive to the angle (t a'/a = -2 at pi for J_r's a), so the ~1 u rounding
// of |v| alone would cost ~2 u. tl = 0 where it does not matter (t < 2^-20) or the squares
// could overflow.
struct Angle {
    double t, tl;
};
inline Angle angle_of(const Vec3& v) {
    const double m = max_abs(v.data(), 3);
    if (!(m > 0x1p-20 && m < 0x1p400)) return {norm(v), 0.0};
    const DD t = dd_norm<3>(v.data());
    return {t.hi, t.lo};
}

// Eq. 32: q (+) v = q Exp(v), a body-frame (right) perturbation.
inline Quat boxplus(const Quat& q, const Vec3& v) { return compose(q, expmap(v)); }

// Eq. 57: q1^-1 q2 for unit q1 (the inverse is the conjugate, eq. 11).
inline Quat between(const Quat& q1, const Quat& q2) { return compose(conjugate(q1), q2); }

// q1^-1 q2 = hi + lo: hi bitwise as between() (algebra.hpp's compose: each component of eq. 3
// a sum of 4 exact products, Dot2, same term order) and lo its remaining error. (Could be
// compose's own double-double form if algebra.hpp offered one.)
inline void between_dd(const Quat& q1, const Quat& q2, Quat& hi, Quat& lo) {
    const double a[4] = {q1.w, -q1.v.x(), -q1.v.y(), -q1.v.z()};
    const double b[4] = {q2.w, q2.v.x(), q2.v.y(), q2.v.z()};
    // sum of s_k a_ik b_jk, k < 4, as hi + lo
    auto dot4 = [&](int i0, int j0, int i1, int j1, double s1, int i2, int j2, double s2,
                    int i3, int j3, double s3, double& h, double& l) {
        const DD t0 = two_prod(a[i0], b[j0]), t1 = two_prod(a[i1], b[j1]);
        const DD t2 = two_prod(a[i2], b[j2]), t3 = two_prod(a[i3], b[j3]);
        DD s = two_sum(t0.hi, s1 * t1.hi);
        double e = s.lo + t0.lo + s1 * t1.lo;
        s = two_sum(s.hi, s2 * t2.hi);
        e += s.lo + s2 * t2.lo;
        s = two_sum(s.hi, s3 * t3.hi);
        e += s.lo + s3 * t3.lo;
        const DD r = fast_two_sum(s.hi, e);
        h = r.hi;
        l = r.lo;
    };
    double h[4], l[4];
    dot4(0, 0, 1, 1, -1.0, 2, 2, -1.0, 3, 3, -1.0, h[0], l[0]);
    dot4(0, 1, 1, 0, 1.0, 2, 3, 1.0, 3, 2, -1.0, h[1], l[1]);
    dot4(0, 2, 2, 0, 1.0, 3, 1, 1.0, 1, 3, -1.0, h[2], l[2]);
    dot4(0, 3, 3, 0, 1.0, 1, 2, 1.0, 2, 1, -1.0, h[3], l[3]);
    hi = Quat(h[0], h[1], h[2], h[3]);
    lo = Quat(l[0], l[1], l[2], l[3]);
}

// Log(hi + lo) for a small lo: Log(hi) plus its first-order change. hi + lo = hi (1 + hi^-1
// lo) and 1 + hi^-1 lo = s Exp(e) + O(lo^2) with e = 2 vec(hi* lo)/|hi|^2, so
// Log(hi + lo) = Log(hi) + J_r^-1(Log hi) e (the scale s does not change a rotation). J_r^-1
// only needs ~1e-3 relative accuracy here (e is ~u |Log|), so its plain closed form serves.
inline Vec3 logmap_dd(const Quat& hi, const Quat& lo) {
    const Vec3 v = logmap(hi);
    const Quat c = compose_plain(conjugate(hi), lo);
    const Vec3 e = c.v * (2.0 / (hi.w * hi.w + hi.v.squaredNorm()));
    const double t = norm(v);
    const double k = t < 1e-2 ? 1.0 / 12 : 1.0 / (t * t) - 0.5 / (t * std::tan(0.5 * t));
    // (logmap may work on -hi, canonical sign: -hi - lo gives the same e)
    return v + (e + 0.5 * v.cross(e) + k * v.cross(v.cross(e)));
}

// Eq. 33: q (-) p = Log(p^-1 q), so that p (+) (q (-) p) = q up to sign. At exactly pi apart
// (p . q = 0) logmap's sign rule picks one of the two opposite vectors, deterministically.
// p^-1 q is kept as hi + lo (between_dd) so that its rounding (~1 u of the result) is not
// added to logmap's.
inline Vec3 boxminus(const Quat& q, const Quat& p) {
    Quat hi, lo;
    between_dd(p, q, hi, lo);
    return logmap_dd(hi, lo);
}

// Eq. 14 on the shortest branch: q^t = Exp(t Log q). Same result for q and -q.
inline Quat pow_unit(const Quat& q, double t) { return expmap(t * logmap(q)); }

// True when logmap(between(q1, q2)) works on -(q1^-1 q2), i.e. when the geodesic from q1 that
// boxminus(q2, q1) describes ends at -q2 (so that eta = 1 must return -q2).
inline bool slerp_end_flips(const Quat& q1, const Quat& q2) {
    const Quat b = between(q1, q2);
    const Quat c = canonical(b);
    return c.w != b.w || c.v != b.v;
}

// Eq. 35 given d = q2 (-) q1: q(eta) = q1 Exp(eta d) = q2' Exp((eta - 1) d), q2' = +-q2 the
// geodesic's end. The second form is used for eta > 1/2 and |d| >= 1: the rotation handed to
// Exp is then at most |d|/2 for eta in [0, 1] (smaller rounding in Exp, and d's own error
// weighs |eta - 1| < 1/2 instead of eta), eta - 1 being exact there. eta = 0 gives q1 and
// eta = 1 gives q2' bit for bit.
inline Quat slerp_given(const Quat& q1, const Quat& q2, double eta, const Vec3& d) {
    if (eta == 0.0) return q1;
    // (for |d| < 1 the first form is as accurate, and it keeps q1's scale for near-unit input)
    if (eta <= 0.5 || (eta != 1.0 && d.squaredNorm() < 1.0)) return compose(q1, expmap(eta * d));
    const Quat end = slerp_end_flips(q1, q2) ? -q2 : q2;
    if (eta == 1.0) return end;
    return compose(end, expmap((eta - 1.0) * d));
}

// Eq. 35: q(eta) = q1 (+) eta (q2 (-) q1), the shortest geodesic, extrapolated for eta outside
// [0, 1]. eta = 0 returns q1 and eta = 1 returns the end of that geodesic, +-q2, bit for bit.
// At exactly 180 degrees (q1 . q2 = 0) the geodesic is the one of boxminus's sign rule.
inline Quat slerp(const Quat& q1, const Quat& q2, double eta) {
    if (eta == 0.0) return q1;
    return slerp_given(q1, q2, eta, boxminus(q2, q1));
}

}  // namespace quatcalc
