# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)
include(GoogleTest)

# The slow tier: tests whose suite name starts with "Slow" (CTest label `slow`). They skip unless
# the environment says COLLMAP_SLOW_TESTS=1, e.g.
#   COLLMAP_SLOW_TESTS=1 ctest --test-dir build -L slow -j2 --output-on-failure
# With this option ON, CTest sets that variable for them and every `ctest` runs them.
option(COLLMAP_SLOW_TESTS "Run the slow test tier (label slow) with every ctest" OFF)

# One test executable per library folder; its Slow* tests form the slow tier.
function(collmap_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main collmap_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    COLLMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    COLLMAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-Slow*")
  set(slow_properties LABELS slow TIMEOUT 7200)
  if(COLLMAP_SLOW_TESTS)
    list(APPEND slow_properties ENVIRONMENT COLLMAP_SLOW_TESTS=1)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "Slow*"
    PROPERTIES ${slow_properties})
endfunction()

add_subdirectory(core)
add_subdirectory(paths)
add_subdirectory(shapes)
add_subdirectory(analysis)
add_subdirectory(apps)
add_subdirectory(fuzz)
add_subdirectory(docs)

# The rooms: no include runs from a room up to a later one, and every header names its room
# (tests/tools/check_rooms.cmake holds the order); the self-test plants violations in a fixture.
add_test(NAME collmap.include_rooms
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -P ${PROJECT_SOURCE_DIR}/tests/tools/check_rooms.cmake)
add_test(NAME collmap.include_rooms_selftest
  COMMAND ${CMAKE_COMMAND} -DCOLLMAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -P ${PROJECT_SOURCE_DIR}/tests/tools/check_rooms_selftest.cmake)

# The installed package as a consumer sees it: at test time, install this build into a prefix
# under the build folder, build tests/install against it and run its app
# (tests/install/run_install_test.cmake).
option(COLLMAP_TEST_INSTALL "Test the installed package with the tests/install consumer" ON)
if(COLLMAP_TEST_INSTALL AND COLLMAP_INSTALL)
  string(REPLACE ";" "|" _collmap_deps_prefix_path "${CMAKE_PREFIX_PATH}")
  # An instrumented install needs an instrumented consumer (the sanitizer runtimes link there).
  list(JOIN COLLMAP_SANITIZE_FLAGS " " _collmap_sanitize_flags)
  add_test(NAME collmap.install_consumer
    COMMAND ${CMAKE_COMMAND}
      -DCOLLMAP_BUILD_DIR=${PROJECT_BINARY_DIR}
      -DCOLLMAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
      -DCONFIG=$<CONFIG>
      -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
      -DGENERATOR=${CMAKE_GENERATOR}
      -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
      -DNM=${CMAKE_NM}
      -DDEPS_PREFIX_PATH=${_collmap_deps_prefix_path}
      "-DSANITIZE_FLAGS=${_collmap_sanitize_flags}"
      -P ${PROJECT_SOURCE_DIR}/tests/install/run_install_test.cmake)
  set_tests_properties(collmap.install_consumer PROPERTIES TIMEOUT 300 LABELS install)
endif()
