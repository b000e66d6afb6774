// SPDX-License-Identifier: MIT
// The fast tier's circle kernels of one ISA (src/lanes/fast_circle.hpp and fast_jacobians.hpp over
// blocks.hpp's block loop and layouts) and their table slots, filled by make_fast_table. Included
// by the ISA units after blocks.hpp, inside the anonymous namespace. No arithmetic here.

namespace LF_ = quatcalc::lanes;
QC_BATCH_OP(FastExpmapOp, no, true, LF_::fast_expmap_checked<L>(a, o))
QC_BATCH_OP(FastLogmapOp, no, true, LF_::fast_logmap_checked<L>(a, o))
QC_BATCH_OP(FastBoxplusOp, no, true, LF_::fast_boxplus_checked<L>(a, b, o))
QC_BATCH_OP(FastBoxminusOp, no, true, LF_::fast_boxminus_checked<L>(a, b, o))
#undef QC_BATCH_OP

// The value-and-Jacobian forms through blocks.hpp's jkernel (src/lanes/fast_jacobians.hpp).
struct FastBoxplusJOp {
    static constexpr bool pairs = false, two = true;
    template <class L>
    static typename L::M run(const typename L::V* a, const typename L::V* b, typename L::V* o,
                             typename L::V* P, typename L::V* Q) {
        return LF_::fast_boxplus_j_checked<L>(a, b, o, P, Q);
    }
};
struct FastBoxminusJOp {
    static constexpr bool pairs = false, two = true;
    template <class L>
    static typename L::M run(const typename L::V* a, const typename L::V* b, typename L::V* o,
                             typename L::V* P, typename L::V* Q) {
        return LF_::fast_boxminus_j_checked<L>(a, b, o, P, Q);
    }
};

// SLERP through blocks.hpp's slerp_kernel.
struct FastSlerpOp {
    template <class L>
    static typename L::M run(const typename L::V* a, const typename L::V* b, typename L::V e,
                             typename L::V* o) {
        return LF_::fast_slerp_checked<L>(a, b, e, o);
    }
};

template <class T>
constexpr void fill_fast_circle(quatcalc::batch::fast::Kernels& k) {
    using Q = Rows<4>;
    using V3 = Rows<3>;
    k.expmap_n = kernel<T, V3, None, Q, FastExpmapOp>;
    k.logmap_n = kernel<T, Q, None, V3, FastLogmapOp>;
    k.boxplus_n = kernel<T, Q, V3, Q, FastBoxplusOp>;
    k.boxminus_n = kernel<T, Q, Q, V3, FastBoxminusOp>;
    k.slerp_n = slerp_kernel<T, FastSlerpOp>;
    k.boxplus_j_nn = jkernel<T, Q, V3, Q, FastBoxplusJOp>;
    k.boxminus_j_nn = jkernel<T, Q, Q, V3, FastBoxminusJOp>;
}
