// SPDX-License-Identifier: MIT
// Swing-twist decomposition (docs/swing_twist.md): q = swing twist, twist a rotation about the
// given axis a, swing a rotation about an axis perpendicular to a (so R(swing) moves a the way
// R(q) does: R(q) a = R(swing) a).
#pragma once

#include <cmath>

#include "algebra.hpp"
#include "numerics.hpp"
#include "rotation.hpp"
#include "types.hpp"

namespace quatcalc {
namespace swing_twist {

struct Decomposition {
    Quat swing, twist;
    bool singular = false;
};

// twist = [q0, (qv . u) u] / |.| (the projection of q on the rotations about u = a/|a|, made
// canonical, q0 >= 0), swing = q twist^-1 (compensated product), so q = swing twist to rounding.
// Singular case: q0 = 0 and qv . u = 0 exactly, i.e. q is a half turn about an axis
// perpendicular to u; the twist is then not determined (every twist about u with the matching
// swing works) and the convention is twist = identity, swing = q. Near it the twist angle is
// ill-conditioned (q0 and qv . u are both small), as the decomposition itself.
inline Decomposition decompose(const Quat& q_in, const Vec3& axis) {
    const Quat q = normalized(q_in);
    const Vec3 u = unit_vector(axis);
    const double p = q.v.dot(u);
    Decomposition r;
    if (q.w == 0.0 && p == 0.0) {
        r.twist = Quat::identity();
        r.swing = q;
        r.singular = true;
        return r;
    }
    const Quat t = canonical(normalized(Quat(q.w, p * u)));
    r.twist = t;
    r.swing = compose(q, conjugate(t));
    return r;
}

}  // namespace swing_twist
}  // namespace quatcalc
