// SPDX-License-Identifier: MIT
#include <collmap/paths/path_factory.hpp>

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

/// Checks the point count, that every coordinate is finite and that not all points coincide.
void check_points(const PathSpec& spec, const char* article_name, std::size_t count, bool exact) {
  const std::size_t n = spec.points.size();
  if (exact ? n != count : n < count) {
    throw_invalid(spec.where, std::string(article_name) +
                                  (exact ? " needs exactly " : " needs at least ") +
                                  std::to_string(count) + " points, got " + std::to_string(n));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!spec.points[i].allFinite()) {
      throw_invalid(spec.where.with_key("points[" + std::to_string(i) + "]"),
                    "coordinates must be finite numbers");
    }
  }
  const bool all_coincide = std::all_of(spec.points.begin(), spec.points.end(),
                                        [&](const Vec3& p) { return p == spec.points.front(); });
  if (all_coincide) throw_invalid(spec.where, "path has zero length: all points coincide");
}

void check_arc(const PathSpec& spec) {
  if (!spec.center.allFinite()) {
    throw_invalid(spec.where.with_key("center"), "coordinates must be finite numbers");
  }
  if (!(std::isfinite(spec.radius) && spec.radius > 0.0)) {
    throw_invalid(spec.where.with_key("radius"),
                  "must be a number > 0 m, got " + std::to_string(spec.radius));
  }
  if (!std::isfinite(spec.start_deg)) {
    throw_invalid(spec.where.with_key("start_deg"), "must be a finite number of degrees");
  }
  if (!std::isfinite(spec.end_deg)) {
    throw_invalid(spec.where.with_key("end_deg"), "must be a finite number of degrees");
  }
  if (spec.start_deg == spec.end_deg) {
    throw_invalid(spec.where, "path has zero length: start_deg equals end_deg");
  }
}

/// Checks what the scenario format requires of each type; throws naming the problem.
void check(const PathSpec& spec) {
  switch (spec.type) {
    case PathSpec::Type::Line:
      return check_points(spec, "a line", 2, true);
    case PathSpec::Type::Polyline:
      return check_points(spec, "a polyline", 2, false);
    case PathSpec::Type::Spline:
      return check_points(spec, "a spline", 2, false);
    case PathSpec::Type::Bezier:
      return check_points(spec, "a bezier", 4, true);
    case PathSpec::Type::Arc:
      return check_arc(spec);
  }
  throw_invalid(spec.where, "unknown path type " + std::to_string(static_cast<int>(spec.type)));
}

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
  return nullptr;  // not reached: check() refused the type
}

}  // namespace

PathPtr make_path(const PathSpec& spec) {
  check(spec);
  try {
    return construct(spec);
  } catch (const InvalidInput& e) {
    // A refusal the checks did not foresee (e.g. a length that underflows): still name spec.where.
    throw_invalid(spec.where, e.what());
  }
}

}  // namespace collmap::paths
