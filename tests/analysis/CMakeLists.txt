# SPDX-License-Identifier: MIT
collmap_add_test_suite(collmap_analysis_tests
  SOURCES
    collision_box_test.cpp
    collision_region_test.cpp
    disc_region_test.cpp
    time_delay_test.cpp
    speed_reduction_test.cpp
    tlvstc_test.cpp
    scratch_test.cpp
  LIBS collmap::analysis)
