# SPDX-License-Identifier: MIT
# cmake -DQC_BUILD_DIR=<build> -P QcUninstall.cmake (the `uninstall` target)
#
# Removes every file that `cmake --install` of this build directory wrote, as listed in its
# install_manifest.txt (install_manifest_<component>.txt for component installs), then the
# directories named after the project (lib/cmake/quatcalc, share/doc/quatcalc) once empty.
# Shared directories (include/, lib/pkgconfig/, the Fortran module directory) stay: other
# software may own them.
file(GLOB manifests "${QC_BUILD_DIR}/install_manifest*.txt")
if(NOT manifests)
  message(FATAL_ERROR "uninstall: no install_manifest.txt in ${QC_BUILD_DIR}: nothing was installed from this build directory")
endif()
set(removed 0)
set(dirs "")
foreach(manifest IN LISTS manifests)
  file(STRINGS "${manifest}" files)
  foreach(f IN LISTS files)
    if(IS_SYMLINK "${f}" OR EXISTS "${f}")
      message(STATUS "Uninstalling: ${f}")
      file(REMOVE "${f}")
      if(IS_SYMLINK "${f}" OR EXISTS "${f}")
        message(FATAL_ERROR "uninstall: could not remove ${f}")
      endif()
      math(EXPR removed "${removed} + 1")
    else()
      message(STATUS "Already absent: ${f}")
    endif()
    get_filename_component(d "${f}" DIRECTORY)
    list(APPEND dirs "${d}")
  endforeach()
endforeach()
list(REMOVE_DUPLICATES dirs)
foreach(d IN LISTS dirs)
  get_filename_component(leaf "${d}" NAME)
  if(leaf STREQUAL "quatcalc" AND IS_DIRECTORY "${d}")
    # rmdir removes a directory only when it is empty
    execute_process(COMMAND rmdir "${d}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      message(STATUS "Removed empty directory: ${d}")
    endif()
  endif()
endforeach()
message(STATUS "uninstall: ${removed} files removed")
