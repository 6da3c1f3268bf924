// SPDX-License-Identifier: MIT
#include <collmap/core/velocity_profile.hpp>

#include <collmap/core/error.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace collmap {
namespace {

void require(bool ok, const char* name, double value, const char* range) {
  if (!ok) {
    throw InvalidInput(std::string("velocity profile: ") + name + " must be " + range + ", got " +
                       number_text(value));
  }
}

}  // namespace

VelocityProfile::VelocityProfile(double length, double vmax, double accel, double start_delay)
    : length_(length), vmax_(vmax), accel_(accel), start_delay_(start_delay) {
  require(std::isfinite(length) && length >= 0.0, "length", length, "a finite number >= 0 m");
  require(std::isfinite(vmax) && vmax > 0.0, "vmax", vmax, "a finite number > 0 m/s");
  require(std::isfinite(accel) && accel > 0.0, "accel", accel, "a finite number > 0 m/s^2");
  require(std::isfinite(start_delay) && start_delay >= 0.0, "start_delay", start_delay,
          "a finite number >= 0 s");
  if (length_ >= vmax_ * vmax_ / accel_) {
    shape_ = Shape::Trapezoidal;
    peak_speed_ = vmax_;
    accel_time_ = vmax_ / accel_;
    accel_length_ = 0.5 * vmax_ * accel_time_;
    // At length == vmax^2 / accel the two roundings can leave this a few ulps below zero, which
    // would put the end of cruising before its start.
    cruise_time_ = std::max(0.0, (length_ - 2.0 * accel_length_) / vmax_);
  } else {
    shape_ = Shape::Triangular;
    accel_time_ = std::sqrt(length_ / accel_);
    peak_speed_ = accel_ * accel_time_;
    accel_length_ = 0.5 * length_;
    cruise_time_ = 0.0;
  }
  duration_ = 2.0 * accel_time_ + cruise_time_;
}

double VelocityProfile::position(double t) const {
  const double tau = t - start_delay_;
  if (tau <= 0.0) return 0.0;
  if (tau >= duration_) return length_;
  if (tau <= accel_time_) return 0.5 * accel_ * tau * tau;
  if (tau <= accel_time_ + cruise_time_) return accel_length_ + peak_speed_ * (tau - accel_time_);
  const double rest = duration_ - tau;
  return length_ - 0.5 * accel_ * rest * rest;
}

double VelocityProfile::velocity(double t) const {
  const double tau = t - start_delay_;
  if (tau <= 0.0 || tau >= duration_) return 0.0;
  if (tau <= accel_time_) return accel_ * tau;
  if (tau <= accel_time_ + cruise_time_) return peak_speed_;
  return accel_ * (duration_ - tau);
}

double VelocityProfile::time_at(double s) const {
  if (s <= 0.0) return start_delay_;
  if (s >= length_) return arrival_time();
  double tau;
  if (s <= accel_length_) {
    tau = std::sqrt(2.0 * s / accel_);
  } else if (s <= length_ - accel_length_) {
    tau = accel_time_ + (s - accel_length_) / peak_speed_;
  } else {
    tau = duration_ - std::sqrt(2.0 * (length_ - s) / accel_);
  }
  return start_delay_ + tau;
}

double VelocityProfile::distance(double t1, double t2) const {
  if (!(t1 <= t2)) {  // reversed, or NaN
    throw InvalidInput("velocity profile: distance needs t1 <= t2, got t1 = " + number_text(t1) +
                       " s, t2 = " + number_text(t2) + " s");
  }
  // Local times of the motion, clipped to it.
  const double k1 = std::clamp(t1 - start_delay_, 0.0, duration_);
  const double k2 = std::clamp(t2 - start_delay_, 0.0, duration_);
  const double kv = accel_time_;
  const double kc = accel_time_ + cruise_time_;
  const double kf = duration_;
  double d = 0.0;
  // Eq. (5), accelerating section [0, kv].
  {
    const double a = std::min(k1, kv), b = std::min(k2, kv);
    d += 0.5 * accel_ * (b * b - a * a);
  }
  // Eq. (6), cruising section [kv, kc].
  {
    const double a = std::clamp(k1, kv, kc), b = std::clamp(k2, kv, kc);
    d += peak_speed_ * (b - a);
  }
  // Eq. (7), decelerating section [kc, kf].
  {
    const double a = std::max(k1, kc), b = std::max(k2, kc);
    d += 0.5 * accel_ * (b - a) * ((kf - a) + (kf - b));
  }
  return d;
}

VelocityProfile VelocityProfile::delayed(double delay) const {
  require(std::isfinite(delay) && delay >= 0.0, "delay", delay, "a finite number >= 0 s");
  return VelocityProfile(length_, vmax_, accel_, start_delay_ + delay);
}

VelocityProfile VelocityProfile::scaled(double f) const {
  require(std::isfinite(f) && f > 0.0, "speed factor", f, "a finite number > 0");
  return VelocityProfile(length_, vmax_ * f, accel_ * f * f, start_delay_ / f);
}

}  // namespace collmap
