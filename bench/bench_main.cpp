// SPDX-License-Identifier: MIT
// Side-by-side benchmarks in one binary and one run: for every operation, quatcalc's batch
// call (qc_n) and single calls in a loop (qc_single) on each code path this CPU supports, and
// the peers of peers.cpp compiled by GCC and by Clang. Names are op/contender/n; every
// benchmark reports items = elements, and bench/run.sh (random interleaving of the
// repetitions, pinned to one core) turns the JSON into ns per element, minimum and median,
// and ratios to the baselines of the same run (make_table.py).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "peers.hpp"
#include "quatcalc.h"

namespace {
using qcbench::Arrays;
using qcbench::Loop;

constexpr std::size_t kSmall = 1000, kBig = 1000000;

struct Data {
    std::vector<double> q, p, v, m, eta, out, J1, J2, src;
    Arrays a{};
    // The matrices and Jacobians only for the small size (the big one runs compose, rotate,
    // rotate_inverse and to_matrix); src feeds the streaming copy (13 doubles per 2 elements at
    // most).
    explicit Data(std::size_t n)
        : q(4 * n),
          p(4 * n),
          v(3 * n),
          m(9 * std::min(n, kSmall)),
          eta(n),
          out(9 * n),
          J1(9 * std::min(n, kSmall)),
          J2(9 * std::min(n, kSmall)),
          src(7 * n) {
        std::mt19937_64 g(12345);
        std::normal_distribution<double> N(0.0, 1.0);
        std::uniform_real_distribution<double> U(0.0, 1.0);
        auto unit = [&](double* x) {
            double s = 0.0;
            for (int k = 0; k < 4; ++k) s += (x[k] = N(g)) * x[k];
            s = std::sqrt(s);
            for (int k = 0; k < 4; ++k) x[k] /= s;
        };
        for (std::size_t i = 0; i < n; ++i) {
            unit(&q[4 * i]);
            unit(&p[4 * i]);
            for (int k = 0; k < 3; ++k) v[3 * i + k] = 2.0 * N(g);  // rotation vectors ~ 1-5 rad
            eta[i] = U(g);
        }
        for (std::size_t i = 0; i < std::min(n, kSmall); ++i) qc_to_matrix(&q[4 * i], &m[9 * i]);
        for (std::size_t i = 0; i < src.size(); ++i) src[i] = U(g);
        a = Arrays{q.data(),   p.data(),   v.data(),  m.data(),
                   eta.data(), out.data(), J1.data(), J2.data()};
    }
};
Data& data(std::size_t n) {
    static Data small(kSmall);
    if (n == kSmall) return small;
    static Data big(kBig);
    return big;
}

// A failed call would time an error path: stop the benchmark instead.
thread_local bool g_failed = false;
inline void must(qc_status s) {
    if (s != QC_OK) g_failed = true;
}

// ---- quatcalc contenders: batch calls (the combined value + Jacobian forms) and single calls ----
#define QC_LOOP(body)                             \
    [](const Arrays& a, std::size_t n) {          \
        for (std::size_t i = 0; i < n; ++i) body; \
    }
#define QC_N(body) [](const Arrays& a, std::size_t n) { body; }
struct QcRow {
    const char* op;
    const char* who;
    Loop run;
};
const QcRow qc_rows[] = {
    {"compose", "qc_n", QC_N(must(qc_compose_n(n, a.q, a.p, a.out, nullptr, nullptr)))},
    {"compose", "qc_single", QC_LOOP(must(qc_compose(a.q + 4 * i, a.p + 4 * i, a.out + 4 * i)))},
    {"rotate", "qc_n", QC_N(must(qc_rotate_n(n, a.q, a.v, a.out, nullptr, nullptr)))},
    {"rotate", "qc_single", QC_LOOP(must(qc_rotate(a.q + 4 * i, a.v + 3 * i, a.out + 3 * i)))},
    {"rotate_inverse", "qc_n",
     QC_N(must(qc_rotate_inverse_n(n, a.q, a.v, a.out, nullptr, nullptr)))},
    {"rotate_inverse", "qc_single",
     QC_LOOP(must(qc_rotate_inverse(a.q + 4 * i, a.v + 3 * i, a.out + 3 * i)))},
    {"to_matrix", "qc_n", QC_N(must(qc_to_matrix_n(n, a.q, a.out, nullptr, nullptr)))},
    {"to_matrix", "qc_single", QC_LOOP(must(qc_to_matrix(a.q + 4 * i, a.out + 9 * i)))},
    {"from_matrix", "qc_n", QC_N(must(qc_from_matrix_n(n, a.m, a.out, nullptr, nullptr)))},
    {"from_matrix", "qc_single", QC_LOOP(must(qc_from_matrix(a.m + 9 * i, a.out + 4 * i)))},
    {"expmap", "qc_n", QC_N(must(qc_expmap_n(n, a.v, a.out, nullptr, nullptr)))},
    {"expmap", "qc_single", QC_LOOP(must(qc_expmap(a.v + 3 * i, a.out + 4 * i)))},
    {"logmap", "qc_n", QC_N(must(qc_logmap_n(n, a.q, a.out, nullptr, nullptr)))},
    {"logmap", "qc_single", QC_LOOP(must(qc_logmap(a.q + 4 * i, a.out + 3 * i)))},
    {"slerp", "qc_n", QC_N(must(qc_slerp_n(n, a.q, a.p, a.eta, a.out, nullptr, nullptr)))},
    {"slerp", "qc_single",
     QC_LOOP(must(qc_slerp(a.q + 4 * i, a.p + 4 * i, a.eta[i], a.out + 4 * i)))},
    {"boxplus", "qc_n", QC_N(must(qc_boxplus_n(n, a.q, a.v, a.out, nullptr, nullptr)))},
    {"boxplus", "qc_single", QC_LOOP(must(qc_boxplus(a.q + 4 * i, a.v + 3 * i, a.out + 4 * i)))},
    {"boxminus", "qc_n", QC_N(must(qc_boxminus_n(n, a.q, a.p, a.out, nullptr, nullptr)))},
    {"boxminus", "qc_single", QC_LOOP(must(qc_boxminus(a.q + 4 * i, a.p + 4 * i, a.out + 3 * i)))},
    {"compose_j", "qc_n", QC_N(must(qc_compose_j_n(n, a.q, a.p, a.out, a.J1, a.J2, nullptr, nullptr)))},
    {"compose_j", "qc_single",
     QC_LOOP(
         must(qc_compose_j(a.q + 4 * i, a.p + 4 * i, a.out + 4 * i, a.J1 + 9 * i, a.J2 + 9 * i)))},
    {"rotate_j", "qc_n", QC_N(must(qc_rotate_j_n(n, a.q, a.v, a.out, a.J1, a.J2, nullptr, nullptr)))},
    {"rotate_j", "qc_single",
     QC_LOOP(
         must(qc_rotate_j(a.q + 4 * i, a.v + 3 * i, a.out + 3 * i, a.J1 + 9 * i, a.J2 + 9 * i)))},
    {"expmap_j", "qc_n", QC_N(must(qc_expmap_j_n(n, a.v, a.out, a.J1, nullptr, nullptr)))},
    {"logmap_j", "qc_n", QC_N(must(qc_logmap_j_n(n, a.q, a.out, a.J1, nullptr, nullptr)))},
    {"expmap_j", "qc_single", QC_LOOP(must(qc_expmap_j(a.v + 3 * i, a.out + 4 * i, a.J1 + 9 * i)))},
    {"logmap_j", "qc_single", QC_LOOP(must(qc_logmap_j(a.q + 4 * i, a.out + 3 * i, a.J1 + 9 * i)))},
    {"boxplus_j", "qc_n", QC_N(must(qc_boxplus_j_n(n, a.q, a.v, a.out, a.J1, a.J2, nullptr, nullptr)))},
    {"boxplus_j", "qc_single",
     QC_LOOP(
         must(qc_boxplus_j(a.q + 4 * i, a.v + 3 * i, a.out + 4 * i, a.J1 + 9 * i, a.J2 + 9 * i)))},
    {"boxminus_j", "qc_n", QC_N(must(qc_boxminus_j_n(n, a.q, a.p, a.out, a.J1, a.J2, nullptr, nullptr)))},
    {"boxminus_j", "qc_single",
     QC_LOOP(
         must(qc_boxminus_j(a.q + 4 * i, a.p + 4 * i, a.out + 3 * i, a.J1 + 9 * i, a.J2 + 9 * i)))},
    {"slerp_j", "qc_n",
     QC_N(must(qc_slerp_j_n(n, a.q, a.p, a.eta, a.out, a.J1, a.J2, a.out + 4 * n, nullptr,
                            nullptr)))},
    {"slerp_j", "qc_single",
     QC_LOOP(must(qc_slerp_j(a.q + 4 * i, a.p + 4 * i, a.eta[i], a.out + 4 * i, a.J1 + 9 * i,
                             a.J2 + 9 * i, a.out + 4 * n + 3 * i)))},
    {"pow_unit_j", "qc_n",
     QC_N(must(qc_pow_unit_j_n(n, a.q, a.eta, a.out, a.J1, a.out + 4 * n, nullptr, nullptr)))},
    {"pow_unit_j", "qc_single",
     QC_LOOP(must(qc_pow_unit_j(a.q + 4 * i, a.eta[i], a.out + 4 * i, a.J1 + 9 * i,
                                a.out + 4 * n + 3 * i)))},
    // the fast tier (qc_fast_*) and the single-call baseline it is measured against
    {"compose", "fast_n", QC_N(must(qc_fast_compose_n(n, a.q, a.p, a.out, nullptr, nullptr)))},
    {"compose", "fast_single",
     QC_LOOP(must(qc_fast_compose(a.q + 4 * i, a.p + 4 * i, a.out + 4 * i)))},
    {"rotate", "fast_n", QC_N(must(qc_fast_rotate_n(n, a.q, a.v, a.out, nullptr, nullptr)))},
    {"rotate", "fast_single",
     QC_LOOP(must(qc_fast_rotate(a.q + 4 * i, a.v + 3 * i, a.out + 3 * i)))},
    {"rotate", "fast_1n", QC_N(must(qc_fast_rotate_1n(n, a.q, a.v, a.out, nullptr, nullptr)))},
    {"rotate_inverse", "fast_n",
     QC_N(must(qc_fast_rotate_inverse_n(n, a.q, a.v, a.out, nullptr, nullptr)))},
    {"rotate_inverse", "fast_single",
     QC_LOOP(must(qc_fast_rotate_inverse(a.q + 4 * i, a.v + 3 * i, a.out + 3 * i)))},
    {"to_matrix", "fast_n", QC_N(must(qc_fast_to_matrix_n(n, a.q, a.out, nullptr, nullptr)))},
    {"to_matrix", "fast_single", QC_LOOP(must(qc_fast_to_matrix(a.q + 4 * i, a.out + 9 * i)))},
    {"compose_j", "fast_n",
     QC_N(must(qc_fast_compose_j_n(n, a.q, a.p, a.out, a.J1, a.J2, nullptr, nullptr)))},
    {"compose_j", "fast_single",
     QC_LOOP(must(qc_fast_compose_j(a.q + 4 * i, a.p + 4 * i, a.out + 4 * i, a.J1 + 9 * i,
                                    a.J2 + 9 * i)))},
    {"rotate_j", "fast_n",
     QC_N(must(qc_fast_rotate_j_n(n, a.q, a.v, a.out, a.J1, a.J2, nullptr, nullptr)))},
    {"rotate_j", "fast_single",
     QC_LOOP(must(qc_fast_rotate_j(a.q + 4 * i, a.v + 3 * i, a.out + 3 * i, a.J1 + 9 * i,
                                   a.J2 + 9 * i)))},
    {"expmap", "fast_n", QC_N(must(qc_fast_expmap_n(n, a.v, a.out, nullptr, nullptr)))},
    {"expmap", "fast_single", QC_LOOP(must(qc_fast_expmap(a.v + 3 * i, a.out + 4 * i)))},
    {"logmap", "fast_n", QC_N(must(qc_fast_logmap_n(n, a.q, a.out, nullptr, nullptr)))},
    {"logmap", "fast_single", QC_LOOP(must(qc_fast_logmap(a.q + 4 * i, a.out + 3 * i)))},
    {"boxplus", "fast_n", QC_N(must(qc_fast_boxplus_n(n, a.q, a.v, a.out, nullptr, nullptr)))},
    {"boxplus", "fast_single",
     QC_LOOP(must(qc_fast_boxplus(a.q + 4 * i, a.v + 3 * i, a.out + 4 * i)))},
    {"boxminus", "fast_n", QC_N(must(qc_fast_boxminus_n(n, a.q, a.p, a.out, nullptr, nullptr)))},
    {"boxminus", "fast_single",
     QC_LOOP(must(qc_fast_boxminus(a.q + 4 * i, a.p + 4 * i, a.out + 3 * i)))},
    {"boxplus_j", "fast_n",
     QC_N(must(qc_fast_boxplus_j_n(n, a.q, a.v, a.out, a.J1, a.J2, nullptr, nullptr)))},
    {"boxplus_j", "fast_single",
     QC_LOOP(must(qc_fast_boxplus_j(a.q + 4 * i, a.v + 3 * i, a.out + 4 * i, a.J1 + 9 * i,
                                    a.J2 + 9 * i)))},
    {"boxminus_j", "fast_n",
     QC_N(must(qc_fast_boxminus_j_n(n, a.q, a.p, a.out, a.J1, a.J2, nullptr, nullptr)))},
    {"boxminus_j", "fast_single",
     QC_LOOP(must(qc_fast_boxminus_j(a.q + 4 * i, a.p + 4 * i, a.out + 3 * i, a.J1 + 9 * i,
                                     a.J2 + 9 * i)))},
    {"slerp", "fast_n",
     QC_N(must(qc_fast_slerp_n(n, a.q, a.p, a.eta, a.out, nullptr, nullptr)))},
    {"slerp", "fast_single",
     QC_LOOP(must(qc_fast_slerp(a.q + 4 * i, a.p + 4 * i, a.eta[i], a.out + 4 * i)))},
};
#undef QC_LOOP
#undef QC_N
// Plain C functions without checks (plain_abi.c), called like the qc_ single functions.
extern "C" int qcb_plain_compose(const double q[4], const double p[4], double o[4]);
extern "C" int qcb_plain_rotate(const double q[4], const double v[3], double o[3]);
void plain_abi_compose(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) qcb_plain_compose(a.q + 4 * i, a.p + 4 * i, a.out + 4 * i);
}
void plain_abi_rotate(const Arrays& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) qcb_plain_rotate(a.q + 4 * i, a.v + 3 * i, a.out + 3 * i);
}

// Doubles a streaming copy reads (and writes) per 2 elements to move an operation's bytes.
struct CopyRow {
    const char* op;
    std::size_t doubles_per_2;
};
const CopyRow copy_rows[] = {
    {"compose", 12}, {"rotate", 10}, {"rotate_inverse", 10}, {"to_matrix", 13}};

bool big_size(const std::string& op) {
    return op == "compose" || op == "rotate" || op == "rotate_inverse" || op == "to_matrix";
}

// Runs one contender; `path` forces a quatcalc code path for its duration, `upward` runs it
// with the caller's rounding mode set upward (the entry guard then switches and restores).
void run(benchmark::State& st, Loop f, const char* path, bool upward) {
    const std::size_t n = static_cast<std::size_t>(st.range(0));
    const Arrays a = data(n).a;
    if (path != nullptr && qc_batch_set_dispatch(path) != QC_OK) {
        st.SkipWithError("path not supported");
        return;
    }
    if (upward) std::fesetround(FE_UPWARD);
    g_failed = false;
    for (auto _ : st) {
        f(a, n);
        benchmark::ClobberMemory();
    }
    if (upward) std::fesetround(FE_TONEAREST);
    if (path != nullptr) qc_batch_set_dispatch("auto");
    if (g_failed) st.SkipWithError(qc_last_error_message());
    st.SetItemsProcessed(static_cast<int64_t>(st.iterations()) * static_cast<int64_t>(n));
}
void copy(benchmark::State& st, std::size_t doubles_per_2) {
    const std::size_t n = static_cast<std::size_t>(st.range(0));
    Data& d = data(n);
    for (auto _ : st) {
        qcbench::stream_copy(d.src.data(), d.out.data(), doubles_per_2 * n / 2);
        benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(static_cast<int64_t>(st.iterations()) * static_cast<int64_t>(n));
}

void add(const std::string& name, const std::string& op, Loop f, const char* path = nullptr,
         bool upward = false) {
    auto* b = benchmark::RegisterBenchmark(name.c_str(), run, f, path, upward);
    b->Arg(kSmall)->UseRealTime();
    if (big_size(op)) b->Arg(kBig);
}

void register_all() {
    data(kSmall);  // built before any timing (and outside callgrind's collection in run)
    // String literals: a path name outlives the registration.
    std::vector<const char*> paths;
    for (const char* p : {"avx512", "avx2", "portable"}) {
        int32_t ok = 0;
        if (qc_batch_dispatch_supported(p, &ok) == QC_OK && ok) paths.push_back(p);
    }
    for (const QcRow& r : qc_rows)
        for (const char* p : paths) add(std::string(r.op) + "/" + r.who + "@" + p, r.op, r.run, p);
    // The entry guard's cost when the caller's rounding mode is not the default.
    for (const QcRow& r : qc_rows)
        if (std::string(r.who) == "qc_single" &&
            (std::string(r.op) == "compose" || std::string(r.op) == "expmap" ||
             std::string(r.op) == "logmap"))
            add(std::string(r.op) + "/qc_single_upward", r.op, r.run, nullptr, true);
    auto peers = [](const char* cc, const qcbench::Peer* t, std::size_t count) {
        for (std::size_t i = 0; i < count; ++i)
            add(std::string(t[i].op) + "/" + t[i].who + "-" + cc, t[i].op, t[i].run);
    };
    std::size_t count = 0;
#ifdef QC_BENCH_HAVE_gcc
    const qcbench::Peer* g = qcbench::gcc::peers(&count);
    peers("gcc", g, count);
#endif
#ifdef QC_BENCH_HAVE_clang
    const qcbench::Peer* c = qcbench::clang::peers(&count);
    peers("clang", c, count);
#endif
    add("compose/plain_abi", "compose", plain_abi_compose);
    add("rotate/plain_abi", "rotate", plain_abi_rotate);
    for (const CopyRow& r : copy_rows)
        benchmark::RegisterBenchmark((std::string(r.op) + "/copy").c_str(), copy, r.doubles_per_2)
            ->Arg(kSmall)
            ->Arg(kBig)
            ->UseRealTime();
}
}  // namespace

int main(int argc, char** argv) {
    register_all();
    benchmark::Initialize(&argc, argv);
    benchmark::AddCustomContext("qc_batch_dispatch", qc_batch_dispatch_name());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
