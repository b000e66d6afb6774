// SPDX-License-Identifier: MIT
// sin and cos of h = |a| (a vector of 1 to 3 finite doubles, h taken exactly, not rounded) for
// any h, as double-doubles: the one argument reduction of the core for angles beyond the reach
// of lanes::sin_cos (kTrigMax). Why exactly: the rounding of |a| to a double is up to
// ulp(h)/2, which is an angle of 2^-29 at h = 2^24 and of 2^943 at h = 1e300; sin h of the
// exact input needs h mod pi/2 to ~2^-110 whatever h is.
//
// Method, in unsigned integers of 64-bit limbs (no floating point but the final conversion):
// 1. Fixed point: A_i = floor(|a_i| 2^128) exactly (components below 2^-75 lose bits below
//    2^-128: the error they cause in h is below 2^-127), S = sum A_i^2 exactly, X = floor(sqrt S)
//    digit by digit: X = h 2^128 - e, 0 <= e < 3 (h < 2^1025, X < 2^1153, 19 limbs).
// 2. Payne-Hanek: X C with C = floor(2^1216 2/pi) (19 limbs) is h (2/pi) 2^1344 to within
//    2^1218 (from e and C's truncation): bits 1344 up give the quadrant k mod 4, the 128 bits
//    below the fraction f with an error below 2^-125 (in turns of pi/2; 117 of them are used).
// 3. r = (f - [f >= 1/2]) pi/2 in double-double (|r| <= pi/4, error < 2^-104 absolute), then
//    lanes::sin_cos_reduced, which also does the quadrant: relative error 0.017 u + 2^-104
//    absolute, as within kTrigMax.
// Cost: the square root's steps, one per bit of X, each over the limbs in use: about 15000
// instructions at h = 1e9 and 430000 at h = 1e300 (callgrind); for the rare huge arguments
// only (the kernels leave them to the core).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "../lanes/trig.hpp"
#include "numerics.hpp"

namespace quatcalc {
namespace huge_trig {

__extension__ typedef unsigned __int128 U128;
__extension__ typedef __int128 I128;

constexpr int kFrac = 128;  // fractional bits of the fixed-point h
constexpr int kLimbs = 19;  // h 2^128 < 2^1153
constexpr int kRoot = 20;   // the root's remainder and trial value (< 2^1156)
constexpr int kWide = 2 * kLimbs;

// floor(2^1216 2/pi), least significant limb first.
constexpr uint64_t kTwoOverPi[kLimbs] = {
    0x56033046fc7b6babULL, 0x6bfb5fb11f8d5d08ULL, 0x3d0739f78a5292eaULL, 0x7527bac7ebe5f17bULL,
    0x4f463f669e5fea2dULL, 0x6d367ecf27cb09b7ULL, 0xef2f118b5a0a6d1fULL, 0x1ff897ffde05980fULL,
    0x9c845f8bbdf9283bULL, 0x3991d639835339f4ULL, 0xe99c7026b45f7e41ULL, 0xe88235f52ebb4484ULL,
    0xfe1deb1cb129a73eULL, 0x06492eea09d1921cULL, 0xb7246e3a424dd2e0ULL, 0xfe5163abdebbc561ULL,
    0xdb6295993c439041ULL, 0xfc2757d1f534ddc0ULL, 0xa2f9836e4e441529ULL};

// floor(|x| 2^128) for finite x, into kLimbs limbs.
inline void to_fixed(double x, uint64_t* out) {
    for (int i = 0; i < kLimbs; ++i) out[i] = 0;
    if (x == 0.0) return;
    int e = 0;
    const double f = std::frexp(std::fabs(x), &e);  // |x| = m 2^(e - 53), m < 2^53
    uint64_t m = static_cast<uint64_t>(std::ldexp(f, 53));
    int s = e - 53 + kFrac;
    if (s < 0) {
        m = s <= -64 ? 0 : m >> -s;
        s = 0;
    }
    const int li = s / 64, b = s % 64;
    out[li] |= m << b;
    if (b != 0 && li + 1 < kLimbs) out[li + 1] |= m >> (64 - b);
}

// acc += x y (acc of kWide limbs, large enough not to overflow).
inline void mul_add(uint64_t* acc, const uint64_t* x, const uint64_t* y) {
    for (int i = 0; i < kLimbs; ++i) {
        if (x[i] == 0) continue;
        uint64_t carry = 0;
        for (int j = 0; j < kLimbs; ++j) {
            const U128 t = static_cast<U128>(x[i]) * y[j] + acc[i + j] + carry;
            acc[i + j] = static_cast<uint64_t>(t);
            carry = static_cast<uint64_t>(t >> 64);
        }
        for (int k = i + kLimbs; carry != 0 && k < kWide; ++k) {
            const U128 t = static_cast<U128>(acc[k]) + carry;
            acc[k] = static_cast<uint64_t>(t);
            carry = static_cast<uint64_t>(t >> 64);
        }
    }
}

// x = (x << s) | in for s = 1 or 2 over the low n limbs (in < 2^s).
inline void shl_or(uint64_t* x, int n, int s, uint64_t in) {
    for (int i = n - 1; i > 0; --i) x[i] = (x[i] << s) | (x[i - 1] >> (64 - s));
    x[0] = (x[0] << s) | in;
}
inline bool geq(const uint64_t* a, const uint64_t* b, int n) {
    for (int i = n - 1; i >= 0; --i)
        if (a[i] != b[i]) return a[i] > b[i];
    return true;
}
inline void sub(uint64_t* a, const uint64_t* b, int n) {
    uint64_t borrow = 0;
    for (int i = 0; i < n; ++i) {
        const uint64_t d = a[i] - b[i] - borrow;
        borrow = (a[i] < b[i] || (a[i] == b[i] && borrow)) ? 1 : 0;
        a[i] = d;
    }
}

// X = floor(sqrt(S)), S of kWide limbs, X of kLimbs, by the binary digit-by-digit method: each
// step brings down two bits of S into the remainder R and keeps the root bit 1 where
// R >= 4 X + 1. Only the limbs in use are shifted.
inline void isqrt(const uint64_t* S, uint64_t* X) {
    uint64_t x[kRoot] = {}, r[kRoot] = {}, t[kRoot] = {};
    int top = kWide * 32 - 1;  // index of the highest bit pair of S that is not zero
    while (top >= 0 && ((S[(2 * top) / 64] >> ((2 * top) % 64)) & 3) == 0) --top;
    for (int p = top; p >= 0; --p) {
        const int n = (top - p + 3) / 64 + 1 < kRoot ? (top - p + 3) / 64 + 1 : kRoot;
        shl_or(r, n, 2, (S[(2 * p) / 64] >> ((2 * p) % 64)) & 3);
        for (int i = 0; i < n; ++i) t[i] = x[i];
        shl_or(t, n, 2, 1);
        if (geq(r, t, n)) {
            sub(r, t, n);
            shl_or(x, n, 1, 1);
        } else {
            shl_or(x, n, 1, 0);
        }
    }
    for (int i = 0; i < kLimbs; ++i) X[i] = x[i];
}

// h mod pi/2 as a double-double r, |r| <= pi/4, and the quadrant k mod 4: h = r + k pi/2 +
// 2 pi j for an integer j. a: n (1 to 3) finite components, h = |a| exactly.
inline void reduce(const double* a, int n, DD& r, int& k) {
    uint64_t A[kLimbs], S[kWide] = {}, X[kLimbs], P[kWide] = {};
    for (int i = 0; i < n; ++i) {
        to_fixed(a[i], A);
        mul_add(S, A, A);
    }
    isqrt(S, X);
    mul_add(P, X, kTwoOverPi);
    const int w = (kFrac + 1216) / 64;  // the limb of the units of h 2/pi
    U128 f = (static_cast<U128>(P[w - 1]) << 64) | P[w - 2];
    k = static_cast<int>(P[w] & 3);
    if (f >> 127) k = (k + 1) & 3;  // f - 1 in two's complement below
    // (117 bits of the signed fraction: its double rounding stays below 2^116, so converts back)
    const I128 fs = static_cast<I128>(f) >> 11;
    const double hi = static_cast<double>(fs);
    const double lo = static_cast<double>(fs - static_cast<I128>(hi));
    r = dd_mul(DD{std::ldexp(hi, -117), std::ldexp(lo, -117)}, kHalfPiDD);
}

}  // namespace huge_trig

// sin and cos of |a| (n = 1 to 3 finite components) in double-double, for any |a| (used beyond
// kTrigMax).
inline lanes::SinCos<Scalar> sin_cos_of_norm(const double* a, int n) {
    DD r;
    int k;
    huge_trig::reduce(a, n, r, k);
    return lanes::sin_cos_reduced<Scalar>(r, Scalar::set1(k == 3 ? -1.0 : k));
}

// sin and cos of x in double-double for any finite x.
inline lanes::SinCos<Scalar> sin_cos_any(double x) {
    if (std::fabs(x) <= lanes::kTrigMax) return lanes::sin_cos<Scalar>(DD{x, 0.0});
    if (!std::isfinite(x)) {  // (no reduction of an infinity: quiet NaNs, no FP exception)
        const double nan = std::numeric_limits<double>::quiet_NaN();
        return lanes::SinCos<Scalar>{DD{nan, nan}, DD{nan, nan}};
    }
    lanes::SinCos<Scalar> sc = sin_cos_of_norm(&x, 1);
    if (x < 0.0) sc.sin = dd_neg(sc.sin);
    return sc;
}

}  // namespace quatcalc
