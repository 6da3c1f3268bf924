# SPDX-License-Identifier: MIT
add_library(collmap_analysis
  src/certificate.cpp
  src/collision_area.cpp
  src/collision_box.cpp
  src/collision_region.cpp
  src/convex_polygon.cpp
  src/coordination.cpp
  src/disc_collision_area.cpp
  src/disc_region.cpp
  src/footprint_projection.cpp
  src/general_region.cpp
  src/library_versions.cpp
  src/multi_robot.cpp
  src/pair_analysis.cpp
  src/plan.cpp
  src/region_outline.cpp
  src/robot.cpp
  src/space_time_planner.cpp
  src/speed_reduction.cpp
  src/time_delay.cpp
  src/tlvstc.cpp
  src/translation.cpp
  src/velocity_study.cpp
  src/work_budget.cpp
)
add_library(collmap::analysis ALIAS collmap_analysis)
set_target_properties(collmap_analysis PROPERTIES EXPORT_NAME analysis OUTPUT_NAME collmap_analysis)
target_include_directories(collmap_analysis PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# CGAL's exact kernel needs GMP and MPFR at link time, so CGAL::CGAL is exported (and found by
# collmapConfig.cmake). OMPL likewise: space_time_planner.cpp calls it, so collmap_dep::ompl is a
# link dependency of the installed library and collmapConfig.cmake finds OMPL and recreates the
# wrapper (cmake/CollmapOmplTarget.cmake). OMPL headers stay in .cpp files.
target_link_libraries(collmap_analysis PUBLIC collmap::core collmap::paths collmap::shapes
  PRIVATE CGAL::CGAL collmap_dep::ompl Threads::Threads
          $<BUILD_INTERFACE:collmap_warnings>)
