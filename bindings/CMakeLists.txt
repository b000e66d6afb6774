# SPDX-License-Identifier: MIT
# Bindings: the Fortran module (when a Fortran compiler was found) and the documentation target.
# The Python package (bindings/python) is pure Python: nothing to build; its tests are in
# tests/python. qctools.genbindings (tools/) regenerates the thin layers from the header.

if(QC_HAVE_FORTRAN)
  # libquatcalc_fortran: module quatcalc (bind(c) interfaces + idiomatic wrappers) over libquatcalc
  add_library(quatcalc_fortran SHARED fortran/quatcalc.f90)
  add_library(quatcalc::quatcalc_fortran ALIAS quatcalc_fortran)
  set(QC_FORTRAN_MODDIR ${CMAKE_CURRENT_BINARY_DIR}/fortran/mod)
  set_target_properties(quatcalc_fortran PROPERTIES
    Fortran_MODULE_DIRECTORY ${QC_FORTRAN_MODDIR}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR})
  target_include_directories(quatcalc_fortran PUBLIC
    $<BUILD_INTERFACE:${QC_FORTRAN_MODDIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(quatcalc_fortran PUBLIC quatcalc)
  # gfortran's -Wuninitialized misfires on allocatable temporaries; keep the rest
  target_compile_options(quatcalc_fortran PRIVATE
    $<$<Fortran_COMPILER_ID:GNU>:-Wall -Wno-uninitialized -Wno-maybe-uninitialized -std=f2018>)
  install(TARGETS quatcalc_fortran
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES ${QC_FORTRAN_MODDIR}/quatcalc.mod DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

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
