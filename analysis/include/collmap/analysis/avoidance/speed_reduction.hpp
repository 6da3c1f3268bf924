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
  Original,       //!< the original profile already avoids the region
  ServoOptimal,   //!< time-optimal among servo-rate controls (constant acceleration per period)
  MinimalDelay,   //!< the minimally delayed original profile was at least as early
};

/// The time-optimal timing of the low robot along its unchanged path that avoids the region.
struct SpeedReduction {
  bool found = false;           //!< false when no timing avoids the region
  std::string reason;           //!< why none exists (empty when found)
  SpeedReductionMethod method = SpeedReductionMethod::Original;  //!< construction used
  double arrival_time = 0.0;    //!< s, arrival of the returned timing
  /// s, a proven lower bound of the arrival of every rest-to-rest timing with |s''| <= accel,
  /// 0 <= s' <= vmax (continuous time, any switching) that avoids the region at every sample.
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

/// Computes the speed reduction. The method propagates the exact reachable set of (s, v) from
/// sample to sample as unions of convex polygons: under servo-rate control (inner, gives a
/// feasible timing and its arrival) and under any control (outer, a polygon that contains the
/// true reachable set, gives the lower bound). The minimally delayed profile (delay_candidate, may
/// be null) is returned instead when it arrives no later.
SpeedReduction reduce_speed(const CollisionRegion& region, const VelocityProfile& low,
                            const VelocityProfile* delay_candidate,
                            const SpeedReductionOptions& options = {});

/// "original", "servo_optimal" or "minimal_delay".
const char* to_string(SpeedReductionMethod method);

}  // namespace collmap::analysis
