# SPDX-License-Identifier: MIT
add_library(collmap_shapes
  src/body.cpp
  src/convex_hull_2d.cpp
  src/convex_hull_3d.cpp
  src/disc.cpp
  src/library_versions.cpp
  src/mesh_loader.cpp
  src/proximity_query.cpp
)
add_library(collmap::shapes ALIAS collmap_shapes)
set_target_properties(collmap_shapes PROPERTIES EXPORT_NAME shapes OUTPUT_NAME collmap_shapes)
target_include_directories(collmap_shapes PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(collmap_shapes PUBLIC collmap::core
  PRIVATE collmap_dep::fcl assimp::assimp $<BUILD_INTERFACE:collmap_warnings>)
