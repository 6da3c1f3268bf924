// SPDX-License-Identifier: MIT
// Quickhull in space (Barber, Dobkin and Huhdanpaa 1996), written for collmap: start from a
// tetrahedron of extreme points; every face keeps the points above it; repeatedly take the point
// farthest above a face, remove the faces it sees, and close the hole with a cone of new faces
// from the horizon edges to that point. Points no more than `eps` above a face count as on it.
#include "convex_hull_internal.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace collmap::shapes::internal {
namespace {

struct Face {
  std::array<int, 3> v{};      // counter-clockwise seen from outside
  Vec3 normal = Vec3::Zero();  // unit, outward
  double offset = 0.0;         // normal . x on the plane
  std::vector<int> outside;    // points above this face
  bool alive = true;
};

std::uint64_t edge_key(int from, int to) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32) |
         static_cast<std::uint32_t>(to);
}

class Quickhull {
 public:
  explicit Quickhull(const std::vector<Vec3>& points) : p_(points) {}

  TriangleMesh run();

 private:
  double height(const Face& f, int i) const { return f.normal.dot(p_[i]) - f.offset; }
  int add_face(int a, int b, int c);
  void assign(const std::vector<int>& candidates, const std::vector<int>& faces);
  void add_point(int face);

  const std::vector<Vec3>& p_;
  double eps_ = 0.0;
  std::vector<Face> faces_;
  std::unordered_map<std::uint64_t, int> edges_;  // directed edge -> face that has it
};

int Quickhull::add_face(int a, int b, int c) {
  Face f;
  f.v = {a, b, c};
  const Vec3 n = (p_[b] - p_[a]).cross(p_[c] - p_[a]);
  const double length = n.norm();
  f.normal = length > 0.0 ? Vec3(n / length) : Vec3::Zero();
  f.offset = f.normal.dot(p_[a] + p_[b] + p_[c]) / 3.0;
  const int id = static_cast<int>(faces_.size());
  faces_.push_back(std::move(f));
  edges_[edge_key(a, b)] = id;
  edges_[edge_key(b, c)] = id;
  edges_[edge_key(c, a)] = id;
  return id;
}

/// Gives each candidate point to the face it is farthest above (points above none are inside).
void Quickhull::assign(const std::vector<int>& candidates, const std::vector<int>& faces) {
  for (const int i : candidates) {
    int best = -1;
    double best_height = eps_;
    for (const int f : faces) {
      const double h = height(faces_[static_cast<std::size_t>(f)], i);
      if (h > best_height) {
        best_height = h;
        best = f;
      }
    }
    if (best >= 0) faces_[static_cast<std::size_t>(best)].outside.push_back(i);
  }
}

void Quickhull::add_point(int face) {
  Face& seed = faces_[static_cast<std::size_t>(face)];
  int apex = seed.outside.front();
  for (const int i : seed.outside) {
    if (height(seed, i) > height(seed, apex)) apex = i;
  }

  // Faces the apex sees, grown from the seed across shared edges (a connected cap).
  std::vector<int> visible{face};
  std::vector<char> is_visible(faces_.size(), 0);
  is_visible[static_cast<std::size_t>(face)] = 1;
  for (std::size_t k = 0; k < visible.size(); ++k) {
    const Face& f = faces_[static_cast<std::size_t>(visible[k])];
    for (int e = 0; e < 3; ++e) {
      const auto it = edges_.find(
          edge_key(f.v[static_cast<std::size_t>((e + 1) % 3)], f.v[static_cast<std::size_t>(e)]));
      if (it == edges_.end()) continue;
      const int nb = it->second;
      if (is_visible[static_cast<std::size_t>(nb)] != 0) continue;
      if (height(faces_[static_cast<std::size_t>(nb)], apex) > eps_) {
        is_visible[static_cast<std::size_t>(nb)] = 1;
        visible.push_back(nb);
      }
    }
  }

  // Horizon: edges of visible faces whose neighbour stays. Keep their direction, so the new
  // faces (from, to, apex) are counter-clockwise from outside too.
  std::vector<std::array<int, 2>> horizon;
  std::vector<int> orphans;
  for (const int id : visible) {
    Face& f = faces_[static_cast<std::size_t>(id)];
    for (int e = 0; e < 3; ++e) {
      const int from = f.v[static_cast<std::size_t>(e)];
      const int to = f.v[static_cast<std::size_t>((e + 1) % 3)];
      const auto it = edges_.find(edge_key(to, from));
      if (it == edges_.end() || is_visible[static_cast<std::size_t>(it->second)] == 0) {
        horizon.push_back({from, to});
      }
    }
    for (const int i : f.outside) {
      if (i != apex) orphans.push_back(i);
    }
    f.outside.clear();
    f.outside.shrink_to_fit();
    f.alive = false;
  }
  for (const int id : visible) {
    const Face& f = faces_[static_cast<std::size_t>(id)];
    for (int e = 0; e < 3; ++e) {
      const auto it = edges_.find(
          edge_key(f.v[static_cast<std::size_t>(e)], f.v[static_cast<std::size_t>((e + 1) % 3)]));
      if (it != edges_.end() && it->second == id) edges_.erase(it);
    }
  }
  std::vector<int> cone;
  cone.reserve(horizon.size());
  for (const auto& [from, to] : horizon) cone.push_back(add_face(from, to, apex));
  assign(orphans, cone);
}

TriangleMesh Quickhull::run() {
  const std::size_t n = p_.size();
  if (n < 4) return {};
  Vec3 lo = p_[0];
  Vec3 hi = p_[0];
  std::array<int, 6> extreme{};  // index of min x, max x, min y, max y, min z, max z
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      if (p_[i][a] < p_[static_cast<std::size_t>(extreme[static_cast<std::size_t>(2 * a)])][a]) {
        extreme[static_cast<std::size_t>(2 * a)] = static_cast<int>(i);
      }
      if (p_[i][a] >
          p_[static_cast<std::size_t>(extreme[static_cast<std::size_t>(2 * a + 1)])][a]) {
        extreme[static_cast<std::size_t>(2 * a + 1)] = static_cast<int>(i);
      }
    }
    lo = lo.cwiseMin(p_[i]);
    hi = hi.cwiseMax(p_[i]);
  }
  const double extent = (hi - lo).maxCoeff();
  if (!(extent > 0.0) || !std::isfinite(extent)) return {};
  const double magnitude = lo.cwiseAbs().cwiseMax(hi.cwiseAbs()).sum();
  eps_ = 1e-10 * std::max(extent, magnitude);

  // A tetrahedron: the two extreme points farthest apart, the point farthest from their line,
  // the point farthest from the plane of those three.
  int i0 = extreme[0];
  int i1 = extreme[1];
  double best = -1.0;
  for (const int a : extreme) {
    for (const int b : extreme) {
      const double d =
          (p_[static_cast<std::size_t>(a)] - p_[static_cast<std::size_t>(b)]).squaredNorm();
      if (d > best) {
        best = d;
        i0 = a;
        i1 = b;
      }
    }
  }
  const Vec3 axis =
      (p_[static_cast<std::size_t>(i1)] - p_[static_cast<std::size_t>(i0)]).normalized();
  int i2 = -1;
  best = eps_;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = (p_[i] - p_[static_cast<std::size_t>(i0)]).cross(axis).norm();
    if (d > best) {
      best = d;
      i2 = static_cast<int>(i);
    }
  }
  if (i2 < 0) return {};
  const Vec3 normal =
      (p_[static_cast<std::size_t>(i1)] - p_[static_cast<std::size_t>(i0)])
          .cross(p_[static_cast<std::size_t>(i2)] - p_[static_cast<std::size_t>(i0)])
          .normalized();
  int i3 = -1;
  best = eps_;
  double side = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = normal.dot(p_[i] - p_[static_cast<std::size_t>(i0)]);
    if (std::abs(d) > best) {
      best = std::abs(d);
      side = d;
      i3 = static_cast<int>(i);
    }
  }
  if (i3 < 0) return {};
  // The base (a, b, c) faces away from the apex d.
  const int a = i0;
  const int b = side > 0.0 ? i2 : i1;
  const int c = side > 0.0 ? i1 : i2;
  const int d = i3;
  const std::vector<int> start{add_face(a, b, c), add_face(a, d, b), add_face(b, d, c),
                               add_face(c, d, a)};
  std::vector<int> rest;
  rest.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int id = static_cast<int>(i);
    if (id != a && id != b && id != c && id != d) rest.push_back(id);
  }
  assign(rest, start);

  // Faces are appended; a face before the current one is either gone or has nothing above it.
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    if (faces_[f].alive && !faces_[f].outside.empty()) add_point(static_cast<int>(f));
  }

  TriangleMesh hull;
  std::vector<int> index(n, -1);
  for (const Face& f : faces_) {
    if (!f.alive) continue;
    std::array<int, 3> t{};
    for (std::size_t k = 0; k < 3; ++k) {
      int& slot = index[static_cast<std::size_t>(f.v[k])];
      if (slot < 0) {
        slot = static_cast<int>(hull.vertices.size());
        hull.vertices.push_back(p_[static_cast<std::size_t>(f.v[k])]);
      }
      t[k] = slot;
    }
    hull.triangles.push_back(t);
  }
  return hull;
}

}  // namespace

TriangleMesh convex_hull_3d(const std::vector<Vec3>& points) { return Quickhull(points).run(); }

}  // namespace collmap::shapes::internal
