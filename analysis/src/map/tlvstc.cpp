// SPDX-License-Identifier: MIT
#include <collmap/analysis/map/tlvstc.hpp>

#include <algorithm>

namespace collmap::analysis {

std::vector<TlvstcPoint> tlvstc(const Timing& timing, const TimeGrid& grid) {
  std::vector<TlvstcPoint> out(grid.size());
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const double t = grid.time(k);
    out[k] = TlvstcPoint{t, timing.position(t)};
  }
  return out;
}

std::size_t samples_to_check(const CollisionRegion& region, const Timing& timing) {
  const std::size_t arrived = region.grid().first_at_or_after(timing.arrival_time()) + 1;
  return std::max(region.size(), arrived);
}

std::optional<std::size_t> first_collision(const CollisionRegion& region, const Timing& timing) {
  const std::size_t n = samples_to_check(region, timing);
  const TimeGrid& grid = region.grid();
  for (std::size_t k = 0; k < n; ++k) {
    const IntervalSet& at = region.at(k);
    if (!at.empty() && at.contains(timing.position(grid.time(k)))) return k;
  }
  return std::nullopt;
}

}  // namespace collmap::analysis
