// General quaternion algebra, eq. 3-7 of the notes: valid for any quaternion, unit or not.
// Domain conditions (q != 0 for inverse and log) are the caller's to check.
#pragma once

#include <cmath>

#include "numerics.hpp"
#include "types.hpp"

namespace quatcalc {

// Eq. 3: q p = [q0 p0 - qv.pv, q0 pv + p0 qv + qv x pv].
inline Quat compose(const Quat& q, const Quat& p) {
    return Quat(q.w * p.w - q.v.dot(p.v), q.w * p.v + p.w * q.v + q.v.cross(p.v));
}

inline Quat conjugate(const Quat& q) { return Quat(q.w, -q.v); }

inline double dot(const Quat& q, const Quat& p) { return q.w * p.w + q.v.dot(p.v); }

// Eq. 4: q^-1 = q* / |q|^2. Divides by |q| twice so that |q|^2 cannot overflow or underflow.
inline Quat inverse(const Quat& q) {
    const double n = norm(q);
    const Quat u = q * (1.0 / n);
    return conjugate(u) * (1.0 / n);
}

inline Quat normalized(const Quat& q) {
    const double n = norm(q);
    return Quat(q.w / n, q.v / n);
}

// log |q| with full accuracy near |q| = 1, where log(n) would lose the digits of n - 1.
inline double log_norm(const Quat& q) {
    const double n = norm(q);
    if (n > 0.5 && n < 2.0) {
        // |q|^2 - 1 exactly enough: the squares of the components sum with one rounding each.
        const double s = (q.w * q.w - 1.0) + q.v.squaredNorm();
        return 0.5 * std::log1p(s);
    }
    return std::log(n);
}

// Eq. 5: log q = [log |q|, qv/|qv| atan2(|qv|, q0)]; eq. 5's acos through atan2. At qv = 0:
// [log q0, 0] for q0 > 0 and [log |q0|, pi, 0, 0] (the x axis, by choice) for q0 < 0.
inline Quat log(const Quat& q) {
    const double nv = norm(q.v);
    const double ln = log_norm(q);
    if (nv == 0.0) {
        if (q.w > 0.0) return Quat(ln, 0.0, 0.0, 0.0);
        return Quat(ln, kPi, 0.0, 0.0);
    }
    const double theta = std::atan2(nv, q.w);
    return Quat(ln, q.v * (theta / nv));
}

// Eq. 6: exp q = exp(q0) [cos |qv|, sin |qv| qv/|qv|].
inline Quat exp(const Quat& q) {
    const double nv = norm(q.v);
    const double e = std::exp(q.w);
    if (nv == 0.0) return Quat(e, 0.0, 0.0, 0.0);
    const double s = std::sin(nv) / nv;  // accurate for every nv > 0 (sin is correctly rounded-ish)
    return Quat(e * std::cos(nv), q.v * (e * s));
}

// Eq. 7: q^t = exp(t log q).
inline Quat pow(const Quat& q, double t) {
    const Quat l = log(q);
    return exp(Quat(t * l.w, t * l.v));
}

}  // namespace quatcalc
