# SPDX-License-Identifier: MIT
collmap_add_test_suite(collmap_shapes_tests
  SOURCES
    disc_test.cpp
  LIBS collmap::shapes)
