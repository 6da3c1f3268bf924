# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.21)
project(collmap VERSION 0.1.0 LANGUAGES CXX)

option(COLLMAP_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(COLLMAP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(COLLMAP_BUILD_BENCHMARKS "Build collmap_bench (Google Benchmark)" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(COLLMAP_CCACHE ccache)
if(COLLMAP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${COLLMAP_CCACHE}")
endif()

include(cmake/CollmapDependencies.cmake)

# Warnings for our own code, through one interface target.
add_library(collmap_warnings INTERFACE)
target_compile_options(collmap_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wconversion
  -Wno-sign-conversion)
if(COLLMAP_WERROR)
  target_compile_options(collmap_warnings INTERFACE -Werror)
endif()

add_subdirectory(core)
add_subdirectory(paths)
add_subdirectory(shapes)
add_subdirectory(analysis)

add_library(collmap_collmap INTERFACE)
add_library(collmap::collmap ALIAS collmap_collmap)
set_target_properties(collmap_collmap PROPERTIES EXPORT_NAME collmap)
target_link_libraries(collmap_collmap INTERFACE collmap::core collmap::paths collmap::shapes
  collmap::analysis)

add_subdirectory(apps)

if(COLLMAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
