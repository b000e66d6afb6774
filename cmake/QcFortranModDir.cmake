# SPDX-License-Identifier: MIT
# qc_fortran_module_dir(<var>): where compiled Fortran modules are installed, relative to the
# prefix. Module files are compiler-specific, so they go into a directory named after the
# compiler's module format, as Debian does: <libdir>/fortran/gfortran-mod-<N>, N the version
# gfortran writes into every .mod (read from a probe module, not guessed from the compiler
# version); other compilers: <libdir>/fortran/<id>-<version>.
function(qc_fortran_module_dir var)
  set(base "${CMAKE_INSTALL_LIBDIR}/fortran")
  set(tag "")
  if(CMAKE_Fortran_COMPILER_ID STREQUAL "GNU")
    set(dir "${CMAKE_BINARY_DIR}/CMakeFiles/qc_fortran_mod_probe")
    file(MAKE_DIRECTORY "${dir}")
    file(WRITE "${dir}/probe.f90" "module qc_mod_probe\nend module qc_mod_probe\n")
    execute_process(COMMAND ${CMAKE_Fortran_COMPILER} -c probe.f90 -o probe.o
      WORKING_DIRECTORY "${dir}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    find_program(QC_GZIP gzip)
    if(rc EQUAL 0 AND EXISTS "${dir}/qc_mod_probe.mod")
      file(READ "${dir}/qc_mod_probe.mod" magic LIMIT 2 HEX)
      if(magic STREQUAL "1f8b" AND QC_GZIP) # gfortran >= 4.9 writes gzip-compressed modules
        execute_process(COMMAND ${QC_GZIP} -dc qc_mod_probe.mod WORKING_DIRECTORY "${dir}"
          OUTPUT_VARIABLE head RESULT_VARIABLE rc ERROR_QUIET)
      else()
        file(READ "${dir}/qc_mod_probe.mod" head LIMIT 200)
      endif()
      if(head MATCHES "^GFORTRAN module version '([0-9]+)'")
        set(tag "gfortran-mod-${CMAKE_MATCH_1}")
      endif()
    endif()
    if(NOT tag)
      message(FATAL_ERROR "quatcalc: could not read the module version of ${CMAKE_Fortran_COMPILER}")
    endif()
  else()
    string(TOLOWER "${CMAKE_Fortran_COMPILER_ID}" id)
    string(REGEX MATCH "^[0-9]+" major "${CMAKE_Fortran_COMPILER_VERSION}")
    set(tag "${id}-${major}")
  endif()
  set(${var} "${base}/${tag}" PARENT_SCOPE)
  # for the packages' dependencies (QcPackaging.cmake)
  set(QC_FORTRAN_MODULE_FORMAT "${tag}" CACHE INTERNAL "module format of the Fortran compiler")
endfunction()
