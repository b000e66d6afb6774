// SPDX-License-Identifier: MIT
// The Rodrigues-parameter kernels (MRP both ways and its shadow, Gibbs vectors both ways) from
// the lanes functions of src/lanes/rodrigues.hpp, and the element checks and sums over elements
// of the means (src/lanes/mean.hpp) and of Wahba's problem (src/lanes/alignment.hpp). Included by
// the ISA units after blocks.hpp (whose block loop, layouts and QC_BATCH_OP it uses), inside the
// anonymous namespace.

QC_BATCH_OP(ToMrpShortestOp, no, false, (L_::to_mrp_checked<L, false>(a, o)))
QC_BATCH_OP(ToMrpGivenOp, no, false, (L_::to_mrp_checked<L, true>(a, o)))
QC_BATCH_OP(FromMrpOp, no, false, (L_::from_rodrigues_checked<L, false>(a, o)))
QC_BATCH_OP(MrpShadowOp, no, false, L_::mrp_shadow_checked<L>(a, o))
QC_BATCH_OP(ToGibbsOp, no, false, L_::to_gibbs_checked<L>(a, o))
QC_BATCH_OP(FromGibbsOp, no, false, (L_::from_rodrigues_checked<L, true>(a, o)))

// The means' element check (a: q, b: w), blocks of T.
template <class T>
std::size_t mean_ok_kernel(std::size_t i, std::size_t n, const double* q, const double* w,
                           double*) {
    return blocks<T, false>(i, n, [&](auto, std::size_t j) {
        typename T::V x[4], wv;
        load<T>(Rows<4>{}, q, j, x);
        load<T>(Rows<1>{}, w, j, &wv);
        return T::all(quatcalc::lanes::mean_element_ok<T>(x, wv));
    });
}

// The scatter sums in lanes of L (kReductionLanes of them: T itself or a Pair of T), one block
// of elements per step, the partial sums in registers throughout.
template <class T>
using Lanes8 =
    typename std::conditional<T::W == quatcalc::lanes::kReductionLanes, T, Pair<T>>::type;
template <class T>
void scatter_kernel(std::size_t nblocks, const double* q, const double* w, double wm, double* acc) {
    using L = Lanes8<T>;
    using V = typename L::V;
    constexpr int E = quatcalc::lanes::kScatterEntries;
    static_assert(L::W == quatcalc::lanes::kReductionLanes && sizeof(V) == 8 * L::W, "lanes");
    V a[E];
    for (int k = 0; k < E; ++k) std::memcpy(&a[k], acc + L::W * k, sizeof(V));
    const V m = L::set1(wm);
    for (std::size_t b = 0; b < nblocks; ++b) {
        V x[4], wv;
        load<L>(Rows<4>{}, q, L::W * b, x);
        load<L>(Rows<1>{}, w, L::W * b, &wv);
        quatcalc::lanes::scatter_add<L>(x, wv, m, a);
    }
    for (int k = 0; k < E; ++k) std::memcpy(acc + L::W * k, &a[k], sizeof(V));
}

// qc_align_vectors' element check, blocks of T.
template <class T>
std::size_t align_ok_kernel(std::size_t i, std::size_t n, const double* a, const double* b,
                            const double* w) {
    return blocks<T, false>(i, n, [&](auto, std::size_t j) {
        typename T::V x[3], y[3], wv;
        load<T>(Rows<3>{}, a, j, x);
        load<T>(Rows<3>{}, b, j, y);
        load<T>(Rows<1>{}, w, j, &wv);
        return T::all(quatcalc::lanes::align_element_ok<T>(x, y, wv));
    });
}

// Wahba's profile in lanes of Lanes8<T>, the partial sums in registers throughout. The product
// by an exact power of two is one rounding, as the core's ldexp.
template <class T>
std::size_t profile_kernel(std::size_t i, std::size_t n, const double* a, const double* b,
                           const double* w, const double* scale, double* hi, double* lo,
                           std::size_t* effective, std::size_t* last) {
    namespace LA = quatcalc::lanes;
    using L = Lanes8<T>;
    using V = typename L::V;
    static_assert(L::W == LA::kReductionLanes && sizeof(V) == 8 * L::W, "lanes");
    LA::DDv<L> B[9];
    for (int k = 0; k < 9; ++k) {
        std::memcpy(&B[k].hi, hi + L::W * k, sizeof(V));
        std::memcpy(&B[k].lo, lo + L::W * k, sizeof(V));
    }
    const V sa = L::set1(scale[0]), sb = L::set1(scale[1]), sw = L::set1(scale[2]);
    const V zero = L::set1(0.0), one = L::set1(1.0);
    std::size_t count = 0, at = *last;
    const std::size_t end = blocks<L, false>(i, n, [&](auto, std::size_t j) {
        V x[3], y[3], wv;
        load<L>(Rows<3>{}, a, j, x);
        load<L>(Rows<3>{}, b, j, y);
        load<L>(Rows<1>{}, w, j, &wv);
        // (as the core: the pairs with w > 0 scaled, the others zeros)
        const typename L::M pos = L::gt(wv, zero);
        for (int k = 0; k < 3; ++k)
            x[k] = L::select(pos, x[k], zero) * sa, y[k] = L::select(pos, y[k], zero) * sb;
        wv = L::select(pos, wv, zero) * sw;
        const typename L::M counts = LA::profile_keep<L>(x, y, wv);
        if (!L::all(LA::profile_exact<L>(x, y, wv))) return false;
        LA::profile_add<L>(x, y, wv, B);
        const V c = L::select(counts, one, zero);
        alignas(64) double cl[L::W];
        std::memcpy(cl, &c, sizeof c);
        for (std::size_t l = 0; l < L::W; ++l)
            if (cl[l] != 0.0) ++count, at = j + l;
        return true;
    });
    for (int k = 0; k < 9; ++k) {
        std::memcpy(hi + L::W * k, &B[k].hi, sizeof(V));
        std::memcpy(lo + L::W * k, &B[k].lo, sizeof(V));
    }
    *effective += count;
    *last = at;
    return end;
}

// k (make_table's) with the slots of this file filled.
template <class T>
constexpr quatcalc::batch::Kernels with_rodrigues(quatcalc::batch::Kernels k) {
    using Q = Rows<4>;
    using V3 = Rows<3>;
    k.to_mrp_n = kernel<T, Q, None, V3, ToMrpShortestOp>;
    k.to_mrp_given_n = kernel<T, Q, None, V3, ToMrpGivenOp>;
    k.from_mrp_n = kernel<T, V3, None, Q, FromMrpOp>;
    k.mrp_shadow_n = kernel<T, V3, None, V3, MrpShadowOp>;
    k.to_gibbs_n = kernel<T, Q, None, V3, ToGibbsOp>;
    k.from_gibbs_n = kernel<T, V3, None, Q, FromGibbsOp>;
    k.mean_ok_n = mean_ok_kernel<T>;
    k.align_ok_n = align_ok_kernel<T>;
    if constexpr (T::W == 4 || T::W == 8) {
        k.scatter_n = scatter_kernel<T>;
        k.profile_n = profile_kernel<T>;
    }
    return k;
}
