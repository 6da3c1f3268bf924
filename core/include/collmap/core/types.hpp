// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

namespace collmap {

/// A point or vector in the plane, metres.
using Vec2 = Eigen::Vector2d;
/// A point or vector in space, metres; z is up.
using Vec3 = Eigen::Vector3d;

}  // namespace collmap
