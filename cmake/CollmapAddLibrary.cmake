# SPDX-License-Identifier: MIT
# collmap_add_library(<name> SOURCES <file>... [PUBLIC <dep>...] [PRIVATE <dep>...]
#                     [INCLUDE_DIR <dir>] [PRIVATE_INCLUDE_DIR <dir>])
# One collmap library: the target collmap_<name> (file libcollmap_<name>), its alias
# collmap::<name> and export name <name>, public headers from INCLUDE_DIR (default: include/ of
# the calling folder) in the build and from the install prefix's include/ when installed, the
# warnings of our own code, and a place in the list of installed libraries
# (global property COLLMAP_LIBRARIES, read by the top-level install rules).
function(collmap_add_library name)
  cmake_parse_arguments(ARG "" "INCLUDE_DIR;PRIVATE_INCLUDE_DIR" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(NOT ARG_SOURCES OR ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "collmap_add_library(${name}): expected SOURCES and known keywords only "
                        "(got: ${ARG_UNPARSED_ARGUMENTS})")
  endif()
  if(NOT ARG_INCLUDE_DIR)
    set(ARG_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
  endif()
  set(target collmap_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(collmap::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${ARG_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(ARG_PRIVATE_INCLUDE_DIR)
    target_include_directories(${target} PRIVATE ${ARG_PRIVATE_INCLUDE_DIR})
  endif()
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC}
    PRIVATE ${ARG_PRIVATE} $<BUILD_INTERFACE:collmap_warnings>)
  set_property(GLOBAL APPEND PROPERTY COLLMAP_LIBRARIES ${target})
endfunction()
