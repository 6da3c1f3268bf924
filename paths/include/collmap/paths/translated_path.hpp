// SPDX-License-Identifier: MIT
#pragma once

#include <collmap/paths/path.hpp>

namespace collmap::paths {

/// A path moved rigidly by a vector offset (m): point(lambda) = base.point(lambda) + offset.
/// Length, tangents and the s <-> lambda map are the base path's.
class TranslatedPath final : public Path {
 public:
  /// base must not be null (InvalidInput otherwise).
  TranslatedPath(PathPtr base, const Vec3& offset);

  double length() const override { return base_->length(); }
  Vec3 point(double lambda) const override { return base_->point(lambda) + offset_; }
  Vec3 tangent(double lambda) const override { return base_->tangent(lambda); }
  double lambda_at(double s) const override { return base_->lambda_at(s); }
  double s_at(double lambda) const override { return base_->s_at(lambda); }
  std::vector<Vec3> linear_vertices() const override;
  /// The base's heights, moved by offset.z, m.
  std::pair<double, double> height_bounds() const override {
    const auto [lo, hi] = base_->height_bounds();
    return {lo + offset_.z(), hi + offset_.z()};
  }

  /// The untranslated path.
  const PathPtr& base() const { return base_; }
  /// The offset, m.
  const Vec3& offset() const { return offset_; }

 private:
  PathPtr base_;
  Vec3 offset_;
};

/// The path moved by offset; translating a TranslatedPath adds the offsets.
PathPtr translate(const PathPtr& path, const Vec3& offset);

}  // namespace collmap::paths
