# SPDX-License-Identifier: MIT
# Tests the installed package the way a user meets it (CTest: collmap.install_consumer):
#   1. cmake --install the build into <WORK_DIR>/prefix;
#   2. checks the installed headers include only std, Eigen and collmap headers, and the installed
#      libraries need no Boost symbol (the package config does not find Boost), OMPL symbols
#      only in collmap_planning (the space-time planner; the package config finds OMPL for it)
#      and CGAL, GMP or MPFR ones only in collmap_areas;
#   3. configures and builds tests/install against the prefix (Release, the same compiler,
#      warnings as errors) and checks that the public-headers unit read no FCL, CGAL, OMPL,
#      assimp, yaml-cpp or nlohmann_json header and no header from the source tree;
#   4. runs the consumer app, which checks the analysis of a two-disc scenario;
#   5. configures, builds and runs tests/install/map_only, which asks for the map component and
#      links collmap::map only, and checks that CGAL and OMPL are neither looked for (its cache),
#      nor read (its -H list), nor linked (its link line and its symbols): a consumer of the
#      collision map and its avoidance needs neither.
# Usage: cmake -DCOLLMAP_BUILD_DIR=... -DCOLLMAP_SOURCE_DIR=... -DWORK_DIR=... [-DCONFIG=Release]
#   [-DCXX_COMPILER=...] [-DGENERATOR=...] [-DMAKE_PROGRAM=...] [-DNM=...]
#   [-DDEPS_PREFIX_PATH=a|b] [-DSANITIZE_FLAGS="-fsanitize=..."] -P run_install_test.cmake
# SANITIZE_FLAGS: the compile and link flags of a sanitizer build (COLLMAP_SANITIZE), which the
# consumer needs to link the instrumented libraries.
cmake_minimum_required(VERSION 3.21)

foreach(var IN ITEMS COLLMAP_BUILD_DIR COLLMAP_SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_install_test.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()
set(prefix ${WORK_DIR}/prefix)
set(consumer ${WORK_DIR}/consumer)

# Runs a command; on failure prints its output and stops with `what`.
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message("${out}")
    message(FATAL_ERROR "${what} failed (${rc})")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

# `text` with the regular-expression specials escaped, in ${out}.
function(regex_escape out text)
  string(REGEX REPLACE "([][.*+?^$()|\\])" "\\\\\\1" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()
regex_escape(prefix_re ${prefix})
regex_escape(source_re ${COLLMAP_SOURCE_DIR})

file(REMOVE_RECURSE ${WORK_DIR})

# 1. Install.
run("cmake --install" ${CMAKE_COMMAND} --install ${COLLMAP_BUILD_DIR} --prefix ${prefix}
    --config ${CONFIG})
message(STATUS "Installed ${COLLMAP_BUILD_DIR} into ${prefix}")

# 2a. Installed headers: collmap's own, including only std, Eigen and collmap headers.
file(GLOB_RECURSE installed_headers LIST_DIRECTORIES false ${prefix}/include/*)
if(NOT installed_headers)
  message(FATAL_ERROR "no headers installed in ${prefix}/include")
endif()
set(bad_includes "")
foreach(header IN LISTS installed_headers)
  if(NOT header MATCHES
     "^${prefix_re}/include/collmap/(core|paths|shapes|analysis)/([a-z]+/)?[a-z0-9_]+\\.hpp$")
    string(APPEND bad_includes "  ${header}: not a collmap public header\n")
    continue()
  endif()
  file(STRINGS ${header} includes REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS includes)
    if(NOT line MATCHES
       "^[ \t]*#[ \t]*include[ \t]*<(collmap/[a-z0-9_/]+\\.hpp|Eigen/[A-Za-z]+|[a-z_]+)>")
      string(APPEND bad_includes "  ${header}: ${line}\n")
    endif()
  endforeach()
endforeach()
if(bad_includes)
  message(FATAL_ERROR "installed headers may include only std, Eigen and collmap headers:\n"
                      "${bad_includes}")
endif()
list(LENGTH installed_headers header_count)
message(STATUS "${header_count} installed headers include only std, Eigen and collmap headers")

# 2b. Installed libraries: no undefined Boost symbol (collmapConfig.cmake does not find Boost),
# OMPL symbols only in collmap_planning (its space-time planner calls OMPL; collmapConfig.cmake
# finds OMPL and links libompl through collmap_dep::ompl for it) and CGAL, GMP or MPFR symbols
# only in collmap_areas (see analysis/CMakeLists.txt).
set(expected_libraries analysis areas core map paths planning shapes)
if(NM)
  file(GLOB libraries ${prefix}/lib*/libcollmap_*.a)
  set(found_libraries "")
  foreach(library IN LISTS libraries)
    get_filename_component(name ${library} NAME_WE)
    string(REGEX REPLACE "^libcollmap_" "" name ${name})
    list(APPEND found_libraries ${name})
  endforeach()
  list(SORT found_libraries)
  if(NOT found_libraries STREQUAL expected_libraries)
    message(FATAL_ERROR "expected the installed libraries ${expected_libraries}, found: "
                        "${found_libraries}")
  endif()
  foreach(library IN LISTS libraries)
    run("nm ${library}" ${NM} -C -u ${library})
    if(library MATCHES "libcollmap_areas\\.a$")
      set(forbidden_symbols "ompl::|boost::")
    elseif(library MATCHES "libcollmap_planning\\.a$")
      set(forbidden_symbols "boost::|CGAL::|__gmp|mpfr_")
    else()
      set(forbidden_symbols "ompl::|boost::|CGAL::|__gmp|mpfr_")
    endif()
    string(REGEX MATCHALL "[^\n]*(${forbidden_symbols})[^\n]*" undefined "${run_output}")
    if(undefined)
      list(REMOVE_DUPLICATES undefined)
      list(JOIN undefined "\n" undefined)
      message(FATAL_ERROR "${library} needs symbols (${forbidden_symbols}) that collmapConfig.cmake "
                          "does not provide for it:\n${undefined}")
    endif()
  endforeach()
  message(STATUS "The installed libraries need no Boost symbol, OMPL ones only in "
                 "collmap_planning and CGAL, GMP or MPFR ones only in collmap_areas")
else()
  message(STATUS "No nm given: skipping the undefined-symbol check")
endif()

# 3. Configure and build the consumer against the prefix only.
set(prefix_path ${prefix})
if(DEPS_PREFIX_PATH)
  string(REPLACE "|" ";" deps "${DEPS_PREFIX_PATH}")
  list(APPEND prefix_path ${deps})
endif()
list(JOIN prefix_path "\\;" prefix_path_arg)
# The configure arguments of both consumers.
set(common_args -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix_path}"
  -DCOLLMAP_CONSUMER_WERROR=ON -DCOLLMAP_CONSUMER_LIST_INCLUDES=ON)
if(GENERATOR)
  list(APPEND common_args -G ${GENERATOR})
endif()
if(MAKE_PROGRAM)
  list(APPEND common_args -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()
if(CXX_COMPILER)
  list(APPEND common_args -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
if(SANITIZE_FLAGS)
  list(APPEND common_args "-DCMAKE_CXX_FLAGS=${SANITIZE_FLAGS}"
    "-DCMAKE_EXE_LINKER_FLAGS=${SANITIZE_FLAGS}")
endif()
run("configuring tests/install" ${CMAKE_COMMAND} -S ${COLLMAP_SOURCE_DIR}/tests/install
    -B ${consumer} ${common_args})
file(STRINGS ${consumer}/CMakeCache.txt collmap_dir REGEX "^collmap_DIR:")
if(NOT collmap_dir MATCHES "^collmap_DIR:PATH=${prefix_re}/lib[^/]*/cmake/collmap$")
  message(FATAL_ERROR "tests/install found collmap elsewhere: ${collmap_dir}")
endif()
message(STATUS "Configured tests/install against ${prefix}")

run("building tests/install" ${CMAKE_COMMAND} --build ${consumer} --config Release)
# The -H lines ('. /path/header', one dot per nesting level) of the public-headers unit.
string(REGEX MATCHALL "(^|\n)\\.+ [^\n]+" included "${run_output}")
string(REGEX MATCHALL "[^\n]*${prefix_re}/include/collmap/[^\n]*" from_prefix "${included}")
if(NOT from_prefix)
  message("${run_output}")
  message(FATAL_ERROR "the public-headers unit read no header from ${prefix}/include/collmap "
                      "(no -H output?)")
endif()
set(forbidden_re "/(fcl|CGAL|ompl[^/]*|assimp|yaml-cpp|nlohmann|ccd|octomap|boost|urdf[a-z_]*|console_bridge)/|/tinyxml\\.h")
string(APPEND forbidden_re "|${source_re}/(core|paths|shapes|analysis)/include/")
string(REGEX MATCHALL "[^\n]*(${forbidden_re})[^\n]*" forbidden "${included}")
if(forbidden)
  list(JOIN forbidden "\n" forbidden)
  message(FATAL_ERROR "the public headers read headers they must not:\n${forbidden}")
endif()
message(STATUS "Built tests/install; the public headers read collmap headers from the prefix "
               "and no FCL, CGAL, OMPL, assimp, urdfdom, yaml-cpp or nlohmann_json header")

# 4. Run the consumer (multi-config generators put it in a Release folder).
set(app ${consumer}/app)
if(NOT EXISTS ${app})
  set(app ${consumer}/Release/app)
endif()
execute_process(COMMAND ${app} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tests/install app failed (${rc})")
endif()

# 5. The map-only consumer: find_package(collmap COMPONENTS map) and collmap::map.
set(map_consumer ${WORK_DIR}/map_consumer)
run("configuring tests/install/map_only" ${CMAKE_COMMAND}
    -S ${COLLMAP_SOURCE_DIR}/tests/install/map_only -B ${map_consumer} ${common_args})
file(STRINGS ${map_consumer}/CMakeCache.txt looked_for
     REGEX "^(CGAL|ompl|OMPL|Boost|GMP|MPFR|gmp|mpfr)_DIR:")
if(looked_for)
  list(JOIN looked_for "\n" looked_for)
  message(FATAL_ERROR "find_package(collmap COMPONENTS map) looked for more than it needs:\n"
                      "${looked_for}")
endif()
run("building tests/install/map_only" ${CMAKE_COMMAND} --build ${map_consumer} --config Release
    --verbose)
set(build_output "${run_output}")
# The compile and link command lines (they name main.cpp or the map_app executable), and the
# -H lines of its one unit.
string(REGEX MATCHALL "[^\n]*(main\\.cpp|-o [^ \n]*map_app)[^\n]*" commands "${build_output}")
string(REGEX MATCHALL "(^|\n)\\.+ [^\n]+" included "${build_output}")
if(NOT commands OR NOT included)
  message("${build_output}")
  message(FATAL_ERROR "no compile or link line, or no -H output, in the map_only build")
endif()
list(JOIN commands "\n" commands)
set(forbidden_re "CGAL|[Oo][Mm][Pp][Ll]|gmp|mpfr|[Bb]oost")
string(REGEX MATCHALL "[^\n]*(${forbidden_re})[^\n]*" forbidden "${commands}")
string(REGEX MATCHALL "[^\n]*/(CGAL|ompl[^/]*|boost|gmp[^/]*|mpfr[^/]*)[/.][^\n]*" forbidden_headers
       "${included}")
if(forbidden OR forbidden_headers)
  list(JOIN forbidden "\n" forbidden)
  list(JOIN forbidden_headers "\n" forbidden_headers)
  message(FATAL_ERROR "the map_only consumer compiles or links against CGAL, OMPL, GMP, MPFR or "
                      "Boost:\n${forbidden}\n${forbidden_headers}")
endif()
set(map_app ${map_consumer}/map_app)
if(NOT EXISTS ${map_app})
  set(map_app ${map_consumer}/Release/map_app)
endif()
if(NM)
  run("nm ${map_app}" ${NM} -C ${map_app})
  string(REGEX MATCHALL "[^\n]*(CGAL::|ompl::|__gmp|mpfr_)[^\n]*" symbols "${run_output}")
  if(symbols)
    list(JOIN symbols "\n" symbols)
    message(FATAL_ERROR "map_app holds CGAL, OMPL, GMP or MPFR symbols:\n${symbols}")
  endif()
endif()
message(STATUS "Built tests/install/map_only with collmap::map: no CGAL, OMPL, GMP, MPFR or Boost "
               "looked for, read, linked or in its symbols")
execute_process(COMMAND ${map_app} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tests/install/map_only map_app failed (${rc})")
endif()
