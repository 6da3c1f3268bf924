# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per library folder.
function(collmap_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main collmap_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    COLLMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    COLLMAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(paths)
add_subdirectory(shapes)
add_subdirectory(analysis)
add_subdirectory(apps)
