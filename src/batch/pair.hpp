// SPDX-License-Identifier: MIT
// Pair<T>: two blocks of T's lanes side by side as one traits class of twice the width
// (W = 2 T::W). Every operation is T's on each half, so each lane computes exactly what it would
// in T; the processor gets two independent dependency chains in alternation, for operations
// whose chain is long enough that one block alone is latency-bound. Included by the ISA units
// after their traits, inside the anonymous namespace.
template <class T>
struct Pair {
    using IV = typename T::V;
    using IM = typename T::M;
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
    static constexpr std::size_t W = 2 * T::W;
    static constexpr bool kSplitProducts = false;

    static V set1(double x) { return {T::set1(x), T::set1(x)}; }
    static V sqrt(V x) { return {T::sqrt(x.a), T::sqrt(x.b)}; }
    static V abs(V x) { return {T::abs(x.a), T::abs(x.b)}; }
    static V vmax(V x, V y) { return {T::vmax(x.a, y.a), T::vmax(x.b, y.b)}; }
    static V vmin(V x, V y) { return {T::vmin(x.a, y.a), T::vmin(x.b, y.b)}; }
    static M lt(V x, V y) { return {T::lt(x.a, y.a), T::lt(x.b, y.b)}; }
    static M le(V x, V y) { return {T::le(x.a, y.a), T::le(x.b, y.b)}; }
    static M gt(V x, V y) { return {T::gt(x.a, y.a), T::gt(x.b, y.b)}; }
    static M ge(V x, V y) { return {T::ge(x.a, y.a), T::ge(x.b, y.b)}; }
    static M eq(V x, V y) { return {T::eq(x.a, y.a), T::eq(x.b, y.b)}; }
    static M mand(M x, M y) { return {T::mand(x.a, y.a), T::mand(x.b, y.b)}; }
    static M mor(M x, M y) { return {T::mor(x.a, y.a), T::mor(x.b, y.b)}; }
    static M mnot(M x) { return {T::mnot(x.a), T::mnot(x.b)}; }
    static bool any(M m) { return T::any(m.a) || T::any(m.b); }
    static bool all(M m) { return T::all(m.a) && T::all(m.b); }
    static V select(M m, V x, V y) { return {T::select(m.a, x.a, y.a), T::select(m.b, x.b, y.b)}; }
    static void two_prod(V x, V y, V& p, V& e) {
        T::two_prod(x.a, y.a, p.a, e.a);
        T::two_prod(x.b, y.b, p.b, e.b);
    }
    static V exponent(V x) { return {T::exponent(x.a), T::exponent(x.b)}; }
    static V lookup16(const double* t, V k) { return {T::lookup16(t, k.a), T::lookup16(t, k.b)}; }
    static M range(V x, double lo, double hi) {
        return {T::range(x.a, lo, hi), T::range(x.b, lo, hi)};
    }
    static void load4(const double* p, V& w, V& x, V& y, V& z) {
        T::load4(p, w.a, x.a, y.a, z.a);
        T::load4(p + 4 * T::W, w.b, x.b, y.b, z.b);
    }
    static void store3(double* p, V x, V y, V z) {
        T::store3(p, x.a, y.a, z.a);
        T::store3(p + 3 * T::W, x.b, y.b, z.b);
    }
    static void load3(const double* p, V& x, V& y, V& z) {
        T::load3(p, x.a, y.a, z.a);
        T::load3(p + 3 * T::W, x.b, y.b, z.b);
    }
    static void store4(double* p, V w, V x, V y, V z) {
        T::store4(p, w.a, x.a, y.a, z.a);
        T::store4(p + 4 * T::W, w.b, x.b, y.b, z.b);
    }
    static void store9(double* p, const V* x) {
        typename T::V a[9], b[9];
        for (int k = 0; k < 9; ++k) a[k] = x[k].a, b[k] = x[k].b;
        T::store9(p, a);
        T::store9(p + 9 * T::W, b);
    }
};
