// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/timing.hpp>
#include <collmap/core/types.hpp>
#include <collmap/paths/path.hpp>

#include <memory>

namespace collmap::paths {

/// A robot's placement at one time: frame origin (m) and yaw about +z (rad).
struct Pose {
  Vec3 position = Vec3::Zero();  //!< frame origin, m
  double yaw = 0.0;              //!< rad, counter-clockwise about +z
};

/// How the body is turned along the path.
struct Heading {
  bool along_tangent = false;  //!< true: body x axis along the path tangent's xy direction
  double yaw = 0.0;            //!< fixed yaw, rad (used when along_tangent is false)
};

/// A path, a timing along it and a heading: the motion of one robot.
class Trajectory {
 public:
  /// path and timing must not be null and timing->length() must equal path->length() within
  /// 1e-9 m relative; throws InvalidInput otherwise.
  Trajectory(PathPtr path, std::shared_ptr<const Timing> timing, Heading heading = {});

  /// Pose at time t (s).
  Pose pose(double t) const;
  /// Pose with the body at arc length s (m) of the path.
  Pose pose_at_length(double s) const;
  /// Frame origin at time t (s).
  Vec3 position(double t) const { return path_->point_at(timing_->position(t)); }

  /// The path.
  const PathPtr& path() const { return path_; }
  /// The timing.
  const std::shared_ptr<const Timing>& timing() const { return timing_; }
  /// The heading.
  const Heading& heading() const { return heading_; }

  /// The same timing and heading on another path of the same length.
  Trajectory with_path(PathPtr path) const { return Trajectory(std::move(path), timing_, heading_); }
  /// The same path and heading with another timing.
  Trajectory with_timing(std::shared_ptr<const Timing> timing) const {
    return Trajectory(path_, std::move(timing), heading_);
  }

 private:
  PathPtr path_;
  std::shared_ptr<const Timing> timing_;
  Heading heading_;
};

}  // namespace collmap::paths
