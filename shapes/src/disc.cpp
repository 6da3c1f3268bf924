// SPDX-License-Identifier: MIT
#include <collmap/shapes/disc.hpp>

#include <cmath>
#include <string>

namespace collmap::shapes {

Disc make_disc(const ShapeSpec& spec) {
  if (spec.type != ShapeSpec::Type::Disc) {
    throw_invalid(spec.where, std::string("expected a disc, got shape type '") +
                                  to_string(spec.type) + "'");
  }
  if (!(std::isfinite(spec.radius) && spec.radius > 0.0)) {
    throw_invalid(spec.where.with_key("radius"),
                  "must be a number > 0 m, got " + std::to_string(spec.radius));
  }
  if (!(std::isfinite(spec.height) && spec.height > 0.0)) {
    throw_invalid(spec.where.with_key("height"),
                  "must be a number > 0 m, got " + std::to_string(spec.height));
  }
  return Disc{spec.radius, spec.height, 0.0};
}

Disc padded(const Disc& disc, double padding) {
  if (!(padding > 0.0)) return disc;
  return Disc{disc.radius + padding, disc.height + 2.0 * padding, disc.base - padding};
}

}  // namespace collmap::shapes
