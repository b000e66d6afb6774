# SPDX-License-Identifier: MIT
# Tests are written against the C header only (include/quatcalc.h) and linked to the shared
# library exactly as a user would link it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CHECK REQUIRED IMPORTED_TARGET check)

# qc_add_check_test(<name> <source>... [LIBS <lib>...]): a Check suite registered in CTest.
function(qc_add_check_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  target_link_libraries(${name} PRIVATE quatcalc PkgConfig::CHECK m ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "c")
  if(ARG_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT})
  endif()
endfunction()

# qc_api_table(<var>): the table of every header function (qctools.api_table), generated
# at build time into the calling folder's build directory; <var> receives its path. The sweep,
# fault-injection, concurrency and fuzz programs all run over it.
if(NOT QC_TOOL)
  message(FATAL_ERROR "quatcalc: the tests need python3 (tools/qctools)")
endif()
file(GLOB QC_TOOL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/qctools/*.py)
function(qc_api_table var)
  set(tbl ${CMAKE_CURRENT_BINARY_DIR}/qa_table.c)
  add_custom_command(OUTPUT ${tbl}
    COMMAND ${QC_TOOL} qctools.api_table ${PROJECT_SOURCE_DIR}/include/quatcalc.h ${tbl}
    DEPENDS ${PROJECT_SOURCE_DIR}/include/quatcalc.h
            ${QC_TOOL_SOURCES}
    COMMENT "Generating the API table from quatcalc.h" VERBATIM)
  set(${var} ${tbl} PARENT_SCOPE)
endfunction()

# One folder per area; each has its own CMakeLists.txt.
file(GLOB QC_TEST_AREAS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area IN LISTS QC_TEST_AREAS)
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
