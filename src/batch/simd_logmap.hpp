// SIMD body of logmap_n: Log, the rotation vector (so3.hpp logmap), as the scalar core computes it.
// Included by kernels_avx2.cpp and kernels_avx512.cpp inside their anonymous namespace.
// (placeholder: takes no block yet, every element goes through the scalar core)

template <class I>
std::size_t logmap_kernel(std::size_t i, std::size_t, const double*, const double*, double*) {
    return i;
}
