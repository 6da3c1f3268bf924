# SPDX-License-Identifier: MIT
collmap_add_library(core
  SOURCES
    src/error.cpp
    src/spec_checks.cpp
    src/input_file.cpp
    src/interval_set.cpp
    src/time_grid.cpp
    src/velocity_profile.cpp
    src/servo_timing.cpp
    src/piecewise_linear_timing.cpp
    src/delayed_timing.cpp
    src/scenario_reader.cpp
    src/scenario_writer.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp)
