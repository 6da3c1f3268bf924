// SPDX-License-Identifier: MIT
#include <collmap/core/servo_timing.hpp>

#include <collmap/core/error.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace collmap {

ServoTiming::ServoTiming(double period, std::vector<double> s, std::vector<double> v, double length)
    : period_(period), s_(std::move(s)), v_(std::move(v)), length_(length), max_speed_(0.0) {
  if (!(period_ > 0.0)) throw InvalidInput("servo timing: period must be > 0");
  if (s_.empty() || s_.size() != v_.size()) {
    throw InvalidInput("servo timing: needs as many velocities as positions (>= 1)");
  }
  for (std::size_t k = 0; k < s_.size(); ++k) {
    if (!std::isfinite(s_[k]) || !std::isfinite(v_[k]) || v_[k] < 0.0 || s_[k] > length_ + 1e-9) {
      throw InvalidInput("servo timing: bad state at sample " + std::to_string(k));
    }
    max_speed_ = std::max(max_speed_, v_[k]);
    if (k + 1 < s_.size()) {
      const double expect = s_[k] + 0.5 * (v_[k] + v_[k + 1]) * period_;
      if (s_[k + 1] < s_[k] || std::abs(s_[k + 1] - expect) > 1e-9) {
        throw InvalidInput("servo timing: positions and velocities disagree at sample " +
                           std::to_string(k));
      }
    }
  }
  start_index_ = 0;
  while (start_index_ + 1 < s_.size() && s_[start_index_ + 1] <= s_[0] &&
         v_[start_index_ + 1] == 0.0) {
    ++start_index_;
  }
  arrival_index_ = s_.size() - 1;
  while (arrival_index_ > 0 && s_[arrival_index_ - 1] >= s_.back() && v_[arrival_index_ - 1] == 0.0) {
    --arrival_index_;
  }
}

double ServoTiming::position(double t) const {
  if (t <= 0.0) return s_.front();
  const double x = t / period_;
  const std::size_t k = static_cast<std::size_t>(std::floor(x));
  if (k + 1 >= s_.size()) return s_.back();
  const double tau = t - static_cast<double>(k) * period_;
  const double u = (v_[k + 1] - v_[k]) / period_;
  return std::min(s_[k + 1], s_[k] + v_[k] * tau + 0.5 * u * tau * tau);
}

double ServoTiming::velocity(double t) const {
  if (t <= 0.0) return 0.0;
  const double x = t / period_;
  const std::size_t k = static_cast<std::size_t>(std::floor(x));
  if (k + 1 >= s_.size()) return 0.0;
  const double tau = t - static_cast<double>(k) * period_;
  return v_[k] + (v_[k + 1] - v_[k]) * tau / period_;
}

double ServoTiming::time_at(double s) const {
  if (s <= s_.front()) return start_time();
  if (s >= s_.back()) return arrival_time();
  // First sample at or past s, then solve the period's quadratic for tau.
  const auto it = std::lower_bound(s_.begin(), s_.end(), s);
  const std::size_t k1 = static_cast<std::size_t>(it - s_.begin());
  const std::size_t k = k1 - 1;
  const double u = (v_[k1] - v_[k]) / period_;
  const double ds = s - s_[k];
  double tau;
  if (std::abs(u) < 1e-12) {
    tau = v_[k] > 0.0 ? ds / v_[k] : 0.0;
  } else {
    const double disc = std::max(0.0, v_[k] * v_[k] + 2.0 * u * ds);
    tau = 2.0 * ds / (v_[k] + std::sqrt(disc));
  }
  return static_cast<double>(k) * period_ + std::clamp(tau, 0.0, period_);
}

double ServoTiming::start_time() const { return static_cast<double>(start_index_) * period_; }

double ServoTiming::arrival_time() const { return static_cast<double>(arrival_index_) * period_; }

}  // namespace collmap
