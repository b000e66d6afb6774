# SPDX-License-Identifier: MIT
# qc_install_pkgconfig(<template.pc.in> LANGUAGE <lang> [COMPONENT <c>])
#
# Installs <name>.pc into <libdir>/pkgconfig with absolute, normalised paths
# (prefix=/usr, includedir=${prefix}/include): pkg-config drops -I/usr/include and
# -L/usr/lib/<triplet> only when they are spelled exactly so, which a prefix computed from
# ${pcfiledir}/../.. never is. The prefix is the one of the install itself, taken when
# `cmake --install` runs, so `--prefix DIR`, DESTDIR and CPack all get a right file; a tree
# moved after installation is used with `pkg-config --define-variable=prefix=NEW`, since every
# path is written from ${prefix}.
#
# The template may use @QC_PC_PREFIX@, @QC_PC_LIBDIR@, @QC_PC_INCLUDEDIR@, @PROJECT_VERSION@,
# @QC_PC_LIBS_PRIVATE@ (qc_runtime_libraries of <lang>, as -l flags), and any other variable
# set when the function is called.
# qc_runtime_libraries(<var> <lang>): the libraries a link by the C compiler lacks for code of
# <lang>: the implicit link libraries of <lang> that C does not have (stdc++ and m for C++ with
# GCC). A static libquatcalc passes them on to its consumers (the .pc's Libs.private, the CMake
# target's link interface), whose link may be driven by a C compiler.
function(qc_runtime_libraries var lang)
  set(libs "${CMAKE_${lang}_IMPLICIT_LINK_LIBRARIES}")
  if(libs)
    list(REMOVE_ITEM libs ${CMAKE_C_IMPLICIT_LINK_LIBRARIES})
    list(REMOVE_DUPLICATES libs)
  endif()
  set(${var} "${libs}" PARENT_SCOPE)
endfunction()

function(qc_install_pkgconfig template)
  cmake_parse_arguments(ARG "" "LANGUAGE;COMPONENT" "" ${ARGN})
  if(NOT ARG_COMPONENT)
    set(ARG_COMPONENT development)
  endif()
  get_filename_component(name ${template} NAME_WE)

  if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
    set(QC_PC_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
    set(dest "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
  else()
    set(QC_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
    set(dest "\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig")
  endif()
  if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
    set(QC_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
  else()
    set(QC_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
  endif()

  qc_runtime_libraries(libs ${ARG_LANGUAGE})
  set(QC_PC_LIBS_PRIVATE "")
  foreach(l IN LISTS libs)
    string(APPEND QC_PC_LIBS_PRIVATE " -l${l}")
  endforeach()
  string(STRIP "${QC_PC_LIBS_PRIVATE}" QC_PC_LIBS_PRIVATE)

  # First pass now (version, directories, libraries); the prefix stays a placeholder.
  set(QC_PC_PREFIX "@QC_PC_PREFIX@")
  set(stage1 ${CMAKE_CURRENT_BINARY_DIR}/${name}.pc.install)
  configure_file(${template} ${stage1} @ONLY)
  # Second pass at install time, into a directory of its own per destination, so that two
  # installs of one build directory (the consumer tests run several) never share a file.
  install(CODE "
    get_filename_component(QC_PC_PREFIX \"\${CMAKE_INSTALL_PREFIX}\" ABSOLUTE)
    string(SHA1 _qc_pc_key \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}\")
    set(_qc_pc \"${CMAKE_CURRENT_BINARY_DIR}/pkgconfig-install/\${_qc_pc_key}/${name}.pc\")
    configure_file(\"${stage1}\" \"\${_qc_pc}\" @ONLY)
    file(INSTALL DESTINATION \"${dest}\" TYPE FILE FILES \"\${_qc_pc}\")
  " COMPONENT ${ARG_COMPONENT})
endfunction()
