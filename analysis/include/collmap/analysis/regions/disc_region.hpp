// SPDX-License-Identifier: MIT
// analysis/regions: building collision regions: the disc closed form and the general builder.
#pragma once

#include <collmap/analysis/map/collision_region.hpp>
#include <collmap/paths/path.hpp>
#include <collmap/paths/trajectory.hpp>
#include <collmap/shapes/disc.hpp>

namespace collmap::analysis {

/// The collision region of two discs in closed form (the paper's eq. 4, solved per straight
/// segment of the low path): at each sample, the s where the axes are at most r_high + r_low
/// apart in xy and the height ranges meet. The low path must be piecewise linear
/// (Path::linear_vertices() not empty); throws InvalidInput otherwise.
CollisionRegion build_disc_region(const paths::Trajectory& high, const shapes::Disc& high_disc,
                                  const paths::Path& low_path, const shapes::Disc& low_disc,
                                  const TimeGrid& grid);

/// The intervals of s (m) where a disc at point p (frame origin, m) overlaps low_disc placed at s
/// on the piecewise-linear low_path; the closed form behind build_disc_region.
IntervalSet disc_overlap_intervals(const Vec3& p, const shapes::Disc& high_disc,
                                   const paths::Path& low_path, const shapes::Disc& low_disc);

/// The same intervals added to `out`, for a low path given by its vertices and length (m): the
/// form for many calls on one path.
void add_disc_overlap(const Vec3& p, const shapes::Disc& high_disc,
                      const std::vector<Vec3>& low_vertices, double low_length,
                      const shapes::Disc& low_disc, IntervalSet& out);

}  // namespace collmap::analysis
