// SPDX-License-Identifier: MIT
#include <collmap/shapes/disc.hpp>

#include <collmap/core/spec_checks.hpp>

#include <cmath>
#include <string>

namespace collmap::shapes {

Disc make_disc(const ShapeSpec& spec) {
  if (spec.type != ShapeSpec::Type::Disc) {
    throw_invalid(spec.where, std::string("expected a disc, got shape type '") +
                                  to_string(spec.type) + "'");
  }
  check_shape_spec(spec);
  return Disc{spec.radius, spec.height};
}

}  // namespace collmap::shapes
