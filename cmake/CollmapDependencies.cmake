# SPDX-License-Identifier: MIT
# Every third-party package, found once, with shims for the ones that lack a namespaced target.
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ccd REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(assimp REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
find_package(ompl REQUIRED)
find_package(urdfdom REQUIRED)

# FCL 0.7 exports a bare `fcl` target: wrap it under a namespace.
if(NOT TARGET collmap_dep::fcl)
  add_library(collmap_dep::fcl INTERFACE IMPORTED)
  set_target_properties(collmap_dep::fcl PROPERTIES INTERFACE_LINK_LIBRARIES "fcl;ccd")
endif()

# OMPL 1.5.2 has no target: collmap_dep::ompl (cmake/CollmapOmplTarget.cmake, also installed
# for the package config), with the compile interface its headers need added here.
if(NOT TARGET collmap_dep::ompl)
  include(${CMAKE_CURRENT_LIST_DIR}/CollmapOmplTarget.cmake)
  set_target_properties(collmap_dep::ompl PROPERTIES
    INTERFACE_LINK_LIBRARIES "Boost::headers;Boost::serialization;Eigen3::Eigen")
endif()

# urdfdom (Debian 3.0) exports urdfdom::urdfdom_model, which brings console_bridge, TinyXML and
# urdfdom_headers; collmap_shapes reads URDF files with it and calls TinyXML and console_bridge
# directly (an XML error's line; urdfdom's messages collected instead of printed).
if(NOT TARGET collmap_dep::urdfdom)
  add_library(collmap_dep::urdfdom INTERFACE IMPORTED)
  set_target_properties(collmap_dep::urdfdom PROPERTIES
    INTERFACE_LINK_LIBRARIES "urdfdom::urdfdom_model;console_bridge::console_bridge")
endif()
