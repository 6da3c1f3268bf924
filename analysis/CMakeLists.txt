# SPDX-License-Identifier: MIT
add_library(collmap_analysis
  src/areas/collision_area.cpp
  src/areas/footprint_projection.cpp
  src/areas/region_outline.cpp
  src/avoidance/convex_polygon.cpp
  src/avoidance/disc_collision_area.cpp
  src/avoidance/speed_reduction.cpp
  src/avoidance/time_delay.cpp
  src/avoidance/translation.cpp
  src/certificate/certificate.cpp
  src/library_versions.cpp
  src/map/collision_box.cpp
  src/map/collision_region.cpp
  src/map/tlvstc.cpp
  src/pair/chosen_avoidance.cpp
  src/pair/pair_analysis.cpp
  src/pair/robot.cpp
  src/pair/surroundings.cpp
  src/pair/velocity_study.cpp
  src/planning/coordination.cpp
  src/planning/plan.cpp
  src/planning/space_time_checker.cpp
  src/planning/space_time_planner.cpp
  src/regions/disc_region.cpp
  src/regions/general_region.cpp
)
add_library(collmap::analysis ALIAS collmap_analysis)
set_target_properties(collmap_analysis PROPERTIES EXPORT_NAME analysis OUTPUT_NAME collmap_analysis)
target_include_directories(collmap_analysis PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# CGAL's exact kernel needs GMP and MPFR at link time, so CGAL::CGAL is exported (and found by
# collmapConfig.cmake). OMPL likewise: space_time_planner.cpp calls it, so collmap_dep::ompl is a
# link dependency of the installed library and collmapConfig.cmake finds OMPL and recreates the
# wrapper (cmake/CollmapOmplTarget.cmake). OMPL headers stay in .cpp files.
target_link_libraries(collmap_analysis PUBLIC collmap::core collmap::paths collmap::shapes
  PRIVATE CGAL::CGAL collmap_dep::ompl Threads::Threads
          $<BUILD_INTERFACE:collmap_warnings>)
