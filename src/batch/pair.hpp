// SPDX-License-Identifier: MIT
// Pair<I>: two blocks of I's lanes side by side as one traits class of twice the width (the
// interface of src/lanes/traits.hpp, W = 2 I::W). Every operation is I's on each half, so each
// lane computes exactly what it would in I; the processor gets two independent dependency
// chains in alternation, for operations whose chain is long enough that one block alone is
// latency-bound. Included by the ISA units after their traits, inside the anonymous namespace.
template <class I>
struct Pair {
    using IV = typename I::V;
    using IM = typename I::M;
    struct V {
        IV a, b;
        friend V operator+(const V& x, const V& y) { return {x.a + y.a, x.b + y.b}; }
        friend V operator-(const V& x, const V& y) { return {x.a - y.a, x.b - y.b}; }
        friend V operator*(const V& x, const V& y) { return {x.a * y.a, x.b * y.b}; }
        friend V operator/(const V& x, const V& y) { return {x.a / y.a, x.b / y.b}; }
        friend V operator-(const V& x) { return {-x.a, -x.b}; }
    };
    struct M {
        IM a, b;
    };
    static constexpr std::size_t W = 2 * I::W;
    static constexpr bool kSplitProducts = false;

    static V set1(double x) { return {I::set1(x), I::set1(x)}; }
    static V sqrt(V x) { return {I::sqrt(x.a), I::sqrt(x.b)}; }
    static V abs(V x) { return {I::abs(x.a), I::abs(x.b)}; }
    static V vmax(V x, V y) { return {I::vmax(x.a, y.a), I::vmax(x.b, y.b)}; }
    static V vmin(V x, V y) { return {I::vmin(x.a, y.a), I::vmin(x.b, y.b)}; }
    static M lt(V x, V y) { return {I::lt(x.a, y.a), I::lt(x.b, y.b)}; }
    static M le(V x, V y) { return {I::le(x.a, y.a), I::le(x.b, y.b)}; }
    static M gt(V x, V y) { return {I::gt(x.a, y.a), I::gt(x.b, y.b)}; }
    static M ge(V x, V y) { return {I::ge(x.a, y.a), I::ge(x.b, y.b)}; }
    static M eq(V x, V y) { return {I::eq(x.a, y.a), I::eq(x.b, y.b)}; }
    static M mand(M x, M y) { return {I::mand(x.a, y.a), I::mand(x.b, y.b)}; }
    static M mor(M x, M y) { return {I::mor(x.a, y.a), I::mor(x.b, y.b)}; }
    static M mnot(M x) { return {I::mnot(x.a), I::mnot(x.b)}; }
    static bool any(M m) { return I::any(m.a) || I::any(m.b); }
    static bool all(M m) { return I::all(m.a) && I::all(m.b); }
    static V select(M m, V x, V y) { return {I::select(m.a, x.a, y.a), I::select(m.b, x.b, y.b)}; }
    static void two_prod(V x, V y, V& p, V& e) {
        I::two_prod(x.a, y.a, p.a, e.a);
        I::two_prod(x.b, y.b, p.b, e.b);
    }
    static V exponent(V x) { return {I::exponent(x.a), I::exponent(x.b)}; }
    static V lookup16(const double* t, V k) { return {I::lookup16(t, k.a), I::lookup16(t, k.b)}; }
    static M range(V x, double lo, double hi) {
        return {I::range(x.a, lo, hi), I::range(x.b, lo, hi)};
    }
    static void load4(const double* p, V& w, V& x, V& y, V& z) {
        I::load4(p, w.a, x.a, y.a, z.a);
        I::load4(p + 4 * I::W, w.b, x.b, y.b, z.b);
    }
    static void store3(double* p, V x, V y, V z) {
        I::store3(p, x.a, y.a, z.a);
        I::store3(p + 3 * I::W, x.b, y.b, z.b);
    }
    static void load3(const double* p, V& x, V& y, V& z) {
        I::load3(p, x.a, y.a, z.a);
        I::load3(p + 3 * I::W, x.b, y.b, z.b);
    }
    static void store4(double* p, V w, V x, V y, V z) {
        I::store4(p, w.a, x.a, y.a, z.a);
        I::store4(p + 4 * I::W, w.b, x.b, y.b, z.b);
    }
};
