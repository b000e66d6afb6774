# Many threads on every function and on shared trajectory handles (ThreadSanitizer in CI).
find_package(Threads REQUIRED)
find_program(QC_PYTHON3 NAMES python3 REQUIRED)
set(_tbl ${CMAKE_CURRENT_BINARY_DIR}/qa_table.c)
add_custom_command(OUTPUT ${_tbl}
  COMMAND ${QC_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/gen_api_table.py
          ${PROJECT_SOURCE_DIR}/include/quatcalc.h ${PROJECT_SOURCE_DIR}/tests/common/api_roles.txt ${_tbl}
  DEPENDS ${PROJECT_SOURCE_DIR}/include/quatcalc.h ${PROJECT_SOURCE_DIR}/tests/common/api_roles.txt
          ${PROJECT_SOURCE_DIR}/scripts/gen_api_table.py ${PROJECT_SOURCE_DIR}/scripts/qcheader.py
  COMMENT "Generating the API table from quatcalc.h" VERBATIM)
add_executable(test_concurrency test_concurrency.c ${_tbl})
target_include_directories(test_concurrency PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_link_libraries(test_concurrency PRIVATE quatcalc Threads::Threads m)
target_compile_options(test_concurrency PRIVATE -Wall -Wextra)
add_test(NAME test_concurrency COMMAND test_concurrency)
set_tests_properties(test_concurrency PROPERTIES LABELS "c;concurrency" TIMEOUT 300)
