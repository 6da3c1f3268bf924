# SPDX-License-Identifier: MIT
add_library(collmap_paths
  src/line_path.cpp
  src/polyline_path.cpp
  src/arc_path.cpp
  src/cubic_chain.cpp
  src/bezier_path.cpp
  src/spline_path.cpp
  src/translated_path.cpp
  src/trajectory.cpp
  src/path_factory.cpp
)
add_library(collmap::paths ALIAS collmap_paths)
set_target_properties(collmap_paths PROPERTIES EXPORT_NAME paths OUTPUT_NAME collmap_paths)
target_include_directories(collmap_paths PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(collmap_paths PUBLIC collmap::core
  PRIVATE $<BUILD_INTERFACE:collmap_warnings>)
