// SPDX-License-Identifier: MIT
// analysis/avoidance: delay, speed reduction, translations, disc translation-plane areas.
#pragma once

#include <collmap/analysis/map/collision_box.hpp>
#include <collmap/core/types.hpp>
#include <collmap/core/velocity_profile.hpp>
#include <collmap/paths/trajectory.hpp>

#include <array>

namespace collmap::analysis {

/// The paper's four translations of the low robot's path (Figs. 5-7).
enum class TranslationCase {
  AlongHigh = 1,     //!< case 1: +u_H, the high robot meets the low path later
  AgainstHigh = 2,   //!< case 2: -u_H, earlier
  AlongLow = 3,      //!< case 3: +u_L, the low robot passes the crossing first
  AgainstLow = 4,    //!< case 4: -u_L, the high robot passes first
};

/// The four cases in order 1..4.
inline constexpr std::array<TranslationCase, 4> kTranslationCases = {
    TranslationCase::AlongHigh, TranslationCase::AgainstHigh, TranslationCase::AlongLow,
    TranslationCase::AgainstLow};

/// Case number 1..4.
inline int case_number(TranslationCase c) { return static_cast<int>(c); }

/// Unit xy direction of each case: u_H is the high path's tangent at the high robot's position at
/// box.t_start, u_L the low path's tangent at s = (s_min + s_max) / 2.
std::array<Vec2, 4> translation_directions(const paths::Trajectory& high,
                                           const paths::Path& low_path, const CollisionBox& box);

/// The paper's distances d1..d4 (m) from the box and the two timings:
/// d1 = s_H(t_start + dt1) - s_H(t_start), dt1 = max(0, t_L(s_max) - t_start);
/// d2 = s_H(t_end) - s_H(t_end - dt2), dt2 = max(0, t_end - t_L(s_min));
/// d3 = max(0, s_max - s_L(t_start)); d4 = max(0, s_L(t_end) - s_min).
std::array<double, 4> paper_distances(const CollisionBox& box, const VelocityProfile& high,
                                      const Timing& low);
/// The same distances for a high robot on any timing (s_H differences instead of eqs. 5-7).
std::array<double, 4> paper_distances(const CollisionBox& box, const Timing& high,
                                      const Timing& low);

}  // namespace collmap::analysis
