# SPDX-License-Identifier: MIT
# A project that needs only collision regions and avoidance: it asks the installed collmap
# package for the map component and links collmap::map, so neither CGAL nor OMPL (nor GMP,
# MPFR, Boost) is looked for, compiled against or linked. run_install_test.cmake builds it and
# checks its cache, its compile line and its link line for them.
cmake_minimum_required(VERSION 3.21)
project(collmap_map_consumer LANGUAGES CXX)

option(COLLMAP_CONSUMER_WERROR "Treat compiler warnings as errors" OFF)
option(COLLMAP_CONSUMER_LIST_INCLUDES
  "Print every header main.cpp includes (-H), for run_install_test.cmake" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(collmap 0.1 REQUIRED COMPONENTS map)
add_executable(map_app main.cpp)
target_link_libraries(map_app PRIVATE collmap::map)
# crossing_discs.hpp, shared with the consumer one folder up.
target_include_directories(map_app PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(map_app PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wold-style-cast $<$<BOOL:${COLLMAP_CONSUMER_WERROR}>:-Werror>
    $<$<BOOL:${COLLMAP_CONSUMER_LIST_INCLUDES}>:-H>)
endif()
