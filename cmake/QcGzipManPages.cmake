# SPDX-License-Identifier: MIT
# Compresses the generated man pages in DIR with GZIP -9n (no name, no time stamp: reproducible),
# as Debian policy wants installed manual pages; man-db reads them and follows their .so links.
#   cmake -DDIR=<man3 directory> -DGZIP=<gzip> -P QcGzipManPages.cmake
file(GLOB pages "${DIR}/*.3")
foreach(page IN LISTS pages)
  execute_process(COMMAND "${GZIP}" -9nf "${page}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gzip failed on ${page}")
  endif()
endforeach()
