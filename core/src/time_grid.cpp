// SPDX-License-Identifier: MIT
#include <collmap/core/time_grid.hpp>

#include <collmap/core/error.hpp>

#include <charconv>
#include <cmath>
#include <limits>
#include <string>

namespace collmap {
namespace {

// Shortest text that reads back as the same double ("0.01", "1e-09", "nan"); std::to_string's
// fixed six decimals would print a period of 1e-9 s as "0.000000".
std::string format(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace

TimeGrid::TimeGrid(double period, double t_end) : period_(period), last_(0) {
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw InvalidInput("servo_period must be a finite number > 0 s, got " + format(period));
  }
  if (!(t_end >= 0.0) || !std::isfinite(t_end)) {
    throw InvalidInput("end time must be a finite number >= 0 s, got " + format(t_end));
  }
  const double k = std::ceil(t_end / period - 1e-9);
  if (k + 1.0 > static_cast<double>(kMaxSamples)) {
    throw InvalidInput("the time grid would hold " + format(k + 1.0) + " samples (servo_period " +
                       format(period) + " s over " + format(t_end) + " s); the limit is " +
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
