# SPDX-License-Identifier: MIT
# cmake -DARCHIVE=libquatcalc.a -DLD=ld -DOBJCOPY=objcopy -DAR=ar -P QcLocalizeArchive.cmake
#
# Rewrites a static archive as one relocatable object whose only global definitions are the
# qc_ functions, so that a static consumer's link sees what a dynamic one sees through the
# version script:
#  - ld -r merges the members; --force-group-allocation dissolves the COMDAT groups (the
#    template instances of Eigen and the standard library), which would otherwise still be
#    matched by name against the consumer's own copies of them at its final link;
#  - objcopy --localize-hidden makes the hidden-visibility internals local, and
#    --keep-global-symbol=qc_* the default-visibility rest (std:: instances).
# Undefined references (libstdc++, libm) stay global: the consumer's link resolves them.
foreach(v ARCHIVE LD OBJCOPY AR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "QcLocalizeArchive.cmake: -D${v}= missing")
  endif()
endforeach()
set(work "${ARCHIVE}.localize")
file(REMOVE_RECURSE "${work}")
file(MAKE_DIRECTORY "${work}")
set(obj "${work}/quatcalc.o")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "QcLocalizeArchive.cmake: '${cmd}' failed (${rc}): ${err}")
  endif()
endfunction()

run(${LD} -r --force-group-allocation -o "${obj}" --whole-archive "${ARCHIVE}")
run(${OBJCOPY} --localize-hidden --wildcard "--keep-global-symbol=qc_*" "${obj}")
file(REMOVE "${ARCHIVE}")
run(${AR} rcs "${ARCHIVE}" "${obj}")
file(REMOVE_RECURSE "${work}")
