// SPDX-License-Identifier: MIT
// SIMD bodies of slerp_n, boxminus_n and boxplus_n (issue 5, batch speed): what qc_slerp,
// qc_boxminus and qc_boxplus do per element (so3_calculus_api.cpp: the unit test, q/|q| for
// inputs off the sphere by more than rounding, then the core), bitwise. The arithmetic is the
// core's own generic code (src/core/circle_lanes.hpp, trig.hpp, atan.hpp) instantiated with the
// ISA traits; every regime a block needs is computed in every lane and the core's branch taken by
// a select. Included by kernels_avx2.cpp and kernels_avx512.cpp inside their anonymous namespace,
// after simd_logmap.hpp (Pair); the core headers are included by them at namespace scope.
//
// A block goes to the scalar core (which also produces the exact statuses) when a lane
//  - fails a check of the C layer (the unit test, evaluated as there; non-finite input fails it
//    or the finite test of eta);
//  - has a factor of an exact product outside lanes.hpp's common range: a non-zero component
//    below 2^-400 in q1, q2 (after q/|q|), q1^-1 q2, eta d / 2 or Exp(eta d) (the upper bounds
//    hold: every one is below 2^20 here), or |s| < 2^-400 for the factor s = eta or eta - 1 of
//    eta d (then s d's products could underflow);
//  - takes a branch not reproduced here: Log of q1^-1 q2 with a vector part not 0 but below
//    2^-450 (covered by the previous point), |s| >= 2^18 in compose_exp_scaled (its plain
//    form), |v/2|^2 > 2^48 in boxplus (exp_pure's libm regime).
// Reproduced: eta = 0 (q1), eta = 1 on the second form (the geodesic's end), q2 = +-q1 (Log of
// a rotation with a zero vector part: d = 0), near-unit input (q/|q|).

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"

// Loads and stores of one block in K's lanes, as arrays: K an ISA traits class, or Pair<I> (two
// blocks; its V is the two halves in order, so load1's copy fills both).
template <class K>
struct CircleIO {
    using V = typename K::V;
    static void load4(const double* p, V* q) { K::load4(p, q[0], q[1], q[2], q[3]); }
    static void store4(double* p, const V* q) { K::store4(p, q[0], q[1], q[2], q[3]); }
    static void load3(const double* p, V* v) { K::load3(p, v[0], v[1], v[2]); }
    static void store3(double* p, const V* v) { K::store3(p, v[0], v[1], v[2]); }
    static V load1(const double* p) {
        V v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }
};

template <class K>
struct Circle {
    using V = typename K::V;
    using M = typename K::M;
    using D = quatcalc::lanes::DDv<K>;

    static V c(double x) { return K::set1(x); }
    static D sel(M m, const D& a, const D& b) {
        return D{K::select(m, a.hi, b.hi), K::select(m, a.lo, b.lo)};
    }
    // Every x_i is 0 or of magnitude >= 2^-400 (a quick test first: none below the bound).
    template <int N>
    static M not_tiny(const V* x) {
        const V bound = c(0x1p-400);
        V m = K::abs(x[0]);
        for (int i = 1; i < N; ++i) m = K::vmin(m, K::abs(x[i]));
        const M big = K::ge(m, bound);
        if (K::all(big)) return big;
        const V one = c(1.0), zero = c(0.0);
        V low = one;
        for (int i = 0; i < N; ++i) low = K::vmin(low, K::select(K::eq(x[i], zero), one, K::abs(x[i])));
        return K::ge(low, bound);
    }
    // x - x is 0 for finite x, NaN otherwise (the ordered compare rejects it).
    template <int N>
    static M finite(const V* x) {
        V s = x[0] - x[0];
        for (int i = 1; i < N; ++i) s = s + (x[i] - x[i]);
        return K::eq(s, c(0.0));
    }

    // The C layer's unit test (| |q| - 1 | <= tol) and as_rotation(): q as is when | |q| - 1 | <=
    // 4 DBL_EPSILON, else normalized(q) = q/|q|; |q| from scaled_norm<4>'s direct branch (the
    // squares summed in order from 0, then sqrt; it applies: a lane passing either test has every
    // |q_i| <= 1.00001, and a larger |q_i| gives s > 1 + tol). | s - 1 | <= 6 eps implies
    // | sqrt(s) rounded - 1 | <= 3 eps: such lanes pass both without the square root. Returns the
    // lanes that pass the unit test (non-finite ones fail it: s is inf or NaN).
    static M as_rotation(V* q) {
        const V s = ((q[0] * q[0] + q[1] * q[1]) + q[2] * q[2]) + q[3] * q[3];
        M keep = K::le(K::abs(s - c(1.0)), c(6.0 * 0x1p-52));
        if (K::all(keep)) return keep;
        const V n = K::sqrt(s);
        const V e = K::abs(n - c(1.0));
        keep = K::le(e, c(4.0 * 0x1p-52));
        for (int i = 0; i < 4; ++i) q[i] = K::select(keep, q[i], q[i] / n);
        return K::le(e, c(quatcalc::batch::kUnitTol));
    }

    // boxminus_dd(q, p) rounded (circle.hpp boxminus): p^-1 q = h + l (between_dd), then
    // logmap_dd(h, l). flip: canonical()'s sign flip of h, i.e. slerp_end_flips(p, q). Returns
    // the lanes reproduced (see the top).
    [[gnu::flatten]] static M boxminus(const V* p, const V* q, V* d, M& flip) {
        namespace L = quatcalc::lanes;
        const V pc[4] = {p[0], -p[1], -p[2], -p[3]};  // conjugate(p)
        V h[4], l[4];
        L::compose_dd<K>(pc, q, nullptr, h, l);
        flip = L::canonical_flip<K>(h[0], h[1], h[2], h[3]);
        V hi[4], lo[4];
        for (int i = 0; i < 4; ++i) {
            hi[i] = K::select(flip, -h[i], h[i]);
            lo[i] = K::select(flip, -l[i], l[i]);
        }
        const M ok = not_tiny<4>(hi);
        const V zero = c(0.0);
        // logmap_dd's nv0 == 0: logmap(hi) of a zero vector part, d = +0
        const M zv = K::eq(K::vmax(K::vmax(K::abs(hi[1]), K::abs(hi[2])), K::abs(hi[3])), zero);
        // (the core's rw: no 1/0 in a lane with w = 0, where it is unused)
        const V w = hi[0], wl = lo[0];
        const V rw = c(1.0) / K::select(K::gt(w, c(0x1p-1000)), w, c(1.0));
        const V nv0 = L::plain_norm<K, 3>(hi + 1);
        const M ser = K::mand(L::log_series_regime<K>(w, nv0), K::mnot(zv));
        D k{};
        if (!K::all(K::mor(ser, zv))) {
            // lanes whose result is discarded (zero vector part, or redone by the core) get the
            // vector [1, 0, 0]: no 1/|qv| = 1/0 or overflow there
            const M use = K::mand(ok, K::mnot(zv));
            const V one = c(1.0);
            const V vh[3] = {K::select(use, hi[1], one), K::select(use, hi[2], zero),
                             K::select(use, hi[3], zero)};
            const V vl[3] = {K::select(use, lo[1], zero), K::select(use, lo[2], zero),
                             K::select(use, lo[3], zero)};
            k = L::log_dd_k_atan<K>(w, wl, rw, vh, vl);
        }
        if (K::any(ser)) k = sel(ser, L::log_k_series<K>(w, wl, rw, nv0), k);
        for (int i = 0; i < 3; ++i)  // (the core's d.hi + d.lo)
            d[i] = K::select(zv, zero, L::dd_scale_round<K>(k, hi[i + 1], lo[i + 1]));
        return ok;
    }

    // One block: qc_slerp per lane (slerp_j: d = boxminus(q2, q1) rounded, then slerp_given).
    static bool slerp(const double* pq1, const double* pq2, const double* peta, double eta1,
                      double* pout) {
        namespace L = quatcalc::lanes;
        using IO = CircleIO<K>;
        V a[4], b[4];
        IO::load4(pq1, a);
        IO::load4(pq2, b);
        const V eta = peta != nullptr ? IO::load1(peta) : c(eta1);
        const V zero = c(0.0), one = c(1.0);
        M ok = K::eq(eta - eta, zero);
        ok = K::mand(ok, K::mand(as_rotation(a), as_rotation(b)));
        ok = K::mand(ok, K::mand(not_tiny<4>(a), not_tiny<4>(b)));
        if (!K::all(ok)) return false;
        V d[3];
        M flip;
        ok = boxminus(a, b, d, flip);
        if (!K::all(ok)) return false;
        // slerp_given(q1, q2, eta, {d, 0})
        const M from_end = L::slerp_from_end<K>(eta, L::dot3<K>(d, d));
        const M at0 = K::eq(eta, zero), at1 = K::mand(from_end, K::eq(eta, one));
        const M trivial = K::mor(at0, at1);
        // base: q1, or the end q2' = +-q2 on the second form; it is also the result of the
        // trivial lanes (eta = 0 is on the first form, eta = 1 returning q2' on the second)
        V base[4];
        for (int i = 0; i < 4; ++i)
            base[i] = K::select(from_end, K::select(flip, -b[i], b[i]), a[i]);
        const D e1 = L::two_sum<K>(eta, -one);  // eta - 1 exactly
        const D s{K::select(from_end, e1.hi, eta), K::select(from_end, e1.lo, zero)};
        V cs = zero;
        if (K::any(K::mand(from_end, K::mnot(trivial))))
            cs = K::select(from_end, L::slerp_rescale<K>(a, b), zero);
        // compose_exp_scaled(base, s, sl, {d, 0}, cs)
        const V as = K::abs(s.hi);
        M good = K::mand(K::lt(as, c(0x1p18)), K::ge(as, c(0x1p-400)));
        V ah[3], al[3];
        for (int i = 0; i < 3; ++i) {
            const D r = L::dd_scale<K>(s, d[i], zero);
            ah[i] = c(0.5) * r.hi;  // expmap_dd's halving
            al[i] = c(0.5) * r.lo;
        }
        good = K::mand(good, not_tiny<3>(ah));
        const V h0 = L::plain_norm<K, 3>(ah);
        const M za = K::eq(h0, zero);
        const M ser = K::mand(K::lt(h0, c(0.0625)), K::mnot(za));
        L::ExpDD<K> e{};
        const M skip = K::mor(K::mor(ser, za), trivial);
        if (!K::all(skip)) {
            // lanes whose trig result is discarded (or whose block the core redoes) take
            // a = [1, 0, 0]: no 1/|a| = 1/0 or overflow there
            const M use = K::mand(K::mnot(skip), good);
            const V th[3] = {K::select(use, ah[0], one), K::select(use, ah[1], zero),
                             K::select(use, ah[2], zero)};
            const V tl[3] = {K::select(use, al[0], zero), K::select(use, al[1], zero),
                             K::select(use, al[2], zero)};
            e = L::exp_dd_trig<K>(th, tl);
        }
        if (K::any(K::mand(ser, K::mnot(trivial)))) {
            const L::ExpDD<K> es = L::exp_dd_series<K>(h0);
            e = L::ExpDD<K>{sel(ser, es.w, e.w), sel(ser, es.s, e.s)};
        }
        V eh[4], el[4];
        L::exp_components<K>(e, ah, al, eh, el);
        // expmap_dd at h0 = 0: the identity, low part [0, al]
        eh[0] = K::select(za, one, eh[0]);
        el[0] = K::select(za, zero, el[0]);
        for (int i = 1; i < 4; ++i) {
            eh[i] = K::select(za, zero, eh[i]);
            el[i] = K::select(za, al[i - 1], el[i]);
        }
        good = K::mand(good, not_tiny<4>(eh));
        V hh[4], ll[4], o[4];
        L::compose_dd<K>(base, eh, el, hh, ll);
        for (int i = 0; i < 4; ++i) {
            o[i] = L::round_scaled<K>(hh[i], ll[i], cs);
            o[i] = K::select(trivial, base[i], o[i]);
        }
        ok = K::mand(K::mor(good, trivial), finite<4>(o));
        if (!K::all(ok)) return false;
        IO::store4(pout, o);
        return true;
    }

    // One block: qc_boxminus per lane, out = q (-) p = Log(p^-1 q).
    [[gnu::flatten]] static bool boxminus_block(const double* pq, const double* pp, double* pout) {
        using IO = CircleIO<K>;
        V q[4], p[4];
        IO::load4(pq, q);
        IO::load4(pp, p);
        M ok = K::mand(as_rotation(q), as_rotation(p));
        ok = K::mand(ok, K::mand(not_tiny<4>(q), not_tiny<4>(p)));
        if (!K::all(ok)) return false;
        V d[3];
        M flip;
        if (!K::all(boxminus(p, q, d, flip))) return false;
        IO::store3(pout, d);
        return true;
    }

    // One block: qc_boxplus per lane, out = compose(q, expmap(v)) (eq. 32), expmap's regimes as
    // simd_expmap.hpp selects them (algebra.hpp exp_pure of v/2).
    [[gnu::flatten]] static bool boxplus_block(const double* pq, const double* pv, double* pout) {
        namespace L = quatcalc::lanes;
        namespace T = quatcalc::trig;
        using IO = CircleIO<K>;
        V q[4], v[3];
        IO::load4(pq, q);
        IO::load3(pv, v);
        M ok = K::mand(as_rotation(q), not_tiny<4>(q));
        const V a[3] = {c(0.5) * v[0], c(0.5) * v[1], c(0.5) * v[2]};
        // (scaled_norm<3>'s direct branch before the sqrt; s <= 2^48: h0 <= kTrigMax, finite v)
        // (|a_i| clamped at 2^25, where s > 2^48 anyway: no square overflows)
        V ca[3];
        for (int i = 0; i < 3; ++i) ca[i] = K::vmin(K::abs(a[i]), c(0x1p25));
        const V s = (ca[0] * ca[0] + ca[1] * ca[1]) + ca[2] * ca[2];
        ok = K::mand(ok, K::mand(K::le(s, c(0x1p48)), not_tiny<3>(a)));
        if (!K::all(ok)) return false;
        M series = K::lt(s, c(0x1p-8));
        V h0 = c(0.0);
        if (K::any(series)) {
            h0 = K::sqrt(s);
            series = K::lt(h0, c(0.0625));
        }
        T::Quat4<K> r{};
        // (series lanes, a = 0 among them, take a = [1, 0, 0] there: no 1/|a| = 1/0)
        if (!K::all(series))
            r = T::exp_pure_dd<K>(K::select(series, c(1.0), a[0]), K::select(series, c(0.0), a[1]),
                                  K::select(series, c(0.0), a[2]));
        if (K::any(series)) {
            const T::Quat4<K> e = T::exp_pure_series<K>(a[0], a[1], a[2], h0);
            r = {K::select(series, e.w, r.w), K::select(series, e.x, r.x),
                 K::select(series, e.y, r.y), K::select(series, e.z, r.z)};
        }
        const V e[4] = {r.w, r.x, r.y, r.z};
        V h[4], l[4];
        L::compose_dd<K>(q, e, nullptr, h, l);
        ok = K::mand(not_tiny<4>(e), finite<4>(h));
        if (!K::all(ok)) return false;
        IO::store4(pout, h);
        return true;
    }
};

// (boxminus, boxminus_block and boxplus_block are flattened, everything they call inlined into
// them: ~10% faster, measured; slerp's block is not, that measured ~3% slower. It also keeps
// GCC from emitting atan.hpp's functions out of line, where its false -Wuninitialized on
// _mm512_undefined_pd would escape the pragma above.)

// Pairs of blocks where both are taken (two independent dependency chains in alternation, as in
// simd_logmap.hpp: AVX-512 slerp_n 29 -> 18 ns per element on the development machine), else
// single blocks. Not for slerp on AVX2 (16 registers: a pair spills more than it gains, 57 vs
// 52 ns measured).
template <class I>
std::size_t slerp_kernel(std::size_t i, std::size_t n, const double* q1, const double* q2,
                         const double* eta, double eta1, double* out) {
    return paired_blocks<I, (I::W >= 8)>(i, n, [&](auto k, std::size_t j) {
        return Circle<typename decltype(k)::type>::slerp(
            q1 + 4 * j, q2 + 4 * j, eta != nullptr ? eta + j : nullptr, eta1, out + 4 * j);
    });
}

template <class I>
std::size_t boxminus_kernel(std::size_t i, std::size_t n, const double* q, const double* p,
                            double* out) {
    return paired_blocks<I, true>(i, n, [&](auto k, std::size_t j) {
        return Circle<typename decltype(k)::type>::boxminus_block(q + 4 * j, p + 4 * j,
                                                                  out + 3 * j);
    });
}

template <class I>
std::size_t boxplus_kernel(std::size_t i, std::size_t n, const double* q, const double* v,
                           double* out) {
    return paired_blocks<I, true>(i, n, [&](auto k, std::size_t j) {
        return Circle<typename decltype(k)::type>::boxplus_block(q + 4 * j, v + 3 * j,
                                                                 out + 4 * j);
    });
}

#pragma GCC diagnostic pop
