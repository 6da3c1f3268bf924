# SPDX-License-Identifier: MIT
collmap_add_test_suite(collmap_core_tests
  SOURCES
    error_test.cpp
    interval_set_test.cpp
    time_grid_test.cpp
    velocity_profile_test.cpp
    piecewise_linear_timing_test.cpp
    delayed_timing_test.cpp
    plane_geometry_test.cpp
    scenario_test.cpp
    spec_checks_test.cpp
  LIBS collmap::core)
