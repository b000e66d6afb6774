// SPDX-License-Identifier: MIT
// The fast tier's kernels of one ISA: its operations over blocks.hpp's block loop and layouts,
// and its table filled by name. Included by the ISA units after blocks.hpp, inside the
// anonymous namespace. No arithmetic here: every lane value comes from src/lanes/fast.hpp.

// An operation of blocks.hpp's kernel(): Fn::run<L>(a, b, o) -> mask, one block at a time.
struct FastOp {
    static constexpr Pairs pairs = Pairs::no;
    static constexpr bool flatten = false;
};
struct FastComposeOp : FastOp {
    template <class L>
    static typename L::M run(const typename L::V* a, const typename L::V* b, typename L::V* o) {
        return L_::fast_compose_checked<L>(a, b, o);
    }
};
struct FastBetweenOp : FastOp {
    template <class L>
    static typename L::M run(const typename L::V* a, const typename L::V* b, typename L::V* o) {
        return L_::fast_between_checked<L>(a, b, o);
    }
};
template <bool INV>
struct FastRotateOp : FastOp {
    template <class L>
    static typename L::M run(const typename L::V* a, const typename L::V* b, typename L::V* o) {
        return L_::fast_rotate_checked<L, INV>(a, b, o);
    }
};
template <bool INV>
struct FastApplyOp : FastOp {
    template <class L>
    static typename L::M run(const typename L::V* a, const typename L::V* b, typename L::V* o) {
        return L_::fast_apply_checked<L, INV>(a, b, o);
    }
};
struct FastToMatrixOp : FastOp {
    template <class L>
    static typename L::M run(const typename L::V* a, const typename L::V*, typename L::V* o) {
        return L_::fast_to_matrix_checked<L>(a, o);
    }
};
struct FastNormalizeOp : FastOp {
    template <class L>
    static typename L::M run(const typename L::V* a, const typename L::V*, typename L::V* o) {
        return L_::fast_normalize_checked<L>(a, o);
    }
};

// The value-and-Jacobian operations of blocks.hpp's jkernel(): Fn::run<L>(a, b, o, P, Q).
struct FastComposeJOp {
    static constexpr bool pairs = false, two = true;
    template <class L>
    static typename L::M run(const typename L::V* a, const typename L::V* b, typename L::V* o,
                             typename L::V* P, typename L::V* Q) {
        return L_::fast_compose_j_checked<L>(a, b, o, P, Q);
    }
};
struct FastRotateJOp {
    static constexpr bool pairs = false, two = true;
    template <class L>
    static typename L::M run(const typename L::V* a, const typename L::V* b, typename L::V* o,
                             typename L::V* P, typename L::V* Q) {
        return L_::fast_rotate_j_checked<L>(a, b, o, P, Q);
    }
};

// qc_fast_compose in one AVX2 vector, lane r component r: ((a0 b0 + a1 b1) + a2 b2) + a3 b3 of
// single.hpp's compose_terms are lanes::fast_compose's operations for that component (x - y
// there, x + (-y) here: the same IEEE result), so the single-element function's bits. False,
// nothing written, for a product that is not finite.
inline bool fast_compose_one(const double* q, const double* p, double* out) {
    Avx2::V a[4], b[4];
    compose_terms(_mm256_loadu_pd(q), _mm256_loadu_pd(p), a, b);
    const Avx2::V r = ((a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]) + a[3] * b[3];
    if (!Avx2::all(L_::finite<Avx2, 1>(&r))) return false;
    _mm256_storeu_pd(out, r);
    return true;
}

struct FastFromMatrixOp : FastOp {
    template <class L>
    static typename L::M run(const typename L::V* a, const typename L::V*, typename L::V* o) {
        return L_::fast_from_matrix_checked<L>(a, o);
    }
};

template <class T>
constexpr quatcalc::batch::fast::Kernels make_fast_table(const char* name) {
    quatcalc::batch::fast::Kernels k{name, T::W};
    using Q = Rows<4>;
    using V3 = Rows<3>;
    k.compose_nn = kernel<T, Q, Q, Q, FastComposeOp>;
    k.compose_1n = kernel<T, One<4>, Q, Q, FastComposeOp>;
    k.compose_n1 = kernel<T, Q, One<4>, Q, FastComposeOp>;
    k.between_nn = kernel<T, Q, Q, Q, FastBetweenOp>;
    k.rotate_nn = kernel<T, Q, V3, V3, FastRotateOp<false>>;
    k.apply_1n = kernel<T, One<9>, V3, V3, FastApplyOp<false>>;
    k.rotinv_nn = kernel<T, Q, V3, V3, FastRotateOp<true>>;
    k.applyt_1n = kernel<T, One<9>, V3, V3, FastApplyOp<true>>;
    k.to_matrix_n = kernel<T, Q, None, Rows<9>, FastToMatrixOp>;
    k.normalize_n = kernel<T, Q, None, Q, FastNormalizeOp>;
    k.compose_j_nn = jkernel<T, Q, Q, Q, FastComposeJOp>;
    k.rotate_j_nn = jkernel<T, Q, V3, V3, FastRotateJOp>;
    k.compose_one = fast_compose_one;
    fill_fast_circle<T>(k);
    k.from_matrix_n = kernel<T, Rows<9>, None, Q, FastFromMatrixOp>;
    return k;
}
