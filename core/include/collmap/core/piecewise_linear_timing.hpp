// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/timing.hpp>

#include <vector>

namespace collmap {

/// A timing given by knots (t_i, s_i) with s linear between them: constant speed on each piece,
/// speed jumps at the knots (no acceleration limit). This is how a space-time planner's polyline
/// [(x, y, t)] moves along the polyline through its (x, y) points. Before t_0 the robot is at
/// s_0 = 0, after t_n at s_n = length() (both at rest).
class PiecewiseLinearTiming final : public Timing {
 public:
  /// times (s) strictly increasing and finite, positions (m) nondecreasing and finite, the same
  /// size (>= 2), positions.front() == 0, positions.back() > 0 (the length). Throws InvalidInput
  /// naming the knot otherwise.
  PiecewiseLinearTiming(std::vector<double> times, std::vector<double> positions);

  /// Traveled length at t (s), m.
  double position(double t) const override;
  /// Speed of the piece that holds t (s) (the later piece at a knot), m/s; 0 outside [t_0, t_n].
  double velocity(double t) const override;
  /// Earliest t (s) with position(t) >= s (m).
  double time_at(double s) const override;
  /// Last time at which the robot is still at s = 0, s.
  double start_time() const override { return start_time_; }
  /// First time at which the robot is at length(), s.
  double arrival_time() const override { return arrival_time_; }
  /// The last knot's s, m.
  double length() const override { return s_.back(); }
  /// Largest speed of a piece, m/s.
  double max_speed() const override { return max_speed_; }

  /// Knot times, s.
  const std::vector<double>& times() const { return t_; }
  /// Knot positions, m.
  const std::vector<double>& positions() const { return s_; }

 private:
  std::vector<double> t_, s_;
  double start_time_ = 0.0, arrival_time_ = 0.0, max_speed_ = 0.0;
};

}  // namespace collmap
