// SPDX-License-Identifier: MIT
// Random rotations (docs/random.md): Shoemake's uniform rotation from three uniform numbers, and
// a counter-based generator (Philox4x32-10, Salmon, Moraes, Dror and Shaw 2011) whose element i
// is a pure function of (seed, i). Everything here is integer arithmetic, IEEE +, -, *, /, sqrt
// and the library's own sin/cos (trig.hpp) and log (below): no libm function whose last bit
// could differ between platforms, and no vector code path, so the same seed gives the same bits
// everywhere (the library is built with -ffp-contract=off).
#pragma once

#include <cmath>
#include <cstdint>

#include "../lanes/trig.hpp"
#include "algebra.hpp"
#include "circle.hpp"
#include "rotation.hpp"
#include "types.hpp"

namespace quatcalc {
namespace random {

// ---- Philox4x32-10 --------------------------------------------------------------------------
struct Block {
    uint32_t x[4];
};

// Ten rounds of Philox4x32 on counter c with key k (the Random123 reference parameters).
inline Block philox4x32_10(Block c, uint32_t k0, uint32_t k1) {
    constexpr uint64_t kM0 = 0xD2511F53u, kM1 = 0xCD9E8D57u;
    constexpr uint32_t kW0 = 0x9E3779B9u, kW1 = 0xBB67AE85u;
    for (int round = 0; round < 10; ++round) {
        if (round > 0) {
            k0 += kW0;
            k1 += kW1;
        }
        const uint64_t p0 = kM0 * c.x[0], p1 = kM1 * c.x[2];
        const uint32_t hi0 = static_cast<uint32_t>(p0 >> 32), lo0 = static_cast<uint32_t>(p0);
        const uint32_t hi1 = static_cast<uint32_t>(p1 >> 32), lo1 = static_cast<uint32_t>(p1);
        c = Block{{hi1 ^ c.x[1] ^ k0, lo1, hi0 ^ c.x[3] ^ k1, lo0}};
    }
    return c;
}

// Block j of element `index`: counter (index low, index high, j, 0), key (seed low, seed high);
// the two 64-bit words x0 + 2^32 x1 and x2 + 2^32 x3.
struct Words {
    uint64_t w0, w1;
};
inline Words block(uint64_t seed, uint64_t index, uint32_t j) {
    const Block b = philox4x32_10(
        Block{{static_cast<uint32_t>(index), static_cast<uint32_t>(index >> 32), j, 0u}},
        static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32));
    return {b.x[0] | static_cast<uint64_t>(b.x[1]) << 32, b.x[2] | static_cast<uint64_t>(b.x[3])
                                                                       << 32};
}

// The top 53 bits of w as a double in [0, 1) (exact), or in (0, 1] (for a logarithm).
inline double unit_interval(uint64_t w) { return static_cast<double>(w >> 11) * 0x1p-53; }
inline double unit_interval_open0(uint64_t w) {
    return static_cast<double>((w >> 11) + 1) * 0x1p-53;
}

// ---- Shoemake --------------------------------------------------------------------------------
// sin and cos of 2 pi u (u in [0, 1]) in double-double: 2 pi u is formed as a double-double.
inline lanes::SinCos<lanes::Scalar> sin_cos_turns(double u) {
    return lanes::sin_cos<lanes::Scalar>(dd_mul(DD{u, 0.0}, kTwoPiDD));
}

// Shoemake's uniform rotation (Graphics Gems III, 1992): for u1, u2, u3 uniform in [0, 1],
// r1 = sqrt(1 - u1), r2 = sqrt(u1), a1 = 2 pi u2, a2 = 2 pi u3,
//   q = [r2 cos a2, r1 sin a1, r1 cos a1, r2 sin a2],
// uniform on the unit sphere of quaternions (u1 fixes how the norm splits between the two
// planes, uniformly in |.|^2; the angles are uniform), hence on SO(3). 1 - u1 is exact for
// u1 a multiple of 2^-53 (as the generator's are).
inline Quat shoemake(double u1, double u2, double u3) {
    const double r1 = std::sqrt(1.0 - u1), r2 = std::sqrt(u1);
    const lanes::SinCos<lanes::Scalar> a1 = sin_cos_turns(u2), a2 = sin_cos_turns(u3);
    return Quat(r2 * dd_round(a2.cos), r1 * dd_round(a1.sin), r1 * dd_round(a1.cos),
                r2 * dd_round(a2.sin));
}

// Element `index` of the uniform stream: shoemake(u1, u2, u3) with u1, u2 from block 0 and u3
// from the first word of block 1.
inline Quat uniform_rotation(uint64_t seed, uint64_t index) {
    const Words b0 = block(seed, index, 0), b1 = block(seed, index, 1);
    return shoemake(unit_interval(b0.w0), unit_interval(b0.w1), unit_interval(b1.w0));
}

// ---- Normal deviates ------------------------------------------------------------------------
// log x for x in (0, 1] (normal): x = 2^e m, m in [1/sqrt 2, sqrt 2), log m = 2 atanh(s),
// s = (m - 1)/(m + 1), |s| <= 0.1716, by its series through s^21 (truncation < 2^-62
// relative); e ln 2 with ln 2 split so that e ln2_hi is exact.
inline double log_unit(double x) {
    int e = 0;
    double m = std::frexp(x, &e);  // exact: m in [1/2, 1)
    if (m < 0.70710678118654752) {
        m *= 2.0;
        --e;
    }
    const double s = (m - 1.0) / (m + 1.0), z = s * s;
    double p = 1.0 / 21.0;
    for (int k = 19; k >= 1; k -= 2) p = 1.0 / k + z * p;
    constexpr double kLn2Hi = 0x1.62e42fefa3800p-1, kLn2Lo = 0x1.ef35793c76730p-45;
    const double de = static_cast<double>(e);
    return de * kLn2Hi + (2.0 * s * p + de * kLn2Lo);
}

// Three independent N(0, 1) deviates for element `index` by the Box-Muller transform on blocks
// 2 and 3: (v1, v2) -> sqrt(-2 log v1) (cos 2 pi v2, sin 2 pi v2), v1 in (0, 1] from the first
// word, v2 in [0, 1) from the second; the third deviate is block 3's cosine one.
inline Vec3 normals(uint64_t seed, uint64_t index) {
    const Words b2 = block(seed, index, 2), b3 = block(seed, index, 3);
    const double ra = std::sqrt(-2.0 * log_unit(unit_interval_open0(b2.w0)));
    const double rb = std::sqrt(-2.0 * log_unit(unit_interval_open0(b3.w0)));
    const lanes::SinCos<lanes::Scalar> ta = sin_cos_turns(unit_interval(b2.w1));
    const lanes::SinCos<lanes::Scalar> tb = sin_cos_turns(unit_interval(b3.w1));
    return Vec3(ra * dd_round(ta.cos), ra * dd_round(ta.sin), rb * dd_round(tb.cos));
}

// |n_i| <= sqrt(-2 log 2^-53) = 8.58 (Box-Muller on v1 >= 2^-53), so sigma n is finite, and so
// is mean Exp(sigma n), for sigma <= kNearSigmaFinite.
constexpr double kNearSigmaFinite = 0x1p1019;

// Element `index` of the concentrated stream: mean (+) sigma n = mean Exp(sigma n), n ~ N(0, I).
inline Quat rotation_near(uint64_t seed, uint64_t index, const Quat& mean, double sigma) {
    return boxplus(mean, sigma * normals(seed, index));
}

}  // namespace random
}  // namespace quatcalc
