// SPDX-License-Identifier: MIT
#include <collmap/analysis/map/collision_box.hpp>

#include <algorithm>

namespace collmap::analysis {

std::optional<CollisionBox> collision_box(const CollisionRegion& region) {
  std::optional<CollisionBox> box;
  for (std::size_t k = 0; k < region.size(); ++k) {
    const IntervalSet& at = region.at(k);
    if (at.empty()) continue;
    const double t = region.grid().time(k);
    if (!box) {
      box = CollisionBox{t, t, at.min(), at.max()};
    } else {
      box->t_end = t;
      box->s_min = std::min(box->s_min, at.min());
      box->s_max = std::max(box->s_max, at.max());
    }
  }
  return box;
}

}  // namespace collmap::analysis
