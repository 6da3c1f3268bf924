// SPDX-License-Identifier: MIT
#include <collmap/shapes/proximity_query.hpp>

#include "body_internal.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/detail/primitive_shape_algorithm/triangle_distance.h>
#include <fcl/narrowphase/detail/traversal/collision/intersect.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <utility>
#include <vector>

namespace collmap::shapes {
namespace {

/// GJK stops when an iteration improves the distance by less than this, m. FCL's default, 1e-6,
/// leaves distances to curved primitives up to ~1e-5 m off; at 1e-12 they are exact to ~1e-11 m
/// for little more cost.
constexpr double kGjkTolerance = 1e-12;

/// Below this distance, m, GJK may have missed a shallow overlap: the boolean query decides.
constexpr double kShallowOverlap = 1e-5;

/// A distance that no proof backs, of bodies that an overlap test says are apart: > 0, and
/// smaller than any step a caller could take on it.
constexpr double kApartUnproven = std::numeric_limits<double>::min();

/// FCL's CollisionObject constructor recomputes the local AABB of the (shared) geometry, a write;
/// making objects one at a time keeps bodies safe to share between threads.
std::mutex& object_creation_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

struct ProximityQuery::State {
  State(Body a, Body b)
      : body_a(std::move(a)), body_b(std::move(b)), required(body_a.padding() + body_b.padding()) {
    if (!body_a.impl().parts.empty() || !body_b.impl().parts.empty()) {
      make_subs();
      return;
    }
    const std::lock_guard<std::mutex> lock(object_creation_mutex());
    object_a = std::make_unique<fcl::CollisionObjectd>(body_a.impl().geometry);
    object_b = std::make_unique<fcl::CollisionObjectd>(body_b.impl().geometry);
    const auto& ba = body_a.impl().bound_geometry;
    const auto& bb = body_b.impl().bound_geometry;
    if (ba || bb) {
      bound_a = std::make_unique<fcl::CollisionObjectd>(ba ? ba : body_a.impl().geometry);
      bound_b = std::make_unique<fcl::CollisionObjectd>(bb ? bb : body_b.impl().geometry);
    }
    // Unsigned distance with FCL's own GJK: libccd's GJK distance in FCL 0.7 is wrong (by up to
    // metres) when faces are parallel and aligned, e.g. boxes side by side at the same height,
    // which is the common case here; the independent GJK is right there and as fast. Overlap
    // tests keep libccd (exact for separated and overlapping pairs, and faster).
    distance_request.enable_signed_distance = false;
    // The nearest points give the direction along which each distance is checked.
    distance_request.enable_nearest_points = true;
    distance_request.gjk_solver_type = fcl::GST_INDEP;
    distance_request.distance_tolerance = kGjkTolerance;
    collision_request.num_max_contacts = 1;
    collision_request.enable_contact = false;
    collision_request.gjk_solver_type = fcl::GST_LIBCCD;
    collision_request.gjk_tolerance = kGjkTolerance;
    // FCL's sphere-triangle distance leaves the distance unset when they intersect, so a
    // mesh-sphere distance can come back as garbage > 0 while they overlap: test overlap first.
    const auto is_mesh = [](const fcl::CollisionGeometryd& g) {
      return g.getObjectType() == fcl::OT_BVH;
    };
    const auto is_sphere = [](const fcl::CollisionGeometryd& g) {
      return g.getNodeType() == fcl::GEOM_SPHERE;
    };
    const fcl::CollisionGeometryd& ga = *body_a.impl().geometry;
    const fcl::CollisionGeometryd& gb = *body_b.impl().geometry;
    overlap_before_distance = (is_mesh(ga) && is_sphere(gb)) || (is_sphere(ga) && is_mesh(gb));
    mesh_a = dynamic_cast<const Mesh*>(&ga);
    mesh_b = dynamic_cast<const Mesh*>(&gb);
    const auto convex = [](const Body& body) {
      return body.type() != ShapeSpec::Type::Mesh || body.impl().convex_hull_model;
    };
    convex_pair = convex(body_a) && convex(body_b);
  }

  // Composite bodies: one query per pair of parts (a non-composite body is its own one part).
  void make_subs() {
    const auto parts_of = [](const Body& body) {
      std::vector<Body::Impl::Part> out = body.impl().parts;
      if (out.empty()) {
        const Bounds bounds = body.local_bounds();
        out.push_back({body, Placement::Identity(), 0.5 * (bounds.min + bounds.max),
                       0.5 * (bounds.max - bounds.min).norm()});
      }
      return out;
    };
    for (const Body::Impl::Part& pa : parts_of(body_a)) {
      for (const Body::Impl::Part& pb : parts_of(body_b)) {
        // Each part keeps its body's padding, so that every pair of parts answers for the
        // required clearance of the two bodies.
        subs.push_back(Sub{ProximityQuery(pa.body.padded(body_a.padding()),
                                          pb.body.padded(body_b.padding())),
                           pa.pose, pb.pose, pa.centre, pb.centre, pa.radius, pb.radius});
      }
    }
  }

  // The point of body's convex set (Body::Impl::Support) farthest along dir, world frame.
  static Vec3 farthest(const Body& body, const Placement& placement, const Vec3& dir) {
    return placement * body.impl().support.farthest(placement.linear().transpose() * dir);
  }

  // A lower bound of the distance between the convex sets of the bodies at these placements,
  // m (<= 0 when none was found): the least extent of their Minkowski difference b - a along x,
  // which bounds the distance for every direction x. FCL's GJK answers (distance d, nearest
  // points) are usually right and the first direction then confirms d; FCL 0.7 sometimes ends
  // far off (boxes that overlap by centimetres reported 0.1 m apart), and then Frank-Wolfe steps
  // improve the direction, each bound valid whatever the iteration does.
  // fa, fb: the FCL objects (exact models or hulls) that gave d and distance_result.
  double separation(const Placement& a, const Placement& b, double d,
                    const fcl::CollisionObjectd& fa, const fcl::CollisionObjectd& fb) {
    const Vec3 x = distance_result.nearest_points[1] - distance_result.nearest_points[0];
    const double first = separation_from(a, b, d, x);
    if (first >= d * (1.0 - 1e-12)) return first;
    const Vec3 first_dir = separating_direction;
    // Unconfirmed: GJK again with the bodies swapped starts from another direction.
    fcl::DistanceResultd swapped;
    fcl::distance(&fb, &fa, distance_request, swapped);
    const double ds = swapped.min_distance;
    if (!(ds > 0.0)) return first;
    const double second = separation_from(a, b, std::min(d, ds),
                                          swapped.nearest_points[0] - swapped.nearest_points[1]);
    if (second >= first) return second;
    separating_direction = first_dir;
    separating_gap = first;
    return first;
  }

  // The separation of the convex sets along x improved by Frank-Wolfe steps (see separation());
  // separating_direction is left as the unit direction of the bound returned.
  double separation_from(const Placement& a, const Placement& b, double d, Vec3 x) {
    const auto least = [&](const Vec3& dir) {
      return Vec3(farthest(body_b, b, -dir) - farthest(body_a, a, dir));
    };
    if (!(x.squaredNorm() > 0.0) || !x.allFinite()) x = b.translation() - a.translation();
    if (!(x.squaredNorm() > 0.0)) x = Vec3::UnitX();
    double bound = -std::numeric_limits<double>::infinity();
    separating_direction = Vec3::Zero();
    constexpr int kSteps = 256;
    for (int k = 0; k < kSteps; ++k) {
      const double n = x.norm();
      if (!(n > 0.0)) break;
      const Vec3 p = least(x);
      const double along = x.dot(p) / n;
      if (along > bound) {
        bound = along;
        separating_direction = x / n;
        separating_gap = along;
      }
      // Confirmed to rounding, or within 1e-9 relative of the least point's norm (the distance
      // lies between the two).
      if (bound >= d * (1.0 - 1e-12) || n - bound <= 1e-9 * n) break;
      const Vec3 step = p - x;
      const double ss = step.squaredNorm();
      const double g = ss > 0.0 ? -x.dot(step) / ss : 0.0;
      if (!(g > 0.0)) break;
      x += std::min(1.0, g) * step;
    }
    return bound;
  }

  bool collide() {
    collision_result.clear();
    fcl::collide(object_a.get(), object_b.get(), collision_request, collision_result);
    const bool hit = collision_result.isCollision();
    if (hit && mesh_a != nullptr && mesh_b != nullptr) {
      const fcl::Contactd& c = collision_result.getContact(0);
      if (c.o1 == mesh_a && c.o2 == mesh_b) witness = {c.b1, c.b2};
    }
    return hit;
  }

  // True when the two triangles of the last overlap FCL found between the meshes still intersect
  // at these placements, by FCL's own triangle test in the frame of a as its traversal does it.
  bool witness_holds(const Placement& a, const Placement& b) const {
    return triangles_intersect(witness, a, b);
  }

  bool triangles_intersect(const std::array<std::intptr_t, 2>& w, const Placement& a,
                           const Placement& b) const {
    if (w[0] < 0 || w[1] < 0) return false;
    const Placement tf1 = a * body_a.impl().geometry_in_body;
    const Placement tf2 = b * body_b.impl().geometry_in_body;
    const fcl::Matrix3d r = tf1.linear().transpose() * tf2.linear();
    const fcl::Vector3d t = tf1.linear().transpose() * (tf2.translation() - tf1.translation());
    const fcl::Triangle& p = mesh_a->tri_indices[w[0]];
    const fcl::Triangle& q = mesh_b->tri_indices[w[1]];
    const fcl::Vector3d* va = mesh_a->vertices;
    const fcl::Vector3d* vb = mesh_b->vertices;
    return fcl::detail::Intersect<double>::intersect_Triangle(va[p[0]], va[p[1]], va[p[2]],
                                                              vb[q[0]], vb[q[1]], vb[q[2]], r, t);
  }

  // True when the two triangles of the last conflict found between the meshes are still closer
  // than `threshold` (m) at these placements: they prove the conflict without a traversal.
  bool witness_within(const Placement& a, const Placement& b, double threshold) const {
    return triangles_within(witness, a, b, threshold);
  }

  bool triangles_within(const std::array<std::intptr_t, 2>& w, const Placement& a,
                        const Placement& b, double threshold) const {
    if (w[0] < 0 || w[1] < 0) return false;
    const Placement tf1 = a * body_a.impl().geometry_in_body;
    const Placement tf2 = b * body_b.impl().geometry_in_body;
    const fcl::Triangle& p = mesh_a->tri_indices[w[0]];
    const fcl::Triangle& q = mesh_b->tri_indices[w[1]];
    const fcl::Vector3d ta[3] = {tf1 * mesh_a->vertices[p[0]], tf1 * mesh_a->vertices[p[1]],
                                 tf1 * mesh_a->vertices[p[2]]};
    const fcl::Vector3d tb[3] = {tf2 * mesh_b->vertices[q[0]], tf2 * mesh_b->vertices[q[1]],
                                 tf2 * mesh_b->vertices[q[2]]};
    fcl::Vector3d pa, pb;
    return fcl::detail::TriangleDistance<double>::triDistance(ta, tb, pa, pb) < threshold;
  }

  // The distance between the hulls (bound models) proven by a separating direction, m; 0 when
  // they touch.
  double hull_distance(const Placement& a, const Placement& b) {
    bound_a->setTransform(a * body_a.impl().geometry_in_body);
    bound_a->computeAABB();
    bound_b->setTransform(b * body_b.impl().geometry_in_body);
    bound_b->computeAABB();
    distance_result.clear();
    fcl::distance(bound_a.get(), bound_b.get(), distance_request, distance_result);
    const double d = distance_result.min_distance;
    if (!(d > kShallowOverlap)) return 0.0;
    return std::min(d, separation(a, b, d, *bound_a, *bound_b));
  }

  // True when the bodies are closer than `threshold` (> 0, m): between convex bodies GJK's
  // distance (an upper bound: the length of a point of their difference) proves a conflict and a
  // separating direction freedom, and where neither does it counts as a conflict; otherwise FCL's
  // distance traversal starts from the threshold as its best distance, so that it prunes every
  // pair of tree nodes at least that far apart and reports a distance only below it.
  bool closer_than(const Placement& a, const Placement& b, double threshold) {
    place(a, b);
    if (overlap_before_distance && collide()) return true;
    distance_result.clear();
    if (convex_pair) {
      fcl::distance(object_a.get(), object_b.get(), distance_request, distance_result);
      const double d = distance_result.min_distance;
      if (!(d >= threshold)) return true;
      return std::min(d, separation(a, b, d, *object_a, *object_b)) < threshold;
    }
    distance_result.min_distance = threshold;
    fcl::distance(object_a.get(), object_b.get(), distance_request, distance_result);
    if (!(distance_result.min_distance < threshold)) return false;
    if (mesh_a != nullptr && mesh_b != nullptr && distance_result.b1 >= 0 &&
        distance_result.b2 >= 0) {
      witness = {distance_result.b1, distance_result.b2};
    }
    return true;
  }

  // Two surface meshes: their distance minus the required clearance when it is below cap, else
  // cap (FCL's traversal starts from cap + required as its best distance and prunes every pair
  // of nodes at least that far apart). 0 on a conflict, whose triangles become the witness.
  double capped(const Placement& a, const Placement& b, double cap) {
    place(a, b);
    const double threshold = cap + required;
    distance_result.clear();
    distance_result.min_distance = threshold;
    fcl::distance(object_a.get(), object_b.get(), distance_request, distance_result);
    const double d = distance_result.min_distance;
    if (!(d < threshold)) return cap;
    const bool named = distance_result.b1 >= 0 && distance_result.b2 >= 0;
    // Triangle distances are exact to rounding; a tiny one is confirmed by the overlap test.
    if (required <= 0.0 && d < kShallowOverlap) {
      if (collide()) return 0.0;
      return std::max(d, kApartUnproven);
    }
    const double excess = d - required;
    if (excess > 0.0) return excess;
    if (named) witness = {distance_result.b1, distance_result.b2};
    return 0.0;
  }

  void place(const Placement& a, const Placement& b) {
    object_a->setTransform(a * body_a.impl().geometry_in_body);
    object_a->computeAABB();
    object_b->setTransform(b * body_b.impl().geometry_in_body);
    object_b->computeAABB();
  }

  Body body_a;
  Body body_b;
  // The clearance the pair must keep, m: the sum of the bodies' paddings.
  double required = 0.0;
  std::unique_ptr<fcl::CollisionObjectd> object_a;
  std::unique_ptr<fcl::CollisionObjectd> object_b;
  // Lower-bound models (convex hulls of meshes; the exact model for other bodies), when either
  // body has one.
  std::unique_ptr<fcl::CollisionObjectd> bound_a;
  std::unique_ptr<fcl::CollisionObjectd> bound_b;
  fcl::DistanceRequestd distance_request;
  fcl::DistanceResultd distance_result;
  fcl::CollisionRequestd collision_request;
  fcl::CollisionResultd collision_result;
  bool overlap_before_distance = false;
  // Both collision models are convex: their FCL distances are checked by separation().
  bool convex_pair = false;
  // Mesh-mesh pairs: both triangle models, and the pair of triangles (indices into each) that
  // overlapped last; a pair that still intersects proves an overlap without a traversal (in a
  // ray scan or a march through a collision interval, the same triangles keep crossing).
  using Mesh = fcl::BVHModel<fcl::OBBRSSd>;
  const Mesh* mesh_a = nullptr;
  const Mesh* mesh_b = nullptr;
  std::array<std::intptr_t, 2> witness{-1, -1};
  // piece_clearance's pairs of tree nodes still to look at (kept to reuse its memory).
  struct Pair {
    int i, j;
  };
  std::vector<Pair> pair_stack;

  // Composite pairs: a query per pair of parts, with the parts' poses and bounding spheres in
  // their bodies' frames.
  struct Sub {
    ProximityQuery query;
    Placement pose_a, pose_b;
    Vec3 centre_a, centre_b;
    double radius_a, radius_b;
    // A lower bound of the parts' distance at these placements of the bodies, m.
    double spheres(const Placement& a, const Placement& b) const {
      return (a * centre_a - b * centre_b).norm() - radius_a - radius_b;
    }
  };
  std::vector<Sub> subs;
  // Composite pairs: the pair of parts whose query found the last conflict.
  int last_sub = -1;
  // The unit direction (world frame, from body a towards body b) of the last separation found.
  Vec3 separating_direction = Vec3::Zero();
  double separating_gap = 0.0;  // the separation along it, m

  // The least of f(sub, placement of a's part, of b's part) over the pairs of parts, each a
  // lower bound (or the value) of that pair's distance minus the required clearance; a pair
  // whose spheres lie at least the least found so far plus the clearance apart is skipped (its
  // value cannot be less). Stops at 0.
  template <typename F>
  double least(const Placement& a, const Placement& b, F&& f) {
    double best = std::numeric_limits<double>::infinity();
    for (Sub& sub : subs) {
      if (sub.spheres(a, b) - required >= best) continue;
      best = std::min(best, f(sub, a * sub.pose_a, b * sub.pose_b));
      if (best <= 0.0) return 0.0;
    }
    return best;
  }
};

ProximityQuery::ProximityQuery(Body a, Body b)
    : state_(std::make_unique<State>(std::move(a), std::move(b))) {}

ProximityQuery::~ProximityQuery() = default;
ProximityQuery::ProximityQuery(ProximityQuery&&) noexcept = default;
ProximityQuery& ProximityQuery::operator=(ProximityQuery&&) noexcept = default;

void ProximityQuery::add_up_parts() {
  distance_queries_ = hull_queries_ = piece_queries_ = collision_queries_ = witness_overlaps_ = 0;
  for (const State::Sub& sub : state_->subs) {
    distance_queries_ += sub.query.distance_queries();
    hull_queries_ += sub.query.hull_queries();
    piece_queries_ += sub.query.piece_queries();
    collision_queries_ += sub.query.collision_queries();
    witness_overlaps_ += sub.query.witness_overlaps();
  }
}

double ProximityQuery::clearance(const Placement& a, const Placement& b) {
  if (!state_->subs.empty()) {
    const double d =
        state_->least(a, b, [](State::Sub& sub, const Placement& pa, const Placement& pb) {
          return sub.query.clearance(pa, pb);
        });
    add_up_parts();
    return d;
  }
  ++distance_queries_;
  State& s = *state_;
  s.place(a, b);
  if (s.overlap_before_distance && s.collide()) return 0.0;
  s.distance_result.clear();
  fcl::distance(s.object_a.get(), s.object_b.get(), s.distance_request, s.distance_result);
  // FCL reports -1 (or 0) for overlapping primitives and 0 for touching meshes; NaN never
  // counts as apart.
  const double d = s.distance_result.min_distance;
  if (!(d > 0.0)) return 0.0;
  // Between convex bodies, what a separating direction proves (FCL's GJK may be far off).
  const double proof =
      s.convex_pair ? std::min(d, s.separation(a, b, d, *s.object_a, *s.object_b)) : d;
  // GJK can miss a shallow overlap and report a tiny positive distance; an unconfirmed one may
  // be an overlap too.
  if (proof < kShallowOverlap) {
    if (s.collide()) return 0.0;
    if (s.required > 0.0) return 0.0;
    return std::max(proof, kApartUnproven);
  }
  const double excess = proof - s.required;
  return excess > 0.0 ? excess : 0.0;
}

bool ProximityQuery::has_hulls() const {
  for (const State::Sub& sub : state_->subs) {
    if (sub.query.has_hulls()) return true;
  }
  return static_cast<bool>(state_->bound_a);
}

double ProximityQuery::hull_clearance(const Placement& a, const Placement& b) {
  if (!state_->subs.empty()) {
    const double d =
        state_->least(a, b, [](State::Sub& sub, const Placement& pa, const Placement& pb) {
          return sub.query.hull_clearance(pa, pb);
        });
    add_up_parts();
    return d;
  }
  State& s = *state_;
  if (!s.bound_a) return clearance(a, b);
  ++distance_queries_;
  ++hull_queries_;
  // Hulls are convex: keep what a separating direction proves (FCL's GJK may be far off).
  const double excess = s.hull_distance(a, b) - s.required;
  return excess > kShallowOverlap ? excess : 0.0;
}

ProximityQuery::Separation ProximityQuery::hull_separation(const Placement& a,
                                                           const Placement& b) {
  State& s = *state_;
  Separation out;
  if (!s.subs.empty() || (!s.bound_a && !s.convex_pair)) {
    out.clearance = hull_clearance(a, b);
    return out;
  }
  s.separating_direction = Vec3::Zero();
  out.clearance = hull_clearance(a, b);
  // What the direction proves on its own (for primitives that nearly touch, the clearance may
  // rest on an overlap test instead).
  const double gap = std::min(out.clearance, s.separating_gap - s.required);
  if (out.clearance > 0.0 && gap > 0.0 && s.separating_direction.squaredNorm() > 0.0) {
    out.direction = s.separating_direction;
    out.gap = gap;
  }
  return out;
}

double ProximityQuery::required_clearance() const { return state_->required; }

constexpr double ProximityQuery::kExactBelow;

double ProximityQuery::clearance_bound(const Placement& a, const Placement& b) {
  if (!state_->subs.empty()) {
    const double d =
        state_->least(a, b, [](State::Sub& sub, const Placement& pa, const Placement& pb) {
          return sub.query.clearance_bound(pa, pb);
        });
    add_up_parts();
    return d;
  }
  if (!state_->bound_a) return clearance(a, b);
  const double d = hull_clearance(a, b);  // proven by a separating direction
  if (d > 0.0) return d;
  // The hulls touch: the exact distance is all a certificate needs below kExactBelow, so one
  // traversal capped there (cheaper than the pieces' bound).
  return has_witnesses() ? clearance_within(a, b, kExactBelow) : clearance(a, b);
}

namespace {

using Pieces = Body::Impl::Pieces;

/// A lower bound of the distance between the hulls of points pa (frame of a) and pb (placed in
/// a's frame by r, t), m, from the separation along directions x of Frank-Wolfe steps towards
/// the least point of their Minkowski difference: for every x, min over pa of x.p - max over pb
/// of x.q bounds |x| times the distance. Stops once the bound reaches `enough`, once the
/// difference has a point nearer than `useless` (returns -1), or within 2 % of the least point.
double piece_bound(const std::vector<Vec3>& pa, const std::vector<Vec3>& pb,
                   const Eigen::Matrix3d& r, const Vec3& t, const Vec3& towards, double enough,
                   double useless) {
  // The point of the difference pa - (r pb + t) that is least along x.
  auto least = [&](const Vec3& x) {
    const Vec3* best_a = &pa[0];
    double da = x.dot(pa[0]);
    for (const Vec3& p : pa) {
      const double d = x.dot(p);
      if (d < da) {
        da = d;
        best_a = &p;
      }
    }
    const Vec3 xb = r.transpose() * x;
    const Vec3* best_b = &pb[0];
    double db = xb.dot(pb[0]);
    for (const Vec3& q : pb) {
      const double d = xb.dot(q);
      if (d > db) {
        db = d;
        best_b = &q;
      }
    }
    return Vec3(*best_a - (r * *best_b + t));
  };
  Vec3 x = towards.squaredNorm() > 0.0 ? towards : Vec3::UnitX();
  x = least(x);  // a point of the difference
  double bound = -std::numeric_limits<double>::infinity();
  constexpr int kSteps = 32;
  for (int k = 0; k < kSteps; ++k) {
    const double n = x.norm();
    if (n <= useless) return -1.0;
    const Vec3 s = least(x);
    bound = std::max(bound, x.dot(s) / n);
    if (bound >= enough || n - bound <= 0.02 * n) break;
    const Vec3 d = s - x;
    const double dd = d.squaredNorm();
    const double g = dd > 0.0 ? -x.dot(d) / dd : 0.0;
    if (!(g > 0.0)) break;
    x += std::min(1.0, g) * d;
  }
  return bound;
}

}  // namespace

bool ProximityQuery::has_pieces() const {
  for (const State::Sub& sub : state_->subs) {
    if (sub.query.has_pieces()) return true;
  }
  return state_->body_a.impl().pieces && state_->body_b.impl().pieces;
}

double ProximityQuery::piece_clearance(const Placement& a, const Placement& b, double useful) {
  if (!state_->subs.empty()) {
    const double d =
        state_->least(a, b, [useful](State::Sub& sub, const Placement& pa, const Placement& pb) {
          return sub.query.piece_clearance(pa, pb, useful);
        });
    add_up_parts();
    return d;
  }
  if (!has_pieces()) return hull_clearance(a, b);
  ++distance_queries_;
  ++piece_queries_;
  const Pieces& pa = *state_->body_a.impl().pieces;
  const Pieces& pb = *state_->body_b.impl().pieces;
  // b's body frame in a's.
  const Placement m = a.inverse() * b;
  const Eigen::Matrix3d r = m.linear();
  const Vec3 t = m.translation();
  // Rounding in the separations (~1e-15 m) and hull points left out within ~1e-10 of the extent.
  const double reserve = 1e-9;
  // Pieces closer than this leave the pair less than `useful` beyond its required clearance.
  const double enough = useful + state_->required;
  double best = std::numeric_limits<double>::infinity();
  using Pair = State::Pair;
  std::vector<Pair>& stack = state_->pair_stack;
  stack.clear();
  stack.push_back({0, 0});
  while (!stack.empty()) {
    const Pair p = stack.back();
    stack.pop_back();
    const Pieces::Node& na = pa.nodes[static_cast<std::size_t>(p.i)];
    const Pieces::Node& nb = pb.nodes[static_cast<std::size_t>(p.j)];
    const Vec3 cb = r * nb.centre + t;
    const double spheres = (na.centre - cb).norm() - na.radius - nb.radius;
    if (spheres >= best) continue;
    if (na.piece >= 0 && nb.piece >= 0) {
      const auto ia = static_cast<std::size_t>(na.piece);
      const auto ib = static_cast<std::size_t>(nb.piece);
      const double d = piece_bound(pa.points[ia], pb.points[ib], r, t,
                                   cb - na.centre, best, enough + reserve);
      if (d < 0.0) return 0.0;
      best = std::min(best, std::max(spheres, d));
      if (best - reserve < enough) return 0.0;
      continue;
    }
    // Open the larger node; the nearer child is looked at first (pushed last).
    const bool open_a = nb.piece >= 0 || (na.piece < 0 && na.radius >= nb.radius);
    if (open_a) {
      const Pieces::Node& l = pa.nodes[static_cast<std::size_t>(na.left)];
      const Pieces::Node& rr = pa.nodes[static_cast<std::size_t>(na.right)];
      const bool left_nearer =
          (l.centre - cb).norm() - l.radius <= (rr.centre - cb).norm() - rr.radius;
      stack.push_back({left_nearer ? na.right : na.left, p.j});
      stack.push_back({left_nearer ? na.left : na.right, p.j});
    } else {
      const Pieces::Node& l = pb.nodes[static_cast<std::size_t>(nb.left)];
      const Pieces::Node& rr = pb.nodes[static_cast<std::size_t>(nb.right)];
      const bool left_nearer = (na.centre - (r * l.centre + t)).norm() - l.radius <=
                               (na.centre - (r * rr.centre + t)).norm() - rr.radius;
      stack.push_back({p.i, left_nearer ? nb.right : nb.left});
      stack.push_back({p.i, left_nearer ? nb.left : nb.right});
    }
  }
  const double d = best - reserve - state_->required;
  return d > 0.0 ? d : 0.0;
}

bool ProximityQuery::overlaps(const Placement& a, const Placement& b) {
  if (!state_->subs.empty()) {
    bool hit = false;
    for (std::size_t i = 0; i < state_->subs.size(); ++i) {
      State::Sub& sub = state_->subs[i];
      // Spheres apart by more than rounding: the parts are apart.
      if (sub.spheres(a, b) > state_->required + 1e-9 * (1.0 + sub.radius_a + sub.radius_b)) continue;
      if (sub.query.overlaps(a * sub.pose_a, b * sub.pose_b)) {
        hit = true;
        state_->last_sub = static_cast<int>(i);
        break;
      }
    }
    add_up_parts();
    return hit;
  }
  ++collision_queries_;
  State& s = *state_;
  if (s.required > 0.0) {
    // Cheapest first: the hulls' proven distance, the triangles of the last conflict, the
    // pieces' lower bound (two surface meshes), then the threshold query.
    if (s.bound_a && s.hull_distance(a, b) >= s.required) return false;
    if (s.mesh_a != nullptr && s.mesh_b != nullptr && s.witness_within(a, b, s.required)) {
      ++witness_overlaps_;
      return true;
    }
    if (has_pieces() && piece_clearance(a, b) > 0.0) return false;
    return s.closer_than(a, b, s.required);
  }
  if (s.witness_holds(a, b)) {
    ++witness_overlaps_;
    return true;
  }
  s.place(a, b);
  return s.collide();
}

std::vector<ProximityQuery::Witness> ProximityQuery::conflict_witnesses(const Placement& a,
                                                                        const Placement& b,
                                                                        std::size_t max) {
  State& s = *state_;
  std::vector<Witness> out;
  if (!s.subs.empty()) {
    for (std::size_t i = 0; i < s.subs.size() && out.size() < max; ++i) {
      State::Sub& sub = s.subs[i];
      if (sub.spheres(a, b) > s.required + 1e-9 * (1.0 + sub.radius_a + sub.radius_b)) continue;
      for (Witness w : sub.query.conflict_witnesses(a * sub.pose_a, b * sub.pose_b,
                                                    max - out.size())) {
        w.part = static_cast<int>(i);
        out.push_back(w);
        s.last_sub = static_cast<int>(i);
      }
    }
    add_up_parts();
    return out;
  }
  if (s.mesh_a == nullptr || s.mesh_b == nullptr || s.required > 0.0 || max <= 1) {
    if (max > 0 && overlaps(a, b)) out.push_back(last_witness());
    return out;
  }
  ++collision_queries_;
  s.place(a, b);
  fcl::CollisionRequestd request = s.collision_request;
  request.num_max_contacts = max;
  s.collision_result.clear();
  fcl::collide(s.object_a.get(), s.object_b.get(), request, s.collision_result);
  for (std::size_t i = 0; i < s.collision_result.numContacts(); ++i) {
    const fcl::Contactd& c = s.collision_result.getContact(i);
    if (c.o1 == s.mesh_a && c.o2 == s.mesh_b) out.push_back(Witness{0, c.b1, c.b2});
  }
  if (!out.empty()) s.witness = {static_cast<std::intptr_t>(out.front().a),
                                 static_cast<std::intptr_t>(out.front().b)};
  return out;
}

ProximityQuery::Witness ProximityQuery::last_witness() const {
  const State& s = *state_;
  if (!s.subs.empty()) {
    if (s.last_sub < 0) return {};
    Witness w = s.subs[static_cast<std::size_t>(s.last_sub)].query.last_witness();
    w.part = s.last_sub;
    return w;
  }
  if (s.mesh_a == nullptr || s.mesh_b == nullptr) return {};
  return Witness{0, s.witness[0], s.witness[1]};
}

bool ProximityQuery::witness_conflicts(const Witness& w, const Placement& a, const Placement& b) {
  if (!w.valid()) return false;
  State& s = *state_;
  if (!s.subs.empty()) {
    if (w.part < 0 || static_cast<std::size_t>(w.part) >= s.subs.size()) return false;
    State::Sub& sub = s.subs[static_cast<std::size_t>(w.part)];
    const bool hit =
        sub.query.witness_conflicts(Witness{0, w.a, w.b}, a * sub.pose_a, b * sub.pose_b);
    triangle_tests_ = 0;
    for (const State::Sub& one : s.subs) triangle_tests_ += one.query.triangle_tests();
    return hit;
  }
  if (s.mesh_a == nullptr || s.mesh_b == nullptr) return false;
  if (w.a >= static_cast<std::int64_t>(s.mesh_a->num_tris) ||
      w.b >= static_cast<std::int64_t>(s.mesh_b->num_tris)) {
    return false;
  }
  ++triangle_tests_;
  const std::array<std::intptr_t, 2> pair{static_cast<std::intptr_t>(w.a),
                                          static_cast<std::intptr_t>(w.b)};
  return s.required > 0.0 ? s.triangles_within(pair, a, b, s.required)
                          : s.triangles_intersect(pair, a, b);
}

bool ProximityQuery::has_witnesses() const {
  const State& s = *state_;
  if (!s.subs.empty()) {
    for (const State::Sub& sub : s.subs) {
      if (!sub.query.has_witnesses()) return false;
    }
    return true;
  }
  return s.mesh_a != nullptr && s.mesh_b != nullptr;
}

double ProximityQuery::clearance_within(const Placement& a, const Placement& b, double cap) {
  State& s = *state_;
  if (!s.subs.empty()) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < s.subs.size(); ++i) {
      State::Sub& sub = s.subs[i];
      // A pair whose spheres keep more than the least so far (or the cap) cannot lower it.
      if (sub.spheres(a, b) - s.required >= std::min(best, cap)) continue;
      const double d = sub.query.clearance_within(a * sub.pose_a, b * sub.pose_b, cap);
      if (d < best) best = d;
      if (best <= 0.0) {
        s.last_sub = static_cast<int>(i);
        best = 0.0;
        break;
      }
    }
    add_up_parts();
    return std::min(best, cap);
  }
  if (s.mesh_a == nullptr || s.mesh_b == nullptr) return clearance(a, b);
  ++distance_queries_;
  return s.capped(a, b, cap);
}

}  // namespace collmap::shapes
