# Bad-input sweep over every function of the header, from a table generated at build time.
find_program(QC_PYTHON3 NAMES python3 REQUIRED)
set(_tbl ${CMAKE_CURRENT_BINARY_DIR}/qa_table.c)
add_custom_command(OUTPUT ${_tbl}
  COMMAND ${QC_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/gen_api_table.py
          ${PROJECT_SOURCE_DIR}/include/quatcalc.h ${PROJECT_SOURCE_DIR}/tests/common/api_roles.txt ${_tbl}
  DEPENDS ${PROJECT_SOURCE_DIR}/include/quatcalc.h ${PROJECT_SOURCE_DIR}/tests/common/api_roles.txt
          ${PROJECT_SOURCE_DIR}/scripts/gen_api_table.py ${PROJECT_SOURCE_DIR}/scripts/qcheader.py
  COMMENT "Generating the API table from quatcalc.h" VERBATIM)
qc_add_check_test(test_sweep test_sweep.c ${_tbl})
