# SPDX-License-Identifier: MIT
# Rules of the source tree that no other test sees.

# Every area has one name in all its homes (tools/qctools/layout.py).
add_test(NAME layout_areas COMMAND ${QC_TOOL} qctools.layout)
set_tests_properties(layout_areas PROPERTIES LABELS "layout")

# The two ISA units at -O0 with their instruction-set flags (read from the library's own
# source properties), and a test that they share no weak function (weak_symbols.sh). Not in the
# sanitizer builds: the same sources, two more instrumented compilations, nothing new to see.
set(qc_isa_units ${PROJECT_SOURCE_DIR}/src/batch/kernels_avx2.cpp
                 ${PROJECT_SOURCE_DIR}/src/batch/kernels_avx512.cpp)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64" AND NOT CMAKE_VERSION VERSION_LESS 3.18
   AND NOT QC_SANITIZE)
  add_library(qc_isa_o0 OBJECT ${qc_isa_units})
  foreach(src IN LISTS qc_isa_units)
    get_source_file_property(opts ${src} DIRECTORY ${PROJECT_SOURCE_DIR} COMPILE_OPTIONS)
    set_source_files_properties(${src} TARGET_DIRECTORY qc_isa_o0 PROPERTIES COMPILE_OPTIONS "${opts};-O0")
  endforeach()
  target_include_directories(qc_isa_o0 PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_compile_options(qc_isa_o0 PRIVATE -ffp-contract=off)
  add_test(NAME isa_weak_symbols
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/weak_symbols.sh $<TARGET_OBJECTS:qc_isa_o0>)
  set_tests_properties(isa_weak_symbols PROPERTIES LABELS "layout")
endif()

# The sources are formatted (.clang-format at the root).
find_program(QC_CLANG_FORMAT NAMES clang-format-14 clang-format)
file(GLOB qc_format_files CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/*/*.cpp ${PROJECT_SOURCE_DIR}/src/*/*.hpp)
add_test(NAME clang_format COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${QC_CLANG_FORMAT}
  "-DFILES=${qc_format_files}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
set_tests_properties(clang_format PROPERTIES LABELS "layout")
