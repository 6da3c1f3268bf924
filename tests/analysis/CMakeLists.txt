# SPDX-License-Identifier: MIT
collmap_add_test_suite(collmap_analysis_tests
  SOURCES
    certificate_test.cpp
    collision_area_test.cpp
    collision_box_test.cpp
    collision_region_test.cpp
    disc_collision_area_test.cpp
    disc_region_test.cpp
    general_region_test.cpp
    independent_check_test.cpp
    mesh_scenarios_test.cpp
    urdf_scenario_test.cpp
    own_timing_test.cpp
    padding_test.cpp
    pair_analysis_test.cpp
    plan_test.cpp
    region_outline_test.cpp
    time_delay_test.cpp
    space_time_planner_test.cpp
    speed_reduction_test.cpp
    tlvstc_test.cpp
    translation_test.cpp
    velocity_study_test.cpp
    work_budget_test.cpp
  LIBS collmap::analysis)
