# SPDX-License-Identifier: MIT
# The installed Python package as the README uses it (CTest: collmap.python.install): installs
# the component `python` of the build into <WORK_DIR>/prefix and imports collmap from
# <prefix>/<SITE> (PYTHONPATH) in a fresh interpreter outside the build, checking that the
# package and its module come from the prefix and analyse a scenario.
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -DPYTHON=... -DSITE=... -DSCENARIO=... -P install_test.cmake
cmake_minimum_required(VERSION 3.21)
foreach(var BUILD_DIR WORK_DIR PYTHON SITE SCENARIO)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_test.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix}
                        --component python
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install --component python failed:\n${out}")
endif()
set(check [=[
import os, sys
import collmap
prefix = os.path.realpath(sys.argv[1])
for f in (collmap.__file__, collmap._collmap.__file__):
    assert os.path.realpath(f).startswith(prefix + os.sep), f + " is not in " + prefix
result = collmap.analyze(sys.argv[2])
print(collmap._collmap.__file__, result.pairs[0].chosen_method)
]=])
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONHOME PYTHONPATH=${prefix}/${SITE}
                        PYTHONDONTWRITEBYTECODE=1 ${PYTHON} -c "${check}" ${prefix} ${SCENARIO}
                WORKING_DIRECTORY ${WORK_DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "import collmap from ${prefix}/${SITE} failed:\n${out}${err}")
endif()
message(STATUS "collmap imported from the install prefix: ${out}")
