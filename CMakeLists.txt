# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.16)
project(quatcalc VERSION 1.0.0 LANGUAGES C CXX)

# ---------------------------------------------------------------------------------------------
# Options
# ---------------------------------------------------------------------------------------------
# A project that adds quatcalc with add_subdirectory() gets the library only, by default.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(QC_TOP_LEVEL ON)
else()
  set(QC_TOP_LEVEL OFF)
endif()
# AUTO builds the tests when quatcalc is the top-level project and Check is found, so that a
# machine with only a compiler, CMake and Eigen builds and installs the library; ON needs Check.
set(QC_BUILD_TESTS AUTO CACHE STRING "Build the test suite: AUTO, ON (needs Check) or OFF")
set_property(CACHE QC_BUILD_TESTS PROPERTY STRINGS AUTO ON OFF)
option(QC_BUILD_EXAMPLES "Build the example programs" ${QC_TOP_LEVEL})
option(QC_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" OFF)
option(QC_BUILD_FORTRAN "Build the Fortran module when a Fortran compiler is found" ON)
option(QC_BUILD_PYTHON_TESTS "Register the Python binding tests (needs python3-numpy)" ON)
# Only as the top-level project: a parent that leaves BUILD_SHARED_LIBS unset keeps its own default.
if(QC_TOP_LEVEL)
  option(BUILD_SHARED_LIBS "Build shared libraries (OFF: static libquatcalc.a, libquatcalc_fortran.a)" ON)
endif()
if(DEFINED BUILD_SHARED_LIBS AND NOT BUILD_SHARED_LIBS)
  set(QC_LIBRARY_TYPE STATIC)
  set(QC_BUILD_PYTHON_TESTS OFF) # the Python package loads the shared library
else()
  set(QC_LIBRARY_TYPE SHARED)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)

# Sanitizers for the library and everything built with it (scripts/ci-asan.sh, ci-tsan.sh):
# -DQC_SANITIZE=address,undefined or thread. Any finding aborts (no recovery).
set(QC_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list (empty: none)")
if(QC_SANITIZE)
  add_compile_options(-fsanitize=${QC_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${QC_SANITIZE})
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# ---------------------------------------------------------------------------------------------
# The library: C++ core (src/core), C ABI (src/capi), batch kernels (src/batch)
# ---------------------------------------------------------------------------------------------
file(GLOB QC_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/core/*.cpp
  ${PROJECT_SOURCE_DIR}/src/capi/*.cpp
  ${PROJECT_SOURCE_DIR}/src/batch/*.cpp)

# SIMD kernels are compiled per file for their instruction set and chosen at run time; the
# rest of the library targets baseline x86-64 (no -march=native), so the binary runs anywhere.
function(qc_set_isa_flags)
  foreach(src IN LISTS ARGN)
    if(src MATCHES "_avx2\\.cpp$")
      set_source_files_properties(${src} PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
    elseif(src MATCHES "_avx512\\.cpp$")
      set_source_files_properties(${src} PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mavx512vl;-mavx2;-mfma")
    endif()
  endforeach()
endfunction()
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  qc_set_isa_flags(${QC_SOURCES})
else()
  list(FILTER QC_SOURCES EXCLUDE REGEX "_avx(2|512)\\.cpp$")
endif()

# The one version number is project(VERSION) above: the header's QC_VERSION_* macros come from it
# (quatcalc_version.h, included by quatcalc.h), as do the .pc and the CMake package version.
math(EXPR QC_VERSION_NUMBER
  "${PROJECT_VERSION_MAJOR} * 10000 + ${PROJECT_VERSION_MINOR} * 100 + ${PROJECT_VERSION_PATCH}")
configure_file(include/quatcalc_version.h.in ${PROJECT_BINARY_DIR}/include/quatcalc_version.h @ONLY)

include(cmake/QcPkgConfig.cmake)
add_library(quatcalc ${QC_LIBRARY_TYPE} ${QC_SOURCES})
add_library(quatcalc::quatcalc ALIAS quatcalc)
set(QC_VERSION_SCRIPT ${PROJECT_SOURCE_DIR}/src/quatcalc.map)
target_include_directories(quatcalc PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(quatcalc PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)
target_compile_definitions(quatcalc PRIVATE QC_BUILDING_LIBRARY EIGEN_NO_DEBUG EIGEN_MPL2_ONLY)
target_compile_options(quatcalc PRIVATE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -fno-math-errno -ffp-contract=off>)
set_target_properties(quatcalc PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  POSITION_INDEPENDENT_CODE ON
  C_VISIBILITY_PRESET hidden
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
if(QC_LIBRARY_TYPE STREQUAL "SHARED")
  target_link_options(quatcalc PRIVATE
    "-Wl,--version-script=${QC_VERSION_SCRIPT}" "-Wl,--no-undefined" "-Wl,-z,relro,-z,now")
  set_target_properties(quatcalc PROPERTIES LINK_DEPENDS ${QC_VERSION_SCRIPT})
else()
  # The archive's objects define the C++ internals (and Eigen's and the standard library's
  # template instances) as global symbols that a consumer's link would see. Merged into one
  # relocatable object, everything but the qc_ functions becomes local to it.
  # objcopy cannot localise GCC's STB_GNU_UNIQUE binding (static data of inline functions and
  # inline variables): have them weak instead, which it can.
  target_compile_options(quatcalc PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
  # A consumer linking with the C compiler needs the C++ runtime (exported as LINK_ONLY).
  qc_runtime_libraries(QC_CXX_RUNTIME_LIBS CXX)
  target_link_libraries(quatcalc PRIVATE ${QC_CXX_RUNTIME_LIBS})
  foreach(tool CMAKE_LINKER CMAKE_OBJCOPY CMAKE_AR)
    if(NOT ${tool})
      message(FATAL_ERROR "quatcalc: a static build needs ld, objcopy and ar (${tool} not found)")
    endif()
  endforeach()
  add_custom_command(TARGET quatcalc POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DARCHIVE=$<TARGET_FILE:quatcalc> -DLD=${CMAKE_LINKER}
            -DOBJCOPY=${CMAKE_OBJCOPY} -DAR=${CMAKE_AR} -P ${PROJECT_SOURCE_DIR}/cmake/QcLocalizeArchive.cmake
    COMMENT "Keeping only the qc_ symbols of libquatcalc.a global" VERBATIM)
endif()

# ---------------------------------------------------------------------------------------------
# Install: header, library with SONAME links, pkg-config file, CMake package, licence.
# Components: runtime (the SONAME library), development (everything to build against it).
# ---------------------------------------------------------------------------------------------
install(TARGETS quatcalc EXPORT quatcalcTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_COMPONENT development
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES include/quatcalc.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
install(FILES ${PROJECT_BINARY_DIR}/include/quatcalc_version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
install(FILES THIRD_PARTY.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
# a component of its own: the packages carry the licence in their copyright file instead
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT license)

qc_install_pkgconfig(${PROJECT_SOURCE_DIR}/quatcalc.pc.in LANGUAGE CXX)

set(QC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/quatcalc)
install(EXPORT quatcalcTargets NAMESPACE quatcalc:: DESTINATION ${QC_CMAKE_DIR} COMPONENT development)
configure_package_config_file(cmake/quatcalcConfig.cmake.in
  ${PROJECT_BINARY_DIR}/quatcalcConfig.cmake INSTALL_DESTINATION ${QC_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/quatcalcConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/quatcalcConfig.cmake
  ${PROJECT_BINARY_DIR}/quatcalcConfigVersion.cmake DESTINATION ${QC_CMAKE_DIR} COMPONENT development)

# cmake --build <dir> --target uninstall: removes what the last `cmake --install` of this build
# directory put down (its install_manifest*.txt).
if(QC_TOP_LEVEL AND NOT TARGET uninstall)
  add_custom_target(uninstall
    COMMAND ${CMAKE_COMMAND} -DQC_BUILD_DIR=${PROJECT_BINARY_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/QcUninstall.cmake
    COMMENT "Removing the files listed in ${PROJECT_BINARY_DIR}/install_manifest*.txt" VERBATIM)
endif()

# ---------------------------------------------------------------------------------------------
# Consumers of the library: examples, bindings, tests, benchmarks
# ---------------------------------------------------------------------------------------------
# The project's generators and checkers (tools/qctools): ${QC_TOOL} qctools.<tool> <args>
find_program(QC_PYTHON3 NAMES python3)
if(QC_PYTHON3)
  set(QC_TOOL ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR}/tools ${QC_PYTHON3} -m)
endif()

if(QC_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(QC_BUILD_FORTRAN)
  include(CheckLanguage)
  check_language(Fortran)
  if(CMAKE_Fortran_COMPILER)
    enable_language(Fortran)
    set(QC_HAVE_FORTRAN ON)
  endif()
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/bindings/CMakeLists.txt)
  add_subdirectory(bindings)
endif()

if(QC_BUILD_TESTS STREQUAL "AUTO")
  set(QC_TESTS OFF)
  if(QC_TOP_LEVEL)
    find_package(PkgConfig QUIET)
    if(PKG_CONFIG_FOUND)
      pkg_check_modules(QC_CHECK_PROBE QUIET check)
    endif()
    if(QC_CHECK_PROBE_FOUND)
      set(QC_TESTS ON)
    else()
      message(STATUS "quatcalc: tests not built (Check not found): install Check (Debian: check) and configure with -DQC_BUILD_TESTS=ON")
    endif()
  else()
    message(STATUS "quatcalc: tests not built (not the top-level project): configure with -DQC_BUILD_TESTS=ON to build them")
  endif()
else()
  set(QC_TESTS ${QC_BUILD_TESTS})
endif()
if(QC_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(QC_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

if(QC_TOP_LEVEL)
  include(cmake/QcPackaging.cmake)
endif()
