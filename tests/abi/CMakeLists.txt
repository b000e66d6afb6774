# SPDX-License-Identifier: MIT
# Packaging and ABI tests: exported names, header rules, C89/C++ compile, installed consumers.
if(QC_LIBRARY_TYPE STREQUAL "SHARED")
  # nm -D of the library = the header's functions = the version script's names.
  add_test(NAME abi_exported_names
    COMMAND ${QC_TOOL} qctools.names check $<TARGET_FILE:quatcalc>)
else()
  # The static archive defines no global symbol but the version script's functions.
  add_test(NAME abi_exported_names
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/static_symbols.sh $<TARGET_FILE:quatcalc> ${QC_VERSION_SCRIPT})
endif()
# Rules of the header a compiler does not check (no function-like macros, allowed types, ...).
add_test(NAME abi_header_lint
  COMMAND ${QC_TOOL} qctools.header lint ${PROJECT_SOURCE_DIR}/include/quatcalc.h)

# One version number: header macros, library, .pc, CMake package, Python package and the
# generated bindings all carry project(VERSION) of CMakeLists.txt.
add_executable(abi_version_print version_print.c)
target_link_libraries(abi_version_print PRIVATE quatcalc)
add_test(NAME abi_version
  COMMAND ${QC_TOOL} qctools.version check ${PROJECT_BINARY_DIR} $<TARGET_FILE:abi_version_print>)

# The header compiles as strict C89 and as C++98 / C++17, warnings as errors.
set(_hdr ${CMAKE_CURRENT_SOURCE_DIR}/header_compile.c)
set(_warn -Wall -Wextra -Werror -pedantic-errors)
add_test(NAME abi_header_c89 COMMAND ${CMAKE_C_COMPILER} -std=c89 ${_warn} -Wstrict-prototypes
  -Wmissing-prototypes -Wdeclaration-after-statement -fsyntax-only -I${PROJECT_SOURCE_DIR}/include -I${PROJECT_BINARY_DIR}/include ${_hdr})
add_test(NAME abi_header_c99 COMMAND ${CMAKE_C_COMPILER} -std=c99 ${_warn} -fsyntax-only
  -I${PROJECT_SOURCE_DIR}/include -I${PROJECT_BINARY_DIR}/include ${_hdr})
foreach(std c++98 c++17)
  string(REPLACE "+" "x" _n ${std})
  add_test(NAME abi_header_${_n} COMMAND ${CMAKE_CXX_COMPILER} -x c++ -std=${std} ${_warn} -Wold-style-cast
    -fsyntax-only -I${PROJECT_SOURCE_DIR}/include -I${PROJECT_BINARY_DIR}/include ${_hdr})
endforeach()

# Install into a temporary prefix, build and run the C and Fortran consumers against it, uninstall.
set(_consumer_flags)
if(QC_SANITIZE)
  set(_consumer_flags -fsanitize=${QC_SANITIZE})
endif()
set(_fc none)
if(TARGET quatcalc_fortran)
  set(_fc ${CMAKE_Fortran_COMPILER})
endif()
add_test(NAME abi_consumers
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumers/run.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_C_COMPILER} ${_fc} ${_consumer_flags})
set_tests_properties(abi_exported_names abi_header_lint abi_version abi_header_c89 abi_header_c99
  abi_header_cxx98 abi_header_cxx17 abi_consumers PROPERTIES LABELS "abi")
set_tests_properties(abi_consumers PROPERTIES TIMEOUT 300 RESOURCE_LOCK build_tree_install)
