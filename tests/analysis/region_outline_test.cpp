// SPDX-License-Identifier: MIT
#include <collmap/analysis/areas/region_outline.hpp>

#include <gtest/gtest.h>

#include <collmap/analysis/map/collision_box.hpp>
#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/regions/disc_region.hpp>
#include <collmap/core/scenario.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace collmap::analysis {
namespace {

IntervalSet set(std::vector<std::pair<double, double>> ivs) {
  IntervalSet out;
  for (const auto& [lo, hi] : ivs) out.add(lo, hi);
  return out;
}

double signed_area(const std::vector<Vec2>& r) {
  double s = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Vec2& p = r[i];
    const Vec2& q = r[(i + 1) % r.size()];
    s += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * s;
}

// The outline as the header defines it, independently: at a servo time the region itself;
// strictly between t_k and t_{k+1} (fraction u) the union of the interpolated intervals
// [(1 - u) I.lo + u J.lo, (1 - u) I.hi + u J.hi] over every pair I, J that meet (all pairs
// tried, no sweep).
IntervalSet oracle_slice(const CollisionRegion& r, double t) {
  const double dt = r.grid().period();
  const double x = t / dt;
  const double k0 = std::floor(x);
  if (x == k0) return r.at(static_cast<std::size_t>(k0));
  const std::size_t k = static_cast<std::size_t>(k0);
  const double u = x - k0;
  IntervalSet out;
  if (k + 1 >= r.size()) return out;
  for (const Interval& a : r.at(k).intervals()) {
    for (const Interval& b : r.at(k + 1).intervals()) {
      if (a.lo <= b.hi && b.lo <= a.hi) {
        out.add((1 - u) * a.lo + u * b.lo, (1 - u) * a.hi + u * b.hi);
      }
    }
  }
  return out;
}

// Distance from s to the nearest end of an interval of set.
double end_distance(const IntervalSet& set, double s) {
  double d = std::numeric_limits<double>::infinity();
  for (const Interval& iv : set.intervals()) d = std::min({d, std::abs(s - iv.lo), std::abs(s - iv.hi)});
  return d;
}

void expect_oriented(const RegionOutline& o) {
  for (const RegionPolygon& p : o.polygons) {
    if (p.outer.size() >= 3) {
      EXPECT_GT(signed_area(p.outer), 0.0);
    } else {
      EXPECT_TRUE(p.holes.empty());
    }
    for (const auto& h : p.holes) EXPECT_LT(signed_area(h), 0.0);
  }
}

// Sample points (t_k, s): every interval end, 1e-9 on either side of it, the middles between
// ends and random values; membership must equal the region's.
void expect_sample_membership(const CollisionRegion& r, const RegionOutline& o, std::mt19937& rng) {
  std::uniform_real_distribution<double> us(-0.5, r.low_length() + 0.5);
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double t = r.grid().time(k);
    std::vector<double> probes;
    for (const Interval& iv : r.at(k).intervals()) {
      for (double e : {iv.lo, iv.hi}) probes.insert(probes.end(), {e, e - 1e-9, e + 1e-9});
      probes.push_back(0.5 * (iv.lo + iv.hi));
    }
    for (int i = 0; i < 20; ++i) probes.push_back(us(rng));
    for (double s : probes) {
      ASSERT_EQ(o.contains(t, s), r.at(k).contains(s)) << "t = " << t << ", s = " << s;
    }
  }
}

void expect_box_matches(const CollisionRegion& r, const RegionOutline& o) {
  const auto expected = collision_box(r);
  const auto box = o.box();
  ASSERT_EQ(box.has_value(), expected.has_value());
  if (!box) return;
  // Exactly: the extreme vertices are the region's own sample times and interval ends.
  EXPECT_EQ(box->t_start, expected->t_start);
  EXPECT_EQ(box->t_end, expected->t_end);
  EXPECT_EQ(box->s_min, expected->s_min);
  EXPECT_EQ(box->s_max, expected->s_max);
  // The paper's corner points (k_s, .), (k_e, .), (., l_s), (., l_e) are points of the region.
  EXPECT_FALSE(r.at(r.grid().first_at_or_after(box->t_start)).empty());
  EXPECT_FALSE(r.at(r.grid().first_at_or_after(box->t_end)).empty());
  bool has_min = false, has_max = false;
  for (std::size_t k = 0; k < r.size(); ++k) {
    has_min = has_min || (!r.at(k).empty() && r.at(k).min() == box->s_min);
    has_max = has_max || (!r.at(k).empty() && r.at(k).max() == box->s_max);
  }
  EXPECT_TRUE(has_min);
  EXPECT_TRUE(has_max);
}

double total_size(const RegionOutline& o) {
  double a = 0.0;
  for (const RegionPolygon& p : o.polygons) a += p.size();
  return a;
}

TEST(RegionOutlineTest, EmptyRegionHasNoPolygons) {
  const CollisionRegion r(TimeGrid(0.5, 1.0), 2.0, {set({}), set({}), set({})});
  const RegionOutline o = region_outline(r);
  EXPECT_TRUE(o.polygons.empty());
  EXPECT_FALSE(o.box().has_value());
  EXPECT_FALSE(o.contains(0.5, 1.0));
}

TEST(RegionOutlineTest, OneIntervalAtOneSampleIsASegment) {
  const CollisionRegion r(TimeGrid(0.5, 1.0), 2.0, {set({}), set({{1.25, 1.5}}), set({})});
  const RegionOutline o = region_outline(r);
  ASSERT_EQ(o.polygons.size(), 1u);
  EXPECT_EQ(o.polygons[0].outer, (std::vector<Vec2>{{0.5, 1.25}, {0.5, 1.5}}));
  EXPECT_EQ(o.polygons[0].size(), 0.0);
  EXPECT_TRUE(o.contains(0.5, 1.3));
  EXPECT_FALSE(o.contains(0.5, 1.6));
  EXPECT_FALSE(o.contains(0.6, 1.3));
  expect_box_matches(r, o);
}

TEST(RegionOutlineTest, OneIntervalPerSampleIsOneRibbon) {
  // t = 0, 0.5, 1, 1.5: [1, 2] -> [1.5, 3] -> [2, 3]; the ends joined by straight edges.
  const CollisionRegion r(TimeGrid(0.5, 1.5), 4.0,
                          {set({}), set({{1.0, 2.0}}), set({{1.5, 3.0}}), set({{2.0, 3.0}})});
  const RegionOutline o = region_outline(r);
  ASSERT_EQ(o.polygons.size(), 1u);
  EXPECT_EQ(o.polygons[0].outer,
            (std::vector<Vec2>{{0.5, 1.0}, {1.0, 1.5}, {1.5, 2.0}, {1.5, 3.0}, {1.0, 3.0}, {0.5, 2.0}}));
  EXPECT_TRUE(o.polygons[0].holes.empty());
  // Two trapezoids: 0.5 * (1 + 1.5) / 2 + 0.5 * (1.5 + 1) / 2.
  EXPECT_DOUBLE_EQ(o.polygons[0].size(), 1.25);
  // Between the samples: at t = 0.75 the interval is [1.25, 2.5].
  EXPECT_TRUE(o.contains(0.75, 1.26));
  EXPECT_FALSE(o.contains(0.75, 1.24));
  EXPECT_TRUE(o.contains(0.75, 2.49));
  EXPECT_FALSE(o.contains(0.75, 2.51));
  expect_oriented(o);
  expect_box_matches(r, o);
  std::mt19937 rng(1);
  expect_sample_membership(r, o, rng);
}

TEST(RegionOutlineTest, SplitThenMergeLeavesAHole) {
  // t = 0, 0.5, 1: [0, 4] -> [0, 1] u [3, 4] -> [0, 4]. The gap opens where the edges
  // (0, 4)-(0.5, 1) and (0, 0)-(0.5, 3) cross, at (1/3, 2), and closes at (2/3, 2).
  const CollisionRegion r(TimeGrid(0.5, 1.0), 4.0,
                          {set({{0.0, 4.0}}), set({{0.0, 1.0}, {3.0, 4.0}}), set({{0.0, 4.0}})});
  const RegionOutline o = region_outline(r);
  ASSERT_EQ(o.polygons.size(), 1u);
  const RegionPolygon& p = o.polygons[0];
  ASSERT_EQ(p.holes.size(), 1u);
  std::vector<Vec2> hole = p.holes[0];
  ASSERT_EQ(hole.size(), 4u);
  std::sort(hole.begin(), hole.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  EXPECT_NEAR(hole[0].x(), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(hole[0].y(), 2.0, 1e-15);
  EXPECT_EQ(hole[1], Vec2(0.5, 1.0));
  EXPECT_EQ(hole[2], Vec2(0.5, 3.0));
  EXPECT_NEAR(hole[3].x(), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(hole[3].y(), 2.0, 1e-15);
  // The rectangle [0, 1] x [0, 4] minus the diamond with diagonals 1/3 and 2.
  EXPECT_NEAR(p.size(), 4.0 - 1.0 / 3.0, 1e-12);
  EXPECT_FALSE(o.contains(0.5, 2.0));
  EXPECT_TRUE(o.contains(0.3, 2.0));
  EXPECT_FALSE(o.contains(0.36, 2.0));
  EXPECT_TRUE(o.contains(0.5, 1.0));
  expect_oriented(o);
  expect_box_matches(r, o);
  std::mt19937 rng(2);
  expect_sample_membership(r, o, rng);
}

TEST(RegionOutlineTest, SplitWithoutMergeIsANotch) {
  // [0, 4] -> [0, 1] u [3, 4] -> [3, 4]: one polygon, the gap open towards later times.
  const CollisionRegion r(TimeGrid(0.5, 1.0), 4.0,
                          {set({{0.0, 4.0}}), set({{0.0, 1.0}, {3.0, 4.0}}), set({{3.0, 4.0}})});
  const RegionOutline o = region_outline(r);
  ASSERT_EQ(o.polygons.size(), 1u);
  EXPECT_TRUE(o.polygons[0].holes.empty());
  // Triangle-free parts: strip 1 is the rectangle [0.5, 1] x [3, 4] (0.5); strip 0 is the
  // trapezoid union [0, 0.5] x [0, 4] minus the notch with tip (1/3, 2), base 2 at t = 0.5.
  EXPECT_NEAR(o.polygons[0].size(), 0.5 + 2.0 - 0.5 * 2.0 * (0.5 - 1.0 / 3.0), 1e-12);
  EXPECT_FALSE(o.contains(0.45, 2.0));
  EXPECT_TRUE(o.contains(0.75, 3.5));
  EXPECT_FALSE(o.contains(0.75, 0.5));
  expect_oriented(o);
  expect_box_matches(r, o);
  std::mt19937 rng(3);
  expect_sample_membership(r, o, rng);
}

TEST(RegionOutlineTest, SeparateIntervalsAreSeparateComponents) {
  const CollisionRegion r(TimeGrid(1.0, 2.0), 5.0,
                          {set({{0.0, 1.0}, {3.0, 4.0}}), set({{0.0, 1.0}, {3.0, 4.0}}),
                           set({{0.0, 1.0}, {3.0, 5.0}})});
  const RegionOutline o = region_outline(r);
  ASSERT_EQ(o.polygons.size(), 2u);
  std::vector<double> sizes{o.polygons[0].size(), o.polygons[1].size()};
  std::sort(sizes.begin(), sizes.end());
  EXPECT_DOUBLE_EQ(sizes[0], 2.0);
  EXPECT_DOUBLE_EQ(sizes[1], 2.5);
  EXPECT_FALSE(o.contains(1.5, 2.0));
  expect_oriented(o);
  expect_box_matches(r, o);
  std::mt19937 rng(4);
  expect_sample_membership(r, o, rng);
}

TEST(RegionOutlineTest, SingleValuesPinchTheOutlineAndRunAsSegments) {
  // [1, 1] -> [0, 2] -> [1, 1] -> [1, 1]: a diamond, then the segment from (2, 1) to (3, 1).
  const CollisionRegion r(TimeGrid(1.0, 3.0), 2.0,
                          {set({{1.0, 1.0}}), set({{0.0, 2.0}}), set({{1.0, 1.0}}), set({{1.0, 1.0}})});
  const RegionOutline o = region_outline(r);
  ASSERT_EQ(o.polygons.size(), 2u);
  EXPECT_EQ(o.polygons[0].outer, (std::vector<Vec2>{{0.0, 1.0}, {1.0, 0.0}, {2.0, 1.0}, {1.0, 2.0}}));
  EXPECT_DOUBLE_EQ(o.polygons[0].size(), 2.0);
  EXPECT_EQ(o.polygons[1].outer, (std::vector<Vec2>{{2.0, 1.0}, {3.0, 1.0}}));
  EXPECT_TRUE(o.contains(3.0, 1.0));
  EXPECT_FALSE(o.contains(3.0, 1.0 + 1e-9));
  EXPECT_TRUE(o.contains(2.5, 1.0));
  expect_oriented(o);
  expect_box_matches(r, o);
  std::mt19937 rng(5);
  expect_sample_membership(r, o, rng);
}

// Random regions: a few intervals per sample drifting, splitting and merging, some single
// values and shared ends; sample membership, the box, orientation, and the outline between the
// samples against the independent slice oracle (points and the area).
TEST(RegionOutlineTest, RandomRegionsMatchTheSampledRegionAndTheInterpolationOracle) {
  std::mt19937 rng(20240612);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int holes = 0, multi = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const double dt = 0.1;
    const int n = 4 + static_cast<int>(u01(rng) * 20);
    const double length = 5.0;
    // Up to three tracks whose middle and width walk on a lattice of 1/8 m (so that ends
    // coincide now and then), now and then absent or a single value; their union at each sample.
    struct Track {
      double mid, width;
    };
    std::vector<Track> tracks;
    const int count = 1 + static_cast<int>(u01(rng) * 3);
    for (int i = 0; i < count; ++i) {
      tracks.push_back({std::round(u01(rng) * 40.0) / 8.0, std::round(u01(rng) * 8.0) / 8.0});
    }
    std::vector<IntervalSet> samples;
    for (int k = 0; k < n; ++k) {
      IntervalSet s;
      for (Track& tr : tracks) {
        tr.mid = std::clamp(tr.mid + std::round((u01(rng) - 0.5) * 8.0) / 8.0, 0.0, length);
        tr.width = std::clamp(tr.width + std::round((u01(rng) - 0.5) * 4.0) / 8.0, 0.0, 1.5);
        if (u01(rng) < 0.1) continue;
        const double w = u01(rng) < 0.1 ? 0.0 : tr.width;
        s.add(std::max(0.0, tr.mid - w), std::min(length, tr.mid + w));
      }
      samples.push_back(std::move(s));
    }
    const CollisionRegion r(TimeGrid(dt, dt * (n - 1)), length, samples);
    const RegionOutline o = region_outline(r);
    expect_oriented(o);
    expect_box_matches(r, o);
    expect_sample_membership(r, o, rng);
    for (const RegionPolygon& p : o.polygons) holes += static_cast<int>(p.holes.size());
    multi += o.polygons.size() > 1;

    // Between samples: random points away from the oracle's interval ends.
    for (int i = 0; i < 400; ++i) {
      const double t = u01(rng) * dt * (n - 1);
      const double s = -0.2 + u01(rng) * (length + 0.4);
      const IntervalSet slice = oracle_slice(r, t);
      if (end_distance(slice, s) < 1e-9) continue;
      ASSERT_EQ(o.contains(t, s), slice.contains(s)) << trial << ": t = " << t << ", s = " << s;
    }
    // Area: the midpoint rule over the oracle's slices.
    double area = 0.0;
    const int steps = 4000;
    for (int k = 0; k + 1 < n; ++k) {
      for (int j = 0; j < steps; ++j) {
        area += oracle_slice(r, dt * (k + (j + 0.5) / steps)).measure() * dt / steps;
      }
    }
    EXPECT_NEAR(total_size(o), area, 1e-4 * (1.0 + area)) << trial;
  }
  EXPECT_GT(holes, 3);
  EXPECT_GT(multi, 20);
}

TEST(RegionOutlineTest, PaperRegionOutlineAgreesWithTheBoxAndTheSamples) {
  const Scenario sc = read_scenario(std::string(COLLMAP_DATA_DIR) + "/scenarios/paper_table1.yaml");
  const ScenarioAnalysis a = analyze_scenario(sc);
  ASSERT_EQ(a.pairs.size(), 1u);
  const CollisionRegion& r = a.pairs[0].region;
  const RegionOutline o = region_outline(r);
  ASSERT_EQ(o.polygons.size(), 1u);
  EXPECT_TRUE(o.polygons[0].holes.empty());
  EXPECT_GT(o.polygons[0].outer.size(), 10u);
  expect_oriented(o);
  expect_box_matches(r, o);
  std::mt19937 rng(6);
  expect_sample_membership(r, o, rng);
  // Its size lies between the measure sums at the left and right samples of every strip (the
  // interpolation of one interval per sample is a trapezoid per strip).
  double trapezoids = 0.0;
  for (std::size_t k = 0; k + 1 < r.size(); ++k) {
    if (!r.at(k).empty() && !r.at(k + 1).empty()) {
      trapezoids += 0.5 * (r.at(k).measure() + r.at(k + 1).measure()) * r.grid().period();
    }
  }
  EXPECT_NEAR(o.polygons[0].size(), trapezoids, 1e-12);
}

}  // namespace
}  // namespace collmap::analysis
