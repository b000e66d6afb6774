# SPDX-License-Identifier: MIT
# Fortran binding tests: one program per area (values derived by hand or from identities, error
# statuses) and a sweep generated from the header (every wrapper's error path). Each prints
# "<area>: N passed, N failed".
if(NOT QC_HAVE_FORTRAN OR NOT TARGET quatcalc_fortran)
  return()
endif()
add_library(qc_fortran_checks STATIC checks.f90)
set_target_properties(qc_fortran_checks PROPERTIES
  Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/mod)
target_include_directories(qc_fortran_checks PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/mod)

set(QC_F_TESTS)
file(GLOB QC_F_AREA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.f90)
list(APPEND QC_F_TESTS ${QC_F_AREA_TESTS})
if(QC_TOOL)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_sweep.f90
    COMMAND ${QC_TOOL} qctools.fortran_sweep ${CMAKE_CURRENT_BINARY_DIR}/test_sweep.f90
    DEPENDS ${PROJECT_SOURCE_DIR}/include/quatcalc.h ${QC_TOOL_SOURCES}
    COMMENT "Fortran NaN sweep over every wrapper")
  list(APPEND QC_F_TESTS ${CMAKE_CURRENT_BINARY_DIR}/test_sweep.f90)
endif()
foreach(src IN LISTS QC_F_TESTS)
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "^test_" "fortran_" tname ${name})
  add_executable(${tname} ${src})
  set_target_properties(${tname} PROPERTIES
    Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/mod_${tname})
  target_link_libraries(${tname} PRIVATE quatcalc_fortran qc_fortran_checks)
  add_test(NAME ${tname} COMMAND ${tname})
  set_tests_properties(${tname} PROPERTIES LABELS fortran TIMEOUT 60)
endforeach()

# The errmsg= example of docs/fortran.md, compiled against the module and run
if(QC_TOOL)
  set(_snip ${CMAKE_CURRENT_BINARY_DIR}/doc_errmsg.f90)
  add_custom_command(OUTPUT ${_snip}
    COMMAND ${QC_TOOL} qctools.snippets ${PROJECT_SOURCE_DIR}/docs/fortran.md errmsg ${_snip}
    DEPENDS ${PROJECT_SOURCE_DIR}/docs/fortran.md ${PROJECT_SOURCE_DIR}/tools/qctools/snippets.py
    COMMENT "The errmsg= example of docs/fortran.md")
  add_executable(fortran_doc_errmsg ${_snip})
  set_target_properties(fortran_doc_errmsg PROPERTIES
    Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/mod_fortran_doc_errmsg)
  target_link_libraries(fortran_doc_errmsg PRIVATE quatcalc_fortran)
  add_test(NAME fortran_doc_errmsg COMMAND fortran_doc_errmsg)
  set_tests_properties(fortran_doc_errmsg PROPERTIES LABELS "fortran;docs" TIMEOUT 60
    PASS_REGULAR_EXPRESSION "qc_logmap: argument 'q'")
endif()

# The Fortran versions of the examples run (smoke tests)
foreach(ex demo calculus_jacobians time_integration)
  if(TARGET ${ex}_f)
    add_test(NAME fortran_example_${ex} COMMAND ${ex}_f)
    set_tests_properties(fortran_example_${ex} PROPERTIES LABELS "fortran;examples" TIMEOUT 60)
  endif()
endforeach()
