# SPDX-License-Identifier: MIT
collmap_add_test_suite(collmap_shapes_tests
  SOURCES
    body_test.cpp
    convex_hull_test.cpp
    disc_test.cpp
    mesh_loader_test.cpp
    proximity_query_test.cpp
    urdf_test.cpp
  LIBS collmap::shapes)
# convex_hull_test.cpp checks the private hull code directly.
target_include_directories(collmap_shapes_tests PRIVATE ${PROJECT_SOURCE_DIR}/shapes/src)
