# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.21)
project(collmap VERSION 0.1.0 LANGUAGES CXX)

option(COLLMAP_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(COLLMAP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(COLLMAP_BUILD_BENCHMARKS "Build collmap_bench (Google Benchmark)" ON)
option(COLLMAP_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(COLLMAP_FUZZ "Build the libFuzzer harnesses of tests/fuzz (Clang only)" OFF)
option(COLLMAP_INSTALL "Generate the install rules and the collmap package config"
  ${PROJECT_IS_TOP_LEVEL})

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

# Sanitizers for every target of the build (libraries, tests, the command), so that the whole test
# suite runs instrumented (./build.sh sanitize). Any report aborts the process: a test that
# triggers one fails. -g1 keeps line numbers in the reports at little compile cost.
if(COLLMAP_SANITIZE)
  set(COLLMAP_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  add_compile_options(${COLLMAP_SANITIZE_FLAGS} -g1)
  add_link_options(${COLLMAP_SANITIZE_FLAGS})
endif()
# libFuzzer: every target instrumented for coverage and with ASan + UBSan; the harnesses add
# -fsanitize=fuzzer at link time (tests/fuzz/CMakeLists.txt).
if(COLLMAP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "COLLMAP_FUZZ needs Clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(COLLMAP_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  add_compile_options(-fsanitize=fuzzer-no-link ${COLLMAP_FUZZ_FLAGS} -g1)
  add_link_options(${COLLMAP_FUZZ_FLAGS})
endif()

include(GNUInstallDirs)
include(cmake/CollmapDependencies.cmake)
include(cmake/CollmapAddLibrary.cmake)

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

# The installed package: public headers, the static libraries of collmap_add_library() and the
# umbrella target, exported as collmap::core, ::paths, ::shapes, ::map, ::areas, ::planning,
# ::analysis and ::collmap, so that a consumer needs only find_package(collmap) and
# target_link_libraries(... collmap::collmap) (or find_package(collmap COMPONENTS map) and
# collmap::map, which needs neither CGAL nor OMPL).
if(COLLMAP_INSTALL)
  include(CMakePackageConfigHelpers)
  set(COLLMAP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/collmap)
  install(DIRECTORY core/include/ paths/include/ shapes/include/ analysis/include/
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
    FILES_MATCHING PATTERN "*.hpp")
  get_property(collmap_libraries GLOBAL PROPERTY COLLMAP_LIBRARIES)
  install(TARGETS ${collmap_libraries} collmap_collmap
    EXPORT collmapTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(TARGETS collmap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT collmapTargets
    NAMESPACE collmap::
    DESTINATION ${COLLMAP_INSTALL_CMAKEDIR})
  configure_package_config_file(cmake/collmapConfig.cmake.in
    ${PROJECT_BINARY_DIR}/collmapConfig.cmake
    INSTALL_DESTINATION ${COLLMAP_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/collmapConfigVersion.cmake
    COMPATIBILITY SameMajorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/collmapConfig.cmake
                ${PROJECT_BINARY_DIR}/collmapConfigVersion.cmake
                cmake/CollmapOmplTarget.cmake
    DESTINATION ${COLLMAP_INSTALL_CMAKEDIR})
endif()

if(COLLMAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(COLLMAP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The Python package `collmap` (python/): on by default when Python 3 (interpreter and
# development files) and pybind11 are found; off by default in the sanitizer and fuzz builds,
# whose instrumented module an uninstrumented interpreter cannot load. build.sh names Debian's
# interpreter (-DPython3_EXECUTABLE=/usr/bin/python3), the one its packages install into.
set(collmap_python_default OFF)
if(NOT COLLMAP_SANITIZE AND NOT COLLMAP_FUZZ)
  find_package(Python3 3.7 COMPONENTS Interpreter Development.Module QUIET)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    set(collmap_python_default ON)
  endif()
endif()
option(COLLMAP_PYTHON "Build the collmap Python package (pybind11)" ${collmap_python_default})
if(COLLMAP_PYTHON)
  add_subdirectory(python)
elseif(COLLMAP_BUILD_TESTS)
  # Shown as skipped (exit code 77), so that a build without the package says so.
  add_test(NAME collmap.python
    COMMAND sh -c "echo 'the Python package is not built (COLLMAP_PYTHON=OFF: Python 3 development files or pybind11 not found, or a sanitizer or fuzz build)'; exit 77")
  set_tests_properties(collmap.python PROPERTIES SKIP_RETURN_CODE 77 LABELS python)
endif()
