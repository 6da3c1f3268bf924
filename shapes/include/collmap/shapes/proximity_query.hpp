// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/shapes/body.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace collmap::shapes {

/// Distance and overlap queries between two bodies, through FCL. One object per pair and per
/// thread (not thread-safe: it keeps FCL request/result state and counters); the bodies may be
/// shared by queries on other threads.
///
/// FCL 0.7 limits and what collmap does about them: a mesh-mesh distance is 0 once the surfaces
/// touch (there is no penetration depth), so clearance() returns 0 for any overlap; a body fully
/// inside a mesh is not seen by a surface-mesh query, so a mesh body may be given a convex-hull
/// collision model (see Body); signed distance is not used (it is slow or unreliable in FCL 0.7).
/// Distances use FCL's own GJK (libccd's is wrong for parallel, aligned faces), within about
/// 1e-11 m for curved shapes and to rounding for polytopes and meshes. FCL 0.7's GJK sometimes
/// ends far off (long boxes that overlap by centimetres called 0.1 m apart), so every distance
/// between convex bodies, and between hulls, is checked: it is the separation of the two bodies
/// along a direction (from GJK's nearest points, improved by Frank-Wolfe steps when they do not
/// confirm GJK's distance), a lower bound of the true distance that is the distance itself
/// wherever GJK is right. A distance below 1e-5 m is confirmed by an overlap test. Touching counts as overlap
/// for spheres, boxes and meshes; for curved pairs (discs, cylinders, capsules) exact touching
/// may go either way.
///
/// Required clearance: the pair must keep the sum of the bodies' paddings (Body::padding()), P.
/// The distance queries then answer for the padded pair: they return the distance minus P, 0
/// when that is not > 0 (the bodies *conflict*), and overlaps() tells whether the distance is
/// below P. With P = 0 that is the distance and the overlap test of the bodies themselves.
///
/// A composite body (Body::part_count() > 0) is queried part by part: one query per pair of
/// parts, the distance the least over the pairs (pairs whose bounding spheres lie farther apart
/// than the least found so far are skipped, as they cannot be nearer), overlap when any pair
/// overlaps; every guarantee above holds for each pair (the separation check for convex parts),
/// and the counters add up the pairs' queries.
class ProximityQuery {
 public:
  /// Both bodies are kept by value (their FCL objects are shared, not copied).
  ProximityQuery(Body a, Body b);
  ~ProximityQuery();
  ProximityQuery(ProximityQuery&&) noexcept;
  ProximityQuery& operator=(ProximityQuery&&) noexcept;

  /// The clearance the pair must keep, m: the sum of the bodies' paddings.
  double required_clearance() const;

  /// Distance between the bodies at these placements minus required_clearance(), m: > 0 when
  /// they keep more than the required clearance, 0 when they conflict (with no padding: when
  /// they touch or overlap; a body inside a surface mesh is apart from it). Counts one distance query (the
  /// overlap tests it may make are not counted: below 1e-5 m, and first for a mesh against a
  /// sphere, whose FCL sphere-triangle distance is undefined when they intersect).
  double clearance(const Placement& a, const Placement& b);
  /// Below this bound (m) clearance_bound() gives the exact clearance of two meshes whose hulls
  /// touch.
  static constexpr double kExactBelow = 0.01;
  /// A lower bound of clearance(a, b), m, cheap for meshes: the distance between their convex
  /// hulls when that is > 0; else, for two surface meshes, clearance_within(kExactBelow) (the
  /// exact clearance below kExactBelow, at least kExactBelow otherwise), for other meshes the
  /// exact clearance. For primitives it is the exact clearance. Counts a distance query for each
  /// of those it asks.
  double clearance_bound(const Placement& a, const Placement& b);
  /// True when a body is a mesh: hull_clearance() then differs from clearance().
  bool has_hulls() const;
  /// The distance between the bodies' convex hulls (meshes) or the bodies (primitives), m: a
  /// lower bound of clearance(); 0 when the hulls touch. Counts one distance query.
  double hull_clearance(const Placement& a, const Placement& b);
  /// hull_clearance() with the direction that proves it, for callers that move a body by a
  /// translation: along `direction` the hulls (convex primitives: the bodies) keep `gap` beyond
  /// the required clearance, so b moved by a translation v still keeps gap + direction.dot(v)
  /// (and a moved by v keeps gap - direction.dot(v)). Between composite bodies and non-convex
  /// bodies without hulls there is no such direction: direction is zero and gap 0.
  struct Separation {
    double clearance = 0.0;         //!< hull_clearance()
    Vec3 direction = Vec3::Zero();  //!< unit, world frame, from a towards b; zero when none
    double gap = 0.0;               //!< m, > 0 with a direction, at most clearance
  };
  Separation hull_separation(const Placement& a, const Placement& b);
  /// True when both bodies are surface meshes: piece_clearance() then bounds more tightly than
  /// hull_clearance().
  bool has_pieces() const;
  /// A lower bound of clearance(a, b), m, for two surface meshes: the least distance between
  /// convex pieces of them (connected components, split to at most 256 triangles; see Body),
  /// found through trees of bounding spheres, each piece distance bounded from below by the
  /// separation of the pieces along a direction (Frank-Wolfe steps towards the nearest points),
  /// so the bound never depends on an iteration converging. Between bodies with separate parts
  /// (a robot between the legs of a frame) it proves freedom where the hulls touch. When the
  /// bound is below `useful` it may stop early and return 0. For other pairs: hull_clearance().
  /// Counts one distance query.
  double piece_clearance(const Placement& a, const Placement& b, double useful = 0.0);
  /// Of the distance queries, the piece ones.
  long piece_queries() const { return piece_queries_; }
  /// True when the bodies conflict: their distance is below required_clearance() (with no
  /// padding: they touch or overlap). With padding it is a distance query stopped at the
  /// threshold: the hulls' distance or (two surface meshes) the pieces' bound prove freedom when
  /// they reach it, GJK's distance (an upper bound) or the triangles of the last conflict prove a
  /// conflict, else FCL's traversal prunes at the threshold (the pieces' bound then counts as a
  /// distance query). Counts one collision query. With no padding, between two surface
  /// meshes, the pair of triangles of the last overlap FCL found is tested first, with FCL's own
  /// triangle test: while it still intersects, it proves the overlap without a BVH traversal
  /// (queries a few millimetres apart, as in ray scans and marches through a collision interval,
  /// keep meeting the same triangles); otherwise FCL decides, as for every other pair.
  bool overlaps(const Placement& a, const Placement& b);

  /// A pair of triangles, one of each surface mesh (of one pair of parts of composite bodies),
  /// that conflicted at some placements. While its triangles still conflict they prove that the
  /// bodies do, with one triangle test instead of a traversal of the meshes' trees.
  struct Witness {
    int part = 0;              //!< the pair of parts (composite bodies), else 0
    std::int64_t a = -1;       //!< triangle of body a's mesh
    std::int64_t b = -1;       //!< triangle of body b's mesh
    bool valid() const { return a >= 0 && b >= 0; }
  };
  /// The witness of the last conflict that overlaps() or clearance_within() found between two
  /// surface meshes; invalid when there was none (or the pair is not mesh-mesh).
  Witness last_witness() const;
  /// True when w's triangles conflict at these placements: they intersect or, with a required
  /// clearance, lie closer than it. A true answer proves the bodies conflict; a false one says
  /// nothing. Counts one triangle test, no FCL query.
  bool witness_conflicts(const Witness& w, const Placement& a, const Placement& b);
  /// Every pair of triangles that conflicts at these placements, up to `max` of them, for two
  /// surface meshes without a required clearance (one traversal that does not stop at the first
  /// conflict); with a required clearance, or for other pairs, last_witness() after an overlap
  /// test, if that finds a conflict. Empty when the bodies do not conflict. Counts one
  /// collision query.
  std::vector<Witness> conflict_witnesses(const Placement& a, const Placement& b,
                                          std::size_t max);
  /// True when both bodies (every pair of parts of composite ones) are surface meshes: their
  /// conflicts then come with witnesses, and clearance_within() traverses with a cap.
  bool has_witnesses() const;
  /// The clearance of the bodies when it is below `cap` (m, > 0), else a lower bound of at least
  /// `cap`: one FCL distance traversal that prunes every pair of tree nodes at least `cap` beyond
  /// the required clearance, so it costs little more than an overlap test when `cap` is small.
  /// 0 when the bodies conflict (last_witness() then names the touching triangles). Other pairs:
  /// clearance(). Counts one distance query.
  double clearance_within(const Placement& a, const Placement& b, double cap);
  /// Triangle tests made by witness_conflicts().
  long triangle_tests() const { return triangle_tests_; }

  /// Distance queries made so far (exact and hull ones).
  long distance_queries() const { return distance_queries_; }
  /// Of those, the ones between convex hulls.
  long hull_queries() const { return hull_queries_; }
  /// Collision queries made so far.
  long collision_queries() const { return collision_queries_; }
  /// Of those, the overlaps proven by the triangle pair of the last overlap (see overlaps()).
  long witness_overlaps() const { return witness_overlaps_; }

 private:
  struct State;
  /// Composite pairs: the counters as the sums of the pairs of parts' counters.
  void add_up_parts();
  std::unique_ptr<State> state_;
  long distance_queries_ = 0;
  long hull_queries_ = 0;
  long piece_queries_ = 0;
  long collision_queries_ = 0;
  long witness_overlaps_ = 0;
  long triangle_tests_ = 0;
};

}  // namespace collmap::shapes
