# SPDX-License-Identifier: MIT
# The analysis in four libraries over one header tree (include/collmap/analysis/<room>/):
#   collmap::map       rooms map, regions, avoidance, certificate, pair: the collision map of a
#                      pair, every avoidance of it and the choice among them; needs neither CGAL
#                      nor OMPL.
#   collmap::areas     room areas: the translation-plane collision areas, footprint projection
#                      and region outline, exact with CGAL (GMP and MPFR at link time).
#   collmap::planning  room planning: coordination, prioritized plans, the space-time checker
#                      and the OMPL space-time planner.
#   collmap::analysis  all three, and analysis_library_versions().
# CGAL and OMPL headers stay in .cpp files; their libraries are link dependencies of the
# installed static libraries (collmapConfig.cmake finds them for the components that need them).
set(collmap_analysis_include ${CMAKE_CURRENT_SOURCE_DIR}/include)
set(collmap_analysis_src ${CMAKE_CURRENT_SOURCE_DIR}/src)

collmap_add_library(map
  SOURCES
    src/avoidance/convex_polygon.cpp
    src/avoidance/disc_collision_area.cpp
    src/avoidance/speed_reduction.cpp
    src/avoidance/time_delay.cpp
    src/avoidance/translation.cpp
    src/certificate/certificate.cpp
    src/map/collision_box.cpp
    src/map/collision_region.cpp
    src/map/tlvstc.cpp
    src/pair/chosen_avoidance.cpp
    src/pair/pair_analysis.cpp
    src/pair/robot.cpp
    src/pair/surroundings.cpp
    src/pair/velocity_study.cpp
    src/pair/work_budget.cpp
    src/regions/disc_region.cpp
    src/regions/general_region.cpp
  INCLUDE_DIR ${collmap_analysis_include}
  PRIVATE_INCLUDE_DIR ${collmap_analysis_src}
  PUBLIC collmap::core collmap::paths collmap::shapes
  PRIVATE Threads::Threads)

collmap_add_library(areas
  SOURCES
    src/areas/collision_area.cpp
    src/areas/footprint_projection.cpp
    src/areas/region_outline.cpp
  INCLUDE_DIR ${collmap_analysis_include}
  PRIVATE_INCLUDE_DIR ${collmap_analysis_src}
  PUBLIC collmap::map
  PRIVATE CGAL::CGAL)

collmap_add_library(planning
  SOURCES
    src/planning/coordination.cpp
    src/planning/plan.cpp
    src/planning/space_time_checker.cpp
    src/planning/space_time_planner.cpp
  INCLUDE_DIR ${collmap_analysis_include}
  PRIVATE_INCLUDE_DIR ${collmap_analysis_src}
  PUBLIC collmap::map
  PRIVATE collmap_dep::ompl Threads::Threads)

collmap_add_library(analysis
  SOURCES src/library_versions.cpp
  INCLUDE_DIR ${collmap_analysis_include}
  PUBLIC collmap::map collmap::areas collmap::planning
  PRIVATE CGAL::CGAL collmap_dep::ompl)
