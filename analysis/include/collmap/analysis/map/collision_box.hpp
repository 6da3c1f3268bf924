// SPDX-License-Identifier: MIT
// analysis/map: the collision map: a pair's region in (t, s), its box and the low robot's TLVSTC.
#pragma once

#include <collmap/analysis/map/collision_region.hpp>

#include <optional>

namespace collmap::analysis {

/// The box around a collision region (the paper's Fig. 2): k_s, k_e, l_s, l_e.
struct CollisionBox {
  double t_start = 0.0;  //!< first sample with a non-empty region, s
  double t_end = 0.0;    //!< last sample with a non-empty region, s
  double s_min = 0.0;    //!< smallest interval end over the region, m
  double s_max = 0.0;    //!< largest interval end over the region, m
};

/// The region's box, or nullopt when the region is empty.
std::optional<CollisionBox> collision_box(const CollisionRegion& region);

}  // namespace collmap::analysis
