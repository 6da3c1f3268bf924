// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/analysis/disc_collision_area.hpp>
#include <collmap/analysis/robot.hpp>

#include <array>
#include <optional>

namespace collmap::analysis::internal {

/// The translation-plane collision area of a disc pair, with the high robot on high_timing, at
/// the grid's samples (substeps = 1). With substeps > 1 it is a superset of the continuous-time
/// area: centers every period / substeps, radius grown by how far the relative position can move
/// in half a substep; a translation outside it is collision-free at every time.
DiscCollisionArea disc_collision_area(const Robot& high, const Robot& low, const Timing& high_timing,
                                      const TimeGrid& grid, int substeps = 1);

/// ray_exit along each direction.
std::array<std::optional<double>, 4> exact_distances(const DiscCollisionArea& area,
                                                     const std::array<Vec2, 4>& directions,
                                                     double max_translation);

}  // namespace collmap::analysis::internal
