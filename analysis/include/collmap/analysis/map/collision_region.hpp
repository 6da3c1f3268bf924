// SPDX-License-Identifier: MIT
// analysis/map: the collision map: a pair's region in (t, s), its box and the low robot's TLVSTC.
#pragma once

#include <collmap/core/interval_set.hpp>
#include <collmap/core/time_grid.hpp>

#include <cstddef>
#include <vector>

namespace collmap::analysis {

/// The collision region of a pair in the plane servo time t x traveled length s of the low
/// robot's path: for every sample t_k, the closed intervals of s in [0, low_length] where the
/// low robot, placed at s, overlaps the high robot at t_k. The grid's last sample lies at or after
/// the high robot's arrival, so the region at any later time equals the last sample's.
class CollisionRegion {
 public:
  /// samples.size() must equal grid.size() (InvalidInput otherwise); low_length in m, > 0.
  CollisionRegion(TimeGrid grid, double low_length, std::vector<IntervalSet> samples);

  /// The servo samples.
  const TimeGrid& grid() const { return grid_; }
  /// Length of the low robot's path, m.
  double low_length() const { return low_length_; }
  /// Intervals of s at sample k; for k beyond the grid, the last sample's (robots at rest).
  const IntervalSet& at(std::size_t k) const {
    return samples_[k < samples_.size() ? k : samples_.size() - 1];
  }
  /// Number of samples held (the grid's size).
  std::size_t size() const { return samples_.size(); }
  /// True when no sample holds an interval.
  bool empty() const;
  /// All samples.
  const std::vector<IntervalSet>& samples() const { return samples_; }

 private:
  TimeGrid grid_;
  double low_length_;
  std::vector<IntervalSet> samples_;
};

}  // namespace collmap::analysis
