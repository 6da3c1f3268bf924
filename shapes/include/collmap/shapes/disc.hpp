// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/core/scenario.hpp>

namespace collmap::shapes {

/// An upright cylinder about its frame's z axis, from z = base to base + height: radius, height
/// and base in metres (a disc of a scenario stands on its origin, base 0). The paper's round
/// robot; two discs overlap when their axes are at most the sum of the radii apart and their
/// height ranges meet (touching counts).
struct Disc final {
  double radius = 0.0;  //!< m, > 0
  double height = 1.0;  //!< m, > 0
  double base = 0.0;    //!< m, z of the bottom in the frame
  /// z of the top in the frame, m.
  double top() const { return base + height; }
};

/// The disc grown by a padding p >= 0 (m) in radius, and downwards and upwards: it holds every
/// point within p of the disc (exactly so where the height ranges of two discs meet), so two
/// padded discs that do not overlap are at least the sum of their paddings apart.
Disc padded(const Disc& disc, double padding);

/// Whether the height ranges of two discs whose frames stand at heights z_a and z_b meet
/// (touching counts).
inline bool heights_meet(double z_a, const Disc& a, double z_b, const Disc& b) {
  return z_b + b.base <= z_a + a.top() && z_a + a.base <= z_b + b.top();
}

/// The disc a scenario shape describes; throws InvalidInput (naming spec.where) when the shape is
/// not a disc or its radius or height is not a finite number > 0.
Disc make_disc(const ShapeSpec& spec);

}  // namespace collmap::shapes
