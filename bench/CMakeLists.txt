# SPDX-License-Identifier: MIT
# Benchmarks: one Google Benchmark binary with quatcalc and every peer side by side.
# Built with -DQC_BUILD_BENCH=ON; bench/run.sh runs it. The peers (peers.cpp) are compiled
# -O3 -march=native twice, by the C++ compiler (GCC) and by Clang (QC_BENCH_CLANG), and both
# objects are linked into the binary; Sophus and manif join when -DQC_BENCH_PEERS_DIR names a
# folder holding sophus/ and manif/. The library itself stays baseline x86-64 with run-time
# dispatch.
find_package(benchmark REQUIRED)
find_program(QC_BENCH_CLANG NAMES clang++-14 clang++ DOC "Clang for the second peer object")
set(QC_BENCH_PEERS_DIR "" CACHE PATH "Folder with sophus/ and manif/ (optional)")

# One flag list for both compilers; -D<namespace>=... gives each object its own Eigen,
# Sophus and manif (no inline function shared between the GCC and the Clang object).
set(peer_flags -std=c++17 -O3 -march=native -DNDEBUG -DEIGEN_NO_DEBUG)
get_target_property(eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
foreach(dir IN LISTS eigen_inc)
  list(APPEND peer_flags -I${dir})
endforeach()
if(QC_BENCH_PEERS_DIR)
  if(EXISTS ${QC_BENCH_PEERS_DIR}/sophus/sophus/so3.hpp)
    list(APPEND peer_flags -DQC_HAVE_SOPHUS -DSOPHUS_USE_BASIC_LOGGING
         -I${QC_BENCH_PEERS_DIR}/sophus)
  else()
    message(WARNING "QC_BENCH_PEERS_DIR: no sophus/sophus/so3.hpp, Sophus skipped")
  endif()
  if(EXISTS ${QC_BENCH_PEERS_DIR}/manif/include/manif/SO3.h)
    list(APPEND peer_flags -DQC_HAVE_MANIF -I${QC_BENCH_PEERS_DIR}/manif/include
         -I${QC_BENCH_PEERS_DIR}/manif/external/tl)
  else()
    message(WARNING "QC_BENCH_PEERS_DIR: no manif/include/manif/SO3.h, manif skipped")
  endif()
endif()
function(peer_flags_for cc out)
  set(${out} ${peer_flags} -DQC_PEER_NS=${cc} -DEigen=qcpeer_${cc}_Eigen
      -DSophus=qcpeer_${cc}_Sophus -Dmanif=qcpeer_${cc}_manif PARENT_SCOPE)
endfunction()

set(peer_objects)
foreach(cc gcc clang)
  set(obj ${CMAKE_CURRENT_BINARY_DIR}/peers_${cc}.o)
  peer_flags_for(${cc} flags)
  if(cc STREQUAL "gcc")
    set(compiler ${CMAKE_CXX_COMPILER})
    list(APPEND flags -DQC_PEER_DEFINES_COPY)
  elseif(QC_BENCH_CLANG)
    set(compiler ${QC_BENCH_CLANG})
  else()
    message(WARNING "no clang++: the Clang peers are left out of the benchmark")
    continue()
  endif()
  add_custom_command(OUTPUT ${obj}
    COMMAND ${compiler} ${flags} -c ${CMAKE_CURRENT_SOURCE_DIR}/peers.cpp -o ${obj}
    DEPENDS peers.cpp peers.hpp
    COMMENT "peers.cpp with ${cc}" VERBATIM)
  list(APPEND peer_objects ${obj})
  list(APPEND peer_defs QC_BENCH_HAVE_${cc})
endforeach()

add_executable(qc_bench bench_main.cpp plain_abi.c ${peer_objects})
set_source_files_properties(plain_abi.c PROPERTIES COMPILE_OPTIONS "-O3;-march=native;-ffp-contract=fast")
set_source_files_properties(${peer_objects} PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)
target_link_libraries(qc_bench PRIVATE quatcalc benchmark::benchmark)
target_compile_definitions(qc_bench PRIVATE ${peer_defs})
target_compile_options(qc_bench PRIVATE -O3)
