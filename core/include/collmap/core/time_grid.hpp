// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>

namespace collmap {

/// Servo samples t_k = k * period, k = 0..K, with K = ceil(t_end / period - 1e-9).
class TimeGrid {
 public:
  /// Largest number of samples a grid may hold; larger requests are refused (InvalidInput).
  static constexpr std::size_t kMaxSamples = 50'000'000;

  /// period > 0 s and t_end >= 0 s; throws InvalidInput otherwise or when K + 1 > kMaxSamples.
  TimeGrid(double period, double t_end);

  /// Servo period, s.
  double period() const { return period_; }
  /// Index of the last sample, K.
  std::size_t last() const { return last_; }
  /// Number of samples, K + 1.
  std::size_t size() const { return last_ + 1; }
  /// t_k = k * period, s.
  double time(std::size_t k) const { return static_cast<double>(k) * period_; }
  /// t_K, s.
  double end_time() const { return time(last_); }
  /// Smallest k with t_k >= t - 1e-9 * period (0 for t <= 0).
  std::size_t first_at_or_after(double t) const;

 private:
  double period_;
  std::size_t last_;
};

}  // namespace collmap
