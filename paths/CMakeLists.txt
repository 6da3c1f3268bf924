# SPDX-License-Identifier: MIT
collmap_add_library(paths
  SOURCES
    src/line_path.cpp
    src/polyline_path.cpp
    src/arc_path.cpp
    src/cubic_chain.cpp
    src/bezier_path.cpp
    src/spline_path.cpp
    src/translated_path.cpp
    src/trajectory.cpp
    src/path_factory.cpp
  PUBLIC collmap::core)
