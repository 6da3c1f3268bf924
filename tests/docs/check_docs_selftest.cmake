# SPDX-License-Identifier: MIT
# check_docs.cmake must pass a clean tree and report each kind of fault in a faulty one
# (CTest: collmap.docs_selftest). Both trees are written under WORK_DIR. The faults are assembled
# here (history words, document names through ${md}) so that this file itself holds none.
# Usage: cmake -DCHECK_SCRIPT=<check_docs.cmake> -DWORK_DIR=<folder> -P check_docs_selftest.cmake
cmake_minimum_required(VERSION 3.21)

foreach(var IN ITEMS CHECK_SCRIPT WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_docs_selftest.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
set(md ".md")

# Runs the check on `root`; sets ${rc_var} and ${out_var}.
function(run_check root rc_var out_var)
  execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${root} -P ${CHECK_SCRIPT}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  set(${rc_var} ${rc} PARENT_SCOPE)
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

# A clean tree: links and named documents that exist, a README of 3 lines, a build folder and a
# demo output folder whose contents are not checked.
set(good "${WORK_DIR}/good")
file(WRITE "${good}/README${md}"
  "# x\nSee [the guide](docs/guide${md}#usage), [data](data/),\n"
  "[a site](https://example.org/a${md}), ![figure](data/fig.svg) and `docs/guide${md}`.\n")
file(WRITE "${good}/docs/guide${md}"
  "# Guide\nBack to [README](../README${md}) or [top](/README${md}).\n"
  "[Usage](#usage); the text of [guide${md}](guide${md}) names its target.\n")
file(WRITE "${good}/data/fig.svg" "<svg/>\n")
file(WRITE "${good}/src/a.cpp" "// The format: docs/guide${md}; see also ../README${md}.\n"
  "// https://github.com/o/r/blob/main/NOTES${md} is a URL, not a file of the tree.\n"
  "int tissue = 3;  // not a history word\n")
file(WRITE "${good}/build/x.cpp" "// DESIGN${md}\n")
file(WRITE "${good}/collmap-demo/y${md}" "[gone](nowhere${md})\n")
run_check("${good}" rc out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_docs.cmake refused a clean tree:\n${out}")
endif()

# A faulty tree: one fault of each kind.
set(bad "${WORK_DIR}/bad")
string(REPEAT "line\n" 230 long_text)
string(CONCAT word_s "Ses" "sion")
string(CONCAT word_i "is" "sue")
file(WRITE "${bad}/README${md}" "# x\n[missing](docs/missing${md})\n${long_text}")
file(WRITE "${bad}/docs/a${md}" "[up](../nothere/b${md}) ![img](img/none.svg)\n")
file(WRITE "${bad}/src/b.cpp" "// The contract is DESIGN${md}.\n// ${word_s} 7 made this faster.\n")
file(WRITE "${bad}/ci.sh" "# added in ${word_i} #12\n")
run_check("${bad}" rc out)
if(rc EQUAL 0)
  message(FATAL_ERROR "check_docs.cmake passed a faulty tree:\n${out}")
endif()
set(expected
  "README${md}:232: README${md} has 232 lines, more than 220"
  "README${md}:2: link to a missing file: docs/missing${md}"
  "docs/a${md}:1: link to a missing file: ../nothere/b${md}"
  "docs/a${md}:1: link to a missing file: img/none.svg"
  "src/b.cpp:1: names a missing document: DESIGN${md}"
  "src/b.cpp:2: development history ('${word_s} 7')"
  "ci.sh:1: development history ('${word_i} #1')")
set(missing "")
foreach(line IN LISTS expected)
  string(FIND "${out}" "${line}" at)
  if(at EQUAL -1)
    string(APPEND missing "  ${line}\n")
  endif()
endforeach()
if(missing)
  message(FATAL_ERROR "check_docs.cmake did not report:\n${missing}Its output:\n${out}")
endif()
list(LENGTH expected count)
message(STATUS
  "check_docs.cmake passes a clean tree and reports all ${count} faults of a faulty one")
