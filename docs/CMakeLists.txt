# SPDX-License-Identifier: MIT
# Doxygen HTML of the C API from the header's comments (qctools.doxyfilter turns the
# header's plain /* */ comments into doc comments). Undocumented API fails the build
# (FAIL_ON_WARNINGS). Target: cmake --build <dir> --target docs -> <dir>/docs/html/index.html
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND AND QC_TOOL)
  list(JOIN QC_TOOL " " QC_DOXY_FILTER)
  set(QC_DOXY_FILTER "${QC_DOXY_FILTER} qctools.doxyfilter")
  configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(docs
    COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    COMMENT "Doxygen HTML of include/quatcalc.h -> ${CMAKE_CURRENT_BINARY_DIR}/html"
    VERBATIM)
  set(QC_DOXYFILE ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile PARENT_SCOPE)
else()
  message(STATUS "quatcalc: doxygen not found, no 'docs' target")
endif()
