// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <collmap/analysis/regions/disc_region.hpp>
#include <collmap/core/error.hpp>
#include <collmap/paths/arc_path.hpp>
#include <collmap/paths/line_path.hpp>
#include <collmap/paths/polyline_path.hpp>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "support/disc_oracle.hpp"
#include "support/disc_scenarios.hpp"
#include "support/pair_fixture.hpp"

namespace collmap::analysis {
namespace {

using test_support::dense_overlap_intervals;

shapes::Disc disc(double radius, double height = 1.0) { return shapes::Disc{radius, height}; }

// Compares the closed form with the dense-sampling oracle; returns a description of the first
// difference, empty when they agree (same count, ends within tol).
std::string compare(const IntervalSet& closed, const std::vector<std::pair<double, double>>& oracle,
                    double tol) {
  const auto& ivs = closed.intervals();
  if (ivs.size() != oracle.size()) {
    std::string out =
        "count " + std::to_string(ivs.size()) + " vs oracle " + std::to_string(oracle.size()) + ":";
    for (const auto& iv : ivs)
      out += " [" + std::to_string(iv.lo) + "," + std::to_string(iv.hi) + "]";
    out += " oracle:";
    for (const auto& iv : oracle) {
      out += " [" + std::to_string(iv.first) + "," + std::to_string(iv.second) + "]";
    }
    return out;
  }
  for (std::size_t i = 0; i < ivs.size(); ++i) {
    if (std::abs(ivs[i].lo - oracle[i].first) > tol ||
        std::abs(ivs[i].hi - oracle[i].second) > tol) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "interval %zu: [%.15g, %.15g] vs oracle [%.15g, %.15g]", i,
                    ivs[i].lo, ivs[i].hi, oracle[i].first, oracle[i].second);
      return buf;
    }
  }
  return "";
}

// ---------------------------------------------------------------------------------------------
// Hand-computed cases

TEST(DiscRegionTest, ParkedHighDiscOverLowLineGivesChordOfTheCircle) {
  // Low line along x from (0,0) to (4,0); high disc parked at (x0, y0); R = 0.2 + 0.3 = 0.5.
  // The low disc overlaps for |x - x0| <= sqrt(R^2 - y0^2) = sqrt(0.25 - 0.09) = 0.4.
  const paths::LinePath low(Vec3(0, 0, 0), Vec3(4, 0, 0));
  const IntervalSet at = disc_overlap_intervals(Vec3(1.7, 0.3, 0.0), disc(0.2), low, disc(0.3));
  ASSERT_EQ(at.intervals().size(), 1u);
  EXPECT_NEAR(at.intervals()[0].lo, 1.3, 1e-12);
  EXPECT_NEAR(at.intervals()[0].hi, 2.1, 1e-12);
}

TEST(DiscRegionTest, ChordIsClippedToThePathEnds) {
  const paths::LinePath low(Vec3(0, 0, 0), Vec3(4, 0, 0));
  // x0 = 0.1: [0.1 - 0.4, 0.1 + 0.4] clipped to [0, 0.5]; x0 = 3.9: [3.5, 4].
  IntervalSet at = disc_overlap_intervals(Vec3(0.1, -0.3, 0.0), disc(0.2), low, disc(0.3));
  ASSERT_EQ(at.intervals().size(), 1u);
  EXPECT_DOUBLE_EQ(at.intervals()[0].lo, 0.0);
  EXPECT_NEAR(at.intervals()[0].hi, 0.5, 1e-12);
  at = disc_overlap_intervals(Vec3(3.9, 0.3, 0.0), disc(0.2), low, disc(0.3));
  ASSERT_EQ(at.intervals().size(), 1u);
  EXPECT_NEAR(at.intervals()[0].lo, 3.5, 1e-12);
  EXPECT_DOUBLE_EQ(at.intervals()[0].hi, 4.0);
}

TEST(DiscRegionTest, DiscOutOfReachGivesNoInterval) {
  const paths::LinePath low(Vec3(0, 0, 0), Vec3(4, 0, 0));
  EXPECT_TRUE(disc_overlap_intervals(Vec3(2.0, 0.5001, 0.0), disc(0.2), low, disc(0.3)).empty());
  EXPECT_TRUE(disc_overlap_intervals(Vec3(-0.51, 0.0, 0.0), disc(0.2), low, disc(0.3)).empty());
}

TEST(DiscRegionTest, TangentDiscTouchesAtOnePoint) {
  // y0 = R: the circle is tangent to the line at x0; touching counts as overlap.
  const paths::LinePath low(Vec3(0, 0, 0), Vec3(4, 0, 0));
  const IntervalSet at = disc_overlap_intervals(Vec3(2.0, 0.5, 0.0), disc(0.25), low, disc(0.25));
  ASSERT_EQ(at.intervals().size(), 1u);
  EXPECT_NEAR(at.intervals()[0].lo, 2.0, 1e-12);
  EXPECT_NEAR(at.intervals()[0].hi, 2.0, 1e-12);
}

TEST(DiscRegionTest, HeightRangesThatDoNotMeetGiveNoInterval) {
  // Low disc spans z in [0, 1]; a high disc of height 1 spans [z, z + 1].
  const paths::LinePath low(Vec3(0, 0, 0), Vec3(4, 0, 0));
  EXPECT_TRUE(disc_overlap_intervals(Vec3(2.0, 0.0, 1.2), disc(0.2), low, disc(0.3)).empty());
  EXPECT_TRUE(disc_overlap_intervals(Vec3(2.0, 0.0, -1.01), disc(0.2), low, disc(0.3)).empty());
  // Touching height ranges count: z = 1 (high base on the low top), z = -1 (high top at 0).
  for (const double z : {1.0, -1.0}) {
    const IntervalSet at = disc_overlap_intervals(Vec3(2.0, 0.0, z), disc(0.2), low, disc(0.3));
    ASSERT_EQ(at.intervals().size(), 1u) << z;
    EXPECT_NEAR(at.intervals()[0].lo, 1.5, 1e-12);
    EXPECT_NEAR(at.intervals()[0].hi, 2.5, 1e-12);
  }
}

TEST(DiscRegionTest, ParkedDiscAtPolylineCornerSpansBothSegments) {
  // Polyline (0,0) -> (2,0) -> (2,2); high disc at (1.9, 0.1), R = 0.5, h = sqrt(0.25 - 0.01).
  // First segment (y = 0): x in [1.9 - h, 2]; second (x = 2, s = 2 + y): y in [0, 0.1 + h].
  const paths::PolylinePath low({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 2, 0)});
  const double h = std::sqrt(0.24);
  const IntervalSet at = disc_overlap_intervals(Vec3(1.9, 0.1, 0.0), disc(0.2), low, disc(0.3));
  ASSERT_EQ(at.intervals().size(), 1u);
  EXPECT_NEAR(at.intervals()[0].lo, 1.9 - h, 1e-12);
  EXPECT_NEAR(at.intervals()[0].hi, 2.1 + h, 1e-12);
}

TEST(DiscRegionTest, SlopedLowPathIsLimitedByTheHeightRanges) {
  // Low line (0,0,0) -> (4,0,4): at x the low disc's base is z = x and s = sqrt(2) x.
  // High disc at (2, 0, 0.5), height 1; R = 1: xy gives x in [1, 3], heights give
  // z_H - h_L <= x <= z_H + h_H, i.e. x in [-0.5, 1.5]. Together x in [1, 1.5].
  const paths::LinePath low(Vec3(0, 0, 0), Vec3(4, 0, 4));
  const IntervalSet at = disc_overlap_intervals(Vec3(2.0, 0.0, 0.5), disc(0.5), low, disc(0.5));
  ASSERT_EQ(at.intervals().size(), 1u);
  EXPECT_NEAR(at.intervals()[0].lo, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(at.intervals()[0].hi, 1.5 * std::sqrt(2.0), 1e-12);
}

TEST(DiscRegionTest, PathRevisitingTheDiscGivesTwoIntervals) {
  // A hairpin: (0,0) -> (4,0) -> (4,1) -> (0,1); disc at (2, 0.5), R = 0.3 sits between the legs
  // and misses them; with R = 0.6 each leg meets it over |x - 2| <= sqrt(0.36 - 0.25).
  const paths::PolylinePath low({Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(4, 1, 0), Vec3(0, 1, 0)});
  EXPECT_TRUE(disc_overlap_intervals(Vec3(2.0, 0.5, 0.0), disc(0.15), low, disc(0.15)).empty());
  const IntervalSet at = disc_overlap_intervals(Vec3(2.0, 0.5, 0.0), disc(0.3), low, disc(0.3));
  const double h = std::sqrt(0.11);
  ASSERT_EQ(at.intervals().size(), 2u);
  EXPECT_NEAR(at.intervals()[0].lo, 2.0 - h, 1e-12);
  EXPECT_NEAR(at.intervals()[0].hi, 2.0 + h, 1e-12);
  EXPECT_NEAR(at.intervals()[1].lo, 5.0 + 2.0 - h,
              1e-12);  // third leg starts at s = 5, x = 4 - (s - 5)
  EXPECT_NEAR(at.intervals()[1].hi, 5.0 + 2.0 + h, 1e-12);
}

TEST(DiscRegionTest, MovingHighDiscIsEvaluatedAtEverySample) {
  // High disc crossing the low line x in [0, 4] along x = 2 (y from -2 to 2, vmax 1, accel 1);
  // low path along x. The region at t is the chord for the high robot's position at t.
  const auto high_path = std::make_shared<paths::LinePath>(Vec3(2, -2, 0), Vec3(2, 2, 0));
  const auto profile = std::make_shared<VelocityProfile>(4.0, 1.0, 1.0);
  const paths::Trajectory high(high_path, profile);
  const paths::LinePath low(Vec3(0, 0, 0), Vec3(4, 0, 0));
  const TimeGrid grid(0.1, profile->arrival_time());
  const CollisionRegion region = build_disc_region(high, disc(0.25), low, disc(0.25), grid);
  ASSERT_EQ(region.size(), grid.size());
  EXPECT_DOUBLE_EQ(region.low_length(), 4.0);
  int non_empty = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const double y = -2.0 + profile->position(grid.time(k));
    const IntervalSet& at = region.at(k);
    if (std::abs(y) > 0.5) {
      EXPECT_TRUE(at.empty()) << k;
      continue;
    }
    ++non_empty;
    const double h = std::sqrt(0.25 - y * y);
    ASSERT_EQ(at.intervals().size(), 1u) << k;
    EXPECT_NEAR(at.intervals()[0].lo, 2.0 - h, 1e-9) << k;
    EXPECT_NEAR(at.intervals()[0].hi, 2.0 + h, 1e-9) << k;
  }
  EXPECT_GT(non_empty, 5);
}

// ---------------------------------------------------------------------------------------------
// Property test against dense sampling

TEST(DiscRegionTest, MatchesDenseSamplingOnRandomScenarios) {
  std::mt19937 rng(20240601);
  test_support::PairOptions options;
  options.servo_period = 0.05;
  options.heights_probability = 0.35;
  int scenarios = 0, compared = 0, non_empty = 0, with_heights = 0, polylines = 0;
  for (; scenarios < 200; ++scenarios) {
    const Scenario sc = test_support::random_crossing_pair(rng, options);
    const test_support::PairFixture f = test_support::make_pair_fixture(sc);
    const paths::Path& low_path = *f.robots[1].path;
    const CollisionRegion region =
        build_disc_region(f.high, f.high_disc(), low_path, f.low_disc(), f.grid);
    if (sc.robots[1].path.points.size() > 2) ++polylines;
    if (sc.robots[0].path.points[0].z() != 0.0) ++with_heights;
    // Samples to compare: up to 8 spread over the non-empty ones (entry and exit included), and
    // 3 at random.
    std::vector<std::size_t> hits;
    for (std::size_t k = 0; k < region.size(); ++k) {
      if (!region.at(k).empty()) hits.push_back(k);
    }
    std::vector<std::size_t> ks;
    if (!hits.empty()) {
      for (int i = 0; i < 8; ++i) {
        ks.push_back(hits[(hits.size() - 1) * static_cast<std::size_t>(i) / 7]);
      }
    }
    for (int i = 0; i < 3; ++i) ks.push_back(rng() % region.size());
    std::sort(ks.begin(), ks.end());
    ks.erase(std::unique(ks.begin(), ks.end()), ks.end());
    for (const std::size_t k : ks) {
      const Vec3 p = f.high.position(f.grid.time(k));
      const auto oracle = dense_overlap_intervals(p, f.high_disc(), low_path, f.low_disc(), 20000);
      const std::string diff = compare(region.at(k), oracle, 1e-9);
      EXPECT_EQ(diff, "") << "scenario " << scenarios << " sample " << k;
      // The per-point closed form gives the same set.
      EXPECT_TRUE(disc_overlap_intervals(p, f.high_disc(), low_path, f.low_disc()) == region.at(k));
      ++compared;
      if (!oracle.empty()) ++non_empty;
    }
  }
  EXPECT_GE(compared, 1000);
  EXPECT_GE(non_empty, 800);
  EXPECT_GE(with_heights, 40);
  EXPECT_GE(polylines, 60);
}

TEST(DiscRegionTest, MatchesDenseSamplingForRandomParkedDiscsOnPolylines) {
  // Random points p (anywhere near the path, random z) against random 3-D polylines.
  std::mt19937 rng(7);
  int non_empty = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Vec3> pts;
    Vec3 q(test_support::uniform(rng, -1, 1), test_support::uniform(rng, -1, 1),
           test_support::uniform(rng, -0.5, 0.5));
    pts.push_back(q);
    const int n = 2 + static_cast<int>(rng() % 4);
    for (int i = 0; i < n; ++i) {
      q += Vec3(test_support::uniform(rng, -1.5, 1.5), test_support::uniform(rng, -1.5, 1.5),
                trial % 3 == 0 ? test_support::uniform(rng, -0.8, 0.8) : 0.0);
      pts.push_back(q);
    }
    const paths::PolylinePath low(pts);
    const shapes::Disc hd =
        disc(test_support::uniform(rng, 0.05, 0.6), test_support::uniform(rng, 0.2, 1.5));
    const shapes::Disc ld =
        disc(test_support::uniform(rng, 0.05, 0.6), test_support::uniform(rng, 0.2, 1.5));
    const Vec3 near = low.point_at(test_support::uniform(rng, 0.0, low.length()));
    const Vec3 p =
        near + Vec3(test_support::uniform(rng, -0.7, 0.7), test_support::uniform(rng, -0.7, 0.7),
                    test_support::uniform(rng, -1.2, 1.2));
    const auto oracle = dense_overlap_intervals(p, hd, low, ld, 20000);
    EXPECT_EQ(compare(disc_overlap_intervals(p, hd, low, ld), oracle, 1e-9), "") << trial;
    if (!oracle.empty()) ++non_empty;
  }
  EXPECT_GE(non_empty, 100);
}

// ---------------------------------------------------------------------------------------------
// Errors

TEST(DiscRegionTest, RejectsLowPathsThatAreNotPiecewiseLinear) {
  const auto high_path = std::make_shared<paths::LinePath>(Vec3(0, 0, 0), Vec3(1, 0, 0));
  const paths::Trajectory high(high_path, std::make_shared<VelocityProfile>(1.0, 1.0, 1.0));
  const paths::ArcPath arc(Vec3(0, 0, 0), 1.0, 0.0, 1.0);
  try {
    build_disc_region(high, disc(0.3), arc, disc(0.3), TimeGrid(0.1, 1.0));
    FAIL() << "no InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(
        e.what(),
        "disc region: the closed form needs a piecewise-linear low path (line or polyline)");
  }
}

}  // namespace
}  // namespace collmap::analysis
