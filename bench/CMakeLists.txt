# SPDX-License-Identifier: MIT
# Benchmarks: one Google Benchmark binary with every baseline side by side.
# Built with -DQC_BUILD_BENCH=ON (CI builds it, does not run it); bench/run.sh runs it.
find_package(benchmark REQUIRED)

# The Eigen baseline alone is compiled -O3 -march=native (the best case for Eigen); the
# library itself stays baseline x86-64 with run-time dispatch.
add_library(qc_bench_eigen OBJECT eigen_baseline.cpp)
target_link_libraries(qc_bench_eigen PRIVATE Eigen3::Eigen)
target_compile_options(qc_bench_eigen PRIVATE -O3 -march=native)
target_compile_definitions(qc_bench_eigen PRIVATE EIGEN_NO_DEBUG)

add_executable(qc_bench bench_main.cpp $<TARGET_OBJECTS:qc_bench_eigen>)
target_link_libraries(qc_bench PRIVATE quatcalc benchmark::benchmark)
target_compile_options(qc_bench PRIVATE -O3)
