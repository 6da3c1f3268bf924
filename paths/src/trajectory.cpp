// SPDX-License-Identifier: MIT
#include <collmap/paths/trajectory.hpp>

#include <collmap/core/error.hpp>

#include <cmath>
#include <string>

namespace collmap::paths {

Trajectory::Trajectory(PathPtr path, std::shared_ptr<const Timing> timing, Heading heading)
    : path_(std::move(path)), timing_(std::move(timing)), heading_(heading) {
  if (!path_) throw InvalidInput("trajectory: path is null");
  if (!timing_) throw InvalidInput("trajectory: timing is null");
  const double l = path_->length();
  if (std::abs(timing_->length() - l) > 1e-9 * std::max(1.0, l)) {
    throw InvalidInput("trajectory: timing covers " + std::to_string(timing_->length()) +
                       " m but the path is " + std::to_string(l) + " m long");
  }
}

Pose Trajectory::pose_at_length(double s) const {
  const double lambda = path_->lambda_at(s);
  Pose pose;
  pose.position = path_->point(lambda);
  if (heading_.along_tangent) {
    const Vec3 t = path_->tangent(lambda);
    pose.yaw = std::atan2(t.y(), t.x());
  } else {
    pose.yaw = heading_.yaw;
  }
  return pose;
}

Pose Trajectory::pose(double t) const { return pose_at_length(timing_->position(t)); }

}  // namespace collmap::paths
