# SPDX-License-Identifier: MIT
# Fuzz harnesses (fuzz_scalar, fuzz_batch, fuzz_trajectory) over the generated API table.
#  - every build: replay executables run the committed corpus plus fixed-seed random inputs as
#    CTest tests (fuzz_replay_*), so the normal, ASan and valgrind suites cover them too;
#  - -DQC_FUZZ=ON with clang: libFuzzer binaries (scripts/ci-fuzz.sh), linked with a static,
#    instrumented copy of the library (-fsanitize=fuzzer-no-link,address,undefined).
option(QC_FUZZ "Build the libFuzzer harnesses (clang)" OFF)
qc_api_table(_tbl)
set(QC_FUZZ_HARNESSES scalar batch trajectory)

foreach(h IN LISTS QC_FUZZ_HARNESSES)
  add_executable(fuzz_${h}_replay fuzz_${h}.c replay_main.c ${_tbl})
  target_include_directories(fuzz_${h}_replay PRIVATE ${PROJECT_SOURCE_DIR}/tests/common ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${h}_replay PRIVATE quatcalc m)
  add_test(NAME fuzz_replay_${h} COMMAND fuzz_${h}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h} --random 3000)
  set_tests_properties(fuzz_replay_${h} PROPERTIES LABELS "c;fuzz" TIMEOUT 300)
endforeach()

if(QC_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang" OR NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "QC_FUZZ needs clang (CC=clang-14 CXX=clang++-14)")
  endif()
  set(_san -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # the library's sources again, as a static instrumented library (a shared one would need
  # clang's shared sanitizer runtime); same definitions, options and per-file ISA flags
  add_library(quatcalc_fuzzlib STATIC ${QC_SOURCES})
  target_include_directories(quatcalc_fuzzlib PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include)
  target_link_libraries(quatcalc_fuzzlib PRIVATE Eigen3::Eigen)
  target_compile_definitions(quatcalc_fuzzlib PRIVATE QC_BUILDING_LIBRARY EIGEN_NO_DEBUG EIGEN_MPL2_ONLY)
  target_compile_options(quatcalc_fuzzlib PRIVATE -fno-math-errno -ffp-contract=off ${_san})
  qc_set_isa_flags(${QC_SOURCES})
  foreach(h IN LISTS QC_FUZZ_HARNESSES)
    add_executable(fuzz_${h} fuzz_${h}.c ${_tbl})
    target_include_directories(fuzz_${h} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(fuzz_${h} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer,address,undefined)
    # whole archive: the table's references are weak and would not pull members in
    target_link_libraries(fuzz_${h} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,quatcalc_fuzzlib>" m)
    set_target_properties(fuzz_${h} PROPERTIES LINKER_LANGUAGE CXX)
  endforeach()
  add_custom_target(fuzzers DEPENDS fuzz_scalar fuzz_batch fuzz_trajectory)
endif()
