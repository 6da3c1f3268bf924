// SPDX-License-Identifier: MIT
#pragma once

namespace collmap {

/// How far along its path a robot is at each time: s(t), nondecreasing, from 0 to length().
/// The robot is at s = 0 before it starts and at s = length() after it arrives.
/// Implementations are immutable and safe to share between threads.
class Timing {
 public:
  virtual ~Timing() = default;

  /// Traveled length at time t (s), metres, in [0, length()].
  virtual double position(double t) const = 0;
  /// Speed along the path at time t (s), m/s, >= 0.
  virtual double velocity(double t) const = 0;
  /// Earliest time at which position(t) >= s; start_time() for s <= 0, arrival_time() for
  /// s >= length().
  virtual double time_at(double s) const = 0;
  /// Time at which the robot leaves s = 0 (its start delay), s.
  virtual double start_time() const = 0;
  /// Time at which the robot reaches length() and stops, s.
  virtual double arrival_time() const = 0;
  /// Path length covered, metres.
  virtual double length() const = 0;
  /// An upper bound of velocity(t) over all t, m/s.
  virtual double max_speed() const = 0;
};

}  // namespace collmap
