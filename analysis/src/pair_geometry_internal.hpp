// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/analysis/disc_collision_area.hpp>
#include <collmap/analysis/robot.hpp>

#include <array>
#include <optional>

namespace collmap::analysis::internal {

/// The translation-plane collision area of a disc pair, with the high robot on high_timing.
DiscCollisionArea disc_collision_area(const Robot& high, const Robot& low, const Timing& high_timing,
                                      const TimeGrid& grid);

/// ray_exit along each direction.
std::array<std::optional<double>, 4> exact_distances(const DiscCollisionArea& area,
                                                     const std::array<Vec2, 4>& directions,
                                                     double max_translation);

}  // namespace collmap::analysis::internal
