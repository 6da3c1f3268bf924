// SPDX-License-Identifier: MIT
// analysis/map: the collision map: a pair's region in (t, s), its box and the low robot's TLVSTC.
#pragma once

#include <collmap/analysis/map/collision_region.hpp>
#include <collmap/core/timing.hpp>

#include <cstddef>
#include <optional>
#include <vector>

namespace collmap::analysis {

/// One point of a TLVSTC (traveled length versus servo time curve).
struct TlvstcPoint {
  double t = 0.0;  //!< servo time, s
  double s = 0.0;  //!< traveled length of the low robot, m
};

/// s(t_k) of a timing at every sample of grid.
std::vector<TlvstcPoint> tlvstc(const Timing& timing, const TimeGrid& grid);

/// Number of samples a timing must be checked over: the grid's, extended until the timing has
/// arrived (the region stays the last sample's after the grid ends).
std::size_t samples_to_check(const CollisionRegion& region, const Timing& timing);

/// The first sample k at which timing's s(t_k) lies in region.at(k), or nullopt when the TLVSTC
/// never meets the region (over samples_to_check(region, timing) samples).
std::optional<std::size_t> first_collision(const CollisionRegion& region, const Timing& timing);

/// True when the TLVSTC of timing meets the region at some sample.
inline bool collides(const CollisionRegion& region, const Timing& timing) {
  return first_collision(region, timing).has_value();
}

}  // namespace collmap::analysis
