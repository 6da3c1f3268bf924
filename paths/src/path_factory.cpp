// SPDX-License-Identifier: MIT
#include <collmap/paths/path_factory.hpp>

#include <collmap/core/spec_checks.hpp>
#include <collmap/paths/arc_path.hpp>
#include <collmap/paths/bezier_path.hpp>
#include <collmap/paths/line_path.hpp>
#include <collmap/paths/polyline_path.hpp>
#include <collmap/paths/spline_path.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace collmap::paths {
namespace {

constexpr double kPi = 3.14159265358979323846;

PathPtr construct(const PathSpec& spec) {
  const std::vector<Vec3>& p = spec.points;
  switch (spec.type) {
    case PathSpec::Type::Line:
      return std::make_shared<LinePath>(p[0], p[1]);
    case PathSpec::Type::Polyline:
      return std::make_shared<PolylinePath>(p);
    case PathSpec::Type::Spline:
      return std::make_shared<SplinePath>(p);
    case PathSpec::Type::Bezier:
      return std::make_shared<BezierPath>(p[0], p[1], p[2], p[3]);
    case PathSpec::Type::Arc:
      return std::make_shared<ArcPath>(spec.center, spec.radius, spec.start_deg * (kPi / 180.0),
                                       spec.end_deg * (kPi / 180.0));
  }
  return nullptr;  // not reached: check_path_spec refused the type
}

}  // namespace

PathPtr make_path(const PathSpec& spec) {
  check_path_spec(spec);
  try {
    return construct(spec);
  } catch (const InvalidInput& e) {
    // A refusal the checks did not foresee (e.g. a length that underflows): still name spec.where.
    throw_invalid(spec.where, e.what());
  }
}

}  // namespace collmap::paths
