// SPDX-License-Identifier: MIT
// apps/figures: SVG figures: the drawing kit and one file per figure.
#pragma once

#include "report/report_reader.hpp"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace collmap::cli {

/// The workspace figure of report.pairs[pair] as SVG text (the paper's Figs. 1, 6 and 7): every
/// robot's path with start and goal, the pair's outlines at the box's t_start and t_end (or at
/// t = 0 without a box), the low robot's path translated by the exact distances of cases 1-4
/// (dashed) and by the optimal translation, and the obstacles; metres on both axes at the same
/// scale. pair must be a valid index.
std::string paths_figure(const Report& report, std::size_t pair);

/// The collision map of report.pairs[pair] as SVG text (the paper's Figs. 2-5): the collision
/// region as bars of one servo period merged into polygons, the collision box, the low robot's
/// TLVSTC, the TLVSTC delayed by the minimal delay and the speed-reduced one, over servo time t (s)
/// and traveled length s (m). pair must be a valid index.
std::string map_figure(const Report& report, std::size_t pair);

/// The collision and non-collision areas of report.pairs[pair] as SVG text (the paper's Fig. 9),
/// in the plane of the low robot's start point (its start + the translation delta): the
/// collision area A filled, the non-collision areas labelled "B: <high> passes first" and
/// "C: <low> passes first", the original start, the start points of cases 1-4 (start + exact
/// distance x direction) and of the optimal translation, both paths faintly, the window of the
/// areas; metres on both axes at the same scale. pair must be a valid index whose areas were
/// computed (pairs[pair].areas->status == "computed"); throws std::invalid_argument otherwise.
std::string areas_figure(const Report& report, std::size_t pair);

/// A velocity study as SVG text: the exact (solid) and paper (dashed) distances of the four
/// translation cases against the high robot's speed factor f.
std::string study_figure(const Study& study);

/// The pose [x, y, yaw] of a trajectory at time t, linear between samples (yaw the short way
/// round), held at the first and last sample outside them; trajectory must not be empty.
std::array<double, 3> pose_at(const std::vector<std::array<double, 5>>& trajectory, double t);

}  // namespace collmap::cli
