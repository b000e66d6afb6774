// SPDX-License-Identifier: MIT
// SIMD bodies of the batch kernels, written once over an ISA traits class I (I::V a vector of
// I::W doubles with GCC vector-extension arithmetic, I::M a lane mask). Included only by
// kernels_avx2.cpp and kernels_avx512.cpp, inside an anonymous namespace, so every function
// has internal linkage (no inline function is shared with the baseline-ISA core).
//
// Bitwise equality with the scalar core. The core evaluates compose (algebra.hpp, eq. 3),
// between (circle.hpp, eq. 57) and rotate (so3.hpp, eq. 16-17) with error-free transformations
// (src/core/lanes.hpp), accumulated in a fixed order. Here the same sums are formed in the same
// order with the same lanes.hpp functions; only the exact product a b = p + e comes from one
// FMA instead of Dekker's splitting. Both give the exact e whenever Dekker's partial products
// neither overflow nor underflow, so the results are bitwise equal;
// blocks with a component outside [2^-400, 2^400] (other than 0) are left to the scalar core,
// which keeps its own handling of those ranges. Everything else is a plain IEEE operation in the
// core's order (the library is built with -ffp-contract=off: no contraction).
// tests/batch checks the bitwise equality on every path; if the core's algorithm changes, these
// bodies must follow (the test fails until they do).
//
// Checks are done on the results and ranges: any NaN/inf input component reaches a result or
// a range test, so a block whose results are all finite, whose operands are in range and whose
// rotations pass the unit test is valid; otherwise the caller redoes the block with the scalar
// path, which produces the exact status.

template <class I>
struct Ops {
    using V = typename I::V;
    using M = typename I::M;
    // lanes.hpp's exact product in I's lanes (the core's own definition).
    using D = quatcalc::lanes::DDv<I>;
    static D two_prod(V a, V b) { return quatcalc::lanes::two_prod<I>(a, b); }
    // A component is in the exact-product range: 0, or 2^-400 <= |x| < 2^400.
    static M in_range(V x) { return I::range(x, 0x1p-400, 0x1p400); }
    static M in_range4(V a, V b, V c, V d) {
        return I::mand(I::mand(in_range(a), in_range(b)), I::mand(in_range(c), in_range(d)));
    }
    // | |q| - 1 | <= tolerance with |q| summed as scaled_norm<4> does in its direct range
    // (w, x, y, z order); outside that range |q| is far from 1 either way.
    static M unit_ok(V w, V x, V y, V z) {
        const V n = I::sqrt(((w * w + x * x) + y * y) + z * z);
        return I::abs_le(n - I::set1(1.0), I::set1(quatcalc::batch::kUnitTol));
    }
    // | |q| - 1 | <= 4 DBL_EPSILON: unit to rounding (the bound of so3_calculus_api.cpp).
    static M unit_exact(V w, V x, V y, V z) {
        const V n = I::sqrt(((w * w + x * x) + y * y) + z * z);
        return I::abs_le(n - I::set1(1.0), I::set1(4.0 * 0x1p-52));
    }
};

// algebra.hpp compose(): each component a_i0 b_j0 + s1 a_i1 b_j1 + s2 a_i2 b_j2 + s3 a_i3 b_j3
// accumulated as there (two_sum chain, errors summed in order), rounded once.
// (always inlined: as a call, four per block, GCC passes the vectors through memory)
template <class I>
[[gnu::always_inline]] inline typename I::V compose_dot4(typename I::V a0, typename I::V b0, typename I::V a1,
                                  typename I::V b1, typename I::V a2, typename I::V b2,
                                  typename I::V a3, typename I::V b3) {
    using O = Ops<I>;
    // a1..a3 carry the sign s1..s3 already (negation is exact, so s * (a b) = (s a) b).
    const typename O::D s = quatcalc::lanes::sum4_dd<I>(O::two_prod(a0, b0), O::two_prod(a1, b1),
                                                        O::two_prod(a2, b2), O::two_prod(a3, b3));
    return s.hi + s.lo;  // compose_dd's fast_two_sum(s.hi, e).hi
}

// Eq. 3: out = q p (BQ / BP: q / p is one broadcast element). BETWEEN: out = q^* p for unit q,
// p (eq. 57: circle.hpp's between() is compose(conjugate(q1), q2), the same sums).
template <class I, bool BQ, bool BP, bool BETWEEN>
std::size_t compose_kernel(std::size_t i, std::size_t n, const double* q, const double* p,
                           double* out) {
    using O = Ops<I>;
    using V = typename I::V;
    constexpr std::size_t W = I::W;
    V qw, qx, qy, qz, pw, px, py, pz;
    if (BQ) I::bcast4(q, qw, qx, qy, qz);
    if (BP) I::bcast4(p, pw, px, py, pz);
    for (; i + W <= n; i += W) {
        if (!BQ) I::load4(q + 4 * i, qw, qx, qy, qz);
        if (!BP) I::load4(p + 4 * i, pw, px, py, pz);
        V ow, ox, oy, oz;
        typename I::M ok = I::product_range8(qw, qx, qy, qz, pw, px, py, pz);
        if (BETWEEN) {
            const V a0 = qw, a1 = -qx, a2 = -qy, a3 = -qz;  // conjugate(q1)
            ow = compose_dot4<I>(a0, pw, -a1, px, -a2, py, -a3, pz);
            ox = compose_dot4<I>(a0, px, a1, pw, a2, pz, -a3, py);
            oy = compose_dot4<I>(a0, py, a2, pw, a3, px, -a1, pz);
            oz = compose_dot4<I>(a0, pz, a3, pw, a1, py, -a2, px);
            // qc_between uses q as is only when | |q| - 1 | <= 4 DBL_EPSILON (else q/|q|)
            ok = I::mand(ok, I::mand(O::unit_exact(qw, qx, qy, qz), O::unit_exact(pw, px, py, pz)));
        } else {
            ow = compose_dot4<I>(qw, pw, -qx, px, -qy, py, -qz, pz);
            ox = compose_dot4<I>(qw, px, qx, pw, qy, pz, -qz, py);
            oy = compose_dot4<I>(qw, py, qy, pw, qz, px, -qx, pz);
            oz = compose_dot4<I>(qw, pz, qz, pw, qx, py, -qy, px);
        }
        // (operands below 2^400 give products below 2^800: the results are finite)
        if (!I::all(ok)) return i;
        I::store4(out + 4 * i, ow, ox, oy, oz);
    }
    return i;
}

// Eq. 17 as so3.hpp's rotate() for near-unit q: rotation_lanes.hpp in I's lanes. INV: rotate by
// the conjugate (rotate_inverse).
template <class I, bool BQ, bool INV>
std::size_t rotate_kernel(std::size_t i, std::size_t n, const double* q, const double* v,
                          double* out) {
    using O = Ops<I>;
    using V = typename I::V;
    using M = typename I::M;
    constexpr std::size_t W = I::W;
    V qw, qx, qy, qz;
    if (BQ) I::bcast4(q, qw, qx, qy, qz);
    for (; i + W <= n; i += W) {
        V vx, vy, vz;
        if (!BQ) I::load4(q + 4 * i, qw, qx, qy, qz);
        I::load3(v + 3 * i, vx, vy, vz);
        const V w = qw;
        const V x = INV ? -qx : qx, y = INV ? -qy : qy, z = INV ? -qz : qz;
        // unit_ok implies the core's Rodrigues branch (| |q|^2 - 1 | < 2.5e-5)
        M ok = I::mand(O::in_range4(w, x, y, z), O::unit_ok(w, x, y, z));
        // v = 0 (exact zero result) and |v| outside (2^-400, 2^400) (power-of-two scaling) are
        // the scalar core's cases: max |v_i| must be in range and non-zero.
        const V m = I::vmax(I::vmax(I::abs(vx), I::abs(vy)), I::abs(vz));
        ok = I::mand(ok, I::range(m, 0x1p-399, 0x1p399));
        ok = I::mand(ok, I::nonzero(m));
        ok = I::mand(ok, I::mand(O::in_range(vx), I::mand(O::in_range(vy), O::in_range(vz))));
        // (before the arithmetic: a huge v would raise FE_OVERFLOW / FE_INVALID in the block)
        if (!I::all(ok)) return i;
        V ox, oy, oz;
        quatcalc::lanes::rotate_rodrigues<I>(w, x, y, z, vx, vy, vz, ox, oy, oz);
        // (unit q and |v_i| < 2^399: every intermediate is below 2^404, the results finite)
        I::store3(out + 3 * i, ox, oy, oz);
    }
    return i;
}

// Eq. 16 as so3.hpp's to_matrix() for near-unit q (unit_ok implies its matrix_near_unit
// branch). out: n x 9 row-major.
template <class I>
std::size_t to_matrix_kernel(std::size_t i, std::size_t n, const double* q, const double*,
                             double* out) {
    using O = Ops<I>;
    using V = typename I::V;
    constexpr std::size_t W = I::W;
    for (; i + W <= n; i += W) {
        V w, x, y, z;
        I::load4(q + 4 * i, w, x, y, z);
        V R[9];
        quatcalc::lanes::matrix_near_unit<I>(w, x, y, z, R);
        // (entries of a unit q's matrix are bounded: no finiteness test needed)
        const typename I::M ok = I::mand(O::in_range4(w, x, y, z), O::unit_ok(w, x, y, z));
        if (!I::all(ok)) return i;
        alignas(64) double t[9][W];
        for (int k = 0; k < 9; ++k) I::store(t[k], R[k]);
        double* o = out + 9 * i;
        for (std::size_t l = 0; l < W; ++l)
            for (int k = 0; k < 9; ++k) o[9 * l + k] = t[k][l];
    }
    return i;
}

// algebra.hpp inverse() (eq. 4: (q / |q|)^* / |q|) and normalized() (q / |q|), with |q| from
// scaled_norm<4>'s direct branch (max |q_i| in (2^-450, 2^450); other blocks go scalar).
template <class I, bool INV>
std::size_t norm_kernel(std::size_t i, std::size_t n, const double* q, const double*,
                        double* out) {
    using V = typename I::V;
    constexpr std::size_t W = I::W;
    for (; i + W <= n; i += W) {
        V w, x, y, z;
        I::load4(q + 4 * i, w, x, y, z);
        const V m = I::vmax(I::vmax(I::abs(w), I::abs(x)), I::vmax(I::abs(y), I::abs(z)));
        const V nq = I::sqrt(((w * w + x * x) + y * y) + z * z);
        V ow, ox, oy, oz;
        if (INV) {
            const V r = I::set1(1.0) / nq;
            ow = (w * r) * r;
            ox = (-(x * r)) * r;
            oy = (-(y * r)) * r;
            oz = (-(z * r)) * r;
        } else {
            ow = w / nq;
            ox = x / nq;
            oy = y / nq;
            oz = z / nq;
        }
        const typename I::M ok = I::mand(I::mand(I::range(m, 0x1p-449, 0x1p449), I::nonzero(m)),
                                         I::finite4(ow, ox, oy, oz));
        if (!I::all(ok)) return i;
        I::store4(out + 4 * i, ow, ox, oy, oz);
    }
    return i;
}

