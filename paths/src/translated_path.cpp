// SPDX-License-Identifier: MIT
#include <collmap/paths/translated_path.hpp>

#include <collmap/core/error.hpp>

namespace collmap::paths {

TranslatedPath::TranslatedPath(PathPtr base, const Vec3& offset)
    : base_(std::move(base)), offset_(offset) {
  if (!base_) throw InvalidInput("translated path: base path is null");
  if (!offset_.allFinite()) throw InvalidInput("translated path: offset must be finite");
}

PathPtr translate(const PathPtr& path, const Vec3& offset) {
  if (const auto* moved = dynamic_cast<const TranslatedPath*>(path.get())) {
    return std::make_shared<TranslatedPath>(moved->base(), moved->offset() + offset);
  }
  return std::make_shared<TranslatedPath>(path, offset);
}

}  // namespace collmap::paths

namespace collmap::paths {

std::vector<Vec3> TranslatedPath::linear_vertices() const {
  std::vector<Vec3> v = base_->linear_vertices();
  for (Vec3& p : v) p += offset_;
  return v;
}

}  // namespace collmap::paths
