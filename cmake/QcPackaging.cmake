# SPDX-License-Identifier: MIT
# CPack: binary packages from the install() components (docs/packaging.md).
#   runtime          -> libquatcalc1          libquatcalc.so.1*
#   fortran_runtime  -> libquatcalc-fortran1  libquatcalc_fortran.so.1* (its own package: the C
#                                             library's users need no Fortran runtime)
#   development      -> libquatcalc-dev       header, .so links, .pc files, CMake package, man
#                                             pages, Fortran module
# `cpack -G DEB` gives the three .deb files, `cpack -G TGZ` one .tar.gz per package. A .deb
# installs into /usr: configure such a build with -DCMAKE_INSTALL_PREFIX=/usr (anything else
# is refused at packaging time, see QcCPackOptions.cmake.in).
set(QC_PACKAGE_MAINTAINER "quatcalc maintainers <maintainers@quatcalc.invalid>" CACHE STRING
  "Maintainer field of the packages (Name <address>)")
set(QC_DEB_RELEASE 1 CACHE STRING "Debian revision of the packages (the -N of 1.0.0-N)")

set(QC_SOVERSION ${PROJECT_VERSION_MAJOR})
set(QC_DEB_VERSION "${PROJECT_VERSION}-${QC_DEB_RELEASE}")
set(QC_PKG_RUNTIME libquatcalc${QC_SOVERSION})
set(QC_PKG_FORTRAN libquatcalc-fortran${QC_SOVERSION})
set(QC_PKG_DEV libquatcalc-dev)

set(CPACK_PACKAGE_NAME quatcalc)
set(CPACK_PACKAGE_VENDOR "The quatcalc authors")
set(CPACK_PACKAGE_CONTACT "${QC_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR "DEB;TGZ")
set(CPACK_SOURCE_GENERATOR "TGZ")
set(CPACK_SOURCE_IGNORE_FILES "/\\\\.git/" "/build[^/]*/" "__pycache__")
set(CPACK_STRIP_FILES ON)
# The install rules run with DESTDIR and the real prefix, so that the .pc files written at
# install time (QcPkgConfig.cmake) name /usr, not the staging directory.
set(CPACK_SET_DESTDIR ON)
set(CPACK_PROJECT_CONFIG_FILE ${PROJECT_BINARY_DIR}/QcCPackOptions.cmake)
set(CPACK_POST_BUILD_SCRIPTS ${PROJECT_SOURCE_DIR}/cmake/QcDebTriggers.cmake)

set(CPACK_COMPONENTS_ALL runtime development)
if(TARGET quatcalc_fortran AND QC_LIBRARY_TYPE STREQUAL "SHARED")
  list(APPEND CPACK_COMPONENTS_ALL fortran_runtime)
endif()
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_ARCHIVE_COMPONENT_INSTALL ON)

# --- Debian --------------------------------------------------------------------------------
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE ${QC_DEB_RELEASE})
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY ">=")
# dpkg-shlibdeps must see libquatcalc.so.1 (which libquatcalc_fortran needs) in the build tree
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${PROJECT_BINARY_DIR})

# Debian's Description: the synopsis line, then the extended text (one per package; CPack's
# CPACK_PACKAGE_DESCRIPTION_SUMMARY stays unset, or it would be put before each).
set(_synopsis "quaternion and SO(3) calculus library with Jacobians")
set(_desc_long
  "quatcalc computes with unit quaternions and rotations: Exp/Log maps, the\n"
  "(+)/(-) operators, SLERP, rotation of vectors, the Jacobian of every\n"
  "operation, angular velocity from samples, integration of body rates and\n"
  "trajectory splines, with batch calls on arrays. A C++17 core behind a stable\n"
  "C ABI.")
string(CONCAT _desc_long ${_desc_long})

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME ${QC_PKG_RUNTIME})
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION libs)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION
  "${_synopsis}\n${_desc_long}\n\nThis package contains the shared library.")

set(CPACK_DEBIAN_FORTRAN_RUNTIME_PACKAGE_NAME ${QC_PKG_FORTRAN})
set(CPACK_DEBIAN_FORTRAN_RUNTIME_PACKAGE_SECTION libs)
set(CPACK_DEBIAN_FORTRAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# dpkg-shlibdeps finds no dependency information for the not yet installed libquatcalc.so.1
set(CPACK_DEBIAN_FORTRAN_RUNTIME_PACKAGE_DEPENDS "${QC_PKG_RUNTIME} (>= ${PROJECT_VERSION})")
set(CPACK_DEBIAN_FORTRAN_RUNTIME_DESCRIPTION
  "${_synopsis} - Fortran binding\n${_desc_long}\n\nThis package contains the shared library of the Fortran binding.")

set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME ${QC_PKG_DEV})
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(_dev_depends "${QC_PKG_RUNTIME} (= ${QC_DEB_VERSION})")
if("fortran_runtime" IN_LIST CPACK_COMPONENTS_ALL)
  string(APPEND _dev_depends ", ${QC_PKG_FORTRAN} (= ${QC_DEB_VERSION})")
endif()
# The compiled module is readable only by compilers of its module format: Debian has such
# packages depend on the virtual gfortran-mod-N (dh_fortran_mod), the compiler first.
if(QC_FORTRAN_MODULE_FORMAT MATCHES "^gfortran-mod-")
  string(REGEX MATCH "^[0-9]+" _gfortran_major "${CMAKE_Fortran_COMPILER_VERSION}")
  string(APPEND _dev_depends ", gfortran-${_gfortran_major} | ${QC_FORTRAN_MODULE_FORMAT}")
endif()
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS "${_dev_depends}")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_RECOMMENDS "pkgconf | pkg-config")
set(CPACK_DEBIAN_DEVELOPMENT_DESCRIPTION
  "${_synopsis} - development files\n${_desc_long}\n\nThis package contains the C header, the pkg-config and CMake files, the manual\npages and the compiled Fortran module.")

foreach(comp runtime fortran_runtime)
  string(TOUPPER ${comp} COMP)
  set(CPACK_DEBIAN_${COMP}_PACKAGE_CONTROL_EXTRA ${PROJECT_SOURCE_DIR}/packaging/deb/triggers)
endforeach()

# --- the symbols file of libquatcalc1 (deb-symbols(5)), from the version script: each symbol
# with the version that first provides it, so that a program using only QUATCALC_1.0 depends
# on libquatcalc1 (>= 1.0.0) and one using a newer node on the version that brought it. A
# released node QUATCALC_X.Y gives X.Y.0; the node in development (newer than
# project(VERSION)) the version being built.
file(STRINGS ${QC_VERSION_SCRIPT} _map)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${QC_VERSION_SCRIPT})
set(_syms "")
set(_node "")
foreach(line IN LISTS _map)
  if(line MATCHES "^(QUATCALC_([0-9]+)\\.([0-9]+)) *{")
    set(_node ${CMAKE_MATCH_1})
    set(_minver "${CMAKE_MATCH_2}.${CMAKE_MATCH_3}.0")
    if(_minver VERSION_GREATER PROJECT_VERSION)
      set(_minver ${PROJECT_VERSION})
    endif()
    string(APPEND _syms " ${_node}@${_node} ${_minver}\n")
  elseif(_node AND line MATCHES "^ *(qc_[a-z0-9_]+) *;")
    string(APPEND _syms " ${CMAKE_MATCH_1}@${_node} ${_minver}\n")
  endif()
endforeach()
if(NOT _syms MATCHES "qc_")
  message(FATAL_ERROR "QcPackaging.cmake: no qc_ symbol read from ${QC_VERSION_SCRIPT}")
endif()
file(WRITE ${PROJECT_BINARY_DIR}/packaging/deb/runtime/symbols
  "libquatcalc.so.${QC_SOVERSION} ${QC_PKG_RUNTIME} #MINVER#\n* Build-Depends-Package: ${QC_PKG_DEV}\n${_syms}")
list(APPEND CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA ${PROJECT_BINARY_DIR}/packaging/deb/runtime/symbols)

# --- per-package copyright and changelog (/usr/share/doc/<package>/), Debian packages only:
# EXCLUDE_FROM_ALL keeps them out of a plain `cmake --install`.
file(STRINGS ${PROJECT_SOURCE_DIR}/LICENSE _lic)
set(QC_LICENSE_TEXT "")
set(QC_COPYRIGHT "")
foreach(line IN LISTS _lic)
  if(line MATCHES "^Copyright \\(c\\) (.*)$")
    set(QC_COPYRIGHT "${CMAKE_MATCH_1}")
  elseif(QC_COPYRIGHT)  # the licence text proper follows the copyright line
    if(line STREQUAL "")
      string(APPEND QC_LICENSE_TEXT " .\n")
    else()
      string(APPEND QC_LICENSE_TEXT " ${line}\n")
    endif()
  endif()
endforeach()
string(REGEX REPLACE "^ \\.\n" "" QC_LICENSE_TEXT "${QC_LICENSE_TEXT}")
string(REGEX REPLACE "\n$" "" QC_LICENSE_TEXT "${QC_LICENSE_TEXT}")

set(_debdoc ${PROJECT_BINARY_DIR}/packaging/deb)
foreach(f copyright changelog)
  file(READ ${PROJECT_SOURCE_DIR}/packaging/deb/${f}.in _t)
  string(REGEX REPLACE "^# SPDX-License-Identifier: [^\n]*\n" "" _t "${_t}") # not part of the format
  string(CONFIGURE "${_t}" _t @ONLY)
  file(WRITE ${_debdoc}/${f} "${_t}")
endforeach()
find_program(QC_GZIP gzip)
if(QC_GZIP)
  execute_process(COMMAND ${QC_GZIP} -9nc changelog WORKING_DIRECTORY ${_debdoc}
    OUTPUT_FILE ${_debdoc}/changelog.Debian.gz)
endif()
set(QC_COMPONENT_OF_quatcalc runtime)
set(QC_COMPONENT_OF_quatcalc_fortran fortran_runtime)
set(QC_PKG_OF_runtime ${QC_PKG_RUNTIME})
set(QC_PKG_OF_fortran_runtime ${QC_PKG_FORTRAN})
set(QC_PKG_OF_development ${QC_PKG_DEV})
foreach(comp IN LISTS CPACK_COMPONENTS_ALL)
  set(_dir ${CMAKE_INSTALL_DATAROOTDIR}/doc/${QC_PKG_OF_${comp}})
  install(FILES ${_debdoc}/copyright DESTINATION ${_dir} COMPONENT ${comp} EXCLUDE_FROM_ALL)
  if(QC_GZIP)
    install(FILES ${_debdoc}/changelog.Debian.gz DESTINATION ${_dir} COMPONENT ${comp} EXCLUDE_FROM_ALL)
  endif()
  # lintian's overrides (what dh_lintian installs), with the reason as their comment
  file(READ ${PROJECT_SOURCE_DIR}/packaging/deb/lintian-overrides.in _t)
  string(REGEX REPLACE "^# SPDX-License-Identifier: [^\n]*\n" "" _t "${_t}")
  string(REGEX REPLACE "\n([a-z])" "\n${QC_PKG_OF_${comp}}: \\1" _t "${_t}")
  file(WRITE ${_debdoc}/${comp}/lintian/${QC_PKG_OF_${comp}} "${_t}")
  install(FILES ${_debdoc}/${comp}/lintian/${QC_PKG_OF_${comp}} DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/lintian/overrides
    COMPONENT ${comp} EXCLUDE_FROM_ALL)
endforeach()

# --- stripped as Debian's dh_strip does: CPACK_STRIP_FILES runs a plain strip, which keeps
# the .comment (compiler version) and .note sections lintian reports.
if(QC_LIBRARY_TYPE STREQUAL "SHARED" AND CMAKE_STRIP)
  set(_libs quatcalc)
  if(TARGET quatcalc_fortran)
    list(APPEND _libs quatcalc_fortran)
  endif()
  if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
    set(_dir "${CMAKE_INSTALL_LIBDIR}")
  else()
    set(_dir "\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
  endif()
  foreach(lib IN LISTS _libs)
    install(CODE "
      set(_f \"\$ENV{DESTDIR}${_dir}/$<TARGET_FILE_NAME:${lib}>\")
      if(CMAKE_INSTALL_DO_STRIP AND EXISTS \"\${_f}\")
        execute_process(COMMAND \"${CMAKE_STRIP}\" --remove-section=.comment --remove-section=.note
          --strip-unneeded \"\${_f}\" RESULT_VARIABLE _rc)
        if(NOT _rc EQUAL 0)
          message(FATAL_ERROR \"strip \${_f} failed\")
        endif()
      endif()
    " COMPONENT ${QC_COMPONENT_OF_${lib}})
  endforeach()
endif()

# --- archives: one per package, named like it
foreach(comp IN LISTS CPACK_COMPONENTS_ALL)
  string(TOUPPER ${comp} COMP)
  set(CPACK_ARCHIVE_${COMP}_FILE_NAME "${QC_PKG_OF_${comp}}-${QC_DEB_VERSION}-${CMAKE_SYSTEM_PROCESSOR}")
endforeach()

configure_file(${PROJECT_SOURCE_DIR}/cmake/QcCPackOptions.cmake.in ${PROJECT_BINARY_DIR}/QcCPackOptions.cmake @ONLY)
include(CPack)
