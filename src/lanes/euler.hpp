// SPDX-License-Identifier: MIT
// Euler and Tait-Bryan angles in lanes (docs/euler.md): the sequence's axes, the double-double
// products of axis quaternions and matrices, and the steps of the direct method that decide
// the angles. src/core/euler.hpp calls them at width 1 (with the scaling and the gimbal-lock
// regimes around them), the batch kernels in SIMD lanes, so both perform the same operations.
#pragma once

#include "atan.hpp"
#include "rotation.hpp"
#include "trig.hpp"

namespace quatcalc {
namespace lanes {

// ---- Sequences -----------------------------------------------------------------------------

constexpr int kEulerSequences = 24;
// Axes (0 = x, 1 = y, 2 = z) of codes 0..11: XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ
// intrinsic; 12..23 the same axes extrinsic (quatcalc.h, QC_EULER_*).
inline constexpr int kEulerAxes[12][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0},
                                          {2, 0, 1}, {2, 1, 0}, {0, 1, 0}, {0, 2, 0},
                                          {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2}};

// A sequence, derived once per call: the axes of t0, t1, t2, and for the direct method the
// extrinsic form (i, j, k), q = E_k(h3) E_j(h2) E_i(h1), k the third axis also for proper
// sequences, with e = Levi-Civita(i, j, k).
struct EulerSeq {
    int axis[3];
    bool extrinsic;
    bool proper;  // axis[0] == axis[2]; otherwise Tait-Bryan
    int i, j, k;
    int e;  // +1 or -1
};
// (keyed on T: no inline function is shared between ISA units)
template <class T>
inline EulerSeq euler_seq(int code) {
    const int* a = kEulerAxes[code % 12];
    EulerSeq s{{a[0], a[1], a[2]}, code >= 12, a[0] == a[2], a[0], a[1], a[2], 1};
    if (!s.extrinsic) {
        s.i = a[2];
        s.k = a[0];
    }
    if (s.proper) s.k = 3 - s.i - s.j;
    s.e = (s.j - s.i + 3) % 3 == 1 ? 1 : -1;
    return s;
}

// ---- From angles: products of axis factors in double-double --------------------------------

template <class T>
struct QuatDDv {
    DDv<T> c[4];  // w, x, y, z
};
template <class T>
struct MatDDv {
    DDv<T> m[3][3];
};

// E_a(t) = [cos(t/2), sin(t/2) e_a] (eq. 15) from sc = sin and cos of t/2.
template <class T>
inline QuatDDv<T> euler_axis_quat(int axis, const SinCos<T>& sc) {
    const DDv<T> z = dd_const<T>(0.0, 0.0);
    QuatDDv<T> q{{sc.cos, z, z, z}};
    q.c[1 + axis] = sc.sin;
    return q;
}
// R_a(t) from sc = sin and cos of t.
template <class T>
inline MatDDv<T> euler_axis_matrix(int a, const SinCos<T>& sc) {
    MatDDv<T> r;
    for (auto& row : r.m)
        for (DDv<T>& x : row) x = dd_const<T>(0.0, 0.0);
    const int j = (a + 1) % 3, k = (a + 2) % 3;
    r.m[a][a] = dd_const<T>(1.0, 0.0);
    r.m[j][j] = r.m[k][k] = sc.cos;
    r.m[j][k] = neg<T>(sc.sin);
    r.m[k][j] = sc.sin;
    return r;
}
// Eq. 3 in double-double (every product and sum with error O(u^2)).
template <class T>
inline QuatDDv<T> euler_mul(const QuatDDv<T>& p, const QuatDDv<T>& q) {
    auto m = [&](int a, int b) { return dd_mul<T>(p.c[a], q.c[b]); };
    QuatDDv<T> r;
    r.c[0] = dd_sub<T>(dd_sub<T>(m(0, 0), m(1, 1)), dd_add<T>(m(2, 2), m(3, 3)));
    r.c[1] = dd_add<T>(dd_add<T>(m(0, 1), m(1, 0)), dd_sub<T>(m(2, 3), m(3, 2)));
    r.c[2] = dd_add<T>(dd_sub<T>(m(0, 2), m(1, 3)), dd_add<T>(m(2, 0), m(3, 1)));
    r.c[3] = dd_add<T>(dd_add<T>(m(0, 3), m(1, 2)), dd_sub<T>(m(3, 0), m(2, 1)));
    return r;
}
template <class T>
inline MatDDv<T> euler_mul(const MatDDv<T>& a, const MatDDv<T>& b) {
    MatDDv<T> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            r.m[i][j] = dd_add<T>(
                dd_add<T>(dd_mul<T>(a.m[i][0], b.m[0][j]), dd_mul<T>(a.m[i][1], b.m[1][j])),
                dd_mul<T>(a.m[i][2], b.m[2][j]));
    return r;
}
// The product of the sequence's three axis factors make(axis, n) (n = 0, 1, 2: the angle's
// index) in its order: intrinsic F0 F1 F2, extrinsic F2 F1 F0.
template <class T, class Make>
inline auto euler_product(const EulerSeq& s, Make make) {
    const auto f0 = make(s.axis[0], 0), f1 = make(s.axis[1], 1), f2 = make(s.axis[2], 2);
    return s.extrinsic ? euler_mul<T>(euler_mul<T>(f2, f1), f0)
                       : euler_mul<T>(euler_mul<T>(f0, f1), f2);
}

// Lanes whose angles the kernels reproduce: each 0 or of magnitude in [kEulerAngleMin,
// kEulerAngleMax) (sin_cos without libm's fallback, and every exact product of the sine and
// cosine products above 2^-969, where Dekker's and the FMA's agree).
constexpr double kEulerAngleMin = 0x1p-290, kEulerAngleMax = 0x1p24;
template <class T>
inline typename T::M euler_angles_ok(const typename T::V* t) {
    typename T::M m = T::range(t[0], kEulerAngleMin, kEulerAngleMax);
    for (int n = 1; n < 3; ++n) m = T::mand(m, T::range(t[n], kEulerAngleMin, kEulerAngleMax));
    return m;
}
// qc_from_euler: the product of the axis quaternions, each component rounded once.
template <class T>
inline typename T::M from_euler_checked(const EulerSeq& s, const typename T::V* t,
                                        typename T::V* q) {
    const typename T::M ok = euler_angles_ok<T>(t);
    if (!T::all(ok)) return ok;
    const QuatDDv<T> r = euler_product<T>(s, [&](int axis, int n) {
        return euler_axis_quat<T>(axis, sin_cos<T>(DDv<T>{T::set1(0.5) * t[n], T::set1(0.0)}));
    });
    for (int c = 0; c < 4; ++c) q[c] = r.c[c].hi + r.c[c].lo;
    return ok;
}
// qc_matrix_from_euler: the product of the axis matrices (full angles), each entry rounded once.
template <class T>
inline typename T::M matrix_from_euler_checked(const EulerSeq& s, const typename T::V* t,
                                               typename T::V* R) {
    const typename T::M ok = euler_angles_ok<T>(t);
    if (!T::all(ok)) return ok;
    const MatDDv<T> r = euler_product<T>(s, [&](int axis, int n) {
        return euler_axis_matrix<T>(axis, sin_cos<T>(DDv<T>{t[n], T::set1(0.0)}));
    });
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) R[3 * i + j] = r.m[i][j].hi + r.m[i][j].lo;
    return ok;
}

// ---- To angles: the direct method's steps ----------------------------------------------------

// The component pairs of the direct method for the extrinsic form (i, j, k) of the sequence,
// from q made canonical (q and -q give the same bits): proper a = q0, b = qi, c = qj,
// d = e qk; Tait-Bryan the exact two-sums a = q0 - qj, b = qi + e qk, c = qj + q0,
// d = e qk - qi. (+ 0: no pair starts at -0, so that the sign tests of atan2 are comparisons.)
template <class T>
inline void euler_pairs(const EulerSeq& s, const typename T::V* q_in, DDv<T>* p) {
    using V = typename T::V;
    const typename T::M flip = canonical_flip<T>(q_in[0], q_in[1], q_in[2], q_in[3]);
    V c4[4];
    for (int n = 0; n < 4; ++n) c4[n] = T::select(flip, -q_in[n], q_in[n]);
    const V zero = T::set1(0.0);
    const V q0 = c4[0] + zero, qi = c4[1 + s.i] + zero, qj = c4[1 + s.j] + zero,
            qk = sgn<T>(s.e, c4[1 + s.k]) + zero;
    if (s.proper) {
        p[0] = {q0, zero};
        p[1] = {qi, zero};
        p[2] = {qj, zero};
        p[3] = {qk, zero};
    } else {
        p[0] = two_sum<T>(q0, -qj);
        p[1] = two_sum<T>(qi, qk);
        p[2] = two_sum<T>(qj, q0);
        p[3] = two_sum<T>(qk, -qi);
    }
}

// Away from the singularity (neither pair's norm below kLockSplit times the other's), with
// sp = atan2(b, a), mp = atan2(d, c) and sum = (|(c, d)| < |(a, b)|): h1 = s - m and h3 = s + m
// rounded together. The rotation depends most on h1 + h3 (h2 < pi/2) or h3 - h1 (all of it at
// the singularity), and two roundings of h1 and h3 would add up in it (measured: 2.3 u in the
// round trip). So one angle is rounded first and the other is formed from it and the exact 2 s
// or 2 m: that combination then carries one rounding. First: an angle that is a double already
// (nothing moves into the other), else the one of the larger magnitude.
template <class T>
inline void euler_split(const DDv<T>& sp, const DDv<T>& mp, typename T::M sum, DDv<T>& h1,
                        DDv<T>& h3) {
    using V = typename T::V;
    using D = DDv<T>;
    const V zero = T::set1(0.0);
    const D a1 = dd_wrap_pi<T>(dd_sub<T>(sp, mp)), a3 = dd_wrap_pi<T>(dd_add<T>(sp, mp));
    const D two{T::set1(2.0) * T::select(sum, sp.hi, mp.hi),
                T::set1(2.0) * T::select(sum, sp.lo, mp.lo)};  // h3 +- h1
    const typename T::M first1 =
        T::mor(T::eq(a1.lo, zero),
               T::mand(T::mnot(T::eq(a3.lo, zero)), T::ge(T::abs(a1.hi), T::abs(a3.hi))));
    h1 = a1;
    h3 = a3;
    if (T::any(first1)) {
        const D r1{a1.hi + a1.lo, zero};
        const D o3 = dd_wrap_pi<T>(D::select(sum, dd_sub<T>(two, r1), dd_add<T>(two, r1)));
        h1 = D::select(first1, r1, h1);
        h3 = D::select(first1, o3, h3);
    }
    const typename T::M first3 = T::mnot(first1);
    if (T::any(first3)) {
        const D r3{a3.hi + a3.lo, zero};
        const D o1 = dd_wrap_pi<T>(D::select(sum, dd_sub<T>(two, r3), dd_sub<T>(r3, two)));
        h1 = D::select(first3, o1, h1);
        h3 = D::select(first3, r3, h3);
    }
}

// The angles t0, t1, t2 from the extrinsic form's h1, h2, h3: Tait-Bryan's offsets (h2 by
// pi/2, h3 by the sign e), each rounded once (+ 0: a zero angle is +0), in the sequence's order.
template <class T>
inline void euler_finish(const EulerSeq& s, DDv<T> h1, DDv<T> h2, DDv<T> h3, typename T::V* t) {
    if (!s.proper) {
        h2 = dd_sub<T>(h2, dd_const<T>(kHalfPiHi, kHalfPiLo));
        if (s.e < 0) h3 = dd_wrap_pi<T>(neg<T>(h3));
    }
    const typename T::V zero = T::set1(0.0);
    const typename T::V t1 = (h1.hi + h1.lo) + zero, t2 = (h2.hi + h2.lo) + zero,
                        t3 = (h3.hi + h3.lo) + zero;
    t[0] = s.extrinsic ? t1 : t3;
    t[1] = t2;
    t[2] = s.extrinsic ? t3 : t1;
}

// The kernels take quaternions whose components are 0 or of magnitude at least
// kEulerComponentMin, and whose pairs' larger entries are both at least kEulerPairMin: then
// every quantity of the steps above is far from underflow with or without the core's
// rescaling by a power of two (so the two agree bitwise), and the middle angle is more than
// ~2^-29 rad from its singular values (the core's lock regimes stay the core's).
constexpr double kEulerComponentMin = 0x1p-200, kEulerPairMin = 0x1p-30;
template <class T>
inline typename T::M euler_components_ok(const typename T::V* x) {
    typename T::M m = T::range(x[0], kEulerComponentMin, 4.0);
    for (int n = 1; n < 4; ++n) m = T::mand(m, T::range(x[n], kEulerComponentMin, 4.0));
    return m;
}

// qc_to_euler for a unit q (the C layer's test) in the lanes away from gimbal lock; other lanes
// are the core's.
template <class T>
inline typename T::M to_euler_checked(const EulerSeq& s, const typename T::V* q, typename T::V* t) {
    using V = typename T::V;
    using D = DDv<T>;
    typename T::M ok = T::mand(clearly_unit<T>(q), euler_components_ok<T>(q));
    if (!T::all(ok)) return ok;
    D p[4];
    euler_pairs<T>(s, q, p);
    const V mab = T::vmax(T::abs(p[0].hi), T::abs(p[1].hi));
    const V mcd = T::vmax(T::abs(p[2].hi), T::abs(p[3].hi));
    const V his[4] = {p[0].hi, p[1].hi, p[2].hi, p[3].hi};
    ok = T::mand(euler_components_ok<T>(his),
                 T::mand(T::ge(mab, T::set1(kEulerPairMin)), T::ge(mcd, T::set1(kEulerPairMin))));
    if (!T::all(ok)) return ok;
    const D nab = dd_hypot_direct<T>(p[0], p[1]), ncd = dd_hypot_direct<T>(p[2], p[3]);
    const D half2 =
        dd_atan2_direct<T>(ncd, nab, T::lt(ncd.hi, T::set1(0.0)), T::lt(nab.hi, T::set1(0.0)));
    const D h2{T::set1(2.0) * half2.hi, T::set1(2.0) * half2.lo};
    const V zero = T::set1(0.0);
    const D sp = dd_atan2_direct<T>(p[1], p[0], T::lt(p[0].hi, zero), T::lt(p[1].hi, zero));
    const D mp = dd_atan2_direct<T>(p[3], p[2], T::lt(p[2].hi, zero), T::lt(p[3].hi, zero));
    D h1, h3;
    euler_split<T>(sp, mp, T::lt(ncd.hi, nab.hi), h1, h3);
    euler_finish<T>(s, h1, h2, h3, t);
    return ok;
}

}  // namespace lanes
}  // namespace quatcalc
