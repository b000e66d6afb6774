# SPDX-License-Identifier: MIT
# Python binding tests (pytest on Debian's /usr/bin/python3 with numpy; SciPy comparisons run
# when SciPy is present) and the generated-bindings check.
if(NOT QC_BUILD_PYTHON_TESTS)
  return()
endif()
find_program(QC_PYBIND_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT QC_PYBIND_PYTHON)
  find_program(QC_PYBIND_PYTHON NAMES python3)
endif()
execute_process(COMMAND ${QC_PYBIND_PYTHON} -c "import numpy, pytest"
  RESULT_VARIABLE QC_PY_OK OUTPUT_QUIET ERROR_QUIET)
if(NOT QC_PY_OK EQUAL 0)
  message(STATUS "quatcalc: ${QC_PYBIND_PYTHON} lacks numpy or pytest: Python tests not registered")
  return()
endif()

# The bindings in bindings/ must be what qctools.genbindings makes of the header: a
# function added to include/quatcalc.h without regenerating fails here.
add_test(NAME bindings_generated
  COMMAND ${QC_TOOL} qctools.genbindings --check)
set_tests_properties(bindings_generated PROPERTIES LABELS "python;fortran")

set(QC_PY_ENV "QUATCALC_LIBRARY=$<TARGET_FILE:quatcalc>"
  "PYTHONPATH=${PROJECT_SOURCE_DIR}/bindings/python:${PROJECT_SOURCE_DIR}/tools"
  "QC_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "PYTHONDONTWRITEBYTECODE=1")
if(QC_PYTHON_EXT)  # quatcalc._ext from this build (bindings/CMakeLists.txt)
  list(APPEND QC_PY_ENV "QUATCALC_EXTENSION=${QC_PYTHON_EXT}")
endif()
file(GLOB QC_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(t IN LISTS QC_PY_TESTS)
  get_filename_component(name ${t} NAME_WE)
  string(REGEX REPLACE "^test_" "python_" tname ${name})
  add_test(NAME ${tname} COMMAND ${QC_PYBIND_PYTHON} -m pytest -q -p no:cacheprovider ${t}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(${tname} PROPERTIES ENVIRONMENT "${QC_PY_ENV}" LABELS python TIMEOUT 120)
endforeach()
# the pip install builds in this build tree (incrementally: quatcalc and quatcalc_pyext)
# python_heavy: left out of the sanitizer stages (a pip build, a cluster of processes)
set_tests_properties(python_install PROPERTIES TIMEOUT 600 RESOURCE_LOCK build_tree_install
  ENVIRONMENT "${QC_PY_ENV};QC_BUILD_DIR=${PROJECT_BINARY_DIR}" LABELS "python;python_heavy")
# the sdist: an archive, a CMake configure of its sources (tens of seconds when the machine is busy)
set_tests_properties(python_sdist PROPERTIES TIMEOUT 300 LABELS "python;python_heavy")
# two worker processes on 1e7 rotations: about 15 s on a quiet 2-core machine, more when busy
set_tests_properties(python_dask PROPERTIES TIMEOUT 300 LABELS "python;python_heavy")

# The Python versions of the examples run (smoke tests: they print, the test checks exit 0)
file(GLOB QC_PY_EXAMPLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/python/*.py)
foreach(ex IN LISTS QC_PY_EXAMPLES)
  get_filename_component(name ${ex} NAME_WE)
  add_test(NAME python_example_${name} COMMAND ${QC_PYBIND_PYTHON} ${ex})
  set_tests_properties(python_example_${name} PROPERTIES ENVIRONMENT "${QC_PY_ENV}"
    LABELS "python;examples" TIMEOUT 60)
endforeach()
