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
  auto where = [&](const char* key) {
    SourceRef ref = spec.where;
    ref.key += std::string(ref.key.empty() ? "" : ".") + key;
    return ref;
  };
  if (!(std::isfinite(spec.radius) && spec.radius > 0.0)) {
    throw_invalid(where("radius"), "must be a number > 0 m, got " + std::to_string(spec.radius));
  }
  if (!(std::isfinite(spec.height) && spec.height > 0.0)) {
    throw_invalid(where("height"), "must be a number > 0 m, got " + std::to_string(spec.height));
  }
  return Disc{spec.radius, spec.height};
}

}  // namespace collmap::shapes
