// SPDX-License-Identifier: MIT
// Single-element compose (qc_compose) in one 4-lane AVX2 vector: lane r computes component r of
// eq. 3 by compose_dot4 (simd_body.hpp) with that component's operands, so the result is
// bitwise the core's (the same exact products summed in the same order). Included by
// kernels_avx2.cpp and kernels_avx512.cpp (both compiled with AVX2 and FMA) inside their
// anonymous namespace, after simd_body.hpp.

inline bool compose_one(const double* q, const double* p, double* out) {
    using I = Avx2;
    using V = I::V;
    const V qv = _mm256_loadu_pd(q), pv = _mm256_loadu_pd(p);
    using O = Ops<I>;
    if (!I::all(I::mand(O::in_range(qv), O::in_range(pv)))) return false;
    // Component r = a0 b0 + a1 b1 + a2 b2 + a3 b3 with the signs on a (algebra.hpp's table):
    //   w: q0 p0 - q1 p1 - q2 p2 - q3 p3      x: q0 p1 + q1 p0 + q2 p3 - q3 p2
    //   y: q0 p2 + q2 p0 + q3 p1 - q1 p3      z: q0 p3 + q3 p0 + q1 p2 - q2 p1
    const V neg0 = _mm256_set_pd(0.0, 0.0, 0.0, -0.0), neg = _mm256_set1_pd(-0.0);
    const V a0 = _mm256_permute4x64_pd(qv, 0x00);
    const V b0 = pv;
    const V a1 = _mm256_xor_pd(_mm256_permute4x64_pd(qv, 0xe5), neg0);  // -q1 q1 q2 q3
    const V b1 = _mm256_permute4x64_pd(pv, 0x01);                       //  p1 p0 p0 p0
    const V a2 = _mm256_xor_pd(_mm256_permute4x64_pd(qv, 0x7a), neg0);  // -q2 q2 q3 q1
    const V b2 = _mm256_permute4x64_pd(pv, 0x9e);                       //  p2 p3 p1 p2
    const V a3 = _mm256_xor_pd(_mm256_permute4x64_pd(qv, 0x9f), neg);   // -q3 -q3 -q1 -q2
    const V b3 = _mm256_permute4x64_pd(pv, 0x7b);                       //  p3 p2 p3 p1
    const V r = compose_dot4<I>(a0, b0, a1, b1, a2, b2, a3, b3);
    const V f = r - r;  // 0 for finite lanes, NaN otherwise
    if (_mm256_movemask_pd(_mm256_cmp_pd(f, _mm256_setzero_pd(), _CMP_EQ_OQ)) != 0xf) return false;
    _mm256_storeu_pd(out, r);
    return true;
}

// Single-element rotate / rotate_inverse (qc_rotate, qc_rotate_inverse): rotation_lanes.hpp's steps
// with one component per lane (x, y, z, and a spare lane), the cross products' operands
// permuted into place, so each lane performs the scalar core's operations for its component.
// Returns false without writing unless the core would take the same path: q and v in the
// exact-product range, v non-zero with max |v_i| in [2^-399, 2^399), q unit by the C layer's
// test, a finite result.
inline bool rotate_one(const double* q, const double* v, double* out, bool inverse) {
    using I = Avx2;
    using V = I::V;
    using D = quatcalc::lanes::DDv<I>;
    using O = Ops<I>;
    namespace L = quatcalc::lanes;
    const V qv = _mm256_loadu_pd(q);
    const V vv = _mm256_set_pd(0.0, v[2], v[1], v[0]);
    if (!I::all(I::mand(O::in_range(qv), O::in_range(vv)))) return false;
    const double m0 = __builtin_fabs(v[0]), m1 = __builtin_fabs(v[1]), m2 = __builtin_fabs(v[2]);
    const double m = m0 > m1 ? (m0 > m2 ? m0 : m2) : (m1 > m2 ? m1 : m2);
    if (!(m >= 0x1p-399 && m < 0x1p399)) return false;
    const double s = inverse ? -1.0 : 1.0;  // rotate_inverse rotates by the conjugate
    const double w = q[0], x = s * q[1], y = s * q[2], z = s * q[3];
    // qc_rotate's unit test (tolerances.hpp, scaled_norm's direct branch), written out here:
    // this translation unit must not instantiate the baseline code's inline functions
    const double n = _mm_cvtsd_f64(_mm_sqrt_pd(_mm_set_sd(((w * w + x * x) + y * y) + z * z)));
    if (!(n - 1.0 <= quatcalc::batch::kUnitTol && 1.0 - n <= quatcalc::batch::kUnitTol))
        return false;
    const V u = _mm256_set_pd(z, z, y, x);                  // x y z (z)
    const V u_yzx = _mm256_permute4x64_pd(u, 0xc9), u_zxy = _mm256_permute4x64_pd(u, 0xd2);
    const V v_yzx = _mm256_permute4x64_pd(vv, 0xc9), v_zxy = _mm256_permute4x64_pd(vv, 0xd2);
    const D c = L::rodrigues_cross<I>(u_yzx, v_zxy, u_zxy, v_yzx);
    const D c_zxy{_mm256_permute4x64_pd(c.hi, 0xd2), _mm256_permute4x64_pd(c.lo, 0xd2)};
    const D c_yzx{_mm256_permute4x64_pd(c.hi, 0xc9), _mm256_permute4x64_pd(c.lo, 0xc9)};
    const D d = L::rodrigues_d<I>(I::set1(w), c, u_yzx, c_zxy, u_zxy, c_yzx);
    const V sl = L::rodrigues_scale<I>(I::set1(w), I::set1(x), I::set1(y), I::set1(z));
    const V r = L::rodrigues_out<I>(vv, d, sl);
    if (!I::all(I::finite3(r, r, r))) return false;  // the spare lane is finite too
    alignas(32) double t[4];
    _mm256_store_pd(t, r);
    out[0] = t[0];
    out[1] = t[1];
    out[2] = t[2];
    return true;
}
