// SPDX-License-Identifier: MIT
// AVX2 batch kernels (this file is compiled with -mavx2 -mfma; the library is built with
// -ffp-contract=off, so no FMA is formed and results stay bitwise those of the scalar core).
// Blocks of 4 elements; array-of-structures data is transposed in registers.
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
const Kernels kAvx2 = make_table<Avx2>("avx2");
}
}  // namespace quatcalc
