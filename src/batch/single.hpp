// SPDX-License-Identifier: MIT
// Single-element compose, rotate and to_matrix in 4-lane AVX2 vectors, one output component per
// lane, with the operands permuted into place so that each lane performs the core's operations for
// its component. Included by the ISA units (both compiled with AVX2 and FMA) inside
// their anonymous namespace, after traits_avx2.hpp. Each returns false without writing unless
// the core would take the same path.

// The width-1 traits of this unit (their instantiations stay inside it).
using Width1 = quatcalc::lanes::ScalarTraits<Avx2>;

// Width 1 with the exact product in one FMA, like the unit's SIMD traits: the kernels
// instantiated on it are the single-element forms of the batch kernels (Kernels::single), so a
// single call runs the same lanes function as a batch element of this path, without Dekker's
// splits (equal results: both products are exact in the kernels' range).
struct Fma1Tag;
struct Fma1 : quatcalc::lanes::ScalarTraits<Fma1Tag> {
    static constexpr std::size_t W = 1;
    static constexpr bool kSplitProducts = false;
    static void two_prod(V a, V b, V& p, V& e) {
        p = a * b;
        e = __builtin_fma(a, b, -p);
    }
    // Every a_i and b_i in lanes::in_product_range (compose's acceptance).
    static M product_range8(const V* a, const V* b) {
        bool ok = true;
        for (int k = 0; k < 4; ++k)
            ok = ok && range(a[k], quatcalc::lanes::kProductMin, quatcalc::lanes::kProductMax) &&
                 range(b[k], quatcalc::lanes::kProductMin, quatcalc::lanes::kProductMax);
        return ok;
    }
    static void store(double* p, V x) { *p = x; }
    static void load4(const double* p, V& w, V& x, V& y, V& z) {
        w = p[0];
        x = p[1];
        y = p[2];
        z = p[3];
    }
    static void store4(double* p, V w, V x, V y, V z) {
        p[0] = w;
        p[1] = x;
        p[2] = y;
        p[3] = z;
    }
    static void load3(const double* p, V& x, V& y, V& z) {
        x = p[0];
        y = p[1];
        z = p[2];
    }
    static void store3(double* p, V x, V y, V z) {
        p[0] = x;
        p[1] = y;
        p[2] = z;
    }
    static void store9(double* p, const V* x) {
        for (int k = 0; k < 9; ++k) p[k] = x[k];
    }
};

// qc_compose: lane r is component r of eq. 3, a0 b0 + a1 b1 + a2 b2 + a3 b3 with the signs on a
// (compose_dd's table):
//   w: q0 p0 - q1 p1 - q2 p2 - q3 p3      x: q0 p1 + q1 p0 + q2 p3 - q3 p2
//   y: q0 p2 + q2 p0 + q3 p1 - q1 p3      z: q0 p3 + q3 p0 + q1 p2 - q2 p1
// The operands of that table: component r is a[0] b[0] + a[1] b[1] + a[2] b[2] + a[3] b[3] in
// lane r, the terms in the order of the sums above (also qc_fast_compose's).
inline void compose_terms(Avx2::V qv, Avx2::V pv, Avx2::V* a, Avx2::V* b) {
    using V = Avx2::V;
    const V neg0 = _mm256_set_pd(0.0, 0.0, 0.0, -0.0), neg = _mm256_set1_pd(-0.0);
    a[0] = _mm256_permute4x64_pd(qv, 0x00);
    b[0] = pv;
    a[1] = _mm256_xor_pd(_mm256_permute4x64_pd(qv, 0xe5), neg0);  // -q1 q1 q2 q3
    b[1] = _mm256_permute4x64_pd(pv, 0x01);                       //  p1 p0 p0 p0
    a[2] = _mm256_xor_pd(_mm256_permute4x64_pd(qv, 0x7a), neg0);  // -q2 q2 q3 q1
    b[2] = _mm256_permute4x64_pd(pv, 0x9e);                       //  p2 p3 p1 p2
    a[3] = _mm256_xor_pd(_mm256_permute4x64_pd(qv, 0x9f), neg);   // -q3 -q3 -q1 -q2
    b[3] = _mm256_permute4x64_pd(pv, 0x7b);                       //  p3 p2 p3 p1
}
inline bool compose_one(const double* q, const double* p, double* out) {
    using T = Avx2;
    using V = T::V;
    namespace L = quatcalc::lanes;
    const V qv = _mm256_loadu_pd(q), pv = _mm256_loadu_pd(p);
    if (!T::all(T::mand(L::in_product_range<T, 1>(&qv), L::in_product_range<T, 1>(&pv))))
        return false;
    V a[4], b[4];
    compose_terms(qv, pv, a, b);
    const L::DDv<T> s = L::sum4_dd<T>(L::two_prod<T>(a[0], b[0]), L::two_prod<T>(a[1], b[1]),
                                      L::two_prod<T>(a[2], b[2]), L::two_prod<T>(a[3], b[3]));
    const V r = s.hi + s.lo;  // compose_dd's fast_two_sum(s.hi, s.lo).hi
    if (!T::all(L::finite<T, 1>(&r))) return false;
    _mm256_storeu_pd(out, r);
    return true;
}

// qc_rotate / qc_rotate_inverse: Rodrigues' steps (lanes::rotate_rodrigues) with x, y, z and a
// spare lane. The core takes that path when q and v are in the exact-product range, max |v_i| in
// (kProductMin, kProductMax), q unit (here: clearly unit) and the result finite.
inline bool rotate_one(const double* q, const double* v, double* out, bool inverse) {
    using T = Avx2;
    using V = T::V;
    namespace L = quatcalc::lanes;
    using D = L::DDv<T>;
    const V qv = _mm256_loadu_pd(q);
    const V vv = _mm256_set_pd(0.0, v[2], v[1], v[0]);
    if (!T::all(T::mand(L::in_product_range<T, 1>(&qv), L::in_product_range<T, 1>(&vv))))
        return false;
    const double m = L::max_abs<Width1, 3>(v);
    if (!(m > L::kProductMin && m < L::kProductMax)) return false;
    const double s = inverse ? -1.0 : 1.0;  // rotate_inverse rotates by the conjugate
    const double c[4] = {q[0], s * q[1], s * q[2], s * q[3]};
    if (!L::clearly_unit<Width1>(c)) return false;
    const double w = c[0], x = c[1], y = c[2], z = c[3];
    const V u = _mm256_set_pd(z, z, y, x);  // x y z (z)
    const V u_yzx = _mm256_permute4x64_pd(u, 0xc9), u_zxy = _mm256_permute4x64_pd(u, 0xd2);
    const V v_yzx = _mm256_permute4x64_pd(vv, 0xc9), v_zxy = _mm256_permute4x64_pd(vv, 0xd2);
    const D cr = L::rodrigues_cross<T>(u_yzx, v_zxy, u_zxy, v_yzx);
    const D c_zxy{_mm256_permute4x64_pd(cr.hi, 0xd2), _mm256_permute4x64_pd(cr.lo, 0xd2)};
    const D c_yzx{_mm256_permute4x64_pd(cr.hi, 0xc9), _mm256_permute4x64_pd(cr.lo, 0xc9)};
    const D d = L::rodrigues_d<T>(T::set1(w), cr, u_yzx, c_zxy, u_zxy, c_yzx);
    const V sl = L::rodrigues_scale<T>(T::set1(w), T::set1(x), T::set1(y), T::set1(z));
    const V r = L::rodrigues_out<T>(vv, d, sl);
    if (!T::all(L::finite<T, 1>(&r))) return false;  // the spare lane is finite too
    alignas(32) double t[4];
    _mm256_store_pd(t, r);
    out[0] = t[0];
    out[1] = t[1];
    out[2] = t[2];
    return true;
}

// A double-double's lanes permuted as _mm256_permute4x64_pd(x, I) does (lane r from lane
// (I >> 2r) & 3), and with the sign of the lanes set in sign flipped (neg per lane).
template <int I>
inline quatcalc::lanes::DDv<Avx2> permute_dd(const quatcalc::lanes::DDv<Avx2>& x) {
    return {_mm256_permute4x64_pd(x.hi, I), _mm256_permute4x64_pd(x.lo, I)};
}
inline quatcalc::lanes::DDv<Avx2> flip_dd(const quatcalc::lanes::DDv<Avx2>& x, Avx2::V sign) {
    return {_mm256_xor_pd(x.hi, sign), _mm256_xor_pd(x.lo, sign)};
}

// qc_to_matrix: eq. 16's entries (matrix_near_unit's table) one per lane, the diagonal R00 R11
// R22 in one vector, the off-diagonal R01 R10 R02 R20 and R12 R21 in two; the ten exact products
// in three vectors (each component squared; x y, x z, y z; w z, w y, w x), permuted into place.
// The core takes that path when q is in the exact-product range and clearly unit.
inline bool to_matrix_one(const double* q, const double*, double* R) {
    using T = Avx2;
    using V = T::V;
    namespace L = quatcalc::lanes;
    using D = L::DDv<T>;
    const V qv = _mm256_loadu_pd(q);  // w x y z
    if (!T::all(L::in_product_range<T, 1>(&qv)) || !L::clearly_unit<Width1>(q)) return false;
    const V h = T::set1(0.5 * L::rodrigues_scale<Fma1>(q[0], q[1], q[2], q[3]));  // 1/|q|^2 - 1
    const D sq = L::two_prod<T>(qv, qv);                                          // ww xx yy zz
    const D uv = L::two_prod<T>(_mm256_permute4x64_pd(qv, 0x25),                  // x x y w
                                _mm256_permute4x64_pd(qv, 0x3e));                 // y z z w
    const D wu = L::two_prod<T>(_mm256_permute4x64_pd(qv, 0x00),                  // w w w w
                                _mm256_permute4x64_pd(qv, 0x1b));                 // z y x w
    // yy + zz, xx + zz, xx + yy (and a spare lane) into 1 - 2 (a + b)(1 + h)
    const V d = L::matrix_diag<T>(permute_dd<0x16>(sq), permute_dd<0x2f>(sq), h);
    const V s03 = _mm256_set_pd(-0.0, 0.0, 0.0, -0.0), s0 = _mm256_set_pd(0.0, 0.0, 0.0, -0.0);
    // xy - wz, xy + wz, xz + wy, xz - wy
    const V o1 = L::matrix_off<T>(permute_dd<0x50>(uv), flip_dd(permute_dd<0x50>(wu), s03), h);
    // yz - wx, yz + wx (and two spare lanes)
    const V o2 = L::matrix_off<T>(permute_dd<0xaa>(uv), flip_dd(permute_dd<0xaa>(wu), s0), h);
    alignas(32) double td[4], t1[4], t2[4];
    _mm256_store_pd(td, d);
    _mm256_store_pd(t1, o1);
    _mm256_store_pd(t2, o2);
    R[0] = td[0];
    R[1] = t1[0];
    R[2] = t1[2];
    R[3] = t1[1];
    R[4] = td[1];
    R[5] = t2[0];
    R[6] = t1[3];
    R[7] = t2[1];
    R[8] = td[2];
    return true;
}
