# SPDX-License-Identifier: MIT
# Many threads on every function and on shared trajectory handles (ThreadSanitizer in CI).
find_package(Threads REQUIRED)
qc_api_table(_tbl)
add_executable(test_concurrency test_concurrency.c ${_tbl})
target_include_directories(test_concurrency PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_link_libraries(test_concurrency PRIVATE quatcalc Threads::Threads m)
target_compile_options(test_concurrency PRIVATE -Wall -Wextra)
add_test(NAME test_concurrency COMMAND test_concurrency)
set_tests_properties(test_concurrency PROPERTIES LABELS "c;concurrency" TIMEOUT 300)
