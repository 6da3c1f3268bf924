# SPDX-License-Identifier: MIT
collmap_add_test_suite(collmap_paths_tests
  SOURCES
    line_path_test.cpp
  LIBS collmap::paths)
