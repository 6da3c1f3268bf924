# SPDX-License-Identifier: MIT
add_library(collmap_analysis
  src/certificate.cpp
  src/collision_box.cpp
  src/collision_region.cpp
  src/convex_polygon.cpp
  src/disc_collision_area.cpp
  src/disc_region.cpp
  src/general_region.cpp
  src/library_versions.cpp
  src/pair_analysis.cpp
  src/robot.cpp
  src/speed_reduction.cpp
  src/time_delay.cpp
  src/tlvstc.cpp
  src/translation.cpp
  src/velocity_study.cpp
)
add_library(collmap::analysis ALIAS collmap_analysis)
set_target_properties(collmap_analysis PROPERTIES EXPORT_NAME analysis OUTPUT_NAME collmap_analysis)
target_include_directories(collmap_analysis PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(collmap_analysis PUBLIC collmap::core collmap::paths collmap::shapes
  PRIVATE CGAL::CGAL collmap_dep::ompl Threads::Threads collmap_warnings)
