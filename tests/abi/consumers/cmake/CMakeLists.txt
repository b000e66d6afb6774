# SPDX-License-Identifier: MIT
# Consumer (2): a CMake project using the installed package.
cmake_minimum_required(VERSION 3.16)
project(quatcalc_consumer LANGUAGES C)
find_package(quatcalc 1 REQUIRED)
add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE quatcalc::quatcalc m)
