# SPDX-License-Identifier: MIT
# Bindings: the Fortran module (when a Fortran compiler was found) and the documentation target.
# The Python package (bindings/python) is pure Python: nothing to build; its tests are in
# tests/python. qctools.genbindings (tools/) regenerates the thin layers from the header.

if(QC_HAVE_FORTRAN)
  # libquatcalc_fortran: module quatcalc (bind(c) interfaces + idiomatic wrappers) over libquatcalc
  add_library(quatcalc_fortran ${QC_LIBRARY_TYPE} fortran/quatcalc.f90)
  add_library(quatcalc::quatcalc_fortran ALIAS quatcalc_fortran)
  set(QC_FORTRAN_MODDIR ${CMAKE_CURRENT_BINARY_DIR}/fortran/mod)
  include(${PROJECT_SOURCE_DIR}/cmake/QcFortranModDir.cmake)
  qc_fortran_module_dir(QC_FORTRAN_MODDIR_INSTALL)
  set_target_properties(quatcalc_fortran PROPERTIES
    Fortran_MODULE_DIRECTORY ${QC_FORTRAN_MODDIR}
    POSITION_INDEPENDENT_CODE ON
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR})
  # An installed libquatcalc_fortran.so.1 finds libquatcalc.so.1 beside it ($ORIGIN), unless
  # both live in a directory the loader searches anyway (/usr/lib/<triplet> of a package,
  # where a RUNPATH is only a liability).
  if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
    set(_libdir "${CMAKE_INSTALL_LIBDIR}")
  else()
    set(_libdir "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
  endif()
  set(_sysdirs ${CMAKE_PLATFORM_IMPLICIT_LINK_DIRECTORIES} ${CMAKE_C_IMPLICIT_LINK_DIRECTORIES})
  if(NOT _libdir IN_LIST _sysdirs)
    set_target_properties(quatcalc_fortran PROPERTIES INSTALL_RPATH "$ORIGIN")
  endif()
  target_include_directories(quatcalc_fortran PUBLIC
    $<BUILD_INTERFACE:${QC_FORTRAN_MODDIR}>
    $<INSTALL_INTERFACE:${QC_FORTRAN_MODDIR_INSTALL}>)
  target_link_libraries(quatcalc_fortran PUBLIC quatcalc)
  if(QC_LIBRARY_TYPE STREQUAL "SHARED")
    target_link_options(quatcalc_fortran PRIVATE "-Wl,--no-undefined" "-Wl,-z,relro,-z,now")
  else()
    qc_runtime_libraries(QC_FORTRAN_RUNTIME_LIBS Fortran)
    target_link_libraries(quatcalc_fortran PRIVATE ${QC_FORTRAN_RUNTIME_LIBS})
  endif()
  # gfortran's -Wuninitialized misfires on allocatable temporaries; keep the rest
  target_compile_options(quatcalc_fortran PRIVATE
    $<$<Fortran_COMPILER_ID:GNU>:-Wall -Wno-uninitialized -Wno-maybe-uninitialized -std=f2018>)
  # Its own package at run time (libquatcalc-fortran1: C users need no Fortran runtime), the
  # rest in the development component beside the C header.
  install(TARGETS quatcalc_fortran EXPORT quatcalcFortranTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT fortran_runtime NAMELINK_COMPONENT development
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
  install(FILES ${QC_FORTRAN_MODDIR}/quatcalc.mod DESTINATION ${QC_FORTRAN_MODDIR_INSTALL}
    COMPONENT development)
  install(EXPORT quatcalcFortranTargets NAMESPACE quatcalc:: DESTINATION ${QC_CMAKE_DIR}
    COMPONENT development)
  if(IS_ABSOLUTE "${QC_FORTRAN_MODDIR_INSTALL}")
    set(QC_PC_FMODDIR "${QC_FORTRAN_MODDIR_INSTALL}")
  else()
    set(QC_PC_FMODDIR "\${prefix}/${QC_FORTRAN_MODDIR_INSTALL}")
  endif()
  qc_install_pkgconfig(${CMAKE_CURRENT_SOURCE_DIR}/fortran/quatcalc-fortran.pc.in LANGUAGE Fortran)

  if(QC_BUILD_EXAMPLES)
    file(GLOB QC_F_EXAMPLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/fortran/*.f90)
    foreach(src IN LISTS QC_F_EXAMPLES)
      get_filename_component(name ${src} NAME_WE)
      add_executable(${name}_f ${src})
      set_target_properties(${name}_f PROPERTIES
        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/examples/fortran OUTPUT_NAME ${name})
      target_link_libraries(${name}_f PRIVATE quatcalc_fortran)
    endforeach()
  endif()
endif()

# The manual and the man pages (when doxygen is found): target docs
add_subdirectory(${PROJECT_SOURCE_DIR}/docs ${PROJECT_BINARY_DIR}/docs)
