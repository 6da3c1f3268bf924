// SPDX-License-Identifier: MIT
// analysis/pair: a low robot against those above it: pair analysis and the choice of avoidance.
#pragma once

#include <collmap/analysis/pair/robot.hpp>
#include <collmap/analysis/pair/surroundings.hpp>
#include <collmap/analysis/regions/general_region.hpp>
#include <collmap/core/time_grid.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace collmap::analysis::internal {

// The distances a sample-exact exit d is tried at until the continuous-time certificate holds:
// d, then d + 1, 2, 4 ... 32 mm, as far as max_distance.
inline std::vector<double> certification_pushes(double d, double max_distance) {
  std::vector<double> out;
  for (int i = 0; i <= 6; ++i) {
    const double dist = d + (i == 0 ? 0.0 : 1e-3 * std::pow(2.0, i - 1));
    if (dist > max_distance) break;
    out.push_back(dist);
  }
  return out;
}

// "Does the low robot, on its path translated by delta with `timing`, touch something at a
// sample?" by direct queries, the sample that collided last time first.
class MotionOracle {
 public:
  MotionOracle(const Robot& low, const Surroundings& around, const TimeGrid& grid,
               std::shared_ptr<const Timing> timing)
      : robot_(low), around_(around) {
    const paths::Trajectory tl(low.path, std::move(timing), low.heading);
    const std::size_t n =
        std::max(grid.size(), grid.first_at_or_after(tl.timing()->arrival_time()) + 1);
    // Translations move the low robot in xy only: just the parts of the bodies that can reach
    // each other's heights are queried (see build_general_region); none for a pair that never can.
    const HeightRange low_heights = path_heights(*low.path);
    auto parts = [&](const shapes::Body& body, HeightRange heights) {
      auto p = parts_that_can_touch(body, heights, low.body, low_heights);
      touches_.push_back(p.has_value());
      return p ? std::move(*p) : std::pair{body, low.body};
    };
    for (const Robot* h : around.higher) {
      auto [hb, lb] = parts(h->body, path_heights(*h->path));
      queries_.emplace_back(std::move(hb), std::move(lb));
      const paths::Trajectory th = h->trajectory();
      std::vector<shapes::Placement> at;
      for (std::size_t k = 0; k < n; ++k) {
        const paths::Pose p = th.pose(grid.time(k));
        at.push_back(shapes::placement(p.position, p.yaw));
      }
      high_.push_back(std::move(at));
    }
    if (around.obstacles != nullptr) {
      for (const Obstacle& o : *around.obstacles) {
        if (const std::optional<HeightRange> z = placement_heights(o.placement)) {
          auto [ob, lb] = parts(o.body, *z);
          fixed_.emplace_back(std::move(ob), std::move(lb));
        } else {
          touches_.push_back(true);
          fixed_.emplace_back(o.body, low.body);
        }
      }
    }
    for (std::size_t k = 0; k < n; ++k) {
      const paths::Pose p = tl.pose(grid.time(k));
      low_.push_back(shapes::placement(p.position, p.yaw));
    }
  }

  bool collides(const Vec2& delta) {
    const Vec3 d(delta.x(), delta.y(), 0.0);
    auto hit = [&](std::size_t k) {
      shapes::Placement pl = low_[k];
      pl.translation() += d;
      for (std::size_t i = 0; i < high_.size(); ++i) {
        const Robot& h = *around_.higher[i];
        if (h.disc && robot_.disc) {
          const Vec3 a = high_[i][k].translation();
          const Vec3 b = pl.translation();
          const double r = h.disc->radius + robot_.disc->radius;
          const bool heights = shapes::heights_meet(a.z(), *h.disc, b.z(), *robot_.disc);
          if (heights && (Vec2(a.x() - b.x(), a.y() - b.y())).squaredNorm() <= r * r) return true;
        } else if (touches_[i] && queries_[i].overlaps(high_[i][k], pl)) {
          return true;
        }
      }
      for (std::size_t i = 0; i < fixed_.size(); ++i) {
        if (touches_[high_.size() + i] &&
            fixed_[i].overlaps((*around_.obstacles)[i].placement, pl)) {
          return true;
        }
      }
      return false;
    };
    if (last_hit_ < low_.size() && hit(last_hit_)) return true;
    for (std::size_t k = 0; k < low_.size(); ++k) {
      if (k != last_hit_ && hit(k)) {
        last_hit_ = k;
        return true;
      }
    }
    return false;
  }

  // Smallest d >= 0 (refined to 1e-4 m) with d * dir free, scanning at `step`.
  std::optional<double> ray_exit(const Vec2& dir, double max_distance, double step) {
    if (!collides(Vec2::Zero())) return 0.0;
    for (double d = 0.0; d < max_distance;) {
      const double next = std::min(max_distance, d + step);
      if (!collides(next * dir)) {
        double a = d, b = next;
        while (b - a > 1e-4) {
          const double m = 0.5 * (a + b);
          (collides(m * dir) ? a : b) = m;
        }
        return b;
      }
      d = next;
    }
    return std::nullopt;
  }

  // The shortest free translation in any xy direction: ray exits every 5 degrees, then refined
  // twice around the best direction (5 then 0.5 degrees, 21 rays each). Returns the unit
  // direction and the distance, or nullopt when no ray is free within max_distance.
  std::optional<std::pair<Vec2, double>> shortest_exit(double max_distance, double step) {
    double best_d = std::numeric_limits<double>::infinity();
    double best_a = 0.0;
    auto try_angle = [&](double a) {
      const Vec2 dir(std::cos(a), std::sin(a));
      const auto d = ray_exit(dir, std::min(best_d, max_distance), step);
      if (d && *d < best_d) {
        best_d = *d;
        best_a = a;
      }
    };
    for (int i = 0; i < 72; ++i) try_angle(2.0 * M_PI * i / 72);
    for (double span : {5.0, 0.5}) {
      const double center = best_a;
      for (int i = -10; i <= 10; ++i) try_angle(center + span * M_PI / 180.0 * i / 10.0);
    }
    if (!std::isfinite(best_d)) return std::nullopt;
    return std::make_pair(Vec2(std::cos(best_a), std::sin(best_a)), best_d);
  }

 private:
  const Robot& robot_;
  const Surroundings& around_;
  std::vector<shapes::ProximityQuery> queries_;
  std::vector<shapes::ProximityQuery> fixed_;
  std::vector<bool> touches_;  // per query (higher robots, then obstacles): can they ever touch
  std::vector<std::vector<shapes::Placement>> high_;
  std::vector<shapes::Placement> low_;
  std::size_t last_hit_ = static_cast<std::size_t>(-1);
};

}  // namespace collmap::analysis::internal
