# SPDX-License-Identifier: MIT
# The rooms of collmap in the order they build on each other, and the check that no #include
# runs from a room up to a later one (CTest: collmap.include_rooms):
#   cmake -DSOURCE_DIR=<tree> -P tests/tools/check_rooms.cmake
# A file's room is its folder: core/, paths/ and shapes/ are one room each; analysis/<room>/ is
# include/collmap/analysis/<room>/ and src/<room>/ (the files directly in include/collmap/analysis/
# and src/ are the room "analysis" over all of them); apps/<room>/ is apps/src/<room>/ (the files
# directly in apps/src/ and apps/bench/ are the room "apps"); the sources directly in python/ (the
# Python module) are the room "python", over all of them. An include names its room the same
# way: <collmap/core/x.hpp>, <collmap/analysis/<room>/x.hpp>, "<room>/x_internal.hpp" inside
# analysis/src, "<room>/x.hpp" inside apps and python (an apps room). A file may include its own
# room and the rooms before it in the list below, never a later one. Every header of a room with
# a line below begins, after its SPDX line, with "// <room>: <that line>". Exits with an error
# that lists every violation.
cmake_minimum_required(VERSION 3.21)

# The rooms, lowest first, with what each holds.
set(rooms
  core paths shapes
  analysis/map analysis/regions analysis/avoidance analysis/certificate analysis/pair
  analysis/areas analysis/planning analysis
  apps/report apps/figures apps/viewer apps/studies apps/cli apps python)
set(line_analysis/map
  "the collision map: a pair's region in (t, s), its box and the low robot's TLVSTC.")
set(line_analysis/regions
  "building collision regions: the disc closed form and the general builder.")
set(line_analysis/avoidance
  "delay, speed reduction, translations, disc translation-plane areas.")
set(line_analysis/certificate
  "continuous-time checks of trajectories between the servo samples.")
set(line_analysis/pair
  "a low robot against those above it: pair analysis and the choice of avoidance.")
set(line_analysis/areas
  "exact plane geometry (CGAL): collision areas, mesh footprints, region outlines.")
set(line_analysis/planning
  "many robots: resolution, prioritized plans, space-time checker and planner.")
set(line_apps/report "the report: report.json written and read back, the text summary.")
set(line_apps/figures "SVG figures: the drawing kit and one file per figure.")
set(line_apps/viewer "the HTML viewer of a report: the page and its script.")
set(line_apps/studies "studies: generated scenarios, the OMPL comparison and its figures.")
set(line_apps/cli "the command line: parsing, one file per subcommand, output files.")

if(NOT DEFINED SOURCE_DIR)
  message(FATAL_ERROR "check_rooms.cmake: -DSOURCE_DIR=... is required")
endif()

# The room of a file (path relative to SOURCE_DIR) in ${out}, "" when it lies in no room.
function(file_room out path)
  set(room "")
  if(path MATCHES "^(core|paths|shapes)/")
    set(room ${CMAKE_MATCH_1})
  elseif(path MATCHES "^analysis/(include/collmap/analysis|src)/([a-z_]+)/")
    set(room analysis/${CMAKE_MATCH_2})
  elseif(path MATCHES "^analysis/(include/collmap/analysis|src)/[^/]+$")
    set(room analysis)
  elseif(path MATCHES "^apps/src/([a-z_]+)/")
    set(room apps/${CMAKE_MATCH_1})
  elseif(path MATCHES "^apps/(src|bench)/[^/]+$")
    set(room apps)
  elseif(path MATCHES "^python/[^/]+$")
    set(room python)
  endif()
  set(${out} "${room}" PARENT_SCOPE)
endfunction()

# The room an include line of a file of `area` (core, analysis or apps...) names in ${out}: ""
# for std and third-party headers, "?" for a collmap include that names no room.
function(include_room out line area)
  set(room "")
  if(line MATCHES "<collmap/(core|paths|shapes)/")
    set(room ${CMAKE_MATCH_1})
  elseif(line MATCHES "<collmap/analysis/([a-z_]+)/")
    set(room analysis/${CMAKE_MATCH_1})
  elseif(line MATCHES "<collmap/analysis/[^/]+>")
    set(room analysis)
  elseif(line MATCHES "<collmap/")
    set(room "?")
  elseif(area MATCHES "^(analysis|apps|python)$")
    if(area STREQUAL "python")
      set(area apps)
    endif()
    if(line MATCHES "\"([a-z_]+)/[^\"]+\"")
      set(room ${area}/${CMAKE_MATCH_1})
    elseif(line MATCHES "\"[^\"]+\"")
      set(room "?")
    endif()
  endif()
  set(${out} "${room}" PARENT_SCOPE)
endfunction()

set(index 0)
foreach(room IN LISTS rooms)
  set(rank_${room} ${index})
  math(EXPR index "${index} + 1")
endforeach()

file(GLOB_RECURSE files RELATIVE ${SOURCE_DIR}
  ${SOURCE_DIR}/core/*.hpp ${SOURCE_DIR}/core/*.cpp
  ${SOURCE_DIR}/paths/*.hpp ${SOURCE_DIR}/paths/*.cpp
  ${SOURCE_DIR}/shapes/*.hpp ${SOURCE_DIR}/shapes/*.cpp
  ${SOURCE_DIR}/analysis/*.hpp ${SOURCE_DIR}/analysis/*.cpp
  ${SOURCE_DIR}/apps/*.hpp ${SOURCE_DIR}/apps/*.cpp
  ${SOURCE_DIR}/python/*.hpp ${SOURCE_DIR}/python/*.cpp)
list(SORT files)
if(NOT files)
  message(FATAL_ERROR "check_rooms.cmake: no source file under ${SOURCE_DIR}")
endif()

set(problems "")
set(edges 0)
foreach(file IN LISTS files)
  file_room(room ${file})
  if(room STREQUAL "" OR NOT DEFINED rank_${room})
    string(APPEND problems "  ${file}: in no room of the list (a new folder must be ranked)\n")
    continue()
  endif()
  string(REGEX REPLACE "/.*" "" area ${room})
  file(STRINGS ${SOURCE_DIR}/${file} includes REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS includes)
    include_room(target "${line}" ${area})
    if(target STREQUAL "")
      continue()
    endif()
    if(target STREQUAL "?" OR NOT DEFINED rank_${target})
      string(APPEND problems "  ${file}: ${line} names no room\n")
      continue()
    endif()
    math(EXPR edges "${edges} + 1")
    if(rank_${target} GREATER rank_${room})
      string(APPEND problems "  ${file} (${room}): ${line} runs up to ${target}\n")
    endif()
  endforeach()
  if(file MATCHES "\\.hpp$" AND DEFINED line_${room})
    file(STRINGS ${SOURCE_DIR}/${file} head LIMIT_COUNT 2)
    list(LENGTH head head_count)
    set(second "")
    if(head_count EQUAL 2)
      list(GET head 1 second)
    endif()
    if(NOT second STREQUAL "// ${room}: ${line_${room}}")
      string(APPEND problems "  ${file}: its second line is not \"// ${room}: ${line_${room}}\"\n")
    endif()
  endif()
endforeach()

list(LENGTH files file_count)
if(problems)
  message(FATAL_ERROR "The rooms (tests/tools/check_rooms.cmake) are not kept:\n${problems}")
endif()
message(STATUS "${file_count} files, ${edges} includes between collmap files: none runs up a room")
