// SPDX-License-Identifier: MIT
// The kernels of one ISA from the lanes functions: one block loop, the loads and stores of the
// array layouts, and the table filled by name. Included by the ISA units after their traits,
// inside the anonymous namespace. No arithmetic here: every lane value comes from src/lanes.

// Runs block(Tag<L>{}, j) -> bool (stored) over [i, n): two blocks at once as Pair<T> while
// both are taken (when pairs is set), else one block of T; returns the first index not stored
// (the caller does that block through the scalar core).
template <class L>
struct Tag {
    using type = L;
};
template <class T, bool pairs, class Block>
std::size_t blocks(std::size_t i, std::size_t n, Block&& block) {
    constexpr std::size_t W = T::W;
    while (i + W <= n) {
        if constexpr (pairs) {
            if (i + 2 * W <= n && block(Tag<Pair<T>>{}, i)) {
                i += 2 * W;
                continue;
            }
        }
        if (!block(Tag<T>{}, i)) return i;
        i += W;
    }
    return i;
}

// Array layouts: Rows<N>, an n x N array (element j at N j); One<N>, one element for all;
// None, no array.
template <int N>
struct Rows {
    static constexpr int width = N;
};
template <int N>
struct One {
    static constexpr int width = N;
};
struct None {
    static constexpr int width = 1;
};

template <class L>
inline void load(Rows<4>, const double* p, std::size_t j, typename L::V* x) {
    L::load4(p + 4 * j, x[0], x[1], x[2], x[3]);
}
template <class L>
inline void load(Rows<3>, const double* p, std::size_t j, typename L::V* x) {
    L::load3(p + 3 * j, x[0], x[1], x[2]);
}
// (a Pair's V is its two halves in order, so one copy fills both)
template <class L>
inline void load(Rows<1>, const double* p, std::size_t j, typename L::V* x) {
    std::memcpy(x, p + j, sizeof *x);
}
// 3x3 matrices: transposed through the stack (a Pair's V is its two halves in order)
template <class L>
inline void load(Rows<9>, const double* p, std::size_t j, typename L::V* x) {
    alignas(64) double t[9][L::W];
    const double* a = p + 9 * j;
    for (std::size_t l = 0; l < L::W; ++l)
        for (int k = 0; k < 9; ++k) t[k][l] = a[9 * l + k];
    for (int k = 0; k < 9; ++k) std::memcpy(&x[k], t[k], sizeof x[k]);
}
template <class L, int N>
inline void load(One<N>, const double* p, std::size_t, typename L::V* x) {
    for (int k = 0; k < N; ++k) x[k] = L::set1(p[k]);
}
template <class L>
inline void load(None, const double*, std::size_t, typename L::V*) {}

template <class L>
inline void store(Rows<4>, double* p, std::size_t j, const typename L::V* x) {
    L::store4(p + 4 * j, x[0], x[1], x[2], x[3]);
}
template <class L>
inline void store(Rows<3>, double* p, std::size_t j, const typename L::V* x) {
    L::store3(p + 3 * j, x[0], x[1], x[2]);
}
// 3x3 matrices: the traits' block store (transposes, no pass through the stack)
template <class L>
inline void store(Rows<9>, double* p, std::size_t j, const typename L::V* x) {
    L::store9(p + 9 * j, x);
}

// An operand of one block in lanes of L: an array of Rows loaded per block, One element
// broadcast once (before the loop, so that what depends on it alone is computed once).
template <class L, class Layout>
struct Operand {
    const double* p;
    explicit Operand(const double* q) : p(q) {}
    void get(std::size_t j, typename L::V* x) const { load<L>(Layout{}, p, j, x); }
};
template <class L, int N>
struct Operand<L, One<N>> {
    typename L::V x[N];
    explicit Operand(const double* p) { load<L>(One<N>{}, p, 0, x); }
    void get(std::size_t, typename L::V* y) const {
        for (int k = 0; k < N; ++k) y[k] = x[k];
    }
};

// One block: load, the lanes function Op::run, store when every lane is reproduced.
template <class L, class A, class B, class Out, class Op>
inline bool block(const Operand<L, A>& a, const Operand<L, B>& b, double* out, std::size_t j) {
    // (o zeroed: Op::run leaves it unwritten in blocks it declines, which are not stored, but
    // GCC cannot see that and warns)
    typename L::V x[A::width], y[B::width], o[Out::width] = {};
    a.get(j, x);
    b.get(j, y);
    if (!L::all(Op::template run<L>(x, y, o))) return false;
    store<L>(Out{}, out, j, o);
    return true;
}
// The same with everything it calls inlined into it (faster for the circle operators), as a
// function of its own (inlined into the loop, the pair and single blocks' code would share
// registers).
template <class L, class A, class B, class Out, class Op>
[[gnu::flatten, gnu::noinline]] bool block_flat(const Operand<L, A>& a, const Operand<L, B>& b,
                                                double* out, std::size_t j) {
    return block<L, A, B, Out, Op>(a, b, out, j);
}

// The one-element form of kernel<T, A, B, Out, Op> (Kernels::One, T of width 1): its block run
// once, without the block loop, everything inlined.
template <class T, class A, class B, class Out, class Op>
[[gnu::flatten]] bool one_kernel(const double* a, const double* b, double* out) {
    static_assert(T::W == 1, "one element");
    return block<T, A, B, Out, Op>(Operand<T, A>(a), Operand<T, B>(b), out, 0);
}

// Whether an operation's blocks go in pairs: never, always (for SIMD traits), or only where the
// traits have registers for both blocks (AVX-512's 32, not AVX2's 16).
enum class Pairs { no, yes, wide };
template <class T, Pairs p>
constexpr bool paired() {
    return p == Pairs::yes ? T::W > 1 : p == Pairs::wide ? T::W >= 8 : false;
}

// Everything but block_flat inlined into the loop, whatever the unit's inlining budget
// (as a call per block, the operands and results pass through memory).
template <class T, class A, class B, class Out, class Op>
[[gnu::flatten]] std::size_t kernel(std::size_t i, std::size_t n, const double* a, const double* b,
                                    double* out) {
    if constexpr (paired<T, Op::pairs>()) {
        return blocks<T, true>(i, n, [&](auto tag, std::size_t j) {
            using L = typename decltype(tag)::type;
            const Operand<L, A> oa(a);
            const Operand<L, B> ob(b);
            if constexpr (Op::flatten) return block_flat<L, A, B, Out, Op>(oa, ob, out, j);
            return block<L, A, B, Out, Op>(oa, ob, out, j);
        });
    } else {
        const Operand<T, A> oa(a);
        const Operand<T, B> ob(b);
        return blocks<T, false>(i, n, [&](auto, std::size_t j) {
            if constexpr (Op::flatten) return block_flat<T, A, B, Out, Op>(oa, ob, out, j);
            return block<T, A, B, Out, Op>(oa, ob, out, j);
        });
    }
}

// SLERP: eta an n-array, or eta1 for every element (eta null); Op::run<L>(q1, q2, eta, out) ->
// mask, the lanes function of a tier.
struct SlerpOp {
    template <class L>
    static typename L::M run(const typename L::V* a, const typename L::V* b, typename L::V e,
                             typename L::V* o) {
        return quatcalc::lanes::slerp_checked<L>(a, b, e, o);
    }
};
template <class L, class Op>
inline bool slerp_block(const double* q1, const double* q2, const double* eta, double eta1,
                        double* out, std::size_t j) {
    typename L::V a[4], b[4], e, o[4];
    load<L>(Rows<4>{}, q1, j, a);
    load<L>(Rows<4>{}, q2, j, b);
    if (eta != nullptr)
        load<L>(Rows<1>{}, eta, j, &e);
    else
        e = L::set1(eta1);
    if (!L::all(Op::template run<L>(a, b, e, o))) return false;
    store<L>(Rows<4>{}, out, j, o);
    return true;
}
template <class T, class Op = SlerpOp>
std::size_t slerp_kernel(std::size_t i, std::size_t n, const double* q1, const double* q2,
                         const double* eta, double eta1, double* out) {
    return blocks<T, paired<T, Pairs::wide>()>(i, n, [&](auto tag, std::size_t j) {
        using L = typename decltype(tag)::type;
        return slerp_block<L, Op>(q1, q2, eta, eta1, out, j);
    });
}
// Its one-element form (T of width 1), for qc_slerp.
template <class T, class Op = SlerpOp>
[[gnu::flatten]] bool slerp_one(const double* q1, const double* q2, double eta, double* out) {
    static_assert(T::W == 1, "one element");
    return slerp_block<T, Op>(q1, q2, nullptr, eta, out, 0);
}

// The value-and-Jacobian forms: one block loads a and b, runs Op::run (value o, Jacobians P, Q,
// all in lanes) and stores o and the Jacobians asked for; everything it calls is inlined (the
// work shared between the value and the Jacobians stays in registers).
template <class L, class A, class B, class Out, class Op>
[[gnu::flatten]] bool jblock(const double* a, const double* b, double* out, double* J1, double* J2,
                             std::size_t j) {
    typename L::V x[A::width], y[B::width], o[Out::width], P[9], Q[9];
    load<L>(A{}, a, j, x);
    load<L>(B{}, b, j, y);
    if (!L::all(Op::template run<L>(x, y, o, P, Q))) return false;
    store<L>(Out{}, out, j, o);
    if (J1 != nullptr) store<L>(Rows<9>{}, J1, j, P);
    if (Op::two && J2 != nullptr) store<L>(Rows<9>{}, J2, j, Q);
    return true;
}
template <class T, class A, class B, class Out, class Op>
std::size_t jkernel(std::size_t i, std::size_t n, const double* a, const double* b, double* out,
                    double* J1, double* J2) {
    return blocks<T, Op::pairs>(i, n, [&](auto tag, std::size_t j) {
        using L = typename decltype(tag)::type;
        return jblock<L, A, B, Out, Op>(a, b, out, J1, J2, j);
    });
}
#define QC_BATCH_JOP(Name, pairs_, two_, call)                                                     \
    struct Name {                                                                                  \
        static constexpr bool pairs = pairs_, two = two_;                                          \
        template <class L>                                                                         \
        static typename L::M run(const typename L::V* a, const typename L::V* b, typename L::V* o, \
                                 typename L::V* P, typename L::V* Q) {                             \
            return call;                                                                           \
        }                                                                                          \
    };
namespace LJ_ = quatcalc::lanes;
QC_BATCH_JOP(ComposeJOp, false, true, LJ_::compose_j_checked<L>(a, b, o, P, Q))
QC_BATCH_JOP(BetweenJOp, false, true, LJ_::between_j_checked<L>(a, b, o, P, Q))
QC_BATCH_JOP(InverseJOp, false, false, LJ_::inverse_j_checked<L>(a, b, o, P, Q))
QC_BATCH_JOP(RotateJOp, false, true, (LJ_::rotate_j_checked<L, false>(a, b, o, P, Q)))
QC_BATCH_JOP(RotateInverseJOp, false, true, (LJ_::rotate_j_checked<L, true>(a, b, o, P, Q)))
QC_BATCH_JOP(ExpmapJOp, false, false, LJ_::expmap_j_checked<L>(a, b, o, P, Q))
QC_BATCH_JOP(LogmapJOp, false, false, LJ_::logmap_j_checked<L>(a, b, o, P, Q))
QC_BATCH_JOP(BoxplusJOp, false, true, LJ_::boxplus_j_checked<L>(a, b, o, P, Q))
QC_BATCH_JOP(BoxminusJOp, false, true, LJ_::boxminus_j_checked<L>(a, b, o, P, Q))
#undef QC_BATCH_JOP

// The same with a scalar per element and the derivative by it (SJKernel), one block at a time.
template <class L, class A, class B, class Op>
[[gnu::flatten]] bool sjblock(const double* a, const double* b, const double* s, double* out,
                              double* J1, double* J2, double* d, std::size_t j) {
    typename L::V x[A::width], y[B::width], e, o[4], P[9], Q[9], D[3];
    load<L>(A{}, a, j, x);
    load<L>(B{}, b, j, y);
    load<L>(Rows<1>{}, s, j, &e);
    if (!L::all(Op::template run<L>(x, y, e, o, P, Q, D))) return false;
    store<L>(Rows<4>{}, out, j, o);
    if (J1 != nullptr) store<L>(Rows<9>{}, J1, j, P);
    if (Op::two && J2 != nullptr) store<L>(Rows<9>{}, J2, j, Q);
    if (d != nullptr) store<L>(Rows<3>{}, d, j, D);
    return true;
}
template <class T, class A, class B, class Op>
std::size_t sjkernel(std::size_t i, std::size_t n, const double* a, const double* b,
                     const double* s, double* out, double* J1, double* J2, double* d) {
    return blocks<T, false>(i, n, [&](auto, std::size_t j) {
        return sjblock<T, A, B, Op>(a, b, s, out, J1, J2, d, j);
    });
}
struct SlerpJOp {
    static constexpr bool two = true;
    template <class L>
    static typename L::M run(const typename L::V* a, const typename L::V* b, typename L::V e,
                             typename L::V* o, typename L::V* P, typename L::V* Q,
                             typename L::V* D) {
        return quatcalc::lanes::slerp_j_checked<L>(a, b, e, o, P, Q, D);
    }
};
struct PowUnitJOp {
    static constexpr bool two = false;
    template <class L>
    static typename L::M run(const typename L::V* a, const typename L::V*, typename L::V e,
                             typename L::V* o, typename L::V* P, typename L::V*, typename L::V* D) {
        return quatcalc::lanes::pow_unit_j_checked<L>(a, e, o, P, D);
    }
};

// The operations: which lanes function, whether blocks go in pairs (Pairs), whether flattened.
#define QC_BATCH_OP(Name, pairs_, flatten_, call)                                \
    struct Name {                                                                \
        static constexpr Pairs pairs = Pairs::pairs_;                            \
        static constexpr bool flatten = flatten_;                                \
        template <class L>                                                       \
        static typename L::M run(const typename L::V* a, const typename L::V* b, \
                                 typename L::V* o) {                             \
            (void)b;                                                             \
            return call;                                                         \
        }                                                                        \
    };
namespace L_ = quatcalc::lanes;
QC_BATCH_OP(ComposeOp, no, false, L_::compose_checked<L>(a, b, o))
QC_BATCH_OP(BetweenOp, no, false, L_::between_checked<L>(a, b, o))
QC_BATCH_OP(RotateOp, no, false, (L_::rotate_checked<L, false>(a, b, o)))
QC_BATCH_OP(RotateInverseOp, no, false, (L_::rotate_checked<L, true>(a, b, o)))
QC_BATCH_OP(ToMatrixOp, no, false, L_::to_matrix_checked<L>(a, o))
QC_BATCH_OP(InverseOp, no, false, (L_::inverse_checked<L, true>(a, o)))
QC_BATCH_OP(NormalizeOp, no, false, (L_::inverse_checked<L, false>(a, o)))
QC_BATCH_OP(ExpmapOp, wide, false, L_::expmap_checked<L>(a, o))
QC_BATCH_OP(LogmapOp, yes, true, L_::logmap_checked<L>(a, o))
QC_BATCH_OP(BoxminusOp, yes, true, L_::boxminus_checked<L>(a, b, o))
QC_BATCH_OP(BoxplusOp, wide, true, L_::boxplus_checked<L>(a, b, o))
QC_BATCH_OP(FromMatrixOp, no, false, L_::from_matrix_checked<L>(a, o))
// (QC_BATCH_OP stays defined for fast_circle_blocks.hpp, which undefines it)

// single: the width-1 table of the same path (for the single-element entry points), or null.
template <class T>
constexpr quatcalc::batch::Kernels make_table(const char* name,
                                              const quatcalc::batch::Kernels* single = nullptr) {
    quatcalc::batch::Kernels k{name, T::W};
    k.single = single;
    using Q = Rows<4>;
    using V3 = Rows<3>;
    k.compose_nn = kernel<T, Q, Q, Q, ComposeOp>;
    k.compose_1n = kernel<T, One<4>, Q, Q, ComposeOp>;
    k.compose_n1 = kernel<T, Q, One<4>, Q, ComposeOp>;
    k.between_nn = kernel<T, Q, Q, Q, BetweenOp>;
    k.rotate_nn = kernel<T, Q, V3, V3, RotateOp>;
    k.rotate_1n = kernel<T, One<4>, V3, V3, RotateOp>;
    k.rotinv_nn = kernel<T, Q, V3, V3, RotateInverseOp>;
    k.rotinv_1n = kernel<T, One<4>, V3, V3, RotateInverseOp>;
    k.to_matrix_n = kernel<T, Q, None, Rows<9>, ToMatrixOp>;
    k.inverse_n = kernel<T, Q, None, Q, InverseOp>;
    k.normalize_n = kernel<T, Q, None, Q, NormalizeOp>;
    k.expmap_n = kernel<T, V3, None, Q, ExpmapOp>;
    k.logmap_n = kernel<T, Q, None, V3, LogmapOp>;
    k.slerp_n = slerp_kernel<T>;
    k.boxminus_n = kernel<T, Q, Q, V3, BoxminusOp>;
    k.boxplus_n = kernel<T, Q, V3, Q, BoxplusOp>;
    k.from_matrix_n = kernel<T, Rows<9>, None, Q, FromMatrixOp>;
    k.compose_j_n = jkernel<T, Q, Q, Q, ComposeJOp>;
    k.between_j_n = jkernel<T, Q, Q, Q, BetweenJOp>;
    k.inverse_j_n = jkernel<T, Q, None, Q, InverseJOp>;
    k.rotate_j_n = jkernel<T, Q, V3, V3, RotateJOp>;
    k.rotinv_j_n = jkernel<T, Q, V3, V3, RotateInverseJOp>;
    k.expmap_j_n = jkernel<T, V3, None, Q, ExpmapJOp>;
    k.logmap_j_n = jkernel<T, Q, None, V3, LogmapJOp>;
    k.boxplus_j_n = jkernel<T, Q, V3, Q, BoxplusJOp>;
    k.boxminus_j_n = jkernel<T, Q, Q, V3, BoxminusJOp>;
    k.slerp_j_n = sjkernel<T, Q, Q, SlerpJOp>;
    k.pow_unit_j_n = sjkernel<T, Q, None, PowUnitJOp>;
    k.compose_one = compose_one;
    k.rotate_one = rotate_one;
    k.between_one = one_kernel<Fma1, Q, Q, Q, BetweenOp>;
    k.to_matrix_one = to_matrix_one;
    k.inverse_one = one_kernel<Fma1, Q, None, Q, InverseOp>;
    k.normalize_one = one_kernel<Fma1, Q, None, Q, NormalizeOp>;
    k.expmap_one = one_kernel<Fma1, V3, None, Q, ExpmapOp>;
    k.logmap_one = one_kernel<Fma1, Q, None, V3, LogmapOp>;
    k.boxminus_one = one_kernel<Fma1, Q, Q, V3, BoxminusOp>;
    k.boxplus_one = one_kernel<Fma1, Q, V3, Q, BoxplusOp>;
    k.from_matrix_one = one_kernel<Fma1, Rows<9>, None, Q, FromMatrixOp>;
    k.slerp_one = slerp_one<Fma1>;
    return k;
}
