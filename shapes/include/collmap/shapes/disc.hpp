// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/scenario.hpp>

namespace collmap::shapes {

/// An upright cylinder standing on its frame origin: radius and height in metres. The paper's
/// round robot; two discs overlap when their axes are at most the sum of the radii apart and
/// their height ranges meet (touching counts).
struct Disc final {
  double radius = 0.0;  //!< m, > 0
  double height = 1.0;  //!< m, > 0
};

/// The disc a scenario shape describes; throws InvalidInput (naming spec.where) when the shape is
/// not a disc or its radius or height is not a finite number > 0.
Disc make_disc(const ShapeSpec& spec);

}  // namespace collmap::shapes
