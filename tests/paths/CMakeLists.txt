# SPDX-License-Identifier: MIT
collmap_add_test_suite(collmap_paths_tests
  SOURCES
    line_path_test.cpp
    polyline_path_test.cpp
    arc_path_test.cpp
    bezier_path_test.cpp
    spline_path_test.cpp
    path_factory_test.cpp
  LIBS collmap::paths)
