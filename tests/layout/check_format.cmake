# SPDX-License-Identifier: MIT
# cmake -DCLANG_FORMAT=... -DFILES="a;b;..." -P check_format.cmake: fails unless clang-format 14
# finds every file formatted.
if(NOT CLANG_FORMAT)
  message(FATAL_ERROR "clang-format not found (scripts/install-deps.sh test installs it)")
endif()
execute_process(COMMAND ${CLANG_FORMAT} --version OUTPUT_VARIABLE version)
if(NOT version MATCHES "version 14\\.")
  message(FATAL_ERROR "the style is clang-format 14's; found: ${version}")
endif()
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${FILES} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "files above are not formatted: clang-format -i FILE")
endif()
list(LENGTH FILES n)
message(STATUS "${n} files formatted")
