// SPDX-License-Identifier: MIT
// Rodrigues parameters in lanes (docs/rodrigues.md): modified Rodrigues parameters (MRP)
// sigma = qv/(1 + q0) and Gibbs vectors g = qv/q0, both ways, and the MRP shadow. The scalar
// core (src/core/rodrigues.hpp) runs these at width 1 with its own norms and range cases; the
// *_checked forms are what a C entry point does per element, for the lanes a kernel reproduces
// bitwise (their mask).
#pragma once

#include "dd.hpp"
#include "rotation.hpp"
#include "tolerances.hpp"

namespace quatcalc {
namespace lanes {

// Three lanes values, selectable (for choose).
template <class T>
struct Vec3v {
    typename T::V c[3];
    static Vec3v select(typename T::M m, const Vec3v& a, const Vec3v& b) {
        return {{T::select(m, a.c[0], b.c[0]), T::select(m, a.c[1], b.c[1]),
                 T::select(m, a.c[2], b.c[2])}};
    }
};

// sigma of q/|q| as given (no sign change), n = |q| and nv = |qv| given: qv/(n + q0) for
// q0 >= 0. For q0 < 0 that denominator cancels; there n + q0 = |qv|^2/(n - q0) (both terms of
// n - q0 positive), sigma = (qv/nv)((n - q0)/nv), nv != 0 (q = -1 has no MRP). Each regime
// divides by 1 in the other's lanes (no 0/0 in lanes whose value is not used).
template <class T>
inline void mrp_as_given(const typename T::V* q, typename T::V n, typename T::V nv,
                         typename T::V* s) {
    using V = typename T::V;
    const V one = T::set1(1.0);
    const typename T::M pos = T::ge(q[0], T::set1(0.0));
    const Vec3v<T> r = choose<T, Vec3v<T>>(
        pos, T::mnot(pos),
        [&] {
            const V d = T::select(pos, n + q[0], one);
            return Vec3v<T>{{q[1] / d, q[2] / d, q[3] / d}};
        },
        [&] {
            const V d = T::select(pos, one, nv), k = (n - q[0]) / d;
            return Vec3v<T>{{(q[1] / d) * k, (q[2] / d) * k, (q[3] / d) * k}};
        });
    for (int i = 0; i < 3; ++i) s[i] = r.c[i];
}

// The MRP with |sigma| <= 1: that of the canonical representative (q0 >= 0; at q0 = 0 both
// sigma and its shadow have norm 1 and the canonical sign rule picks one). n = |q|.
template <class T>
inline void mrp_shortest(const typename T::V* q_in, typename T::V n, typename T::V* s) {
    const typename T::M flip = canonical_flip<T>(q_in[0], q_in[1], q_in[2], q_in[3]);
    typename T::V q[4];
    for (int i = 0; i < 4; ++i) q[i] = T::select(flip, -q_in[i], q_in[i]);
    mrp_as_given<T>(q, n, n, s);  // (q0 >= 0 now: |qv| is not used)
}

// The shadow MRP -sigma/|sigma|^2 (the MRP of -q), n = |sigma| != 0: -(sigma/n)/n, so that no
// square overflows or underflows.
template <class T>
inline void mrp_shadow(const typename T::V* s, typename T::V n, typename T::V* out) {
    for (int i = 0; i < 3; ++i) out[i] = -(s[i] / n) / n;
}

// |x|^2 as an exact sum of squares in double-double for max |x_i| <= 2^500, 0 when max |x_i| is
// below 2^-450 (there it is below u^2 of the 1 it is added to; its squares would underflow).
template <class T>
inline DDv<T> small_or_squares(const typename T::V* x) {
    const typename T::M tiny = T::lt(max_abs<T, 3>(x), T::set1(0x1p-450));
    return choose<T, DDv<T>>(
        tiny, T::mnot(tiny),
        [] {
            return DDv<T>{T::set1(0.0), T::set1(0.0)};
        },
        [&] { return dd_sum_squares<T, 3>(x); });
}

// (k + kl) x_i, each rounded once, for a double-double k.
template <class T>
inline void scale_components(const DDv<T>& k, const typename T::V* x, typename T::V* out) {
    for (int i = 0; i < 3; ++i) {
        const DDv<T> p = two_prod<T>(k.hi, x[i]);
        out[i] = p.hi + (p.lo + k.lo * x[i]);
    }
}

// q = [1 - |s|^2, 2 s]/(1 + |s|^2) for max |s_i| <= 2^500, s2 = small_or_squares(s): the
// quotients formed in double-double, each component rounded once.
template <class T>
inline void from_mrp_direct(const typename T::V* s, const DDv<T>& s2, typename T::V* q) {
    const typename T::V one = T::set1(1.0);
    const DDv<T> d = dd_add<T>(s2, one);
    const DDv<T> w = dd_div<T>(dd_add<T>(neg<T>(s2), one), d);
    const DDv<T> k = dd_div<T>(DDv<T>{T::set1(2.0), T::set1(0.0)}, d);
    q[0] = w.hi + w.lo;
    scale_components<T>(k, s, q + 1);
}

// q = [1, g]/sqrt(1 + |g|^2) for max |g_i| <= 2^500, g2 = small_or_squares(g): the square root
// and reciprocal in double-double, each component rounded once.
template <class T>
inline void from_gibbs_direct(const typename T::V* g, const DDv<T>& g2, typename T::V* q) {
    const DDv<T> k =
        dd_div<T>(DDv<T>{T::set1(1.0), T::set1(0.0)}, dd_sqrt<T>(dd_add<T>(g2, T::set1(1.0))));
    q[0] = k.hi + k.lo;
    scale_components<T>(k, g, q + 1);
}

// Gibbs vector g = qv/q0 (q0 != 0; the same for q and -q).
template <class T>
inline void to_gibbs(const typename T::V* q, typename T::V* g) {
    for (int i = 0; i < 3; ++i) g[i] = q[i + 1] / q[0];
}

// ---- per lane, as the C entry points ------------------------------------------------------

// qc_to_mrp per lane (AS_GIVEN: QC_MRP_AS_GIVEN, else QC_MRP_SHORTEST). Lanes are reproduced
// when q is clearly unit (the C layer's test passes; |q| is the plain norm) and, for a lane
// with q0 < 0 as given, max |qv| is above kDirectMin (|qv| the plain norm too; this excludes
// q = -1, the domain error). Results are finite there.
template <class T, bool AS_GIVEN>
inline typename T::M to_mrp_checked(const typename T::V* q, typename T::V* s) {
    using V = typename T::V;
    typename T::M ok = clearly_unit<T>(q);
    if (AS_GIVEN)
        ok = T::mand(ok, T::mor(T::ge(q[0], T::set1(0.0)),
                                T::gt(max_abs<T, 3>(q + 1), T::set1(kDirectMin))));
    if (!T::all(ok)) return ok;
    const V n = plain_norm<T, 4>(q);
    if (AS_GIVEN)
        mrp_as_given<T>(q, n, plain_norm<T, 3>(q + 1), s);
    else
        mrp_shortest<T>(q, n, s);
    return ok;
}

// qc_mrp_shadow per lane: sigma finite, max |sigma_i| in (kDirectMin, kDirectMax) (|sigma| the
// plain norm; no zero, the domain error, and no quotient beyond 2^451).
template <class T>
inline typename T::M mrp_shadow_checked(const typename T::V* s, typename T::V* out) {
    const typename T::V m = max_abs<T, 3>(s);  // (T::vmax may drop a NaN: finite first)
    const typename T::M ok = T::mand(
        finite<T, 3>(s), T::mand(T::gt(m, T::set1(kDirectMin)), T::lt(m, T::set1(kDirectMax))));
    if (!T::all(ok)) return ok;
    mrp_shadow<T>(s, plain_norm<T, 3>(s), out);
    return ok;
}

// qc_from_mrp (GIBBS false) / qc_from_gibbs per lane: every component 0 or in the exact-product
// range (the products of the direct form are then exact in every traits; non-finite input is
// excluded).
template <class T, bool GIBBS>
inline typename T::M from_rodrigues_checked(const typename T::V* x, typename T::V* q) {
    const typename T::M ok = in_product_range<T, 3>(x);
    if (!T::all(ok)) return ok;
    if (GIBBS)
        from_gibbs_direct<T>(x, small_or_squares<T>(x), q);
    else
        from_mrp_direct<T>(x, small_or_squares<T>(x), q);
    return ok;
}

// qc_to_gibbs per lane: q clearly unit and |q0| >= kProductMin (no division by 0, the domain
// error, and no quotient beyond 2^401).
template <class T>
inline typename T::M to_gibbs_checked(const typename T::V* q, typename T::V* g) {
    const typename T::M ok = T::mand(clearly_unit<T>(q), T::ge(T::abs(q[0]), T::set1(kProductMin)));
    if (!T::all(ok)) return ok;
    to_gibbs<T>(q, g);
    return ok;
}

}  // namespace lanes
}  // namespace quatcalc
