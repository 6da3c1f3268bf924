// SPDX-License-Identifier: MIT
#include <collmap/analysis/avoidance/translation.hpp>

#include <algorithm>

namespace collmap::analysis {
namespace {

Vec2 unit_xy(const Vec3& v) {
  const Vec2 xy(v.x(), v.y());
  const double n = xy.norm();
  return n > 0.0 ? Vec2(xy / n) : Vec2(1.0, 0.0);
}

}  // namespace

std::array<Vec2, 4> translation_directions(const paths::Trajectory& high,
                                           const paths::Path& low_path, const CollisionBox& box) {
  const Vec2 uh = unit_xy(high.path()->tangent_at(high.timing()->position(box.t_start)));
  const Vec2 ul = unit_xy(low_path.tangent_at(0.5 * (box.s_min + box.s_max)));
  return {uh, Vec2(-uh), ul, Vec2(-ul)};
}

namespace {

template <class HighDistance>
std::array<double, 4> paper_distances_with(const CollisionBox& box, const HighDistance& high,
                                           const Timing& low) {
  const double dt1 = std::max(0.0, low.time_at(box.s_max) - box.t_start);
  const double dt2 = std::max(0.0, box.t_end - low.time_at(box.s_min));
  const double d1 = high(box.t_start, box.t_start + dt1);
  const double d2 = high(std::max(0.0, box.t_end - dt2), box.t_end);
  const double d3 = std::max(0.0, box.s_max - low.position(box.t_start));
  const double d4 = std::max(0.0, low.position(box.t_end) - box.s_min);
  return {d1, d2, d3, d4};
}

}  // namespace

std::array<double, 4> paper_distances(const CollisionBox& box, const VelocityProfile& high,
                                      const Timing& low) {
  return paper_distances_with(
      box, [&](double a, double b) { return high.distance(a, b); }, low);
}

std::array<double, 4> paper_distances(const CollisionBox& box, const Timing& high,
                                      const Timing& low) {
  return paper_distances_with(
      box, [&](double a, double b) { return high.position(b) - high.position(a); }, low);
}

}  // namespace collmap::analysis
