// SPDX-License-Identifier: MIT
// analysis/avoidance: delay, speed reduction, translations, disc translation-plane areas.
#pragma once

#include <collmap/analysis/map/collision_box.hpp>
#include <collmap/analysis/map/collision_region.hpp>
#include <collmap/core/timing.hpp>

#include <optional>
#include <string>

namespace collmap::analysis {

/// The paper's time delay: max(0, t_end - t_L(s_min)), t_L the inverse of the low robot's
/// timing (its start delay included), s.
double paper_delay(const CollisionBox& box, const Timing& low);

/// Result of the minimal-delay search.
struct MinimalDelay {
  std::optional<double> delay;  //!< m * period, s; nullopt when no delay up to max_delay works
  std::string reason;           //!< why there is none (empty when found)
};

/// The smallest m * period (m >= 0, s) for which the low robot on its timing `low` (any type: a
/// trapezoidal profile, a servo timing, ...), started that much later (collmap::delayed), does not
/// collide; exact at the samples (forbidden delays are computed per sample, then the answer is
/// confirmed by first_collision). max_delay in s.
MinimalDelay minimal_delay(const CollisionRegion& region, const Timing& low, double max_delay);

}  // namespace collmap::analysis
