// SPDX-License-Identifier: MIT
// analysis/avoidance: delay, speed reduction, translations, disc translation-plane areas.
#pragma once

#include <collmap/analysis/map/collision_region.hpp>
#include <collmap/core/velocity_profile.hpp>

#include <memory>
#include <optional>
#include <string>

namespace collmap::analysis {

/// Which construction produced a speed reduction.
enum class SpeedReductionMethod {
  Original,       //!< the robot's own timing already avoids the region
  ServoOptimal,   //!< time-optimal among servo-rate controls (constant acceleration per period)
  MinimalDelay,   //!< the minimally delayed own timing was at least as early
};

/// The time-optimal timing of the low robot along its unchanged path that avoids the region.
struct SpeedReduction {
  bool found = false;           //!< false when no timing avoids the region
  std::string reason;           //!< why none exists (empty when found)
  SpeedReductionMethod method = SpeedReductionMethod::Original;  //!< construction used
  double arrival_time = 0.0;    //!< s, arrival of the returned timing
  /// s, a proven lower bound of the arrival of every rest-to-rest timing with |s''| <= accel,
  /// 0 <= s' <= vmax (continuous time, any switching) that starts no earlier than the own timing
  /// and avoids the region at every sample.
  double lower_bound = 0.0;
  std::shared_ptr<const Timing> timing;  //!< the timing (null when not found)
};

/// Options of the speed-reduction search.
struct SpeedReductionOptions {
  double margin = 1e-9;  //!< m: the returned s(t_k) keep at least this distance from the region
  /// Largest number of convex pieces kept per sample; beyond it the smallest are dropped (the
  /// result stays feasible, the lower bound stays valid).
  std::size_t max_pieces = 64;
};

/// Computes the speed reduction of a robot whose own timing is `low` (any type) and whose limits
/// are `limits` (vmax, accel; its length is the path's). `low` itself is returned (method
/// Original) when it avoids the region at the samples; otherwise the new timing starts no
/// earlier than low.start_time() and keeps |s''| <= accel, 0 <= s' <= vmax. The method
/// propagates the exact reachable set of (s, v) from sample to sample as unions of convex
/// polygons: under servo-rate control (inner, gives a feasible timing and its arrival) and under
/// any control (outer, a polygon that contains the true reachable set, gives the lower bound).
/// The minimally delayed own timing (delay_candidate, may be null) is returned instead when it
/// arrives no later. Throws InvalidInput when low is null or its length is not the limits'.
SpeedReduction reduce_speed(const CollisionRegion& region, const std::shared_ptr<const Timing>& low,
                            const VelocityProfile& limits,
                            const std::shared_ptr<const Timing>& delay_candidate,
                            const SpeedReductionOptions& options = {});

/// The speed reduction of a robot on the trapezoidal profile `low`, which is also its limits.
SpeedReduction reduce_speed(const CollisionRegion& region, const VelocityProfile& low,
                            const VelocityProfile* delay_candidate,
                            const SpeedReductionOptions& options = {});

/// "original", "servo_optimal" or "minimal_delay".
const char* to_string(SpeedReductionMethod method);

}  // namespace collmap::analysis
