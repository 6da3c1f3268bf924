// SPDX-License-Identifier: MIT
#include <collmap/core/delayed_timing.hpp>

#include <collmap/core/error.hpp>
#include <collmap/core/piecewise_linear_timing.hpp>
#include <collmap/core/servo_timing.hpp>
#include <collmap/core/velocity_profile.hpp>

#include "support/invalid_input.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace collmap {
namespace {

using test_support::invalid_input_message;

// By hand: period 0.5 s, rest until t = 1, ramp to 1 m/s (2 m/s^2), 1 s at 1 m/s, ramp down.
//   t: 0    0.5  1    1.5   2     2.5   3
//   s: 0    0    0    0.25  0.75  1.25  1.5
//   v: 0    0    0    1     1     1     0
std::shared_ptr<const ServoTiming> servo() {
  return std::make_shared<ServoTiming>(0.5, std::vector<double>{0, 0, 0, 0.25, 0.75, 1.25, 1.5},
                                       std::vector<double>{0, 0, 0, 1, 1, 1, 0}, 1.5);
}

TEST(DelayedTimingTest, AServoTimingStartedLaterByHand) {
  const DelayedTiming d(servo(), 0.7);
  EXPECT_DOUBLE_EQ(d.delay(), 0.7);
  EXPECT_DOUBLE_EQ(d.length(), 1.5);
  EXPECT_DOUBLE_EQ(d.max_speed(), 1.0);
  EXPECT_DOUBLE_EQ(d.start_time(), 1.7);
  EXPECT_DOUBLE_EQ(d.arrival_time(), 3.7);
  EXPECT_DOUBLE_EQ(d.position(1.0), 0.0);
  EXPECT_DOUBLE_EQ(d.position(1.7), 0.0);
  // 0.2 s into the ramp: (t - 1)^2 of the base at t - 0.7 = 1.2.
  EXPECT_NEAR(d.position(1.9), 0.04, 1e-12);
  EXPECT_NEAR(d.velocity(1.9), 0.4, 1e-12);
  EXPECT_NEAR(d.position(2.7), 0.75, 1e-12);
  EXPECT_NEAR(d.velocity(2.7), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(d.position(10.0), 1.5);
  EXPECT_DOUBLE_EQ(d.velocity(10.0), 0.0);
  // Earliest times: s = 0.04 at 1.9 s, s = 1.25 at 3.2 s.
  EXPECT_NEAR(d.time_at(0.04), 1.9, 1e-12);
  EXPECT_NEAR(d.time_at(1.25), 3.2, 1e-12);
  EXPECT_DOUBLE_EQ(d.time_at(0.0), 1.7);
  EXPECT_DOUBLE_EQ(d.time_at(2.0), 3.7);
}

TEST(DelayedTimingTest, DelayedKeepsTheMostSpecificType) {
  // A trapezoid stays one, with its start delay grown.
  const auto vp = std::make_shared<VelocityProfile>(2.5, 1.0, 2.0, 0.25);
  const auto a = delayed(vp, 1.5);
  const auto* av = dynamic_cast<const VelocityProfile*>(a.get());
  ASSERT_NE(av, nullptr);
  EXPECT_DOUBLE_EQ(av->start_time(), 1.75);
  EXPECT_DOUBLE_EQ(av->arrival_time(), 1.75 + 3.0);
  // A servo timing is shared, not copied; delays of delays add up.
  const std::shared_ptr<const ServoTiming> s = servo();
  const auto b = delayed(delayed(s, 0.5), 0.25);
  const auto* bd = dynamic_cast<const DelayedTiming*>(b.get());
  ASSERT_NE(bd, nullptr);
  EXPECT_EQ(bd->base(), s);
  EXPECT_DOUBLE_EQ(bd->delay(), 0.75);
  const DelayedForm form = delayed_form(*b);
  EXPECT_EQ(form.base, s.get());
  EXPECT_DOUBLE_EQ(form.delay, 0.75);
  EXPECT_EQ(delayed_form(*s).base, s.get());
  EXPECT_DOUBLE_EQ(delayed_form(*s).delay, 0.0);
  // No delay: the timing itself.
  EXPECT_EQ(delayed(s, 0.0), s);
  // Any other timing is wrapped.
  const auto p = std::make_shared<PiecewiseLinearTiming>(std::vector<double>{0, 1},
                                                         std::vector<double>{0, 1});
  const auto c = delayed(p, 2.0);
  ASSERT_NE(dynamic_cast<const DelayedTiming*>(c.get()), nullptr);
  EXPECT_DOUBLE_EQ(c->position(2.5), 0.5);
  EXPECT_DOUBLE_EQ(c->arrival_time(), 3.0);
}

TEST(DelayedTimingTest, RefusesBadDelaysAndNoTiming) {
  EXPECT_EQ(invalid_input_message([] { delayed(servo(), -1.0); }),
            "delayed timing: delay must be a finite number >= 0 s, got -1");
  EXPECT_EQ(invalid_input_message([] { DelayedTiming(servo(), std::nan("")); }),
            "delayed timing: delay must be a finite number >= 0 s, got nan");
  EXPECT_EQ(invalid_input_message([] { delayed(nullptr, 1.0); }),
            "delayed timing: no timing to delay");
  EXPECT_EQ(invalid_input_message([] { DelayedTiming(nullptr, 1.0); }),
            "delayed timing: no timing to delay");
}

}  // namespace
}  // namespace collmap
