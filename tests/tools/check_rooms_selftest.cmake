# SPDX-License-Identifier: MIT
# check_rooms.cmake must fail on tests/tools/rooms_fixture and name every violation planted
# there (CTest: collmap.include_rooms_selftest):
#   cmake -DCOLLMAP_SOURCE_DIR=<collmap> -P tests/tools/check_rooms_selftest.cmake
cmake_minimum_required(VERSION 3.21)
set(tools ${COLLMAP_SOURCE_DIR}/tests/tools)
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${tools}/rooms_fixture
                        -P ${tools}/check_rooms.cmake
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc EQUAL 0)
  message(FATAL_ERROR "check_rooms.cmake passed the fixture:\n${out}")
endif()
# CMake wraps long messages: compare with the line breaks and indents taken out.
string(REGEX REPLACE "[ \n]+" " " flat "${out}")
set(expected
  "analysis/include/collmap/analysis/map/low.hpp (analysis/map): #include <collmap/analysis/planning/high.hpp> runs up to analysis/planning"
  "analysis/include/collmap/analysis/planning/high.hpp: its second line is not \"// analysis/planning:"
  "apps/src/report/report.cpp (apps/report): #include \"cli/command.hpp\" runs up to apps/cli"
  "apps/src/report/report.cpp: #include \"plain.hpp\" names no room"
  "analysis/src/newroom/unranked.cpp: in no room of the list")
set(missing "")
foreach(text IN LISTS expected)
  string(FIND "${flat}" "${text}" at)
  if(at LESS 0)
    string(APPEND missing "  ${text}\n")
  endif()
endforeach()
if(missing)
  message(FATAL_ERROR "check_rooms.cmake did not report:\n${missing}Its output:\n${out}")
endif()
foreach(text IN ITEMS "low.hpp: its second line" "command.hpp: its second line"
                      "report.cpp (apps/report): #include <collmap/analysis/planning")
  string(FIND "${flat}" "${text}" at)
  if(NOT at LESS 0)
    message(FATAL_ERROR "check_rooms.cmake reported what is allowed (${text}):\n${out}")
  endif()
endforeach()
message(STATUS "check_rooms.cmake reports every violation planted in the fixture, and no allowed include")
