// SPDX-License-Identifier: MIT
// The kernel table of one ISA, from the bodies in simd_body.hpp, simd_expmap.hpp,
// simd_logmap.hpp, simd_single.hpp and simd_circle.hpp. Included last by kernels_avx2.cpp and
// kernels_avx512.cpp, inside their anonymous namespace.
template <class I>
constexpr quatcalc::batch::Kernels make_table(const char* name) {
    return quatcalc::batch::Kernels{name,
                                    I::W,
                                    compose_kernel<I, false, false, false>,
                                    compose_kernel<I, true, false, false>,
                                    compose_kernel<I, false, true, false>,
                                    compose_kernel<I, false, false, true>,
                                    rotate_kernel<I, false, false>,
                                    rotate_kernel<I, true, false>,
                                    rotate_kernel<I, false, true>,
                                    rotate_kernel<I, true, true>,
                                    to_matrix_kernel<I>,
                                    norm_kernel<I, true>,
                                    norm_kernel<I, false>,
                                    expmap_kernel<I>,
                                    logmap_kernel<I>,
                                    compose_one,
                                    rotate_one,
                                    slerp_kernel<I>,
                                    boxminus_kernel<I>,
                                    boxplus_kernel<I>};
}
