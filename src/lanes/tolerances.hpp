// SPDX-License-Identifier: MIT
// The library's acceptance bounds and ranges, each once, and the lane masks built on them. The
// C layer checks its arguments with the same functions (width 1) as the batch kernels use to
// decide which lanes they reproduce bitwise; qc_unit_tolerance() and
// qc_rotation_matrix_tolerance() publish the first two bounds.
#pragma once

#include "dd.hpp"

namespace quatcalc {
namespace lanes {

// A rotation quaternion may be this far from norm 1 (it is then used as q/|q|).
constexpr double kUnitTolerance = 1e-5;
// A rotation matrix may have entries of R^T R - I this large (qc_from_matrix).
constexpr double kRotationMatrixTolerance = 1e-5;
// from_matrix: up to this max |R^T R - I| its first-order correction of Shepperd's estimate is
// the nearest rotation to well within the accuracy limit (the neglected term is of the order of
// the square of the defect: 2^-60 here); matrices further from orthonormal are refined by
// power iteration.
constexpr double kMatrixFirstOrder = 0x1p-30;
// | |q| - 1 | up to this is "unit to rounding": such a q is used as it is, not as q/|q|.
constexpr double kUnitToRounding = 4.0 * 0x1p-52;
// | |q|^2 - 1 | up to this implies | |q| - 1 | <= 3 eps (eps = 2^-52), inside kUnitToRounding:
// such a q is used as it is without the square root (as_rotation, the fast kernels).
constexpr double kSquaredUnitToRounding = 6.0 * 0x1p-52;
// | |q|^2 - 1 | up to this (exact squares summed in double-double) is the rounding of a unit
// quaternion: a correctly rounded unit p has | |p|^2 - 1 | <= sum |p_i| ulp(p_i) <= 2^-52 (plus
// O(u^2); the margin here covers that). Normalisation returns such a q as it is, so that it is
// idempotent; the cost in accuracy is | |q| - 1 | <= ~u.
constexpr double kUnitBand = 0x1.00001p-52;
// Rotations in compensated arithmetic need | |q|^2 - 1 | below this; every
// rotation within kUnitTolerance is inside.
constexpr double kNearUnitSquaredNorm = 2.5e-5;
// Norms take the squares directly while the largest magnitude is in (kDirectMin, kDirectMax)
// and scale by a power of two outside.
constexpr double kDirectMin = 0x1p-450, kDirectMax = 0x1p450;
// Both forms of the exact product (Dekker's split, FMA) agree for factors that are 0 or of
// magnitude in [kProductMin, kProductMax): the common range in which a kernel reproduces the
// core. (Its bit patterns, for traits that test it on integers.)
constexpr double kProductMin = 0x1p-400, kProductMax = 0x1p400;
constexpr int kProductExponent = 400;

// | n - 1 | <= kUnitTolerance for a norm n (false for NaN): the C layer's test of a rotation.
template <class T>
inline typename T::M unit_norm_ok(typename T::V n) {
    return T::le(T::abs(n - T::set1(1.0)), T::set1(kUnitTolerance));
}
// | |q|^2 - 1 | <= kUnitTolerance: then | |q| - 1 | <= kUnitTolerance/2 + u, so unit_norm_ok holds;
// kernels take such lanes without a square root and leave the rest to the core.
template <class T>
inline typename T::M clearly_unit(const typename T::V* q) {
    const typename T::V e = sum_squares_plain<T, 4>(q) - T::set1(1.0);
    return T::le(T::abs(e), T::set1(kUnitTolerance));
}
// | |q| - 1 | <= kUnitToRounding (the plain norm).
template <class T>
inline typename T::M unit_to_rounding(const typename T::V* q) {
    const typename T::V e = plain_norm<T, 4>(q) - T::set1(1.0);
    return T::le(T::abs(e), T::set1(kUnitToRounding));
}
// | |q|^2 - 1 | below kNearUnitSquaredNorm: the compensated rotations apply.
template <class T>
inline typename T::M near_unit(const typename T::V* q) {
    const typename T::V e = sum_squares_plain<T, 4>(q) - T::set1(1.0);
    return T::lt(T::abs(e), T::set1(kNearUnitSquaredNorm));
}
// The rotation the calculus functions use for an accepted q: q itself when it is unit to
// rounding, else q/|q|. Returns unit_norm_ok of the same norm. Lanes within
// kSquaredUnitToRounding pass both tests without the square root.
template <class T>
inline typename T::M as_rotation(typename T::V* q) {
    using V = typename T::V;
    const V s = sum_squares_plain<T, 4>(q);
    const typename T::M near = T::le(T::abs(s - T::set1(1.0)), T::set1(kSquaredUnitToRounding));
    if (T::all(near)) return near;
    const V n = T::sqrt(s);
    const V e = T::abs(n - T::set1(1.0));
    const typename T::M keep = T::le(e, T::set1(kUnitToRounding));
    for (int i = 0; i < 4; ++i) q[i] = T::select(keep, q[i], q[i] / n);
    return unit_norm_ok<T>(n);
}
// A rotation matrix as the C layer accepts it (qc_from_matrix): every entry of E = R^T R - I
// (its upper triangle e, see lanes::gram_defect) at most kRotationMatrixTolerance in magnitude,
// and det R > 0 (false for NaN).
template <class T>
inline typename T::M rotation_matrix_ok(const typename T::V* e, typename T::V det) {
    const typename T::V tol = T::set1(kRotationMatrixTolerance);
    typename T::M ok = T::gt(det, T::set1(0.0));
    for (int i = 0; i < 6; ++i) ok = T::mand(ok, T::le(T::abs(e[i]), tol));
    return ok;
}
// Every x_i is 0 or of magnitude >= kProductMin (a quick test first: none below the bound).
template <class T, int N>
inline typename T::M not_tiny(const typename T::V* x) {
    using V = typename T::V;
    const V bound = T::set1(kProductMin);
    V m = T::abs(x[0]);
    for (int i = 1; i < N; ++i) m = T::vmin(m, T::abs(x[i]));
    const typename T::M big = T::ge(m, bound);
    if (T::all(big)) return big;
    const V one = T::set1(1.0), zero = T::set1(0.0);
    V low = one;
    for (int i = 0; i < N; ++i) low = T::vmin(low, T::select(T::eq(x[i], zero), one, T::abs(x[i])));
    return T::ge(low, bound);
}
// Every x_i is 0 or in [kProductMin, kProductMax).
template <class T, int N>
inline typename T::M in_product_range(const typename T::V* x) {
    typename T::M m = T::range(x[0], kProductMin, kProductMax);
    for (int i = 1; i < N; ++i) m = T::mand(m, T::range(x[i], kProductMin, kProductMax));
    return m;
}
// Every x_i finite: x - x is 0 for finite x and NaN otherwise.
template <class T, int N>
inline typename T::M finite(const typename T::V* x) {
    typename T::V s = x[0] - x[0];
    for (int i = 1; i < N; ++i) s = s + (x[i] - x[i]);
    return T::eq(s, T::set1(0.0));
}

}  // namespace lanes
}  // namespace quatcalc
