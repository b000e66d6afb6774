// SPDX-License-Identifier: MIT
// AVX-512 (F, DQ, VL) lanes traits and the AoS <-> SoA
// transposes of the batch kernels. Included by the AVX-512 unit inside its anonymous
// namespace, so that every instantiation keyed on these traits has internal linkage (no
// include guard: once per translation unit).

inline __m512i idx(long long a0, long long a1, long long a2, long long a3, long long a4,
                   long long a5, long long a6, long long a7) {
    return _mm512_set_epi64(a7, a6, a5, a4, a3, a2, a1, a0);
}
inline __m512d perm(__m512d a, __m512i i, __m512d b) { return _mm512_permutex2var_pd(a, i, b); }

struct Avx512 {
    using V = __m512d;
    using M = __mmask8;
    static constexpr std::size_t W = 8;
    static constexpr bool kSplitProducts = false;

    static void store(double* p, V x) { _mm512_store_pd(p, x); }
    static V set1(double x) { return _mm512_set1_pd(x); }
    static V sqrt(V x) { return _mm512_sqrt_pd(x); }
    static M mand(M a, M b) { return static_cast<M>(a & b); }
    static V abs(V x) { return _mm512_abs_pd(x); }
    static V vmax(V a, V b) { return _mm512_max_pd(a, b); }
    // x == 0 or lo <= |x| < hi (false for NaN)
    static M range(V x, double lo, double hi) {
        const V a = _mm512_abs_pd(x);
        const M in = static_cast<M>(_mm512_cmp_pd_mask(a, _mm512_set1_pd(lo), _CMP_GE_OQ) &
                                    _mm512_cmp_pd_mask(a, _mm512_set1_pd(hi), _CMP_LT_OQ));
        return static_cast<M>(in | _mm512_cmp_pd_mask(a, _mm512_setzero_pd(), _CMP_EQ_OQ));
    }
    static bool all(M m) { return m == 0xff; }
    static bool any(M m) { return m != 0; }
    static V vmin(V a, V b) { return _mm512_min_pd(a, b); }
    static M lt(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
    static M le(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_LE_OQ); }
    static M gt(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ); }
    static M ge(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_GE_OQ); }
    static M eq(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_EQ_OQ); }
    static M mor(M a, M b) { return static_cast<M>(a | b); }
    static M mnot(M a) { return static_cast<M>(~a); }
    static V select(M m, V a, V b) { return _mm512_mask_blend_pd(m, b, a); }
    // p + e = a b exactly (equal to the core's Dekker product in its range).
    static void two_prod(V a, V b, V& p, V& e) {
        p = a * b;
        e = _mm512_fmsub_pd(a, b, p);
    }
    // Every a_i and b_i in lanes::in_product_range (compose's acceptance), on the magnitudes'
    // bit patterns (ordered like the magnitudes): the largest below kProductMax's, and the
    // smallest non-zero one at least kProductMin's (|x| - 1 wraps 0 to the top). No mask logic:
    // cheaper than eight range tests.
    static M product_range8(const V* a, const V* b) {
        const __m512i m = _mm512_set1_epi64(0x7fffffffffffffffLL), one = _mm512_set1_epi64(1);
        auto mag = [&](V x) { return _mm512_and_si512(_mm512_castpd_si512(x), m); };
        const __m512i A0 = mag(a[0]), A1 = mag(a[1]), A2 = mag(a[2]), A3 = mag(a[3]);
        const __m512i B0 = mag(b[0]), B1 = mag(b[1]), B2 = mag(b[2]), B3 = mag(b[3]);
        const __m512i big =
            _mm512_max_epu64(_mm512_max_epu64(_mm512_max_epu64(A0, A1), _mm512_max_epu64(A2, A3)),
                             _mm512_max_epu64(_mm512_max_epu64(B0, B1), _mm512_max_epu64(B2, B3)));
        auto dec = [&](__m512i x) { return _mm512_sub_epi64(x, one); };
        const __m512i small =
            _mm512_min_epu64(_mm512_min_epu64(_mm512_min_epu64(dec(A0), dec(A1)),
                                              _mm512_min_epu64(dec(A2), dec(A3))),
                             _mm512_min_epu64(_mm512_min_epu64(dec(B0), dec(B1)),
                                              _mm512_min_epu64(dec(B2), dec(B3))));
        constexpr long long kMinBits =
            static_cast<long long>(1023 - quatcalc::lanes::kProductExponent) << 52;
        constexpr long long kMaxBits =
            static_cast<long long>(1023 + quatcalc::lanes::kProductExponent) << 52;
        const __m512i lo = _mm512_set1_epi64(kMinBits - 1);
        const __m512i hi = _mm512_set1_epi64(kMaxBits);
        return _mm512_mask_cmpge_epu64_mask(_mm512_cmplt_epu64_mask(big, hi), small, lo);
    }
    static V exponent(V x) {
        const __m512i b = _mm512_srli_epi64(_mm512_castpd_si512(x), 52);
        const __m512i e = _mm512_and_si512(b, _mm512_set1_epi64(0x7ff));
        return _mm512_cvtepi64_pd(_mm512_sub_epi64(e, _mm512_set1_epi64(1023)));
    }
    static V lookup16(const double* t, V k) {
        return _mm512_permutex2var_pd(_mm512_loadu_pd(t), _mm512_cvtpd_epi64(k),
                                      _mm512_loadu_pd(t + 8));
    }

    static void bcast4(const double* p, V& w, V& x, V& y, V& z) {
        w = _mm512_set1_pd(p[0]);
        x = _mm512_set1_pd(p[1]);
        y = _mm512_set1_pd(p[2]);
        z = _mm512_set1_pd(p[3]);
    }
    // Two registers of 4 quaternions <-> [c0 x4 | c1 x4] and [c2 x4 | c3 x4] (an involution).
    static void split(V r0, V r1, V& a, V& b) {
        a = perm(r0, idx(0, 4, 8, 12, 1, 5, 9, 13), r1);
        b = perm(r0, idx(2, 6, 10, 14, 3, 7, 11, 15), r1);
    }
    static void load4(const double* p, V& w, V& x, V& y, V& z) {
        V a, b, c, d;
        split(_mm512_loadu_pd(p), _mm512_loadu_pd(p + 8), a, b);
        split(_mm512_loadu_pd(p + 16), _mm512_loadu_pd(p + 24), c, d);
        w = _mm512_shuffle_f64x2(a, c, 0x44);
        x = _mm512_shuffle_f64x2(a, c, 0xee);
        y = _mm512_shuffle_f64x2(b, d, 0x44);
        z = _mm512_shuffle_f64x2(b, d, 0xee);
    }
    static void store4(double* p, V w, V x, V y, V z) {
        V r0, r1, r2, r3;
        split(_mm512_shuffle_f64x2(w, x, 0x44), _mm512_shuffle_f64x2(y, z, 0x44), r0, r1);
        split(_mm512_shuffle_f64x2(w, x, 0xee), _mm512_shuffle_f64x2(y, z, 0xee), r2, r3);
        _mm512_storeu_pd(p, r0);
        _mm512_storeu_pd(p + 8, r1);
        _mm512_storeu_pd(p + 16, r2);
        _mm512_storeu_pd(p + 24, r3);
    }
    // 8 row-major 3x3 matrices (element k at p + 9 k) from their 9 entries: entries 0-3 and 4-7
    // by store4's shuffles, stored in 4-double halves, the ninth lane by lane.
    static void store9(double* p, const V* x) {
        V r[8];
        split(_mm512_shuffle_f64x2(x[0], x[1], 0x44), _mm512_shuffle_f64x2(x[2], x[3], 0x44), r[0],
              r[1]);
        split(_mm512_shuffle_f64x2(x[0], x[1], 0xee), _mm512_shuffle_f64x2(x[2], x[3], 0xee), r[2],
              r[3]);
        split(_mm512_shuffle_f64x2(x[4], x[5], 0x44), _mm512_shuffle_f64x2(x[6], x[7], 0x44), r[4],
              r[5]);
        split(_mm512_shuffle_f64x2(x[4], x[5], 0xee), _mm512_shuffle_f64x2(x[6], x[7], 0xee), r[6],
              r[7]);
        for (int k = 0; k < 4; ++k) {
            _mm256_storeu_pd(p + 18 * k, _mm512_castpd512_pd256(r[k]));
            _mm256_storeu_pd(p + 18 * k + 9, _mm512_extractf64x4_pd(r[k], 1));
            _mm256_storeu_pd(p + 18 * k + 4, _mm512_castpd512_pd256(r[k + 4]));
            _mm256_storeu_pd(p + 18 * k + 13, _mm512_extractf64x4_pd(r[k + 4], 1));
        }
        // (the lane index of an extract must be a constant)
        const __m128d h[4] = {_mm512_extractf64x2_pd(x[8], 0), _mm512_extractf64x2_pd(x[8], 1),
                              _mm512_extractf64x2_pd(x[8], 2), _mm512_extractf64x2_pd(x[8], 3)};
        for (int k = 0; k < 4; ++k) {
            _mm_storel_pd(p + 18 * k + 8, h[k]);
            _mm_storeh_pd(p + 18 * k + 17, h[k]);
        }
    }
    // 8 vectors in 3 registers: element k of component c is double 3 k + c.
    static void load3(const double* p, V& x, V& y, V& z) {
        const V r0 = _mm512_loadu_pd(p), r1 = _mm512_loadu_pd(p + 8), r2 = _mm512_loadu_pd(p + 16);
        x = perm(perm(r0, idx(0, 3, 6, 9, 12, 15, 0, 0), r1), idx(0, 1, 2, 3, 4, 5, 10, 13), r2);
        y = perm(perm(r0, idx(1, 4, 7, 10, 13, 0, 0, 0), r1), idx(0, 1, 2, 3, 4, 8, 11, 14), r2);
        z = perm(perm(r0, idx(2, 5, 8, 11, 14, 0, 0, 0), r1), idx(0, 1, 2, 3, 4, 9, 12, 15), r2);
    }
    static void store3(double* p, V x, V y, V z) {
        _mm512_storeu_pd(
            p, perm(perm(x, idx(0, 8, 0, 1, 9, 0, 2, 10), y), idx(0, 1, 8, 3, 4, 9, 6, 7), z));
        _mm512_storeu_pd(p + 8, perm(perm(x, idx(0, 3, 11, 0, 4, 12, 0, 5), y),
                                     idx(10, 1, 2, 11, 4, 5, 12, 7), z));
        _mm512_storeu_pd(p + 16, perm(perm(x, idx(13, 0, 6, 14, 0, 7, 15, 0), y),
                                      idx(0, 13, 2, 3, 14, 5, 6, 15), z));
    }
};
