# SPDX-License-Identifier: MIT
# Bindings: the Fortran module (when a Fortran compiler was found), the Python package's C
# extension quatcalc._ext (when Python's and numpy's headers are found) and the documentation
# target. The rest of the Python package (bindings/python) is Python; its tests are in
# tests/python. qctools.genbindings (tools/) regenerates the thin layers from the header.

# quatcalc._ext: numpy semantics of the element-wise functions in C. It is not linked to
# libquatcalc: the package hands it the addresses of the library ctypes loaded.
set(QC_BUILD_PYTHON_EXT AUTO CACHE STRING "Build the Python extension quatcalc._ext: AUTO, ON or OFF")
if(NOT QC_BUILD_PYTHON_EXT STREQUAL "OFF" AND QC_LIBRARY_TYPE STREQUAL "SHARED")
  if(QC_BUILD_PYTHON_EXT STREQUAL "ON")
    set(_req REQUIRED)
  else()
    set(_req QUIET)
  endif()
  # the interpreter the package runs on (Debian's, with its numpy), unless Python3_EXECUTABLE says
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy ${_req})
  if(Python3_Development.Module_FOUND AND Python3_NumPy_FOUND)
    Python3_add_library(quatcalc_pyext MODULE WITH_SOABI python/quatcalc/_ext.c)
    set_target_properties(quatcalc_pyext PROPERTIES OUTPUT_NAME _ext C_STANDARD 11
      C_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/python)
    target_include_directories(quatcalc_pyext PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/python/quatcalc
      $<TARGET_PROPERTY:quatcalc,INTERFACE_INCLUDE_DIRECTORIES>)
    target_link_libraries(quatcalc_pyext PRIVATE Python3::NumPy)
    # -fno-math-errno: _ext's sqrt of a sum of squares never sets errno, and without the errno
    # branch its row-norm loop vectorizes
    target_compile_options(quatcalc_pyext PRIVATE
      $<$<C_COMPILER_ID:GNU,Clang>:-Wall -Wextra -fno-math-errno>)
    add_dependencies(quatcalc_pyext quatcalc)
    set(QC_PYTHON_EXT $<TARGET_FILE:quatcalc_pyext> PARENT_SCOPE)
  else()
    message(STATUS "quatcalc: Python or numpy headers not found (Debian: python3-dev python3-numpy): quatcalc._ext not built")
  endif()
endif()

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
