// SPDX-License-Identifier: MIT
// Side-by-side benchmarks (one binary, one run): Eigen loops (-O3 -march=native),
// the batch calls qc_*_n on the active dispatch path, single-element qc_* calls in a loop,
// and a STREAM-like copy for the memory bandwidth. Every benchmark reports items = elements;
// bench/run.sh turns the JSON into ns per element and ratios.
#include <benchmark/benchmark.h>

#include <cfenv>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "baseline.hpp"
#include "quatcalc.h"

namespace {

struct Data {
    std::vector<double> q, p, v, eta, out;  // out: room for n matrices
    explicit Data(std::size_t n) : q(4 * n), p(4 * n), v(3 * n), eta(n), out(9 * n) {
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
    }
};

// One data set per size, built outside the timed region.
Data& data(std::size_t n) {
    static Data small(1000), big(1000000);
    return n == 1000 ? small : big;
}

void finish(benchmark::State& st, std::size_t n) {
    st.SetItemsProcessed(static_cast<int64_t>(st.iterations()) * static_cast<int64_t>(n));
}
void must(qc_status s, benchmark::State& st) {
    if (s != QC_OK) st.SkipWithError(qc_last_error_message());
}

// ---- compose ----
void BM_compose_eigen(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        qcbench::eigen_compose(d.q.data(), d.p.data(), d.out.data(), n);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_compose_plain(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        qcbench::plain_compose(d.q.data(), d.p.data(), d.out.data(), n);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_compose_qc_n(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        must(qc_compose_n(n, d.q.data(), d.p.data(), d.out.data(), nullptr, nullptr), st);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_compose_qc_single(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        for (std::size_t i = 0; i < n; ++i) qc_compose(&d.q[4 * i], &d.p[4 * i], &d.out[4 * i]);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}

// ---- rotate ----
void BM_rotate_eigen(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        qcbench::eigen_rotate(d.q.data(), d.v.data(), d.out.data(), n);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_rotate_plain(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        qcbench::plain_rotate(d.q.data(), d.v.data(), d.out.data(), n);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_rotate_qc_n(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        must(qc_rotate_n(n, d.q.data(), d.v.data(), d.out.data(), nullptr, nullptr), st);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_rotate_qc_1n(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        must(qc_rotate_1n(n, d.q.data(), d.v.data(), d.out.data(), nullptr, nullptr), st);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_rotate_qc_single(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        for (std::size_t i = 0; i < n; ++i) qc_rotate(&d.q[4 * i], &d.v[3 * i], &d.out[3 * i]);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}

// ---- expmap / logmap / slerp / boxplus / boxminus / to_matrix ----
void BM_expmap_eigen(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        qcbench::eigen_expmap(d.v.data(), d.out.data(), n);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_expmap_qc_n(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        must(qc_expmap_n(n, d.v.data(), d.out.data(), nullptr, nullptr), st);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_logmap_eigen(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        qcbench::eigen_logmap(d.q.data(), d.out.data(), n);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_logmap_qc_n(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        must(qc_logmap_n(n, d.q.data(), d.out.data(), nullptr, nullptr), st);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_slerp_eigen(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        qcbench::eigen_slerp(d.q.data(), d.p.data(), d.eta.data(), d.out.data(), n);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_slerp_qc_n(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        must(qc_slerp_n(n, d.q.data(), d.p.data(), d.eta.data(), d.out.data(), nullptr, nullptr),
             st);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_boxplus_eigen(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        qcbench::eigen_boxplus(d.q.data(), d.v.data(), d.out.data(), n);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_boxplus_qc_n(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        must(qc_boxplus_n(n, d.q.data(), d.v.data(), d.out.data(), nullptr, nullptr), st);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_boxminus_eigen(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        qcbench::eigen_boxminus(d.q.data(), d.p.data(), d.out.data(), n);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_boxminus_qc_n(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        must(qc_boxminus_n(n, d.q.data(), d.p.data(), d.out.data(), nullptr, nullptr), st);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_to_matrix_eigen(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        qcbench::eigen_to_matrix(d.q.data(), d.out.data(), n);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}
void BM_to_matrix_qc_n(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        must(qc_to_matrix_n(n, d.q.data(), d.out.data(), nullptr, nullptr), st);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}

// ---- bandwidth: copy of n quaternions (32 bytes read + 32 written per element) ----
void BM_copy_stream(benchmark::State& st) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    for (auto _ : st) {
        qcbench::stream_copy(d.q.data(), d.out.data(), 4 * n);
        benchmark::ClobberMemory();
    }
    finish(st, n);
}

}  // namespace

// Single calls in the caller's environment: the entry guard reads MXCSR (default
// environment), or switches to it and back (mode = FE_UPWARD: results then differ only on a
// library without the guard). n = 1000 (in cache).
void single_calls(benchmark::State& st, int mode, int fn) {
    const std::size_t n = st.range(0);
    Data& d = data(n);
    std::fesetround(mode);
    for (auto _ : st) {
        for (std::size_t i = 0; i < n; ++i) {
            if (fn == 0) qc_expmap(&d.v[3 * i], &d.out[4 * i]);
            if (fn == 1) qc_logmap(&d.q[4 * i], &d.out[3 * i]);
            if (fn == 2) qc_compose(&d.q[4 * i], &d.p[4 * i], &d.out[4 * i]);
        }
        benchmark::ClobberMemory();
    }
    std::fesetround(FE_TONEAREST);
    finish(st, n);
}
void BM_expmap_qc_single(benchmark::State& st) { single_calls(st, FE_TONEAREST, 0); }
void BM_expmap_qc_single_upward(benchmark::State& st) { single_calls(st, FE_UPWARD, 0); }
void BM_logmap_qc_single(benchmark::State& st) { single_calls(st, FE_TONEAREST, 1); }
void BM_logmap_qc_single_upward(benchmark::State& st) { single_calls(st, FE_UPWARD, 1); }
void BM_compose_qc_single_upward(benchmark::State& st) { single_calls(st, FE_UPWARD, 2); }

#define QC_SIZES ->Arg(1000)->Arg(1000000)->UseRealTime()
BENCHMARK(BM_copy_stream) QC_SIZES;
BENCHMARK(BM_compose_eigen) QC_SIZES;
BENCHMARK(BM_compose_plain) QC_SIZES;
BENCHMARK(BM_compose_qc_n) QC_SIZES;
BENCHMARK(BM_compose_qc_single) QC_SIZES;
BENCHMARK(BM_rotate_eigen) QC_SIZES;
BENCHMARK(BM_rotate_plain) QC_SIZES;
BENCHMARK(BM_rotate_qc_n) QC_SIZES;
BENCHMARK(BM_rotate_qc_1n) QC_SIZES;
BENCHMARK(BM_rotate_qc_single) QC_SIZES;
BENCHMARK(BM_expmap_eigen) QC_SIZES;
BENCHMARK(BM_expmap_qc_n) QC_SIZES;
BENCHMARK(BM_logmap_eigen) QC_SIZES;
BENCHMARK(BM_logmap_qc_n) QC_SIZES;
BENCHMARK(BM_slerp_eigen) QC_SIZES;
BENCHMARK(BM_slerp_qc_n) QC_SIZES;
BENCHMARK(BM_boxplus_eigen) QC_SIZES;
BENCHMARK(BM_boxplus_qc_n) QC_SIZES;
BENCHMARK(BM_boxminus_eigen) QC_SIZES;
BENCHMARK(BM_boxminus_qc_n) QC_SIZES;
BENCHMARK(BM_to_matrix_eigen) QC_SIZES;
BENCHMARK(BM_to_matrix_qc_n) QC_SIZES;
BENCHMARK(BM_expmap_qc_single)->Arg(1000)->UseRealTime();
BENCHMARK(BM_expmap_qc_single_upward)->Arg(1000)->UseRealTime();
BENCHMARK(BM_logmap_qc_single)->Arg(1000)->UseRealTime();
BENCHMARK(BM_logmap_qc_single_upward)->Arg(1000)->UseRealTime();
BENCHMARK(BM_compose_qc_single_upward)->Arg(1000)->UseRealTime();

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::AddCustomContext("qc_batch_dispatch", qc_batch_dispatch_name());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
