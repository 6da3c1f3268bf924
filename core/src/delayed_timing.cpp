// SPDX-License-Identifier: MIT
#include <collmap/core/delayed_timing.hpp>

#include <collmap/core/error.hpp>
#include <collmap/core/velocity_profile.hpp>

#include <charconv>
#include <cmath>
#include <string>

namespace collmap {

namespace {

std::string format(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void check_delay(double delay) {
  if (!(std::isfinite(delay) && delay >= 0.0)) {
    throw InvalidInput("delayed timing: delay must be a finite number >= 0 s, got " +
                       format(delay));
  }
}

}  // namespace

DelayedTiming::DelayedTiming(std::shared_ptr<const Timing> base, double delay)
    : base_(std::move(base)), delay_(delay) {
  if (!base_) throw InvalidInput("delayed timing: no timing to delay");
  check_delay(delay_);
}

std::shared_ptr<const Timing> delayed(const std::shared_ptr<const Timing>& timing, double delay) {
  if (!timing) throw InvalidInput("delayed timing: no timing to delay");
  check_delay(delay);
  if (delay == 0.0) return timing;
  if (const auto* vp = dynamic_cast<const VelocityProfile*>(timing.get())) {
    return std::make_shared<VelocityProfile>(vp->delayed(delay));
  }
  if (const auto* dt = dynamic_cast<const DelayedTiming*>(timing.get())) {
    return std::make_shared<DelayedTiming>(dt->base(), dt->delay() + delay);
  }
  return std::make_shared<DelayedTiming>(timing, delay);
}

DelayedForm delayed_form(const Timing& timing) {
  if (const auto* dt = dynamic_cast<const DelayedTiming*>(&timing)) {
    const DelayedForm inner = delayed_form(*dt->base());
    return DelayedForm{inner.base, inner.delay + dt->delay()};
  }
  return DelayedForm{&timing, 0.0};
}

}  // namespace collmap
