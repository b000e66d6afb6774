# SPDX-License-Identifier: MIT
# The manual: its links and references stay inside the repository (docs_references), the
# project tools check what they claim to check (tools_selftest), and the installed man pages
# cover every function of the header (docs_man_pages, when the manual is built).
add_test(NAME docs_references COMMAND ${QC_TOOL} qctools.refcheck)
add_test(NAME tools_selftest COMMAND ${QC_TOOL} qctools.selftest)
set_tests_properties(docs_references tools_selftest PROPERTIES LABELS docs)
if(TARGET docs)
  add_test(NAME docs_man_pages
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/man_pages.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  # abi_consumers installs from the same build tree (and rewrites its install manifests)
  set_tests_properties(docs_man_pages PROPERTIES LABELS docs TIMEOUT 120 RESOURCE_LOCK build_tree_install)
endif()
