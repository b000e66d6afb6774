// SPDX-License-Identifier: MIT
// Rotations in lanes: the sign rule of the shortest branch, Log (rotation vector) with its
// regimes, Exp, and eq. 16-17 for near-unit quaternions in compensated arithmetic. Quaternions
// are arrays w, x, y, z of lanes values, vectors x, y, z. The *_checked forms are what a C entry
// point does per element, for the lanes a kernel reproduces bitwise (their mask).
#pragma once

#include "algebra.hpp"
#include "atan.hpp"
#include "dd.hpp"
#include "tolerances.hpp"

namespace quatcalc {
namespace lanes {

// ---- Log: v = k qv with k = 2 phi/|qv|, phi = atan2(|qv|, w), for q canonical (w >= 0) --------

// v = k qv with k = 2 phi/|qv|, phi = atan2(|qv|, w), for q canonical (w >= 0) and |qv| > 0.

// The canonical sign rule (the core's canonical()): flip q when w < 0, or w == 0 and the first
// non-zero vector component is negative.
template <class T>
inline typename T::M canonical_flip(typename T::V w, typename T::V x, typename T::V y,
                                    typename T::V z) {
    const typename T::V zero = T::set1(0.0);
    const typename T::M wz = T::eq(w, zero);
    if (!T::any(wz)) return T::lt(w, zero);  // (the usual case, at less cost)
    typename T::M f = T::lt(z, zero);
    f = T::mor(T::lt(y, zero), T::mand(T::eq(y, zero), f));
    f = T::mor(T::lt(x, zero), T::mand(T::eq(x, zero), f));
    return T::mor(T::lt(w, zero), T::mand(wz, f));
}

// The small-angle regime, |qv| < w/128 (nvh: |qv| rounded).
template <class T>
inline typename T::M log_series_regime(typename T::V w, typename T::V nvh) {
    return T::lt(nvh, w * T::set1(0x1p-7));
}

// k there: 2/(w + wl) (1 - t^2/3 + t^4/5 ...), t = |qv|/w, with 2/(w + wl) a double-double:
// relative accuracy of v down to the smallest angle. |qv|'s rounding only enters through
// t^2/3 (< 2^-14): nvh need not carry its low part. Truncation t^10/11 < 2^-70. rw = 1/w.
template <class T>
inline DDv<T> log_k_series(typename T::V w, typename T::V wl, typename T::V rw, typename T::V nvh) {
    using V = typename T::V;
    const V t = nvh * rw, t2 = t * t;
    auto c = [](double x) { return T::set1(x); };
    const V d = t2 * (c(1.0 / 3.0) - t2 * (c(1.0 / 5.0) - t2 * (c(1.0 / 7.0) - t2 * c(1.0 / 9.0))));
    const DDv<T> i = dd_div_r<T>(DDv<T>{T::set1(2.0), T::set1(0.0)}, DDv<T>{w, wl}, rw);
    return fast_two_sum<T>(i.hi, i.lo - i.hi * d);
}

// k elsewhere, with |qv| = nv a double-double (its error would pass to phi at weight
// sin(theta)) and w = w + wl (rw = 1/w, rn = 1/nv.hi): phi = atan(|qv|/w) for w > |qv|
// (theta < pi/2), else pi/2 - atan(w/|qv|), both by one atan_ratio on the selected operands.
template <class T>
inline DDv<T> log_k_atan(typename T::V w, typename T::V wl, typename T::V rw, const DDv<T>& nv,
                         typename T::V rn) {
    const typename T::M direct = T::gt(w, nv.hi);
    const DDv<T> phi = atan_ratio<T>(T::select(direct, nv.hi, w), T::select(direct, nv.lo, wl),
                                     T::select(direct, w, nv.hi), T::select(direct, wl, nv.lo),
                                     T::select(direct, rw, rn), T::mnot(direct));
    const typename T::V two = T::set1(2.0);
    return dd_div_r<T>(DDv<T>{two * phi.hi, two * phi.lo}, nv, rn);
}

// Log(q) given nv = |qv| as a double-double (the core's dd_norm, the kernels' direct form of
// it); the canonical sign is applied here, and qv = 0 gives 0. Accuracy: phi from atan_ratio is
// a double-double (error O(u^2) plus <= 0.015 u of phi), k = 2 phi/|qv| a double-double
// multiplied exactly, so v_i is one rounding from k's value. Small angles (|qv| < w/128):
// k = 2/w (1 - t^2/3 + ...), relative accuracy of v down to the smallest angle.
// nonzero: the caller has qv != 0 in every lane (the zero-vector lanes' selects are left out).
template <class T, bool nonzero = false>
inline void logmap(const typename T::V* q_in, const DDv<T>& nv, typename T::V* v) {
    using V = typename T::V;
    const typename T::M flip = canonical_flip<T>(q_in[0], q_in[1], q_in[2], q_in[3]);
    V q[4];
    for (int i = 0; i < 4; ++i) q[i] = T::select(flip, -q_in[i], q_in[i]);
    // rw = 1/w is used only where w > |qv| (the series and atan_ratio's direct form), which a
    // w at or below 2^-1000 cannot satisfy for a near-unit q: 1/w there would be 1/0 at w = 0 or
    // overflow for a subnormal w, so those lanes take 1/1
    const V zero = T::set1(0.0), one = T::set1(1.0);
    const V w = q[0], rw = one / T::select(T::gt(w, T::set1(0x1p-1000)), w, one);
    const typename T::M ser = log_series_regime<T>(w, nv.hi);
    typename T::M zv = T::eq(zero, one), atan = T::mnot(ser);
    if (!nonzero) {
        zv = T::eq(nv.hi, zero);
        atan = T::mnot(T::mor(ser, zv));
    }
    const DDv<T> k = choose<T, DDv<T>>(
        ser, atan, [&] { return log_k_series<T>(w, zero, rw, nv.hi); },
        [&] { return log_k_atan<T>(w, zero, rw, nv, T::set1(1.0) / nv.hi); });
    for (int i = 0; i < 3; ++i) {
        const DDv<T> p = two_prod<T>(k.hi, q[i + 1]);  // v_i = k x_i, one rounding from k's value
        const V r = p.hi + (p.lo + k.lo * q[i + 1]);
        v[i] = nonzero ? r : T::select(zv, zero, r);
    }
}

// qc_logmap per lane. Lanes are reproduced when |q|^2 is within kUnitTolerance of 1 (then the C
// layer's test passes and every |q_i| <= 1.00001), no component other than 0 is below
// kProductMin (every exact product of the regimes is then 0 or above 2^-800, and |qv| is in the
// direct range) and qv is not 0 (whose lanes would evaluate the regimes at |qv| = 0).
template <class T>
inline typename T::M logmap_checked(const typename T::V* q, typename T::V* v) {
    typename T::M ok = T::mand(clearly_unit<T>(q), not_tiny<T, 4>(q));
    ok = T::mand(ok, T::gt(max_abs<T, 3>(q + 1), T::set1(0.0)));
    if (!T::all(ok)) return ok;
    logmap<T, true>(q, dd_sqrt<T>(dd_sum_squares<T, 3>(q + 1)), v);
    return ok;
}

// ---- Exp(v) = exp(v/2) = [cos(theta/2), sin(theta/2)/theta v] (eq. 13, 15) -----------------

// qc_expmap per lane: exp_pure of v/2 (halving is exact but for subnormal components, which the
// kernels leave to the core).
template <class T>
inline typename T::M expmap_checked(const typename T::V* v, typename T::V* q) {
    using V = typename T::V;
    const V h = T::set1(0.5);
    const V a[3] = {h * v[0], h * v[1], h * v[2]};
    const V s = sum_squares_clamped<T>(a);
    const typename T::M ok = exp_pure_accepts<T>(a, s);
    if (!T::all(ok)) return ok;
    const Quat4<T> r = exp_pure_sq<T>(a, s);
    q[0] = r.w;
    q[1] = r.x;
    q[2] = r.y;
    q[3] = r.z;
    return ok;
}

// ---- Eq. 16-17 for q near unit ---------------------------------------------------------------
// Near unit: | |q|^2 - 1 | < kNearUnitSquaredNorm, which every rotation the C layer accepts
// satisfies; 1/|q|^2 is then a short series in delta = |q|^2 - 1 instead of a double-double
// division.

// R(q/|q|) v = v + (2/|q|^2) (w c + u x c), c = u x v, for q = [w, u] near unit (| |q| - 1 | <=
// 1e-5, the C layer checks). Every product is exact (two_prod) and every sum carries its error,
// so c and d = w c + u x c are double-doubles within O(u^2 |v|); 2/|q|^2 = 2 + s_l with
// s_l = -2 delta (1 - delta (1 - delta)), delta = |q|^2 - 1 from exact squares (|delta| <=
// 2.1e-5: the truncation is delta^4 ~ 2e-19 relative, and s_l d is 4e-5 of the result, so its
// roundings are negligible); 2 d is exact. The result v + 2 d + s_l d is one two_sum and one
// rounding: within ~0.5 ulp of |v| per component plus O(u^2 |v|).
// Operands: the components of q and v in the exact-product range (callers scale v by a power of
// two otherwise). The steps of rotate_rodrigues, each per component; callers may pass the
// components in any lane arrangement (one component per lane for a single rotation).
// c = a b - c d as a double-double (error O(u^2 (|a b| + |c d|))): a component of u x v.
template <class T>
inline DDv<T> rodrigues_cross(typename T::V a, typename T::V b, typename T::V c, typename T::V d) {
    const DDv<T> p = two_prod<T>(a, b), q = two_prod<T>(c, d);
    const DDv<T> s = two_sum<T>(p.hi, -q.hi);
    return {s.hi, s.lo + (p.lo - q.lo)};
}
// d_i = w c_i + a c_j - b c_k (a component of w c + u x c): three exact products of c's high
// parts, two two_sums, and the products with c's low parts added plainly (O(u) of the sum).
template <class T>
inline DDv<T> rodrigues_d(typename T::V w, const DDv<T>& c0, typename T::V a, const DDv<T>& c1,
                          typename T::V b, const DDv<T>& c2) {
    using V = typename T::V;
    const DDv<T> p0 = two_prod<T>(w, c0.hi), p1 = two_prod<T>(a, c1.hi),
                 p2 = two_prod<T>(-b, c2.hi);
    const DDv<T> s1 = two_sum<T>(p0.hi, p1.hi);
    const DDv<T> s2 = two_sum<T>(s1.hi, p2.hi);
    const V lo =
        ((s1.lo + s2.lo) + ((p0.lo + p1.lo) + p2.lo)) + ((w * c0.lo + a * c1.lo) - b * c2.lo);
    return {s2.hi, lo};
}
// s_l = 2/|q|^2 - 2 = -2 delta (1 - delta (1 - delta)), delta = |q|^2 - 1 from exact squares
// summed by two_sums (n2.hi - 1 is exact by Sterbenz).
template <class T>
inline typename T::V rodrigues_scale(typename T::V w, typename T::V x, typename T::V y,
                                     typename T::V z) {
    using V = typename T::V;
    const V q[4] = {w, x, y, z};
    const DDv<T> n2 = sum_squares<T, 4>(q);
    const V one = T::set1(1.0), two = T::set1(2.0);
    const V delta = (n2.hi - one) + n2.lo;
    return -two * (delta * (one - delta * (one - delta)));
}
// v + (2 + s_l) d: 2 d is exact, one two_sum and one rounding.
template <class T>
inline typename T::V rodrigues_out(typename T::V v, const DDv<T>& d, typename T::V sl) {
    const typename T::V two = T::set1(2.0);
    const DDv<T> r = two_sum<T>(v, two * d.hi);
    return r.hi + (r.lo + (two * d.lo + sl * d.hi));
}

// Eq. 16's entries from their exact products' sums a + b and h = 1/|q|^2 - 1 (see
// matrix_near_unit): a diagonal entry 1 - 2 (a + b)(1 + h), an off-diagonal one 2 (a + b)(1 + h).
template <class T>
inline typename T::V matrix_diag(const DDv<T>& a, const DDv<T>& b, typename T::V h) {
    const typename T::V one = T::set1(1.0), two = T::set1(2.0);
    const DDv<T> t = dd_add<T>(a, b);
    const DDv<T> r = two_sum<T>(one, -two * t.hi);
    return r.hi + (r.lo - two * (t.lo + t.hi * h));
}
template <class T>
inline typename T::V matrix_off(const DDv<T>& a, const DDv<T>& b, typename T::V h) {
    const DDv<T> t = dd_add<T>(a, b);
    return T::set1(2.0) * (t.hi + (t.lo + t.hi * h));
}

// Eq. 16 for q/|q|: R = I - (2/|q|^2)([u x]^2 - w [u x]) written entry by entry as
// R_ii = 1 - 2 (u_j^2 + u_k^2)/|q|^2 and R_ij = 2 (u_i u_j -+ w u_k)/|q|^2, with the ten
// products exact, the sums double-doubles, and 1/|q|^2 = 1 + s_l/2: each entry is one
// two_sum (diagonal) or exact doubling and one rounding: within ~0.5 ulp (no cancellation
// survives in 1 - 2(y^2 + z^2) near pi or in u_i u_j - w u_k anywhere). R row-major.
template <class T>
inline void matrix_near_unit(typename T::V w, typename T::V x, typename T::V y, typename T::V z,
                             typename T::V R[9]) {
    using V = typename T::V;
    using D = DDv<T>;
    const D xx = two_prod<T>(x, x), yy = two_prod<T>(y, y), zz = two_prod<T>(z, z);
    const D xy = two_prod<T>(x, y), xz = two_prod<T>(x, z), yz = two_prod<T>(y, z);
    const D wx = two_prod<T>(w, x), wy = two_prod<T>(w, y), wz = two_prod<T>(w, z);
    const V h = T::set1(0.5) * rodrigues_scale<T>(w, x, y, z);  // 1/|q|^2 - 1
    auto diag = [&](const D& a, const D& b) { return matrix_diag<T>(a, b, h); };
    auto off = [&](const D& a, const D& b) { return matrix_off<T>(a, b, h); };
    R[0] = diag(yy, zz);
    R[4] = diag(xx, zz);
    R[8] = diag(xx, yy);
    R[1] = off(xy, neg<T>(wz));
    R[3] = off(xy, wz);
    R[2] = off(xz, wy);
    R[6] = off(xz, neg<T>(wy));
    R[5] = off(yz, neg<T>(wx));
    R[7] = off(yz, wx);
}

// sl: rodrigues_scale(w, x, y, z).
template <class T>
inline void rotate_rodrigues_scaled(typename T::V w, typename T::V x, typename T::V y,
                                    typename T::V z, typename T::V sl, typename T::V vx,
                                    typename T::V vy, typename T::V vz, typename T::V& ox,
                                    typename T::V& oy, typename T::V& oz) {
    using D = DDv<T>;
    const D cx = rodrigues_cross<T>(y, vz, z, vy), cy = rodrigues_cross<T>(z, vx, x, vz),
            cz = rodrigues_cross<T>(x, vy, y, vx);
    const D dx = rodrigues_d<T>(w, cx, y, cz, z, cy);
    const D dy = rodrigues_d<T>(w, cy, z, cx, x, cz);
    const D dz = rodrigues_d<T>(w, cz, x, cy, y, cx);
    ox = rodrigues_out<T>(vx, dx, sl);
    oy = rodrigues_out<T>(vy, dy, sl);
    oz = rodrigues_out<T>(vz, dz, sl);
}
template <class T>
inline void rotate_rodrigues(typename T::V w, typename T::V x, typename T::V y, typename T::V z,
                             typename T::V vx, typename T::V vy, typename T::V vz,
                             typename T::V& ox, typename T::V& oy, typename T::V& oz) {
    rotate_rodrigues_scaled<T>(w, x, y, z, rodrigues_scale<T>(w, x, y, z), vx, vy, vz, ox, oy, oz);
}

// qc_rotate (INV: qc_rotate_inverse, the rotation by the conjugate) per lane. Lanes are
// reproduced when q is clearly unit (so near unit: Rodrigues' form), q and v are in the exact
// product range and max |v_i| is in (kProductMin, kProductMax) (the core then does not scale v;
// every intermediate is below 2^404, the results finite).
template <class T, bool INV>
inline typename T::M rotate_checked(const typename T::V* q_in, const typename T::V* v,
                                    typename T::V* out) {
    using V = typename T::V;
    const V q[4] = {q_in[0], INV ? -q_in[1] : q_in[1], INV ? -q_in[2] : q_in[2],
                    INV ? -q_in[3] : q_in[3]};
    typename T::M ok = T::mand(in_product_range<T, 4>(q), clearly_unit<T>(q));
    // (declined before the arithmetic: a huge q or v would overflow there, inf - inf)
    if (!T::all(ok)) return ok;
    // q's part before v's test: for one q and many v it stays out of the loop
    const V sl = rodrigues_scale<T>(q[0], q[1], q[2], q[3]);
    const V m = max_abs<T, 3>(v);
    ok = T::mand(T::gt(m, T::set1(kProductMin)), T::lt(m, T::set1(kProductMax)));
    ok = T::mand(ok, in_product_range<T, 3>(v));
    if (!T::all(ok)) return ok;
    rotate_rodrigues_scaled<T>(q[0], q[1], q[2], q[3], sl, v[0], v[1], v[2], out[0], out[1],
                               out[2]);
    return ok;
}

// qc_to_matrix per lane (R row-major; entries of a unit q's matrix are bounded).
template <class T>
inline typename T::M to_matrix_checked(const typename T::V* q, typename T::V* R) {
    matrix_near_unit<T>(q[0], q[1], q[2], q[3], R);
    return T::mand(in_product_range<T, 4>(q), clearly_unit<T>(q));
}

// ---- Eq. 16 inverted: the quaternion of the rotation nearest to a matrix ---------------------
// Matrices row-major. M(R) is the symmetric 4x4 with M(R(q)) = 4 q q^T, affine in R:
//   m00 = 1 + R00 + R11 + R22   m11 = 1 + R00 - R11 - R22   m22 = 1 - R00 + R11 - R22
//   m33 = 1 - R00 - R11 + R22   m01 = R21 - R12   m02 = R02 - R20   m03 = R10 - R01
//   m12 = R01 + R10             m13 = R02 + R20   m23 = R12 + R21
// Since q^T M q = tr(R(q)^T R) + 1, M's dominant eigenvector is the quaternion of the rotation
// nearest to R in the Frobenius norm (Bar-Itzhack); for an exact rotation every column of M is
// a multiple of q.

// E = R^T R - I, upper triangle e = E00 E01 E02 E11 E12 E22: exact products, their high parts
// summed by two_sums with every error added, one rounding (the 1 of E_ii subtracted exactly, by
// Sterbenz, near orthonormal): within ~u |E_ij| + O(u^2), so that a defect of a few u is seen
// as it is. Entries in the exact-product range.
template <class T>
inline void gram_defect(const typename T::V* R, typename T::V* e) {
    using D = DDv<T>;
    int n = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j) {
            const D p0 = two_prod<T>(R[i], R[j]), p1 = two_prod<T>(R[3 + i], R[3 + j]),
                    p2 = two_prod<T>(R[6 + i], R[6 + j]);
            const D s1 = two_sum<T>(p0.hi, p1.hi), s2 = two_sum<T>(s1.hi, p2.hi);
            const typename T::V hi = i == j ? s2.hi - T::set1(1.0) : s2.hi;
            e[n++] = hi + ((s1.lo + s2.lo) + ((p0.lo + p1.lo) + p2.lo));
        }
}
// det R by cofactors of the first row (its sign is all the check reads).
template <class T>
inline typename T::V det3(const typename T::V* R) {
    return (R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6])) +
           R[2] * (R[3] * R[7] - R[4] * R[6]);
}

// M(R) without its constant (linear in X): diagonal d, off-diagonal o (m01 m02 m03 m12 m13 m23).
template <class T>
inline void matrix_m_linear(const typename T::V* X, typename T::V* d, typename T::V* o) {
    d[0] = (X[0] + X[4]) + X[8];
    d[1] = (X[0] - X[4]) - X[8];
    d[2] = (X[4] - X[0]) - X[8];
    d[3] = (X[8] - X[0]) - X[4];
    o[0] = X[7] - X[5];
    o[1] = X[2] - X[6];
    o[2] = X[3] - X[1];
    o[3] = X[1] + X[3];
    o[4] = X[2] + X[6];
    o[5] = X[5] + X[7];
}
// M(R) exactly, as double-doubles (two_sums of R's entries).
template <class T>
inline void matrix_m(const typename T::V* R, DDv<T>* d, DDv<T>* o) {
    using D = DDv<T>;
    const typename T::V one = T::set1(1.0);
    auto diag = [&](typename T::V a, typename T::V b, typename T::V c) {
        const D s1 = two_sum<T>(one, a), s2 = two_sum<T>(s1.hi, b), s3 = two_sum<T>(s2.hi, c);
        return D{s3.hi, (s1.lo + s2.lo) + s3.lo};
    };
    d[0] = diag(R[0], R[4], R[8]);
    d[1] = diag(R[0], -R[4], -R[8]);
    d[2] = diag(-R[0], R[4], -R[8]);
    d[3] = diag(-R[0], -R[4], R[8]);
    o[0] = two_sum<T>(R[7], -R[5]);
    o[1] = two_sum<T>(R[2], -R[6]);
    o[2] = two_sum<T>(R[3], -R[1]);
    o[3] = two_sum<T>(R[1], R[3]);
    o[4] = two_sum<T>(R[2], R[6]);
    o[5] = two_sum<T>(R[5], R[7]);
}
// Entry (i, j) of M from its diagonal d and off-diagonal o (X: T::V or DDv<T>; keyed on the
// traits T so that each ISA unit has its own instance).
template <class T, class X>
inline const X& m_entry(const X* d, const X* o, int i, int j) {
    static constexpr int k[4][4] = {{0, 0, 1, 2}, {0, 0, 3, 4}, {1, 3, 0, 5}, {2, 4, 5, 0}};
    return i == j ? d[i] : o[k[i][j]];
}

// One power-iteration step c -> M c / |M c| in double-double (M exact, products exact, Dot2
// sums), rounded to double.
template <class T>
inline void nearest_rotation_step(const DDv<T>* d, const DDv<T>* o, const typename T::V* c,
                                  typename T::V* out) {
    using V = typename T::V;
    using D = DDv<T>;
    D p[4];
    V ph[4];
    for (int i = 0; i < 4; ++i) {
        D t[4];
        for (int j = 0; j < 4; ++j) {
            const D& m = m_entry<T>(d, o, i, j);
            t[j] = two_prod<T>(m.hi, c[j]);
            t[j].lo = t[j].lo + m.lo * c[j];
        }
        p[i] = sum4_dd<T>(t[0], t[1], t[2], t[3]);
        ph[i] = p[i].hi;
    }
    // |p| with p's low parts: |p_hi + p_lo| = |p_hi| + p_hi.p_lo/|p_hi| + O(u^2)
    D n = dd_sqrt<T>(dd_sum_squares<T, 4>(ph));
    const V pl = ((ph[0] * p[0].lo + ph[1] * p[1].lo) + ph[2] * p[2].lo) + ph[3] * p[3].lo;
    n = fast_two_sum<T>(n.hi, n.lo + pl / n.hi);
    for (int i = 0; i < 4; ++i) out[i] = dd_div<T>(p[i], n).hi;
}

// The quaternion (canonical, unit) of the rotation nearest to R, given e = gram_defect(R), for
// max |E| <= kRotationMatrixTolerance.
// Shepperd's estimate is M's column k of largest diagonal (m_kk >= 1, so nothing cancelled is
// divided by), normalised. It is off from the nearest rotation by the symmetric part of R's
// defect: R = Rn P with P = (R^T R)^(1/2) = I + E/2 + O(E^2), and one column of M(R) is that of
// M(Rn) (a multiple of the answer) plus one of M(Rn (P - I)), which is not. So the column is
// taken of M(R) - M(R E/2) = M(Rn) + O(E^2): exact M(R) in double-double, the correction (of
// the order of E) plainly, and the double-double column normalised with its low parts. For
// max |E| <= kMatrixFirstOrder the O(E^2) left is below 2^-60 and the result is within ~0.9 u
// of the nearest rotation; beyond, up to three power-iteration steps follow: each shrinks the
// error by ~|E|/4 <= 2.5e-6, so a step that moved the estimate by less than 2^-40 leaves less
// than 2^-58 and is the last (two steps from the corrected estimate, whose error is O(E^2)).
// Operands: R's entries 0 or in the exact-product range.
template <class T>
inline void nearest_rotation(const typename T::V* R, const typename T::V* e, typename T::V* q) {
    using V = typename T::V;
    using D = DDv<T>;
    D d[4], o[6];
    matrix_m<T>(R, d, o);
    // X = R E/2 and its part of M
    const V h = T::set1(0.5);
    const V E[9] = {e[0], e[1], e[2], e[1], e[3], e[4], e[2], e[4], e[5]};
    V X[9], xd[4], xo[6];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            X[3 * i + j] =
                h * ((R[3 * i] * E[j] + R[3 * i + 1] * E[3 + j]) + R[3 * i + 2] * E[6 + j]);
    matrix_m_linear<T>(X, xd, xo);
    // column k of the largest diagonal (the first of equal ones)
    V ch[4], cl[4], best = d[0].hi;
    for (int i = 0; i < 4; ++i) {
        ch[i] = m_entry<T>(d, o, i, 0).hi;
        cl[i] = m_entry<T>(d, o, i, 0).lo - m_entry<T>(xd, xo, i, 0);
    }
    for (int k = 1; k < 4; ++k) {
        const typename T::M take = T::gt(d[k].hi, best);
        best = T::select(take, d[k].hi, best);
        for (int i = 0; i < 4; ++i) {
            ch[i] = T::select(take, m_entry<T>(d, o, i, k).hi, ch[i]);
            cl[i] = T::select(take, m_entry<T>(d, o, i, k).lo - m_entry<T>(xd, xo, i, k), cl[i]);
        }
    }
    // c / |c| for c = ch + cl: |c|^2 = S + 2 ch.cl to O(u^2) (S exact squares), |c| = n + ne,
    // and each q_i = c_i / |c| as r c_i corrected by its exact remainder (r = 1/n)
    const D S = sum_squares<T, 4>(ch);
    const V sl =
        S.lo + T::set1(2.0) * (((ch[0] * cl[0] + ch[1] * cl[1]) + ch[2] * cl[2]) + ch[3] * cl[3]);
    const V n = T::sqrt(S.hi), r = T::set1(1.0) / n;
    const D nn = two_prod<T>(n, n);
    const V ne = (((S.hi - nn.hi) - nn.lo) + sl) * (h * r);
    for (int i = 0; i < 4; ++i) {
        const V qi = ch[i] * r;
        const D t = two_prod<T>(qi, n);
        q[i] = qi + ((((ch[i] - t.hi) - t.lo) + cl[i]) - qi * ne) * r;
    }
    // matrices further from orthonormal: power iteration from there
    typename T::M more = T::gt(max_abs<T, 6>(e), T::set1(kMatrixFirstOrder));
    for (int it = 0; it < 3 && T::any(more); ++it) {
        V s[4];
        nearest_rotation_step<T>(d, o, q, s);
        const V moved = ((T::abs(s[0] - q[0]) + T::abs(s[1] - q[1])) + T::abs(s[2] - q[2])) +
                        T::abs(s[3] - q[3]);
        for (int i = 0; i < 4; ++i) q[i] = T::select(more, s[i], q[i]);
        more = T::mand(more, T::mnot(T::lt(moved, T::set1(0x1p-40))));
    }
    const typename T::M flip = canonical_flip<T>(q[0], q[1], q[2], q[3]);
    for (int i = 0; i < 4; ++i) q[i] = T::select(flip, -q[i], q[i]);
}

// qc_from_matrix per lane. Lanes are reproduced when every entry of R is 0 or in the
// exact-product range (then every exact product of gram_defect and nearest_rotation is one in
// every traits; this excludes non-finite entries) and R passes the C layer's check.
template <class T>
inline typename T::M from_matrix_checked(const typename T::V* R, typename T::V* q) {
    typename T::M ok = in_product_range<T, 9>(R);
    if (!T::all(ok)) return ok;
    typename T::V e[6];
    gram_defect<T>(R, e);
    ok = rotation_matrix_ok<T>(e, det3<T>(R));
    if (!T::all(ok)) return ok;
    nearest_rotation<T>(R, e, q);
    return ok;
}

}  // namespace lanes
}  // namespace quatcalc
