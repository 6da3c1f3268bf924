// SPDX-License-Identifier: MIT
#include <collmap/core/spec_checks.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace collmap {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Limits = ScenarioLimits;

/// The place of one field of a spec written at `spec_where`.
class Fields {
 public:
  Fields(const SourceRef& spec_where, const FieldWhere& where)
      : spec_where_(spec_where), where_(where) {}
  SourceRef operator()(const std::string& field) const {
    return where_ ? where_(field) : spec_where_.with_key(field);
  }
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw_invalid((*this)(field), what);
  }

 private:
  const SourceRef& spec_where_;
  const FieldWhere& where_;
};

void check_coordinates(const Fields& at, const std::string& field, const Vec3& p, double limit) {
  if (!p.allFinite()) at.fail(field, "coordinates must be finite numbers");
  if (!(p.cwiseAbs().maxCoeff() <= limit)) {
    at.fail(field, "coordinates must be from -" + limit_text(limit) + " to " + limit_text(limit) +
                       " m, got [" + number_text(p.x()) + ", " + number_text(p.y()) + ", " +
                       number_text(p.z()) + "]");
  }
}

/// A number from -limit to limit (unit).
void check_within(const Fields& at, const std::string& field, double x, double limit,
                  const char* unit) {
  if (!std::isfinite(x)) at.fail(field, "must be a finite number, got " + number_text(x));
  if (!(std::abs(x) <= limit)) {
    at.fail(field, "must be a number from -" + limit_text(limit) + " to " + limit_text(limit) +
                       " " + unit + ", got " + number_text(x));
  }
}

void check_angle(const Fields& at, const std::string& field, double deg) {
  check_within(at, field, deg, Limits::kMaxAngleDeg, "degrees");
}

void check_arc(const PathSpec& spec, const Fields& at) {
  check_coordinates(at, "center", spec.center, Limits::kMaxCoordinate);
  if (!(std::isfinite(spec.radius) && spec.radius > 0.0 && spec.radius <= Limits::kMaxCoordinate)) {
    at.fail("radius", "must be a number > 0 and at most " + limit_text(Limits::kMaxCoordinate) +
                          " m, got " + number_text(spec.radius));
  }
  check_angle(at, "start_deg", spec.start_deg);
  check_angle(at, "end_deg", spec.end_deg);
  if (spec.end_deg == spec.start_deg) {
    at.fail("end_deg", "must differ from start_deg, got " + number_text(spec.end_deg) + " for both");
  }
  const double sweep = std::abs(spec.end_deg - spec.start_deg);
  if (sweep > Limits::kMaxArcSweepDeg) {
    at.fail("end_deg", "the arc sweeps " + limit_text(sweep) + " degrees from start_deg " +
                           limit_text(spec.start_deg) + "; the limit is " +
                           limit_text(Limits::kMaxArcSweepDeg) + " (ten turns)");
  }
}

/// A body length: from kMinBodyExtent to kMaxBodyExtent m.
void check_length(const Fields& at, const std::string& field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    at.fail(field, "must be a number > 0 m, got " + number_text(value));
  }
  if (!(value >= Limits::kMinBodyExtent && value <= Limits::kMaxBodyExtent)) {
    at.fail(field, "must be a number from " + limit_text(Limits::kMinBodyExtent) + " to " +
                       limit_text(Limits::kMaxBodyExtent) +
                       " m (the sizes of bodies collmap takes), got " + number_text(value));
  }
}

void check_polygon(const std::vector<Vec2>& pts, const Fields& at) {
  const std::size_t n = pts.size();
  if (n < 3) at.fail("points", "a polygon needs at least 3 points, got " + std::to_string(n));
  if (n > Limits::kMaxPolygonPoints) {
    at.fail("points", "a polygon holds " + std::to_string(n) + " points; the limit is " +
                          std::to_string(Limits::kMaxPolygonPoints));
  }
  for (std::size_t i = 0; i < n; ++i) {
    check_coordinates(at, "points[" + std::to_string(i) + "]", Vec3(pts[i].x(), pts[i].y(), 0.0),
                      Limits::kMaxBodyExtent);
  }
  const auto cross = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
  double area2 = 0.0;
  double extent = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = pts[i];
    const Vec2& b = pts[(i + 1) % n];
    if (a == b) {
      at.fail("points", "polygon points[" + std::to_string((i + 1) % n) + "] repeats points[" +
                            std::to_string(i) + "]");
    }
    area2 += cross(a, b);
    extent = std::max(extent, (b - a).norm());
  }
  const double eps = 1e-12 * extent * extent;
  if (std::abs(area2) <= eps) at.fail("points", "polygon has zero area");
  if (area2 < 0.0) at.fail("points", "polygon points are clockwise; list them counter-clockwise");
  // Convex: every turn is to the left (straight allowed) and the turns add up to one revolution.
  double turning = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e1 = pts[(i + 1) % n] - pts[i];
    const Vec2 e2 = pts[(i + 2) % n] - pts[(i + 1) % n];
    const double c = cross(e1, e2);
    if (c < -eps) {
      at.fail("points", "polygon is not convex at points[" + std::to_string((i + 1) % n) + "]");
    }
    turning += std::atan2(c, e1.dot(e2));
  }
  if (turning > 3.0 * kPi) at.fail("points", "polygon is not simple: its edges cross");
  // Its width (the smallest, over the edges, of the farthest vertex from the edge's line): a
  // body thinner than kMinBodyExtent makes the region builder's steps too small to finish.
  double width = std::numeric_limits<double>::infinity();
  std::size_t narrow = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 edge = pts[(i + 1) % n] - pts[i];
    const double len = edge.norm();
    double far = 0.0;
    for (const Vec2& p : pts) far = std::max(far, std::abs(cross(edge, p - pts[i])) / len);
    if (far < width) {
      width = far;
      narrow = i;
    }
  }
  if (width < Limits::kMinBodyExtent) {
    std::ostringstream os;
    os << "polygon is " << width << " m wide across points[" << narrow << "]-points["
       << (narrow + 1) % n << "]; the thinnest body collmap takes is "
       << limit_text(Limits::kMinBodyExtent) << " m";
    at.fail("points", os.str());
  }
}

}  // namespace

const char* path_phrase(PathSpec::Type type) {
  switch (type) {
    case PathSpec::Type::Line: return "a line";
    case PathSpec::Type::Polyline: return "a polyline";
    case PathSpec::Type::Spline: return "a spline";
    case PathSpec::Type::Bezier: return "a bezier";
    case PathSpec::Type::Arc: return "an arc";
  }
  return "a path";
}

void check_path_spec(const PathSpec& spec, const FieldWhere& where) {
  const Fields at(spec.where, where);
  if (spec.type == PathSpec::Type::Arc) return check_arc(spec, at);
  const std::size_t n = spec.points.size();
  const std::string got = ", got " + std::to_string(n);
  switch (spec.type) {
    case PathSpec::Type::Line:
      if (n != 2) at.fail("points", "a line needs exactly 2 points" + got);
      break;
    case PathSpec::Type::Bezier:
      if (n != 4) at.fail("points", "a bezier needs exactly 4 points" + got);
      break;
    case PathSpec::Type::Polyline:
    case PathSpec::Type::Spline:
      if (n < 2) at.fail("points", std::string(path_phrase(spec.type)) + " needs at least 2 points" + got);
      break;
    default:
      throw_invalid(spec.where, "unknown path type " + std::to_string(static_cast<int>(spec.type)));
  }
  if (n > Limits::kMaxPathPoints) {
    at.fail("points", "the path holds " + std::to_string(n) + " points; the limit is " +
                          std::to_string(Limits::kMaxPathPoints));
  }
  for (std::size_t i = 0; i < n; ++i) {
    check_coordinates(at, "points[" + std::to_string(i) + "]", spec.points[i],
                      Limits::kMaxCoordinate);
  }
  const bool all_same = std::all_of(spec.points.begin(), spec.points.end(),
                                    [&](const Vec3& q) { return q == spec.points.front(); });
  if (all_same) at.fail("points", "path has zero length: all points coincide");
  if (spec.type == PathSpec::Type::Spline) {
    for (std::size_t i = 1; i < n; ++i) {
      if (spec.points[i] == spec.points[i - 1]) {
        at.fail("points", "spline points[" + std::to_string(i) + "] repeats points[" +
                              std::to_string(i - 1) + "]; a spline needs distinct consecutive points");
      }
    }
  }
}

void check_shape_spec(const ShapeSpec& spec, const FieldWhere& where) {
  const Fields at(spec.where, where);
  switch (spec.type) {
    case ShapeSpec::Type::Disc:
    case ShapeSpec::Type::Cylinder:
      check_length(at, "radius", spec.radius);
      check_length(at, "height", spec.height);
      return;
    case ShapeSpec::Type::Capsule:
      check_length(at, "radius", spec.radius);
      check_length(at, "height", spec.height);
      if (spec.height < 2.0 * spec.radius) {
        at.fail("height", "a capsule's height includes both caps and must be at least 2 * radius = " +
                              number_text(2.0 * spec.radius) + " m, got " + number_text(spec.height));
      }
      return;
    case ShapeSpec::Type::Sphere:
      check_length(at, "radius", spec.radius);
      return;
    case ShapeSpec::Type::Box:
      for (Eigen::Index i = 0; i < 3; ++i) {
        check_length(at, "size[" + std::to_string(i) + "]", spec.size[i]);
      }
      return;
    case ShapeSpec::Type::Polygon:
      check_polygon(spec.points, at);
      check_length(at, "height", spec.height);
      return;
    case ShapeSpec::Type::Mesh:
      if (spec.file.empty()) at.fail("file", "must name a mesh file");
      if (!(std::isfinite(spec.scale) && spec.scale > 0.0)) {
        at.fail("scale", "must be a number > 0, got " + number_text(spec.scale));
      }
      for (Eigen::Index i = 0; i < 3; ++i) {
        const std::string index = "[" + std::to_string(i) + "]";
        check_within(at, "offset" + index, spec.offset[i], Limits::kMaxBodyExtent, "m");
        check_angle(at, "rpy_deg" + index, spec.rpy_deg[i]);
      }
      return;
  }
  throw_invalid(spec.where, "unknown shape type " + std::to_string(static_cast<int>(spec.type)));
}

}  // namespace collmap
