// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/paths/trajectory.hpp>
#include <collmap/shapes/disc.hpp>

#include <functional>
#include <limits>

namespace collmap::analysis {

/// Outcome of the continuous-time check of a pair.
struct Certificate {
  /// True when the clearance is proven > 0 at every time of [t0, t1] (not only at samples).
  bool certified = false;
  /// Smallest clearance found, m (<= 0 means the bodies touch or overlap at that time); the true
  /// minimum lies within `tolerance` below it.
  double min_clearance = 0.0;
  double at_time = 0.0;  //!< time of min_clearance, s
  long evaluations = 0;  //!< clearance evaluations made
};

/// Branch and bound over [t0, t1] on a clearance function c(t) (m) that changes at most
/// `lipschitz` m per s: the bound on [a, b] is (c(a) + c(b)) / 2 - lipschitz (b - a) / 2.
/// Starts from samples every `step` s, subdivides until every interval is proven above the
/// smallest value found minus `tolerance`. certified means min_clearance > tolerance.
/// At most max_evaluations evaluations are made (twice that when a second pass is needed to
/// prove a clearly separated pair); when they run out the result is not certified. The search
/// stops as soon as a clearance <= floor is found (for clearances that never go below 0, such
/// as FCL's, floor = 0: the bodies touch, nothing lower can be found).
Certificate certify_clearance(const std::function<double(double)>& clearance, double lipschitz,
                              double t0, double t1, double step, double tolerance = 1e-6,
                              long max_evaluations = 2'000'000,
                              double floor = -std::numeric_limits<double>::infinity());

/// Clearance of two discs at their poses (m): the xy gap between the cylinders, or the vertical
/// gap when their height ranges do not meet, whichever is larger.
double disc_clearance(const Vec3& p_high, const shapes::Disc& high, const Vec3& p_low,
                      const shapes::Disc& low);

/// Certifies two disc trajectories between t = 0 and both arrivals, on the servo grid `step`.
Certificate certify_discs(const paths::Trajectory& high, const shapes::Disc& high_disc,
                          const paths::Trajectory& low, const shapes::Disc& low_disc,
                          double step, double tolerance = 1e-6);

}  // namespace collmap::analysis
