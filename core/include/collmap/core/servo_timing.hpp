// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/timing.hpp>

#include <cstddef>
#include <vector>

namespace collmap {

/// A timing given by its state (s, v) at servo samples t_k = k * period, with constant
/// acceleration inside each period: s(t_k + tau) = s_k + v_k tau + (v_{k+1} - v_k) tau^2 / (2 period).
/// Before sample 0 the robot is at s_0 at rest; after the last sample, at the last s at rest.
class ServoTiming final : public Timing {
 public:
  /// s and v have the same size (>= 1), s nondecreasing, v >= 0, period > 0, length >= max s;
  /// s_{k+1} must equal s_k + (v_k + v_{k+1}) period / 2 within 1e-9 m. Throws InvalidInput
  /// otherwise.
  ServoTiming(double period, std::vector<double> s, std::vector<double> v, double length);

  double position(double t) const override;
  double velocity(double t) const override;
  double time_at(double s) const override;
  double start_time() const override;
  double arrival_time() const override;
  double length() const override { return length_; }
  double max_speed() const override { return max_speed_; }

  /// Servo period, s.
  double period() const { return period_; }
  /// s at every sample, m.
  const std::vector<double>& positions() const { return s_; }
  /// v at every sample, m/s.
  const std::vector<double>& velocities() const { return v_; }

 private:
  double period_;
  std::vector<double> s_, v_;
  double length_, max_speed_;
  std::size_t start_index_, arrival_index_;
};

}  // namespace collmap
