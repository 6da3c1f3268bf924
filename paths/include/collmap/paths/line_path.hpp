// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/paths/path.hpp>

namespace collmap::paths {

/// The straight segment from a to b (the paper's eq. 1): point(lambda) = a + lambda (b - a).
class LinePath final : public Path {
 public:
  /// Throws InvalidInput when a and b coincide (a path of zero length) or are not finite.
  LinePath(const Vec3& a, const Vec3& b);

  double length() const override { return length_; }
  Vec3 point(double lambda) const override;
  Vec3 tangent(double lambda) const override;
  double lambda_at(double s) const override;
  double s_at(double lambda) const override;
  std::vector<Vec3> linear_vertices() const override { return {a_, b_}; }

  /// Start point a.
  const Vec3& a() const { return a_; }
  /// End point b.
  const Vec3& b() const { return b_; }

 private:
  Vec3 a_, b_, direction_;
  double length_;
};

}  // namespace collmap::paths
