// SPDX-License-Identifier: MIT
// analysis/certificate: continuous-time checks of trajectories between the servo samples.
#pragma once

#include <collmap/paths/trajectory.hpp>
#include <collmap/shapes/disc.hpp>

#include <functional>
#include <limits>
#include <optional>
#include <vector>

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
/// Starts from samples on the grid of `step` s (after a clearance c the next one is the grid point
/// c / lipschitz later, at most 16 steps), subdivides until every interval is proven above the
/// smallest value found minus `tolerance`. certified means min_clearance > tolerance.
/// At most max_evaluations evaluations are made (twice that when a second pass is needed to
/// prove a clearly separated pair); when they run out the result is not certified. The search
/// stops as soon as a clearance <= floor is found (for clearances that never go below 0, such
/// as FCL's, floor = 0: the bodies touch, nothing lower can be found).
/// `look_first` (s), when given and within [t0, t1], is where a nearby trajectory was found
/// touching (the at_time of its failed certificate): the clearance is evaluated there and at
/// +-step/8, +-step/4, +-step/2 before anything else, so that a trajectory that still touches
/// there fails after a few evaluations instead of a whole pass. Those values count like any
/// other.
Certificate certify_clearance(const std::function<double(double)>& clearance, double lipschitz,
                              double t0, double t1, double step, double tolerance = 1e-6,
                              long max_evaluations = 2'000'000,
                              double floor = -std::numeric_limits<double>::infinity(),
                              std::optional<double> look_first = std::nullopt);

/// Clearance of two discs at their poses (m): the xy gap between the cylinders, or the vertical
/// gap when their height ranges do not meet, whichever is larger.
double disc_clearance(const Vec3& p_high, const shapes::Disc& high, const Vec3& p_low,
                      const shapes::Disc& low);

/// Certifies two disc trajectories between t = 0 and both arrivals, on the servo grid `step`.
Certificate certify_discs(const paths::Trajectory& high, const shapes::Disc& high_disc,
                          const paths::Trajectory& low, const shapes::Disc& low_disc,
                          double step, double tolerance = 1e-6);

/// A turn on the spot: under tangent heading a body on a piecewise-linear path turns at each
/// inner vertex at once, from the heading of one segment to that of the next (through the
/// smaller angle).
struct PoseJump {
  double time = 0.0;        //!< s, when the body turns (twice, at both ends, if it rests there)
  double yaw_before = 0.0;  //!< rad
  double yaw_after = 0.0;   //!< rad, within pi of yaw_before
};

/// The pose jumps of a trajectory (none for a fixed heading or a path without corners).
std::vector<PoseJump> pose_jumps(const paths::Trajectory& trajectory);

/// certify_clearance for a clearance that depends on several bodies' trajectories
/// (clearance(motions, t)), sound where a body turns on the spot: the clearance jumps there, so
/// [t0, t1] is cut at every pose jump of a motion whose turn_radius is > 0 (its body's radius
/// about z; 0 when the clearance does not depend on that body's yaw, e.g. a disc), each piece is
/// certified on its own (1e-9 s off each cut), and each turn is certified over the yaw — the body
/// at its vertex turning from yaw_before to yaw_after, its points moving at most turn_radius per
/// radian, the other bodies where they are at that time. The result holds for every time of
/// [t0, t1] and every pose of the turns; evaluations add up over the parts. `look_first` (see
/// certify_clearance) is looked at before any part; a clearance <= floor found there or in any
/// part ends the whole check (not certified).
Certificate certify_motions(
    const std::function<double(const std::vector<paths::Trajectory>&, double)>& clearance,
    const std::vector<paths::Trajectory>& motions, const std::vector<double>& turn_radius,
    double lipschitz, double t0, double t1, double step, double tolerance = 1e-6,
    long max_evaluations = 2'000'000, double floor = -std::numeric_limits<double>::infinity(),
    std::optional<double> look_first = std::nullopt);

}  // namespace collmap::analysis
