# SPDX-License-Identifier: MIT
add_library(collmap_core
  src/error.cpp
  src/input_file.cpp
  src/interval_set.cpp
  src/time_grid.cpp
  src/velocity_profile.cpp
  src/servo_timing.cpp
  src/piecewise_linear_timing.cpp
  src/delayed_timing.cpp
  src/scenario_reader.cpp
  src/scenario_writer.cpp
)
add_library(collmap::core ALIAS collmap_core)
set_target_properties(collmap_core PROPERTIES EXPORT_NAME core OUTPUT_NAME collmap_core)
target_include_directories(collmap_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(collmap_core PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp $<BUILD_INTERFACE:collmap_warnings>)
