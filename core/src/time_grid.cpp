// SPDX-License-Identifier: MIT
#include <collmap/core/time_grid.hpp>

#include <collmap/core/error.hpp>

#include <cmath>
#include <string>

namespace collmap {

TimeGrid::TimeGrid(double period, double t_end) : period_(period), last_(0) {
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw InvalidInput("servo_period must be a finite number > 0 s, got " + std::to_string(period));
  }
  if (!(t_end >= 0.0) || !std::isfinite(t_end)) {
    throw InvalidInput("end time must be a finite number >= 0 s, got " + std::to_string(t_end));
  }
  const double k = std::ceil(t_end / period - 1e-9);
  if (k + 1.0 > static_cast<double>(kMaxSamples)) {
    throw InvalidInput("the time grid would hold " + std::to_string(k + 1.0) +
                       " samples (servo_period " + std::to_string(period) + " s over " +
                       std::to_string(t_end) + " s); the limit is " +
                       std::to_string(kMaxSamples));
  }
  last_ = k > 0.0 ? static_cast<std::size_t>(k) : 0;
}

std::size_t TimeGrid::first_at_or_after(double t) const {
  if (t <= 0.0) return 0;
  const double k = std::ceil(t / period_ - 1e-9);
  return static_cast<std::size_t>(k);
}

}  // namespace collmap
