# SPDX-License-Identifier: MIT
# Consumer (4): a Fortran program built by CMake against the installed package's fortran component.
cmake_minimum_required(VERSION 3.16)
project(quatcalc_fortran_consumer LANGUAGES Fortran)
find_package(quatcalc 1 REQUIRED COMPONENTS fortran)
add_executable(consumer main.f90)
target_link_libraries(consumer PRIVATE quatcalc::quatcalc_fortran)
