# SPDX-License-Identifier: MIT
# One program per area; each is also shown in Fortran and Python under bindings/.
file(GLOB QC_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
foreach(src IN LISTS QC_EXAMPLES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE quatcalc m)
endforeach()
