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

// Two blocks of I side by side as one lanes type (lanes.hpp interface, W = 2 I::W): every
// operation is I's on each half, so each lane computes exactly what it would in I. It gives
// the processor two independent chains in alternation: logmap's dependency chain (the
// double-double norm and its sqrt, the reduction's division, the polynomial, k's product) is
// long enough that one block alone is latency-bound (AVX-512: ~7.6 ns per element alone,
// ~5.5 in pairs, measured on the development machine; four blocks spill registers).
template <class I>
struct Pair {
    using IV = typename I::V;
    using IM = typename I::M;
    struct V {
        IV a, b;
        friend V operator+(const V& x, const V& y) { return {x.a + y.a, x.b + y.b}; }
        friend V operator-(const V& x, const V& y) { return {x.a - y.a, x.b - y.b}; }
        friend V operator*(const V& x, const V& y) { return {x.a * y.a, x.b * y.b}; }
        friend V operator/(const V& x, const V& y) { return {x.a / y.a, x.b / y.b}; }
        friend V operator-(const V& x) { return {-x.a, -x.b}; }
    };
    struct M {
        IM a, b;
    };
    static constexpr std::size_t W = 2 * I::W;

    static V set1(double x) { return {I::set1(x), I::set1(x)}; }
    static V sqrt(V x) { return {I::sqrt(x.a), I::sqrt(x.b)}; }
    static V abs(V x) { return {I::abs(x.a), I::abs(x.b)}; }
    static V vmax(V x, V y) { return {I::vmax(x.a, y.a), I::vmax(x.b, y.b)}; }
    static V vmin(V x, V y) { return {I::vmin(x.a, y.a), I::vmin(x.b, y.b)}; }
    static M lt(V x, V y) { return {I::lt(x.a, y.a), I::lt(x.b, y.b)}; }
    static M le(V x, V y) { return {I::le(x.a, y.a), I::le(x.b, y.b)}; }
    static M gt(V x, V y) { return {I::gt(x.a, y.a), I::gt(x.b, y.b)}; }
    static M ge(V x, V y) { return {I::ge(x.a, y.a), I::ge(x.b, y.b)}; }
    static M eq(V x, V y) { return {I::eq(x.a, y.a), I::eq(x.b, y.b)}; }
    static M mand(M x, M y) { return {I::mand(x.a, y.a), I::mand(x.b, y.b)}; }
    static M mor(M x, M y) { return {I::mor(x.a, y.a), I::mor(x.b, y.b)}; }
    static M mnot(M x) { return {I::mnot(x.a), I::mnot(x.b)}; }
    static bool any(M m) { return I::any(m.a) || I::any(m.b); }
    static bool all(M m) { return I::all(m.a) && I::all(m.b); }
    static V select(M m, V x, V y) { return {I::select(m.a, x.a, y.a), I::select(m.b, x.b, y.b)}; }
    static void two_prod(V x, V y, V& p, V& e) {
        I::two_prod(x.a, y.a, p.a, e.a);
        I::two_prod(x.b, y.b, p.b, e.b);
    }
    static V exp2i(V k) { return {I::exp2i(k.a), I::exp2i(k.b)}; }
    static V exponent(V x) { return {I::exponent(x.a), I::exponent(x.b)}; }
    static V lookup16(const double* t, V k) { return {I::lookup16(t, k.a), I::lookup16(t, k.b)}; }
    // the batch-side members the kernel uses
    static M abs_le(V x, V y) { return {I::abs_le(x.a, y.a), I::abs_le(x.b, y.b)}; }
    static M range(V x, double lo, double hi) {
        return {I::range(x.a, lo, hi), I::range(x.b, lo, hi)};
    }
    static void load4(const double* p, V& w, V& x, V& y, V& z) {
        I::load4(p, w.a, x.a, y.a, z.a);
        I::load4(p + 4 * I::W, w.b, x.b, y.b, z.b);
    }
    static void store3(double* p, V x, V y, V z) {
        I::store3(p, x.a, y.a, z.a);
        I::store3(p + 3 * I::W, x.b, y.b, z.b);
    }
};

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
    // numerics.hpp dd_norm<3>'s direct branch: dd_sqrt of the exact squares summed in
    // double-double in x, y, z order, from 0: dd_add(0, x^2) is x^2's two_prod itself (hi + lo
    // rounds to hi, and lo is never -0 here), so the sum starts there. The squares are those
    // of canonical()'s -q as well (negation is exact), so they are taken before the flip.
    D ss = O::two_prod(x, x);
    ss = O::dd_add(ss, O::two_prod(y, y));
    ss = O::dd_add(ss, O::two_prod(z, z));
    // canonical()
    const M flip = L::canonical_flip<K>(w, x, y, z);
    w = K::select(flip, -w, w);
    x = K::select(flip, -x, x);
    y = K::select(flip, -y, y);
    z = K::select(flip, -z, z);
    const V rw = K::set1(1.0) / w;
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

// Pairs of blocks where both are taken, else single blocks.
template <class I>
std::size_t logmap_kernel(std::size_t i, std::size_t n, const double* q, const double*,
                          double* v) {
    constexpr std::size_t W = I::W;
    while (i + W <= n) {
        if (i + 2 * W <= n && logmap_block<Pair<I>>(q + 4 * i, v + 3 * i)) {
            i += 2 * W;
            continue;
        }
        if (!logmap_block<I>(q + 4 * i, v + 3 * i)) return i;
        i += W;
    }
    return i;
}

#pragma GCC diagnostic pop
