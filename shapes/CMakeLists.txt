# SPDX-License-Identifier: MIT
collmap_add_library(shapes
  SOURCES
    src/body.cpp
    src/convex_hull_2d.cpp
    src/convex_hull_3d.cpp
    src/disc.cpp
    src/library_versions.cpp
    src/mesh_loader.cpp
    src/proximity_query.cpp
    src/urdf_loader.cpp
  PUBLIC collmap::core
  PRIVATE collmap_dep::fcl assimp::assimp collmap_dep::urdfdom)
