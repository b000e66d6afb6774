// SPDX-License-Identifier: MIT
// AVX2 + FMA lanes traits and the AoS <-> SoA transposes
// of the batch kernels. Included by the ISA units inside their anonymous namespace, so that
// every instantiation keyed on these traits has internal linkage (no include guard: once per
// translation unit).

struct Avx2 {
    using V = __m256d;
    using M = __m256d;  // lane masks as all-ones / all-zeros doubles
    static constexpr std::size_t W = 4;
    static constexpr bool kSplitProducts = false;

    static void store(double* p, V x) { _mm256_store_pd(p, x); }
    static V set1(double x) { return _mm256_set1_pd(x); }
    static V sqrt(V x) { return _mm256_sqrt_pd(x); }
    static M mand(M a, M b) { return _mm256_and_pd(a, b); }
    static V abs(V x) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), x); }
    static V vmax(V a, V b) { return _mm256_max_pd(a, b); }
    // x == 0 or lo <= |x| < hi (false for NaN)
    static M range(V x, double lo, double hi) {
        const V a = abs(x);
        const M in = _mm256_and_pd(_mm256_cmp_pd(a, _mm256_set1_pd(lo), _CMP_GE_OQ),
                                   _mm256_cmp_pd(a, _mm256_set1_pd(hi), _CMP_LT_OQ));
        return _mm256_or_pd(in, _mm256_cmp_pd(a, _mm256_setzero_pd(), _CMP_EQ_OQ));
    }
    static bool all(M m) { return _mm256_movemask_pd(m) == 0xf; }
    static bool any(M m) { return _mm256_movemask_pd(m) != 0; }
    static V vmin(V a, V b) { return _mm256_min_pd(a, b); }
    static M lt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
    static M le(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
    static M gt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
    static M ge(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
    static M eq(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }
    static M mor(M a, M b) { return _mm256_or_pd(a, b); }
    static M mnot(M a) { return _mm256_xor_pd(a, _mm256_castsi256_pd(_mm256_set1_epi64x(-1))); }
    static V select(M m, V a, V b) { return _mm256_blendv_pd(b, a, m); }
    // p + e = a b exactly (equal to the core's Dekker product in its range).
    static void two_prod(V a, V b, V& p, V& e) {
        p = a * b;
        e = _mm256_fmsub_pd(a, b, p);
    }
    // Integer-valued doubles k in [-2^51, 2^51] <-> int64 lanes by the 1.5 2^52 bias.
    static __m256i to_i64(V k) {
        const V m = _mm256_set1_pd(0x1.8p52);
        return _mm256_sub_epi64(_mm256_castpd_si256(_mm256_add_pd(k, m)), _mm256_castpd_si256(m));
    }
    // Every a_i and b_i in lanes::in_product_range (compose's acceptance).
    static M product_range8(const V* a, const V* b) {
        auto r = [](V x) {
            return range(x, quatcalc::lanes::kProductMin, quatcalc::lanes::kProductMax);
        };
        return mand(mand(mand(r(a[0]), r(a[1])), mand(r(a[2]), r(a[3]))),
                    mand(mand(r(b[0]), r(b[1])), mand(r(b[2]), r(b[3]))));
    }
    static V exponent(V x) {
        const __m256i b = _mm256_srli_epi64(_mm256_castpd_si256(x), 52);
        const __m256i e = _mm256_and_si256(b, _mm256_set1_epi64x(0x7ff));
        const V m = _mm256_set1_pd(0x1p52);  // 2^52 + e as a double, minus 2^52 + 1023
        return _mm256_sub_pd(_mm256_castsi256_pd(_mm256_or_si256(e, _mm256_castpd_si256(m))),
                             _mm256_set1_pd(0x1p52 + 1023.0));
    }
    static V lookup16(const double* t, V k) { return _mm256_i64gather_pd(t, to_i64(k), 8); }

    static void bcast4(const double* p, V& w, V& x, V& y, V& z) {
        w = _mm256_set1_pd(p[0]);
        x = _mm256_set1_pd(p[1]);
        y = _mm256_set1_pd(p[2]);
        z = _mm256_set1_pd(p[3]);
    }
    // 4 x 4 transpose: rows are quaternions, columns components (an involution, so store uses
    // the same shuffles).
    static void transpose4(V r0, V r1, V r2, V r3, V& c0, V& c1, V& c2, V& c3) {
        const V t0 = _mm256_unpacklo_pd(r0, r1);  // a0 b0 a2 b2
        const V t1 = _mm256_unpackhi_pd(r0, r1);  // a1 b1 a3 b3
        const V t2 = _mm256_unpacklo_pd(r2, r3);
        const V t3 = _mm256_unpackhi_pd(r2, r3);
        c0 = _mm256_permute2f128_pd(t0, t2, 0x20);
        c1 = _mm256_permute2f128_pd(t1, t3, 0x20);
        c2 = _mm256_permute2f128_pd(t0, t2, 0x31);
        c3 = _mm256_permute2f128_pd(t1, t3, 0x31);
    }
    static void load4(const double* p, V& w, V& x, V& y, V& z) {
        transpose4(_mm256_loadu_pd(p), _mm256_loadu_pd(p + 4), _mm256_loadu_pd(p + 8),
                   _mm256_loadu_pd(p + 12), w, x, y, z);
    }
    static void store4(double* p, V w, V x, V y, V z) {
        V r0, r1, r2, r3;
        transpose4(w, x, y, z, r0, r1, r2, r3);
        _mm256_storeu_pd(p, r0);
        _mm256_storeu_pd(p + 4, r1);
        _mm256_storeu_pd(p + 8, r2);
        _mm256_storeu_pd(p + 12, r3);
    }
    // 4 vectors: a = x0 y0 z0 x1, b = y1 z1 x2 y2, c = z2 x3 y3 z3.
    static void load3(const double* p, V& x, V& y, V& z) {
        const V a = _mm256_loadu_pd(p), b = _mm256_loadu_pd(p + 4), c = _mm256_loadu_pd(p + 8);
        const V tx = _mm256_blend_pd(_mm256_blend_pd(a, b, 0x4), c, 0x2);  // x0 x3 x2 x1
        const V ty = _mm256_blend_pd(_mm256_blend_pd(a, b, 0x9), c, 0x4);  // y1 y0 y3 y2
        const V tz = _mm256_blend_pd(_mm256_blend_pd(a, b, 0x2), c, 0x9);  // z2 z1 z0 z3
        x = _mm256_permute4x64_pd(tx, 0x6c);                               // (0, 3, 2, 1)
        y = _mm256_permute4x64_pd(ty, 0xb1);                               // (1, 0, 3, 2)
        z = _mm256_permute4x64_pd(tz, 0xc6);                               // (2, 1, 0, 3)
    }
    static void store3(double* p, V x, V y, V z) {
        const V tx = _mm256_permute4x64_pd(x, 0x6c);  // the permutations are involutions
        const V ty = _mm256_permute4x64_pd(y, 0xb1);
        const V tz = _mm256_permute4x64_pd(z, 0xc6);
        _mm256_storeu_pd(p, _mm256_blend_pd(_mm256_blend_pd(tx, ty, 0x2), tz, 0x4));
        _mm256_storeu_pd(p + 4, _mm256_blend_pd(_mm256_blend_pd(ty, tz, 0x2), tx, 0x4));
        _mm256_storeu_pd(p + 8, _mm256_blend_pd(_mm256_blend_pd(tz, tx, 0x2), ty, 0x4));
    }
    // 4 row-major 3x3 matrices (element k at p + 9 k) from their 9 entries: entries 0-3 and 4-7
    // by two 4 x 4 transposes, the ninth lane by lane.
    static void store9(double* p, const V* x) {
        V a[4], b[4];
        transpose4(x[0], x[1], x[2], x[3], a[0], a[1], a[2], a[3]);
        transpose4(x[4], x[5], x[6], x[7], b[0], b[1], b[2], b[3]);
        for (int k = 0; k < 4; ++k) {
            _mm256_storeu_pd(p + 9 * k, a[k]);
            _mm256_storeu_pd(p + 9 * k + 4, b[k]);
        }
        const __m128d lo = _mm256_castpd256_pd128(x[8]), hi = _mm256_extractf128_pd(x[8], 1);
        _mm_storel_pd(p + 8, lo);
        _mm_storeh_pd(p + 17, lo);
        _mm_storel_pd(p + 26, hi);
        _mm_storeh_pd(p + 35, hi);
    }
};
