# SPDX-License-Identifier: MIT
# Runs the README's library example (built from README.md by tests/docs/CMakeLists.txt) and
# checks that it prints exactly the output README.md shows (CTest: collmap.readme_example).
# Usage: cmake -DREADME=<README.md> -DEXAMPLE=<executable> -P run_readme_example.cmake
cmake_minimum_required(VERSION 3.21)
include(${CMAKE_CURRENT_LIST_DIR}/readme_example.cmake)

collmap_readme_example("${README}" readme)
if(readme_error)
  message(FATAL_ERROR "${readme_error}")
endif()
if(NOT EXAMPLE OR NOT EXISTS "${EXAMPLE}")
  message(FATAL_ERROR "the README example was not built (${EXAMPLE})")
endif()
execute_process(COMMAND "${EXAMPLE}" RESULT_VARIABLE rc OUTPUT_VARIABLE printed
                ERROR_VARIABLE errors)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the README example exited with ${rc}:\n${printed}${errors}")
endif()
if(NOT printed STREQUAL readme_output)
  message(FATAL_ERROR "the README example prints\n${printed}\nbut README.md shows\n"
                      "${readme_output}")
endif()
message(STATUS "the README example prints what README.md shows:\n${printed}")
