// SPDX-License-Identifier: MIT
// SIMD body of logmap_n: Log, the rotation vector (so3.hpp logmap), as the scalar core computes
// it. Included by kernels_avx2.cpp and kernels_avx512.cpp inside their anonymous namespace.
//
// The regimes are atan.hpp's generic functions (the scalar core's own code), instantiated here
// with the ISA traits; every regime a block needs is computed in every lane and the scalar
// core's branch is taken by a select, so each stored lane is bitwise the scalar result.
// atan.hpp (templates and constant data only) is included by kernels_*.cpp at namespace scope.

// GCC 12 warns falsely (-Wuninitialized) about _mm512_undefined_pd() inside its own
// intrinsics once they are inlined here (as kernels_avx512.cpp notes for -Wmaybe-uninitialized).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"


// One block of K::W elements at q -> v: what qc_logmap_n does per element (finite and unit
// check, then canonical() and logmap()); false, nothing stored, when a lane is left to the
// scalar core (which also produces the exact status). Such lanes:
//  - not clearly unit: | s - 1 | > tol, s = |q|^2 summed as scaled_norm<4> does. Lanes taken
//    have | |q| - 1 | <= tol/2 + u, so the C layer's check passes; those nearer the bound,
//    non-unit and non-finite ones (s is then inf or NaN) are the scalar core's. Taken lanes
//    have every |component| <= 1.00001, far below the upper bounds below;
//  - outside the range where two_prod is exact in either form (lanes.hpp): a component other
//    than 0 below 2^-400. Then every exact product of the regimes is 0 or above 2^-800
//    (squares; atan_ratio's numerator yh - xh T, a multiple of ulp(yh) or ulp(xh T) with
//    yh = w or |qv|, xh T >= 2^-9 xh; k ~ 2 times a component);
//  - |qv| = 0 (the core's early return) or max |qv_i| below 2^-400 (dd_norm's scaled branch).
template <class K>
bool logmap_block(const double* q, double* v) {
    using O = Ops<K>;
    using V = typename K::V;
    using M = typename K::M;
    using D = typename O::D;
    namespace L = quatcalc::lanes;
    V w, x, y, z;
    K::load4(q, w, x, y, z);
    const V s = ((w * w + x * x) + y * y) + z * z;
    M ok = K::abs_le(s - K::set1(1.0), K::set1(quatcalc::batch::kUnitTol));
    // then every |component| <= 1.00001: only the lower bound of the exact-product range is
    // left to check, and max |qv_i| >= 2^-400 for dd_norm's direct branch. Both hold when no
    // component is below 2^-400 (the usual case); else zeros count as 1 for the first. (A NaN
    // may pass these minima and maxima, but not the unit test.)
    const V ax = K::abs(x), ay = K::abs(y), az = K::abs(z);
    const V bound = K::set1(0x1p-400);
    if (!K::all(K::ge(K::vmin(K::vmin(K::abs(w), ax), K::vmin(ay, az)), bound))) {
        const V one = K::set1(1.0), zero = K::set1(0.0);
        auto mag = [&](V c) { return K::select(K::eq(c, zero), one, K::abs(c)); };
        const V low = K::vmin(K::vmin(mag(w), mag(x)), K::vmin(mag(y), mag(z)));
        ok = K::mand(ok, K::ge(low, bound));
        ok = K::mand(ok, K::ge(K::vmax(K::vmax(ax, ay), az), bound));
    }
    if (!K::all(ok)) return false;
    // numerics.hpp dd_norm<3>'s direct branch: dd_sqrt of lanes.hpp's dd_sum_squares. The
    // squares are those of canonical()'s -q as well (negation is exact), so they are taken
    // before the flip.
    const V xyz[3] = {x, y, z};
    D ss = L::dd_sum_squares<K, 3>(xyz);
    // canonical()
    const M flip = L::canonical_flip<K>(w, x, y, z);
    w = K::select(flip, -w, w);
    x = K::select(flip, -x, x);
    y = K::select(flip, -y, y);
    z = K::select(flip, -z, z);
    // (the core's rw: no 1/0 in a lane with w = 0, where it is unused)
    const V rw = K::set1(1.0) / K::select(K::gt(w, K::set1(0x1p-1000)), w, K::set1(1.0));
    const D nv = L::dd_sqrt<K>(ss);
    const M ser = L::log_series_regime<K>(w, nv.hi);
    D k;
    if (K::all(ser)) {
        k = L::log_k_series<K>(w, K::set1(0.0), rw, nv.hi);
    } else {
        k = L::log_k_atan<K>(w, K::set1(0.0), rw, nv, K::set1(1.0) / nv.hi);
        if (K::any(ser)) {
            const D ks = L::log_k_series<K>(w, K::set1(0.0), rw, nv.hi);
            k = D{K::select(ser, ks.hi, k.hi), K::select(ser, ks.lo, k.lo)};
        }
    }
    const V ox = L::log_component<K>(k, x), oy = L::log_component<K>(k, y);
    const V oz = L::log_component<K>(k, z);
    // (finite: |k| <= 2 pi/|qv| with |qv| >= 2^-400, or ~2/w with w ~ 1)
    K::store3(v, ox, oy, oz);
    return true;
}

// Pairs of blocks where both are taken, else single blocks (isa_pair.hpp).
template <class I>
std::size_t logmap_kernel(std::size_t i, std::size_t n, const double* q, const double*,
                          double* v) {
    return paired_blocks<I, true>(i, n, [&](auto k, std::size_t j) {
        return logmap_block<typename decltype(k)::type>(q + 4 * j, v + 3 * j);
    });
}

#pragma GCC diagnostic pop
