// SPDX-License-Identifier: MIT
#include <collmap/core/time_grid.hpp>

#include <collmap/core/error.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace collmap {

TimeGrid::TimeGrid(double period, double t_end) : period_(period), last_(0) {
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw InvalidInput("servo_period must be a finite number > 0 s, got " + number_text(period));
  }
  if (!(t_end >= 0.0) || !std::isfinite(t_end)) {
    throw InvalidInput("end time must be a finite number >= 0 s, got " + number_text(t_end));
  }
  const double k = std::ceil(t_end / period - 1e-9);
  if (k + 1.0 > static_cast<double>(kMaxSamples)) {
    throw InvalidInput("the time grid would hold " + number_text(k + 1.0) +
                       " samples (servo_period " + number_text(period) + " s over " +
                       number_text(t_end) + " s); the limit is " +
                       std::to_string(kMaxSamples));
  }
  last_ = k > 0.0 ? static_cast<std::size_t>(k) : 0;
}

std::size_t TimeGrid::first_at_or_after(double t) const {
  if (t <= 0.0) return 0;
  const double k = std::ceil(t / period_ - 1e-9);
  // No representable k (t huge, +inf or NaN): converting k would be undefined behaviour, so answer
  // with the largest index, which lies past the end of every grid.
  constexpr double kLimit = static_cast<double>(std::numeric_limits<std::size_t>::max());
  if (!(k < kLimit)) return std::numeric_limits<std::size_t>::max();
  return static_cast<std::size_t>(k);
}

}  // namespace collmap
