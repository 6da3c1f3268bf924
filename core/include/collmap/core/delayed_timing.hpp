// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/timing.hpp>

#include <memory>

namespace collmap {

/// Another timing started `delay` s later: position(t) = base.position(t - delay), and every time
/// it reports is the base's plus the delay. It shares the base (no copy of its samples).
class DelayedTiming final : public Timing {
 public:
  /// base not null, delay finite and >= 0 s; throws InvalidInput (naming the delay) otherwise.
  DelayedTiming(std::shared_ptr<const Timing> base, double delay);

  double position(double t) const override { return base_->position(t - delay_); }
  double velocity(double t) const override { return base_->velocity(t - delay_); }
  double time_at(double s) const override { return base_->time_at(s) + delay_; }
  double start_time() const override { return base_->start_time() + delay_; }
  double arrival_time() const override { return base_->arrival_time() + delay_; }
  double length() const override { return base_->length(); }
  double max_speed() const override { return base_->max_speed(); }

  /// The timing that is delayed (never itself a DelayedTiming when built by delayed()).
  const std::shared_ptr<const Timing>& base() const { return base_; }
  /// The delay, s.
  double delay() const { return delay_; }

 private:
  std::shared_ptr<const Timing> base_;
  double delay_;
};

/// `timing` started `delay` s (finite, >= 0) later, as the most specific type: a VelocityProfile
/// stays one (its start delay grows), a DelayedTiming adds the delay to its own, any other timing
/// (ServoTiming, PiecewiseLinearTiming...) is wrapped in a DelayedTiming. A delay of 0 returns
/// `timing` itself. Throws InvalidInput for a null timing or a bad delay.
std::shared_ptr<const Timing> delayed(const std::shared_ptr<const Timing>& timing, double delay);

/// A timing split into the timing it delays and the delay: the innermost base of a DelayedTiming
/// and the sum of the delays, or any other timing itself and 0.
struct DelayedForm {
  const Timing* base = nullptr;  //!< the undelayed timing
  double delay = 0.0;            //!< s
};

/// Splits `timing` into its base and delay (see DelayedForm).
DelayedForm delayed_form(const Timing& timing);

}  // namespace collmap
