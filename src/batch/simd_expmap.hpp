// SPDX-License-Identifier: MIT
// SIMD body of expmap_n: Exp(v) = exp_pure(v / 2) (eq. 13; algebra.hpp), its series and
// double-double regimes evaluated by the core's own generic functions (trig.hpp:
// exp_pure_series, exp_pure_dd, sin_cos) in I's lanes and selected per lane by h0 < 1/16 as the
// scalar core branches. Included by kernels_avx2.cpp and kernels_avx512.cpp inside their
// anonymous namespace, after simd_body.hpp; trig.hpp (templates and constants only) is included
// by them at namespace scope.
//
// Blocks go to the scalar core when a lane is outside what is reproduced here bitwise:
// a non-finite component (the core reports it) or h0 > trig::kTrigMax (the libm regime): both
// fail s = |a|^2 <= 2^48 (NaN, inf and overflowing squares compare false; s <= 2^48 implies
// h0 = sqrt(s) <= 2^24, and the few lanes with s just above 2^48 but h0 = 2^24 merely go
// scalar); a non-zero component below 2^-400 (its square would not be exact, so the core's
// Dekker product and the FMA one could differ; and the core's norms scale by powers of two
// for max |a_i| <= 2^-450). a = 0 is kept: the series gives exactly the core's identity (w = 1,
// and each +-0 - 0 (+-0) is +0).


template <class I>
std::size_t expmap_kernel(std::size_t i, std::size_t n, const double* v, const double*,
                          double* q) {
    using V = typename I::V;
    using M = typename I::M;
    using Q4 = quatcalc::trig::Quat4<I>;
    constexpr std::size_t W = I::W;
    const V half = I::set1(0.5), tiny = I::set1(0x1p-400), zero = I::set1(0.0);
    auto exact_square = [&](V x) { return I::mor(I::ge(I::abs(x), tiny), I::eq(x, zero)); };
    for (; i + W <= n; i += W) {
        V vx, vy, vz;
        I::load3(v + 3 * i, vx, vy, vz);
        const V ax = half * vx, ay = half * vy, az = half * vz;
        // numerics.hpp scaled_norm<3>'s direct branch before the sqrt (0 + ax^2 = ax^2 exactly);
        // |a_i| clamped at 2^25 (such lanes fail s <= 2^48 anyway) so that no square overflows
        const V big = I::set1(0x1p25);
        const V cx = I::vmin(I::abs(ax), big), cy = I::vmin(I::abs(ay), big);
        const V cz = I::vmin(I::abs(az), big);
        const V s = (cx * cx + cy * cy) + cz * cz;
        M ok = I::mand(I::le(s, I::set1(0x1p48)), exact_square(ax));
        ok = I::mand(ok, I::mand(exact_square(ay), exact_square(az)));
        if (!I::all(ok)) return i;
        // the core's regime test h0 < 1/16, h0 = sqrt(s): only s < 2^-8 can pass it
        M series = I::lt(s, I::set1(0x1p-8));
        V h0 = zero;
        if (I::any(series)) {
            h0 = I::sqrt(s);
            series = I::lt(h0, I::set1(0.0625));
        }
        // each regime only when a lane needs it (the other's lanes are discarded by the select)
        Q4 r{};
        // (series lanes, a = 0 among them, take a = [1, 0, 0] there: no 1/|a| = 1/0)
        if (!I::all(series))
            r = quatcalc::trig::exp_pure_dd<I>(I::select(series, I::set1(1.0), ax),
                                               I::select(series, zero, ay), I::select(series, zero, az));
        if (I::any(series)) {
            const Q4 e = quatcalc::trig::exp_pure_series<I>(ax, ay, az, h0);
            r = {I::select(series, e.w, r.w), I::select(series, e.x, r.x),
                 I::select(series, e.y, r.y), I::select(series, e.z, r.z)};
        }
        I::store4(q + 4 * i, r.w, r.x, r.y, r.z);
    }
    return i;
}
