// SPDX-License-Identifier: MIT
// analysis/planning: many robots: resolution, prioritized plans, space-time checker and planner.
#pragma once

#include <collmap/analysis/pair/robot.hpp>
#include <collmap/analysis/pair/surroundings.hpp>
#include <collmap/paths/trajectory.hpp>

#include <memory>
#include <vector>

namespace collmap::analysis {

/// A vertex of a space-time polyline: the robot's frame origin in the plane (m) at time t (s).
struct SpaceTimePoint {
  double x = 0.0;  //!< m
  double y = 0.0;  //!< m
  double t = 0.0;  //!< s
};

/// The motion a space-time polyline describes, as a collmap trajectory: a PolylinePath through
/// the (x, y, z) points (consecutive equal positions, i.e. waits, are one vertex) and a
/// PiecewiseLinearTiming that is at each vertex at its time (constant speed in between, a wait
/// where the position does not change). Consecutive points with the same time and position are
/// merged. Throws InvalidInput when there are fewer than 2 points, a time decreases, a point
/// moves in zero time, or all positions coincide.
paths::Trajectory space_time_trajectory(const std::vector<SpaceTimePoint>& points,
                                        const paths::Heading& heading, double z = 0.0);

/// Options of the space-time validity checks.
struct SpaceTimeCheckOptions {
  /// m: a motion is valid only when the clearance stays above this along it (proven by
  /// conservative advancement: at least margin / 2 between the evaluations).
  double margin = 1e-3;
  /// m/s: the speed limit of motions; <= 0 takes the low robot's profile->vmax().
  double vmax = 0.0;
};

/// The collmap side of the space-time problem of one low robot (no OMPL): whether the low robot
/// can be at (x, y) at time t, and whether it can move on the straight space-time segment
/// between two such points, against its Surroundings (the higher robots at that time, the
/// obstacles, the workspace). The body is placed at (x, y, z of the low path's start) with its
/// fixed yaw; a robot with tangent heading is checked as the upright cylinder that holds its
/// body turned about z (conservative: the yaw of a space-time state is not known).
/// Not thread-safe (it holds FCL queries); one per planning run. The robots and obstacles must
/// outlive it.
class SpaceTimeChecker {
 public:
  /// Throws InvalidInput when the low robot has no profile or the speed limit is not > 0.
  SpaceTimeChecker(const Robot& low, const Surroundings& around,
                   const SpaceTimeCheckOptions& options = {});
  ~SpaceTimeChecker();
  SpaceTimeChecker(SpaceTimeChecker&&) noexcept;
  SpaceTimeChecker& operator=(SpaceTimeChecker&&) noexcept;

  /// True when the footprint is inside the workspace (when one is given) and the body overlaps
  /// no higher robot at time p.t and no obstacle (ProximityQuery::overlaps; the disc closed form
  /// for disc pairs).
  bool state_valid(const SpaceTimePoint& p);
  /// True when b is reached from a forward in time (b.t > a.t), no faster than the speed limit
  /// (|b - a| <= vmax (b.t - a.t), relative tolerance 1e-9), b is a valid state and the
  /// clearance along the segment stays above the margin. a is assumed valid.
  bool motion_valid(const SpaceTimePoint& a, const SpaceTimePoint& b);
  /// Like motion_valid; when the segment fails only part-way, last_valid_fraction (in [0, 1))
  /// says how far along it the clearance was last proven (0 for backward or too fast motions).
  bool motion_valid(const SpaceTimePoint& a, const SpaceTimePoint& b, double& last_valid_fraction);
  /// Smallest clearance (m) of the body at (p.x, p.y) at time p.t to the higher robots and the
  /// obstacles (a lower bound for meshes; <= 0 when they touch); +infinity with nothing around.
  double clearance(const SpaceTimePoint& p);
  /// Earliest time (s) from which the robot resting at (x, y) keeps the margin forever (within
  /// period / 8 on the late side): 0 when it always does, +infinity when never (a higher robot
  /// rests there or an obstacle covers it).
  double rest_free_from(double x, double y, double period);

  /// The speed limit of motions, m/s.
  double vmax() const;
  /// The latest arrival of the higher robots, s: after it everything around is at rest.
  double horizon() const;
  /// Motion checks made so far.
  long motion_checks() const;
  /// Clearance evaluations made so far (by motion checks and rest_free_from).
  long clearance_evaluations() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace collmap::analysis
