// SPDX-License-Identifier: MIT
#include <collmap/analysis/avoidance/time_delay.hpp>

#include <collmap/analysis/map/tlvstc.hpp>
#include <collmap/core/delayed_timing.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <utility>
#include <vector>

namespace collmap::analysis {

double paper_delay(const CollisionBox& box, const Timing& low) {
  return std::max(0.0, box.t_end - low.time_at(box.s_min));
}

namespace {

constexpr long long kHuge = std::numeric_limits<long long>::max() / 4;

long long floor_ll(double x) {
  if (x >= static_cast<double>(kHuge)) return kHuge;
  if (x <= -static_cast<double>(kHuge)) return -kHuge;
  return static_cast<long long>(std::floor(x));
}

long long ceil_ll(double x) {
  if (x >= static_cast<double>(kHuge)) return kHuge;
  if (x <= -static_cast<double>(kHuge)) return -kHuge;
  return static_cast<long long>(std::ceil(x));
}

}  // namespace

MinimalDelay minimal_delay(const CollisionRegion& region, const Timing& low, double max_delay) {
  const TimeGrid& grid = region.grid();
  const double dt = grid.period();
  const double inf = std::numeric_limits<double>::infinity();
  const double length = low.length();
  // Times at which the original timing is inside [lo, hi]: [tau_lo, tau_hi].
  auto tau_range = [&](const Interval& iv) {
    const double tau_lo = iv.lo <= 0.0 ? -inf : low.time_at(iv.lo);
    const double tau_hi = iv.hi >= length ? inf : low.time_at(iv.hi);
    return std::make_pair(tau_lo, tau_hi);
  };
  // Forbidden ranges of m (inclusive).
  std::vector<std::pair<long long, long long>> forbidden;
  for (std::size_t k = 0; k < region.size(); ++k) {
    const double tk = grid.time(k);
    for (const Interval& iv : region.at(k).intervals()) {
      const auto [tau_lo, tau_hi] = tau_range(iv);
      const long long a = ceil_ll((tk - tau_hi) / dt - 1e-9);
      const long long b = floor_ll((tk - tau_lo) / dt + 1e-9);
      if (a <= b && b >= 0) forbidden.emplace_back(std::max(0LL, a), b);
    }
  }
  // After the grid the region stays the last sample's: sample k > K is forbidden for m when
  // t_{k - m} falls in [tau_lo, tau_hi], i.e. for every m >= K + 1 - j_max.
  const long long last = static_cast<long long>(grid.last());
  for (const Interval& iv : region.at(grid.last()).intervals()) {
    const auto [tau_lo, tau_hi] = tau_range(iv);
    const long long j_min = ceil_ll(tau_lo / dt - 1e-9);
    const long long j_max = floor_ll(tau_hi / dt + 1e-9);
    if (j_min <= j_max) forbidden.emplace_back(std::max(0LL, last + 1 - j_max), kHuge);
  }
  std::sort(forbidden.begin(), forbidden.end());
  const long long m_limit = floor_ll(max_delay / dt + 1e-9);
  MinimalDelay out;
  long long m = 0;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    for (const auto& [a, b] : forbidden) {
      if (a > m) break;
      if (b >= m) m = b == kHuge ? kHuge : b + 1;
    }
    if (m > m_limit) break;
    // Confirm at the samples (guards the rounding above); a rare miss forbids just this m.
    // A view of `low` (not owned: the aliasing constructor with an empty owner) started later.
    const std::shared_ptr<const Timing> view(std::shared_ptr<const Timing>(), &low);
    const DelayedTiming delayed(view, static_cast<double>(m) * dt);
    if (!collides(region, delayed)) {
      out.delay = static_cast<double>(m) * dt;
      return out;
    }
    forbidden.emplace_back(m, m);
    std::sort(forbidden.begin(), forbidden.end());
  }
  std::ostringstream why;
  if (region.at(grid.last()).contains(length)) {
    why << "the low robot's goal lies inside the high robot's final position";
  } else if (m >= kHuge) {
    why << "the high robot rests on the low robot's path after its arrival";
  } else {
    why << "no delay up to " << max_delay << " s avoids the collision region";
  }
  out.reason = why.str();
  return out;
}

}  // namespace collmap::analysis
