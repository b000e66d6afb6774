# SPDX-License-Identifier: MIT
# The manual, when doxygen is found: HTML (the header's groups and the docs/ pages) and the
# section-3 man pages (one per group; every function, macro and type links to its group's, so
# `man qc_boxplus` works once installed). Built with the library (target docs); a Doxygen
# warning fails it (FAIL_ON_WARNINGS). The plain build needs neither doxygen nor python.
option(QC_BUILD_DOCS "Build the HTML manual and the man pages when doxygen is found" ON)
find_package(Doxygen QUIET)
if(NOT QC_BUILD_DOCS OR NOT DOXYGEN_FOUND OR NOT QC_TOOL)
  message(STATUS "quatcalc: doxygen (or python3) not found: no manual, no man pages")
  return()
endif()
list(JOIN QC_TOOL " " QC_DOXY_FILTER)
set(QC_DOXY_FILTER "${QC_DOXY_FILTER} qctools.doxyfilter")
file(GLOB QC_DOC_PAGE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.md)
list(JOIN QC_DOC_PAGE_FILES " " QC_DOC_PAGES)
# formulas of the pages: a local MathJax (Debian's libjs-mathjax) when there is one
find_path(QC_MATHJAX_DIR MathJax.js PATHS /usr/share/javascript/mathjax NO_DEFAULT_PATH)
if(QC_MATHJAX_DIR)
  set(QC_MATHJAX ${QC_MATHJAX_DIR})
else()
  set(QC_MATHJAX https://cdn.jsdelivr.net/npm/mathjax@2)
endif()
find_program(QC_GZIP gzip REQUIRED)
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
set(QC_DOXYFILE ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile PARENT_SCOPE)

file(GLOB QC_TOOL_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/qctools/*.py)
set(_stamp ${CMAKE_CURRENT_BINARY_DIR}/doxygen.stamp)
add_custom_command(OUTPUT ${_stamp}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/html ${CMAKE_CURRENT_BINARY_DIR}/man
  COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_BINARY_DIR}/man/man3 -DGZIP=${QC_GZIP}
          -P ${PROJECT_SOURCE_DIR}/cmake/QcGzipManPages.cmake
  COMMAND ${CMAKE_COMMAND} -E touch ${_stamp}
  DEPENDS ${PROJECT_SOURCE_DIR}/include/quatcalc.h ${PROJECT_BINARY_DIR}/include/quatcalc_version.h
          ${QC_DOC_PAGE_FILES} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile ${QC_TOOL_FILES}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Doxygen: the manual (docs/html/index.html) and the man pages (docs/man/man3)"
  VERBATIM)
add_custom_target(docs ALL DEPENDS ${_stamp})

# The man pages of the API: the groups (quatcalc_*.3), the header files and the links of every
# function, macro and type (qc_*.3, QC_*.3), compressed; the docs/ pages stay HTML only.
install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/man/man3/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man3
  COMPONENT development
  FILES_MATCHING PATTERN "quatcalc*.3.gz" PATTERN "qc_*.3.gz" PATTERN "QC_*.3.gz")
