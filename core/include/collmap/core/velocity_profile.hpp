// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/timing.hpp>

namespace collmap {

/// The rest-to-rest profile of the paper: accelerate at `accel`, cruise at `vmax`, decelerate at
/// `accel` (trapezoidal), or accelerate and decelerate without cruising when the path is shorter
/// than vmax^2 / accel (triangular). Times are absolute: motion starts at start_delay.
class VelocityProfile final : public Timing {
 public:
  /// Shape of the speed curve.
  enum class Shape { Trapezoidal, Triangular };

  /// length >= 0 m, vmax > 0 m/s, accel > 0 m/s^2, start_delay >= 0 s (all finite);
  /// throws InvalidInput otherwise.
  VelocityProfile(double length, double vmax, double accel, double start_delay = 0.0);

  double position(double t) const override;
  double velocity(double t) const override;
  double time_at(double s) const override;
  double start_time() const override { return start_delay_; }
  double arrival_time() const override { return start_delay_ + duration_; }
  double length() const override { return length_; }
  double max_speed() const override { return peak_speed_; }

  /// Trapezoidal or triangular.
  Shape shape() const { return shape_; }
  /// Time spent moving, s (arrival_time() - start_time()).
  double duration() const { return duration_; }
  /// Maximum speed parameter, m/s.
  double vmax() const { return vmax_; }
  /// Acceleration = deceleration, m/s^2.
  double accel() const { return accel_; }
  /// Time from the start of motion until the top speed is reached (the paper's k_v), s.
  double accel_time() const { return accel_time_; }
  /// Time spent cruising at vmax, s (0 when triangular).
  double cruise_time() const { return cruise_time_; }
  /// Top speed actually reached, m/s (vmax when trapezoidal).
  double peak_speed() const { return peak_speed_; }

  /// Distance covered between absolute times t1 <= t2 (s), metres, by the paper's eqs. 5-7
  /// applied to each section (accelerating, cruising, decelerating) that [t1, t2] crosses.
  /// Throws InvalidInput when t1 > t2.
  double distance(double t1, double t2) const;

  /// The same motion with the same start delay shifted by `delay` s (>= 0).
  VelocityProfile delayed(double delay) const;
  /// The motion run f times as fast (f > 0): vmax * f, accel * f^2, start delay / f,
  /// so that position_f(t) = position(f * t).
  VelocityProfile scaled(double f) const;

 private:
  double length_, vmax_, accel_, start_delay_;
  Shape shape_;
  double accel_time_, cruise_time_, duration_, peak_speed_, accel_length_;
};

}  // namespace collmap
