// SPDX-License-Identifier: MIT
#include <collmap/core/piecewise_linear_timing.hpp>

#include <collmap/core/error.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <string>

namespace collmap {

namespace {

[[noreturn]] void bad_knot(std::size_t i, double t, double s, const char* why) {
  std::ostringstream os;
  os << "piecewise-linear timing: knot " << i << " (t = " << t << " s, s = " << s
     << " m): " << why;
  throw InvalidInput(os.str());
}

}  // namespace

PiecewiseLinearTiming::PiecewiseLinearTiming(std::vector<double> times,
                                             std::vector<double> positions)
    : t_(std::move(times)), s_(std::move(positions)) {
  if (t_.size() != s_.size() || t_.size() < 2) {
    throw InvalidInput("piecewise-linear timing: needs as many times as positions (>= 2), got " +
                       std::to_string(t_.size()) + " and " + std::to_string(s_.size()));
  }
  for (std::size_t i = 0; i < t_.size(); ++i) {
    if (!std::isfinite(t_[i]) || !std::isfinite(s_[i])) bad_knot(i, t_[i], s_[i], "not finite");
    if (i == 0 && s_[i] != 0.0) bad_knot(i, t_[i], s_[i], "the first position must be 0");
    if (i > 0 && !(t_[i] > t_[i - 1])) bad_knot(i, t_[i], s_[i], "times must increase");
    if (i > 0 && s_[i] < s_[i - 1]) bad_knot(i, t_[i], s_[i], "positions must not decrease");
    if (i > 0) max_speed_ = std::max(max_speed_, (s_[i] - s_[i - 1]) / (t_[i] - t_[i - 1]));
  }
  if (!(s_.back() > 0.0)) bad_knot(s_.size() - 1, t_.back(), s_.back(), "the length must be > 0");
  std::size_t i = 0;
  while (i + 1 < s_.size() && s_[i + 1] == 0.0) ++i;
  start_time_ = t_[i];
  std::size_t j = s_.size() - 1;
  while (j > 0 && s_[j - 1] == s_.back()) --j;
  arrival_time_ = t_[j];
}

double PiecewiseLinearTiming::position(double t) const {
  if (t <= t_.front()) return 0.0;
  if (t >= t_.back()) return s_.back();
  const std::size_t k =
      static_cast<std::size_t>(std::distance(t_.begin(), std::upper_bound(t_.begin(), t_.end(), t))) - 1;
  const double u = (t - t_[k]) / (t_[k + 1] - t_[k]);
  return std::min(s_[k + 1], s_[k] + u * (s_[k + 1] - s_[k]));
}

double PiecewiseLinearTiming::velocity(double t) const {
  if (t < t_.front() || t >= t_.back()) return 0.0;
  const std::size_t k =
      static_cast<std::size_t>(std::distance(t_.begin(), std::upper_bound(t_.begin(), t_.end(), t))) - 1;
  return (s_[k + 1] - s_[k]) / (t_[k + 1] - t_[k]);
}

double PiecewiseLinearTiming::time_at(double s) const {
  if (s <= 0.0) return start_time_;
  if (s >= s_.back()) return arrival_time_;
  // First knot with s_k >= s; the piece before it crosses s (it has a positive slope).
  const std::size_t k =
      static_cast<std::size_t>(std::distance(s_.begin(), std::lower_bound(s_.begin(), s_.end(), s)));
  if (s_[k] == s) {
    std::size_t first = k;
    while (first > 0 && s_[first - 1] == s) --first;
    return t_[first];
  }
  const double u = (s - s_[k - 1]) / (s_[k] - s_[k - 1]);
  return t_[k - 1] + u * (t_[k] - t_[k - 1]);
}

}  // namespace collmap
