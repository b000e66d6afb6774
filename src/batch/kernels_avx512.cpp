// SPDX-License-Identifier: MIT
// AVX-512 batch kernels (compiled with -mavx512f -mavx512dq -mavx512vl; -ffp-contract=off
// keeps FMA out, so results stay bitwise those of the scalar core). Blocks of 8 elements;
// array-of-structures data is transposed in registers with two-source permutes.
// GCC 12 warns falsely about _mm512_undefined_pd() inside its own intrinsics.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>

#include <cstddef>

#include "../core/lanes.hpp"
#include "../core/atan.hpp"
#include "../core/circle_lanes.hpp"
#include "../core/rotation_lanes.hpp"
#include "../core/trig.hpp"
#include "kernels.hpp"

namespace {

#include "isa_avx2.hpp"
#include "isa_avx512.hpp"
#include "isa_pair.hpp"
#include "simd_body.hpp"
#include "simd_expmap.hpp"
#include "simd_logmap.hpp"
#include "simd_circle.hpp"
#include "simd_single.hpp"
#include "simd_table.hpp"

}  // namespace

namespace quatcalc {
namespace batch {
const Kernels kAvx512 = make_table<Avx512>("avx512");
}
}  // namespace quatcalc
