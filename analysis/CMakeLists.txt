# SPDX-License-Identifier: MIT
add_library(collmap_analysis
  src/library_versions.cpp
)
add_library(collmap::analysis ALIAS collmap_analysis)
set_target_properties(collmap_analysis PROPERTIES EXPORT_NAME analysis OUTPUT_NAME collmap_analysis)
target_include_directories(collmap_analysis PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(collmap_analysis PUBLIC collmap::core collmap::paths collmap::shapes
  PRIVATE CGAL::CGAL collmap_dep::ompl collmap_warnings)
