// SPDX-License-Identifier: MIT
#include <collmap/shapes/body.hpp>

#include "body_internal.hpp"
#include "convex_hull_internal.hpp"
#include "mesh_loader_internal.hpp"

#include <collmap/core/spec_checks.hpp>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace collmap::shapes {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kRoundSides = 64;

/// Refuses a mesh thinner than ScenarioLimits::kMinBodyExtent in x, y or z (other than flat: 0)
/// or larger than kMaxBodyExtent: the region builder's steps follow the thinnest body.
void check_mesh_extents(const ShapeSpec& spec, const Bounds& bounds) {
  const Vec3 extent = bounds.max - bounds.min;
  static const char* const kAxes[] = {"x", "y", "z"};
  for (Eigen::Index i = 0; i < 3; ++i) {
    const double e = extent[i];
    std::ostringstream measured;  // 6 digits: the file's floats are not the user's numbers
    measured << "mesh file '" << spec.file << "' is " << e << " m "
             << (e < ScenarioLimits::kMinBodyExtent ? "thick" : "long") << " in " << kAxes[i]
             << " (scale " << spec.scale << ")";
    if (e > 0.0 && e < ScenarioLimits::kMinBodyExtent) {
      throw_invalid(spec.where.with_key("scale"),
                    measured.str() + "; bodies are at least " +
                        number_text(ScenarioLimits::kMinBodyExtent) + " m thick (or flat)");
    }
    if (e > ScenarioLimits::kMaxBodyExtent) {
      throw_invalid(spec.where.with_key("scale"),
                    measured.str() + "; the largest body collmap takes is " +
                        number_text(ScenarioLimits::kMaxBodyExtent) +
                        " m (a file in millimetres needs scale: 0.001)");
    }
  }
}

/// A regular 64-gon, counter-clockwise, whose edges touch the circle of this radius.
std::vector<Vec2> round_outline(double radius) {
  const double outer = radius / std::cos(kPi / kRoundSides);
  std::vector<Vec2> out;
  out.reserve(kRoundSides);
  for (int i = 0; i < kRoundSides; ++i) {
    const double a = 2.0 * kPi * i / kRoundSides;
    out.emplace_back(outer * std::cos(a), outer * std::sin(a));
  }
  return out;
}

/// An upright round body (disc, cylinder, capsule) of this radius standing on z = 0.
void set_round(Body::Impl& impl, double radius, double height) {
  impl.bounds = Bounds{Vec3(-radius, -radius, 0.0), Vec3(radius, radius, height)};
  impl.radius_about_z = radius;
  impl.footprint_hull = round_outline(radius);
  impl.geometry_in_body = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.5 * height));
  impl.support.radius = radius;
  impl.support.height = height;
}

/// An FCL convex polytope with triangle or polygon faces (counter-clockwise from outside).
std::shared_ptr<fcl::Convexd> make_convex(const std::vector<Vec3>& vertices,
                                          const std::vector<std::vector<int>>& faces) {
  auto points = std::make_shared<std::vector<fcl::Vector3d>>(vertices.begin(), vertices.end());
  auto encoded = std::make_shared<std::vector<int>>();
  for (const auto& face : faces) {
    encoded->push_back(static_cast<int>(face.size()));
    encoded->insert(encoded->end(), face.begin(), face.end());
  }
  return std::make_shared<fcl::Convexd>(points, static_cast<int>(faces.size()), encoded);
}

void build_polygon(const ShapeSpec& spec, Body::Impl& impl) {
  const double height = spec.height;
  // The hull drops collinear points; the polygon is convex (check_shape_spec), so nothing else.
  const std::vector<Vec2> outline = internal::convex_hull_2d(spec.points);
  const std::size_t m = outline.size();
  std::vector<Vec3> vertices;
  for (const Vec2& p : outline) vertices.emplace_back(p.x(), p.y(), 0.0);
  for (const Vec2& p : outline) vertices.emplace_back(p.x(), p.y(), height);
  std::vector<std::vector<int>> faces;
  std::vector<int> bottom;
  std::vector<int> top;
  for (std::size_t i = 0; i < m; ++i) {
    bottom.push_back(static_cast<int>(m - 1 - i));  // seen from below
    top.push_back(static_cast<int>(m + i));
    const int j = static_cast<int>((i + 1) % m);
    faces.push_back({static_cast<int>(i), j, static_cast<int>(m) + j, static_cast<int>(m + i)});
  }
  faces.push_back(bottom);
  faces.push_back(top);
  impl.geometry = make_convex(vertices, faces);
  impl.support.points = vertices;

  impl.bounds = Bounds{Vec3(outline[0].x(), outline[0].y(), 0.0),
                       Vec3(outline[0].x(), outline[0].y(), height)};
  for (const Vec2& p : outline) {
    impl.bounds.min.head<2>() = impl.bounds.min.head<2>().cwiseMin(p);
    impl.bounds.max.head<2>() = impl.bounds.max.head<2>().cwiseMax(p);
    impl.radius_about_z = std::max(impl.radius_about_z, p.norm());
  }
  impl.footprint_hull = outline;
}

/// Bounds, radius about z and footprint of a mesh body, from impl.mesh.
void measure_mesh(Body::Impl& impl) {
  const std::vector<Vec3>& vertices = impl.mesh.vertices;
  impl.bounds = Bounds{vertices.front(), vertices.front()};
  std::vector<Vec2> projected;
  projected.reserve(vertices.size());
  for (const Vec3& v : vertices) {
    impl.bounds.min = impl.bounds.min.cwiseMin(v);
    impl.bounds.max = impl.bounds.max.cwiseMax(v);
    impl.radius_about_z = std::max(impl.radius_about_z, v.head<2>().norm());
    projected.push_back(v.head<2>());
  }
  impl.footprint_hull = internal::convex_hull_2d(std::move(projected));
}

/// The pieces of a surface mesh (see Body::Impl::Pieces).
std::shared_ptr<const Body::Impl::Pieces> make_pieces(const TriangleMesh& mesh) {
  using Pieces = Body::Impl::Pieces;
  // Connected components, by shared vertices.
  std::vector<int> parent(mesh.vertices.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto root = [&](int v) {
    while (parent[static_cast<std::size_t>(v)] != v) {
      int& p = parent[static_cast<std::size_t>(v)];
      p = parent[static_cast<std::size_t>(p)];
      v = p;
    }
    return v;
  };
  for (const auto& t : mesh.triangles) {
    const int r0 = root(t[0]);
    for (int k = 1; k < 3; ++k) {
      const int rk = root(t[k]);
      if (rk != r0) parent[static_cast<std::size_t>(rk)] = r0;
    }
  }
  std::vector<std::vector<int>> groups;
  {
    std::vector<int> group_of(mesh.vertices.size(), -1);
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      int& g = group_of[static_cast<std::size_t>(root(mesh.triangles[i][0]))];
      if (g < 0) {
        g = static_cast<int>(groups.size());
        groups.emplace_back();
      }
      groups[static_cast<std::size_t>(g)].push_back(static_cast<int>(i));
    }
  }
  std::vector<Vec3> centroids;
  centroids.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    centroids.emplace_back((mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0);
  }
  auto centroid = [&](int i) -> const Vec3& { return centroids[static_cast<std::size_t>(i)]; };
  auto out = std::make_shared<Pieces>();
  std::vector<Vec3> centres;
  std::vector<double> radii;
  // Splits a group in halves along its longest extent until it is small enough, then keeps it.
  std::vector<std::vector<int>> todo = std::move(groups);
  while (!todo.empty()) {
    std::vector<int> g = std::move(todo.back());
    todo.pop_back();
    if (g.size() > Pieces::kPieceTriangles) {
      Vec3 lo = centroid(g[0]), hi = lo;
      for (int i : g) {
        lo = lo.cwiseMin(centroid(i));
        hi = hi.cwiseMax(centroid(i));
      }
      Eigen::Index axis = 0;
      (hi - lo).maxCoeff(&axis);
      const auto mid = g.begin() + static_cast<std::ptrdiff_t>(g.size() / 2);
      std::nth_element(g.begin(), mid, g.end(),
                       [&](int a, int b) { return centroid(a)[axis] < centroid(b)[axis]; });
      todo.emplace_back(g.begin(), mid);
      todo.emplace_back(mid, g.end());
      continue;
    }
    std::vector<Vec3> pts;
    for (int i : g) {
      for (int v : mesh.triangles[static_cast<std::size_t>(i)]) pts.push_back(mesh.vertices[v]);
    }
    std::sort(pts.begin(), pts.end(), [](const Vec3& a, const Vec3& b) {
      return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
    });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    const TriangleMesh hull = internal::convex_hull_3d(pts);
    if (!hull.triangles.empty()) pts = hull.vertices;  // flat pieces keep all their points
    Vec3 lo = pts[0], hi = pts[0];
    for (const Vec3& p : pts) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Vec3 c = 0.5 * (lo + hi);
    double r = 0.0;
    for (const Vec3& p : pts) r = std::max(r, (p - c).norm());
    centres.push_back(c);
    radii.push_back(r);
    out->points.push_back(std::move(pts));
  }
  // The sphere tree: halves of the pieces by their centres, recursively.
  std::vector<int> order(out->points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  struct Task {
    int node;
    std::size_t begin, end;
  };
  out->nodes.emplace_back();
  std::vector<Task> tasks{{0, 0, order.size()}};
  while (!tasks.empty()) {
    const Task task = tasks.back();
    tasks.pop_back();
    Vec3 lo = centres[static_cast<std::size_t>(order[task.begin])], hi = lo;
    for (std::size_t i = task.begin; i < task.end; ++i) {
      const std::size_t k = static_cast<std::size_t>(order[i]);
      lo = lo.cwiseMin(centres[k] - Vec3::Constant(radii[k]));
      hi = hi.cwiseMax(centres[k] + Vec3::Constant(radii[k]));
    }
    Pieces::Node node;
    node.centre = 0.5 * (lo + hi);
    for (std::size_t i = task.begin; i < task.end; ++i) {
      const std::size_t k = static_cast<std::size_t>(order[i]);
      node.radius = std::max(node.radius, (centres[k] - node.centre).norm() + radii[k]);
    }
    if (task.end - task.begin == 1) {
      node.piece = order[task.begin];
      node.centre = centres[static_cast<std::size_t>(node.piece)];
      node.radius = radii[static_cast<std::size_t>(node.piece)];
    } else {
      Vec3 clo = centres[static_cast<std::size_t>(order[task.begin])], chi = clo;
      for (std::size_t i = task.begin; i < task.end; ++i) {
        clo = clo.cwiseMin(centres[static_cast<std::size_t>(order[i])]);
        chi = chi.cwiseMax(centres[static_cast<std::size_t>(order[i])]);
      }
      Eigen::Index axis = 0;
      (chi - clo).maxCoeff(&axis);
      const std::size_t mid = task.begin + (task.end - task.begin) / 2;
      std::nth_element(order.begin() + static_cast<std::ptrdiff_t>(task.begin),
                       order.begin() + static_cast<std::ptrdiff_t>(mid),
                       order.begin() + static_cast<std::ptrdiff_t>(task.end), [&](int a, int b) {
                         return centres[static_cast<std::size_t>(a)][axis] <
                                centres[static_cast<std::size_t>(b)][axis];
                       });
      node.left = static_cast<int>(out->nodes.size());
      node.right = node.left + 1;
      out->nodes.emplace_back();
      out->nodes.emplace_back();
      tasks.push_back({node.left, task.begin, mid});
      tasks.push_back({node.right, mid, task.end});
    }
    out->nodes[static_cast<std::size_t>(task.node)] = node;
  }
  return out;
}

/// The surface model of a mesh body: the OBBRSS BVH of impl.mesh's triangles, and the convex hull
/// of its vertices as the lower bound of its distances.
void build_surface_model(Body::Impl& impl) {
  const std::vector<Vec3>& vertices = impl.mesh.vertices;
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> points(vertices.begin(), vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(impl.mesh.triangles.size());
  for (const auto& t : impl.mesh.triangles) {
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                           static_cast<std::size_t>(t[2]));
  }
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  model->addSubModel(points, triangles);
  model->endModel();
  model->computeLocalAABB();
  impl.geometry = model;
  // The hull bounds distances from below: queries ask it first.
  impl.bound_geometry = nullptr;
  const TriangleMesh hull = internal::convex_hull_3d(vertices);
  if (!hull.triangles.empty()) {
    std::vector<std::vector<int>> faces;
    faces.reserve(hull.triangles.size());
    for (const auto& t : hull.triangles) faces.push_back({t[0], t[1], t[2]});
    impl.bound_geometry = make_convex(hull.vertices, faces);
  }
  impl.support.points = hull.triangles.empty() ? vertices : hull.vertices;
  impl.pieces = make_pieces(impl.mesh);
}

void build_mesh(const ShapeSpec& spec, Body::Impl& impl) {
  impl.mesh = internal::load_mesh(spec);
  measure_mesh(impl);
  check_mesh_extents(spec, impl.bounds);
  const std::vector<Vec3>& vertices = impl.mesh.vertices;
  impl.convex_hull_model = spec.convex_hull_model;
  if (spec.convex_hull_model) {
    impl.hull = internal::convex_hull_3d(vertices);
    if (impl.hull.triangles.empty()) {
      throw_invalid(spec.where.with_key("file"),
                    "mesh file '" + spec.file +
                        "' is flat: its convex hull has no volume (collision: convex_hull needs "
                        "a solid)");
    }
    std::vector<std::vector<int>> faces;
    faces.reserve(impl.hull.triangles.size());
    for (const auto& t : impl.hull.triangles) faces.push_back({t[0], t[1], t[2]});
    impl.geometry = make_convex(impl.hull.vertices, faces);
    impl.support.points = impl.hull.vertices;
    return;
  }
  build_surface_model(impl);
}

}  // namespace

Placement placement(const Vec3& position, double yaw) {
  Placement p = Placement::Identity();
  p.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  p.translation() = position;
  return p;
}

Body Body::from_spec(const ShapeSpec& spec) {
  check_shape_spec(spec);
  auto impl = std::make_shared<Impl>();
  impl->type = spec.type;
  switch (spec.type) {
    case ShapeSpec::Type::Disc:
    case ShapeSpec::Type::Cylinder: {
      const double r = spec.radius;
      const double h = spec.height;
      impl->geometry = std::make_shared<fcl::Cylinderd>(r, h);
      set_round(*impl, r, h);
      impl->support.kind = Impl::Support::Kind::Cylinder;
      break;
    }
    case ShapeSpec::Type::Capsule: {
      const double r = spec.radius;
      const double h = spec.height;
      if (h == 2.0 * r) {
        impl->geometry = std::make_shared<fcl::Sphered>(r);
      } else {
        impl->geometry = std::make_shared<fcl::Capsuled>(r, h - 2.0 * r);
      }
      set_round(*impl, r, h);
      impl->support.kind = Impl::Support::Kind::Capsule;
      break;
    }
    case ShapeSpec::Type::Sphere: {
      const double r = spec.radius;
      impl->geometry = std::make_shared<fcl::Sphered>(r);
      impl->bounds = Bounds{Vec3::Constant(-r), Vec3::Constant(r)};
      impl->radius_about_z = r;
      impl->footprint_hull = round_outline(r);
      impl->support.kind = Impl::Support::Kind::Sphere;
      impl->support.radius = r;
      break;
    }
    case ShapeSpec::Type::Box: {
      Vec3 size;
      for (Eigen::Index i = 0; i < 3; ++i) {
        size[i] = spec.size[i];
      }
      impl->geometry = std::make_shared<fcl::Boxd>(size);
      const Vec2 half = 0.5 * size.head<2>();
      impl->bounds = Bounds{Vec3(-half.x(), -half.y(), 0.0), Vec3(half.x(), half.y(), size.z())};
      impl->radius_about_z = half.norm();
      impl->footprint_hull = {Vec2(-half.x(), -half.y()), Vec2(half.x(), -half.y()),
                              Vec2(half.x(), half.y()), Vec2(-half.x(), half.y())};
      impl->geometry_in_body = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.5 * size.z()));
      impl->support.kind = Impl::Support::Kind::Box;
      impl->support.half = half;
      impl->support.height = size.z();
      break;
    }
    case ShapeSpec::Type::Polygon:
      build_polygon(spec, *impl);
      break;
    case ShapeSpec::Type::Mesh:
      build_mesh(spec, *impl);
      break;
  }
  if (impl->geometry == nullptr) throw_invalid(spec.where, "unknown shape type");
  impl->geometry->computeLocalAABB();
  return Body(std::move(impl));
}

Vec3 Body::Impl::Support::farthest(const Vec3& dir) const {
  const double xy = dir.head<2>().norm();
  switch (kind) {
    case Kind::Cylinder: {
      const Vec2 rim = xy > 0.0 ? Vec2(radius / xy * dir.head<2>()) : Vec2::Zero();
      return Vec3(rim.x(), rim.y(), dir.z() > 0.0 ? height : 0.0);
    }
    case Kind::Sphere:
    case Kind::Capsule: {
      const double n = dir.norm();
      const Vec3 ball = n > 0.0 ? Vec3(radius / n * dir) : Vec3::Zero();
      if (kind == Kind::Sphere) return ball;
      return ball + Vec3(0.0, 0.0, dir.z() > 0.0 ? height - radius : radius);
    }
    case Kind::Box:
      return Vec3(dir.x() >= 0.0 ? half.x() : -half.x(), dir.y() >= 0.0 ? half.y() : -half.y(),
                  dir.z() > 0.0 ? height : 0.0);
    case Kind::Points:
      break;
  }
  const Vec3* best = &points.front();
  double most = dir.dot(*best);
  for (const Vec3& p : points) {
    const double d = dir.dot(p);
    if (d > most) {
      most = d;
      best = &p;
    }
  }
  return *best;
}

ShapeSpec::Type Body::type() const { return impl_->type; }

Bounds Body::local_bounds() const { return impl_->bounds; }

double Body::radius_about_z() const { return impl_->radius_about_z; }

std::vector<Vec2> Body::footprint_hull() const { return impl_->footprint_hull; }

const TriangleMesh& Body::mesh() const { return impl_->mesh; }

const TriangleMesh& Body::collision_mesh() const {
  return impl_->convex_hull_model ? impl_->hull : impl_->mesh;
}

std::size_t Body::triangle_count() const { return impl_->mesh.triangles.size(); }

std::optional<Body> Body::in_z_band(double lo, double hi) const {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi)) {
    throw InvalidInput("a z band needs finite lo <= hi, got [" + number_text(lo) + ", " +
                       number_text(hi) + "]");
  }
  const Impl& whole = *impl_;
  if (whole.type != ShapeSpec::Type::Mesh || whole.convex_hull_model) return *this;
  const std::lock_guard<std::mutex> lock(whole.band_mutex);
  for (const Impl::Band& b : whole.bands) {
    if (b.lo == lo && b.hi == hi) {
      if (b.whole) return *this;
      if (!b.part) return std::nullopt;
      return Body(b.part);
    }
  }
  const TriangleMesh& mesh = whole.mesh;
  std::vector<int> index(mesh.vertices.size(), -1);
  auto part = std::make_shared<Impl>();
  part->type = whole.type;
  for (const auto& t : mesh.triangles) {
    const double z0 = std::min({mesh.vertices[t[0]].z(), mesh.vertices[t[1]].z(),
                                mesh.vertices[t[2]].z()});
    const double z1 = std::max({mesh.vertices[t[0]].z(), mesh.vertices[t[1]].z(),
                                mesh.vertices[t[2]].z()});
    if (z1 < lo || z0 > hi) continue;
    std::array<int, 3> kept{};
    for (int k = 0; k < 3; ++k) {
      int& i = index[static_cast<std::size_t>(t[k])];
      if (i < 0) {
        i = static_cast<int>(part->mesh.vertices.size());
        part->mesh.vertices.push_back(mesh.vertices[static_cast<std::size_t>(t[k])]);
      }
      kept[k] = i;
    }
    part->mesh.triangles.push_back(kept);
  }
  const bool all = part->mesh.triangles.size() == mesh.triangles.size();
  std::shared_ptr<const Impl> made;
  if (!all && !part->mesh.triangles.empty()) {
    part->geometry_in_body = whole.geometry_in_body;
    measure_mesh(*part);
    build_surface_model(*part);
    part->geometry->computeLocalAABB();
    made = part;
  }
  constexpr std::size_t kKeptBands = 8;
  if (whole.bands.size() == kKeptBands) whole.bands.erase(whole.bands.begin());
  whole.bands.push_back(Impl::Band{lo, hi, made, all});
  if (all) return *this;
  if (!made) return std::nullopt;
  return Body(made);
}

}  // namespace collmap::shapes
