// SPDX-License-Identifier: MIT
#include <collmap/analysis/map/collision_region.hpp>

#include <collmap/core/error.hpp>

#include <string>

namespace collmap::analysis {

CollisionRegion::CollisionRegion(TimeGrid grid, double low_length, std::vector<IntervalSet> samples)
    : grid_(grid), low_length_(low_length), samples_(std::move(samples)) {
  if (samples_.size() != grid_.size()) {
    throw InvalidInput("collision region: " + std::to_string(samples_.size()) +
                       " samples for a grid of " + std::to_string(grid_.size()));
  }
  if (!(low_length_ > 0.0)) throw InvalidInput("collision region: low path length must be > 0");
}

bool CollisionRegion::empty() const {
  for (const IntervalSet& s : samples_) {
    if (!s.empty()) return false;
  }
  return true;
}

}  // namespace collmap::analysis
