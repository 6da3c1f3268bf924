// SPDX-License-Identifier: MIT
#include <collmap/core/interval_set.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace collmap {
namespace {

using Ends = std::vector<std::pair<double, double>>;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// The intervals of a set as (lo, hi) pairs, so that gtest can compare and print them.
Ends ends(const IntervalSet& set) {
  Ends out;
  for (const Interval& iv : set.intervals()) out.emplace_back(iv.lo, iv.hi);
  return out;
}

IntervalSet make(const Ends& intervals) {
  IntervalSet set;
  for (const auto& [lo, hi] : intervals) set.add(lo, hi);
  return set;
}

// Sorted, each lo <= hi, and strictly apart (touching intervals must have been merged).
::testing::AssertionResult sorted_and_disjoint(const IntervalSet& set) {
  const auto& v = set.intervals();
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!(v[i].lo <= v[i].hi)) {
      return ::testing::AssertionFailure() << "interval " << i << " is [" << v[i].lo << ", "
                                           << v[i].hi << "]";
    }
    if (i > 0 && !(v[i - 1].hi < v[i].lo)) {
      return ::testing::AssertionFailure() << "intervals " << i - 1 << " and " << i
                                           << " overlap or touch: [" << v[i - 1].lo << ", "
                                           << v[i - 1].hi << "], [" << v[i].lo << ", " << v[i].hi
                                           << "]";
    }
  }
  return ::testing::AssertionSuccess();
}

// ---------------------------------------------------------------------------------------------
// Interval

TEST(IntervalSetTest, IntervalContainsItsEndsAndHasWidth) {
  const Interval iv{1.0, 3.5};
  EXPECT_TRUE(iv.contains(1.0));
  EXPECT_TRUE(iv.contains(3.5));
  EXPECT_TRUE(iv.contains(2.0));
  EXPECT_FALSE(iv.contains(0.999));
  EXPECT_FALSE(iv.contains(3.501));
  EXPECT_FALSE(iv.contains(kNaN));
  EXPECT_DOUBLE_EQ(iv.width(), 2.5);
}

// ---------------------------------------------------------------------------------------------
// Empty set

TEST(IntervalSetTest, EmptySetContainsNothingAndMeasuresZero) {
  const IntervalSet set;
  EXPECT_TRUE(set.empty());
  EXPECT_TRUE(set.intervals().empty());
  EXPECT_FALSE(set.contains(0.0));
  EXPECT_EQ(set.find(0.0), nullptr);
  EXPECT_FALSE(set.intersects(-kInf, kInf));
  EXPECT_DOUBLE_EQ(set.measure(), 0.0);
  EXPECT_TRUE(set.clipped(-kInf, kInf).empty());
  EXPECT_EQ(set, IntervalSet());
}

// ---------------------------------------------------------------------------------------------
// add

TEST(IntervalSetTest, AddSingleIntervalKeepsIt) {
  IntervalSet set;
  set.add(1.0, 2.0);
  EXPECT_FALSE(set.empty());
  EXPECT_EQ(ends(set), (Ends{{1.0, 2.0}}));
  EXPECT_DOUBLE_EQ(set.min(), 1.0);
  EXPECT_DOUBLE_EQ(set.max(), 2.0);
}

TEST(IntervalSetTest, AddKeepsDisjointIntervalsSorted) {
  const IntervalSet set = make({{5.0, 6.0}, {1.0, 2.0}, {3.0, 4.0}, {-2.0, -1.0}});
  EXPECT_EQ(ends(set), (Ends{{-2.0, -1.0}, {1.0, 2.0}, {3.0, 4.0}, {5.0, 6.0}}));
  EXPECT_DOUBLE_EQ(set.min(), -2.0);
  EXPECT_DOUBLE_EQ(set.max(), 6.0);
}

TEST(IntervalSetTest, AddMergesOverlappingIntervals) {
  EXPECT_EQ(ends(make({{1.0, 3.0}, {2.0, 5.0}})), (Ends{{1.0, 5.0}}));
  EXPECT_EQ(ends(make({{2.0, 5.0}, {1.0, 3.0}})), (Ends{{1.0, 5.0}}));
  // Contained in an existing interval: nothing changes.
  EXPECT_EQ(ends(make({{1.0, 5.0}, {2.0, 3.0}})), (Ends{{1.0, 5.0}}));
  // Containing an existing interval: it is swallowed.
  EXPECT_EQ(ends(make({{2.0, 3.0}, {1.0, 5.0}})), (Ends{{1.0, 5.0}}));
}

TEST(IntervalSetTest, AddMergesTouchingIntervals) {
  // Closed intervals sharing an end point are one interval.
  EXPECT_EQ(ends(make({{1.0, 2.0}, {2.0, 3.0}})), (Ends{{1.0, 3.0}}));
  EXPECT_EQ(ends(make({{2.0, 3.0}, {1.0, 2.0}})), (Ends{{1.0, 3.0}}));
  // A gap of one ulp is not touching.
  const double next = std::nextafter(2.0, 3.0);
  EXPECT_EQ(ends(make({{1.0, 2.0}, {next, 3.0}})), (Ends{{1.0, 2.0}, {next, 3.0}}));
}

TEST(IntervalSetTest, AddBridgingSeveralIntervalsMergesThemAll) {
  IntervalSet set = make({{1.0, 2.0}, {3.0, 4.0}, {5.0, 6.0}, {7.0, 8.0}, {10.0, 11.0}});
  set.add(1.5, 7.0);  // overlaps the first, swallows two, touches the fourth
  EXPECT_EQ(ends(set), (Ends{{1.0, 8.0}, {10.0, 11.0}}));
  set.add(-1.0, 20.0);
  EXPECT_EQ(ends(set), (Ends{{-1.0, 20.0}}));
}

TEST(IntervalSetTest, AddFillingAGapExactlyJoinsNeighbours) {
  IntervalSet set = make({{1.0, 2.0}, {3.0, 4.0}});
  set.add(2.0, 3.0);
  EXPECT_EQ(ends(set), (Ends{{1.0, 4.0}}));
}

TEST(IntervalSetTest, AddPointIntervalIsKeptAndMergedWhenTouching) {
  IntervalSet set;
  set.add(2.0, 2.0);
  EXPECT_EQ(ends(set), (Ends{{2.0, 2.0}}));
  EXPECT_TRUE(set.contains(2.0));
  EXPECT_DOUBLE_EQ(set.measure(), 0.0);
  set.add(1.0, 2.0);  // touches the point
  EXPECT_EQ(ends(set), (Ends{{1.0, 2.0}}));
  set.add(3.0, 3.0);  // apart
  EXPECT_EQ(ends(set), (Ends{{1.0, 2.0}, {3.0, 3.0}}));
}

TEST(IntervalSetTest, AddIgnoresReversedInterval) {
  IntervalSet set;
  set.add(2.0, 1.0);
  EXPECT_TRUE(set.empty());
  set.add(0.0, 1.0);
  set.add(5.0, -5.0);
  EXPECT_EQ(ends(set), (Ends{{0.0, 1.0}}));
}

TEST(IntervalSetTest, AddIgnoresNaNEnds) {
  IntervalSet set;
  set.add(kNaN, 1.0);
  set.add(0.0, kNaN);
  set.add(kNaN, kNaN);
  EXPECT_TRUE(set.empty());
  set.add(0.0, 1.0);
  set.add(kNaN, 5.0);
  set.add(-5.0, kNaN);
  EXPECT_EQ(ends(set), (Ends{{0.0, 1.0}}));
}

TEST(IntervalSetTest, AddAcceptsInfiniteEnds) {
  IntervalSet set = make({{1.0, 2.0}, {5.0, kInf}});
  set.add(-kInf, 0.0);
  EXPECT_EQ(ends(set), (Ends{{-kInf, 0.0}, {1.0, 2.0}, {5.0, kInf}}));
  EXPECT_TRUE(set.contains(1e300));
  EXPECT_TRUE(set.contains(-1e300));
}

TEST(IntervalSetTest, AddSetUnitesBothSets) {
  IntervalSet a = make({{1.0, 2.0}, {5.0, 6.0}});
  const IntervalSet b = make({{1.5, 3.0}, {6.0, 7.0}, {9.0, 10.0}});
  a.add(b);
  EXPECT_EQ(ends(a), (Ends{{1.0, 3.0}, {5.0, 7.0}, {9.0, 10.0}}));
  a.add(IntervalSet());
  EXPECT_EQ(ends(a), (Ends{{1.0, 3.0}, {5.0, 7.0}, {9.0, 10.0}}));
}

TEST(IntervalSetTest, AddSetToItselfLeavesItUnchanged) {
  IntervalSet set = make({{1.0, 2.0}, {3.0, 4.0}, {5.0, 6.0}, {8.0, 9.0}});
  const IntervalSet before = set;
  set.add(set);
  EXPECT_EQ(set, before);
}

TEST(IntervalSetTest, RandomInsertionMatchesBooleanOccupancyOracle) {
  // Interval ends are whole numbers in [0, 100]; the oracle samples every quarter, so a covered
  // point, a gap (needs an uncovered quarter between two ends) and a touching end are all seen.
  constexpr int kQuarters = 400;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> end(0, 100);
  std::uniform_int_distribution<int> count(0, 25);
  for (int trial = 0; trial < 300; ++trial) {
    IntervalSet set;
    std::vector<bool> covered(kQuarters + 1, false);
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
      int lo = end(rng);
      int hi = end(rng);
      if (i % 4 == 3) std::swap(lo, hi);  // sometimes reversed: must be ignored when lo > hi
      set.add(lo, hi);
      for (int q = 4 * lo; q <= 4 * hi; ++q) covered[static_cast<std::size_t>(q)] = true;
      ASSERT_TRUE(sorted_and_disjoint(set)) << "trial " << trial << ", after " << i + 1;
    }
    // Point membership.
    for (int q = 0; q <= kQuarters; ++q) {
      const double x = 0.25 * q;
      ASSERT_EQ(set.contains(x), covered[static_cast<std::size_t>(q)])
          << "trial " << trial << ", x = " << x;
    }
    // Maximal runs of covered quarters are exactly the intervals, ends included.
    Ends runs;
    for (int q = 0; q <= kQuarters; ++q) {
      if (!covered[static_cast<std::size_t>(q)]) continue;
      const int first = q;
      while (q + 1 <= kQuarters && covered[static_cast<std::size_t>(q + 1)]) ++q;
      runs.emplace_back(0.25 * first, 0.25 * q);
    }
    ASSERT_EQ(ends(set), runs) << "trial " << trial;
    double oracle_measure = 0.0;
    for (const auto& [lo, hi] : runs) oracle_measure += hi - lo;
    ASSERT_DOUBLE_EQ(set.measure(), oracle_measure) << "trial " << trial;
  }
}

TEST(IntervalSetTest, InsertionOrderDoesNotMatter) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(-10.0, 10.0);
  for (int trial = 0; trial < 100; ++trial) {
    Ends added;
    for (int i = 0; i < 20; ++i) {
      const double a = value(rng);
      const double b = value(rng);
      added.emplace_back(std::min(a, b), std::min(a, b) + 0.3 * std::abs(b - a));
    }
    const IntervalSet forward = make(added);
    std::shuffle(added.begin(), added.end(), rng);
    const IntervalSet shuffled = make(added);
    ASSERT_EQ(forward, shuffled) << "trial " << trial;
    ASSERT_TRUE(sorted_and_disjoint(forward));
  }
}

// ---------------------------------------------------------------------------------------------
// contains, find

TEST(IntervalSetTest, ContainsIncludesBothEnds) {
  const IntervalSet set = make({{1.0, 2.0}, {4.0, 5.0}});
  EXPECT_TRUE(set.contains(1.0));
  EXPECT_TRUE(set.contains(1.5));
  EXPECT_TRUE(set.contains(2.0));
  EXPECT_TRUE(set.contains(4.0));
  EXPECT_TRUE(set.contains(5.0));
  EXPECT_FALSE(set.contains(std::nextafter(1.0, 0.0)));
  EXPECT_FALSE(set.contains(std::nextafter(2.0, 3.0)));
  EXPECT_FALSE(set.contains(3.0));
  EXPECT_FALSE(set.contains(0.0));
  EXPECT_FALSE(set.contains(6.0));
  EXPECT_FALSE(set.contains(kNaN));
}

TEST(IntervalSetTest, FindReturnsTheIntervalHoldingThePoint) {
  const IntervalSet set = make({{1.0, 2.0}, {4.0, 5.0}});
  ASSERT_NE(set.find(2.0), nullptr);
  EXPECT_EQ(set.find(2.0), &set.intervals()[0]);
  EXPECT_EQ(set.find(1.0), &set.intervals()[0]);
  EXPECT_EQ(set.find(4.0), &set.intervals()[1]);
  EXPECT_EQ(set.find(5.0), &set.intervals()[1]);
  EXPECT_DOUBLE_EQ(set.find(4.5)->lo, 4.0);
  EXPECT_DOUBLE_EQ(set.find(4.5)->hi, 5.0);
  EXPECT_EQ(set.find(3.0), nullptr);
  EXPECT_EQ(set.find(0.5), nullptr);
  EXPECT_EQ(set.find(5.5), nullptr);
  EXPECT_EQ(set.find(kNaN), nullptr);
}

TEST(IntervalSetTest, ContainsMatchesBruteForceOnRandomSets) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(0.0, 10.0);
  for (int trial = 0; trial < 100; ++trial) {
    Ends added;
    IntervalSet set;
    for (int i = 0; i < 8; ++i) {
      const double lo = value(rng);
      const double hi = lo + 0.5 * value(rng) * value(rng) / 10.0;
      added.emplace_back(lo, hi);
      set.add(lo, hi);
    }
    for (int i = 0; i < 200; ++i) {
      // Query random points and every added end.
      const double x = i < 16 ? (i % 2 == 0 ? added[static_cast<std::size_t>(i / 2)].first
                                            : added[static_cast<std::size_t>(i / 2)].second)
                              : value(rng);
      const bool expected = std::any_of(added.begin(), added.end(), [x](const auto& iv) {
        return iv.first <= x && x <= iv.second;
      });
      ASSERT_EQ(set.contains(x), expected) << "trial " << trial << ", x = " << x;
      const Interval* hit = set.find(x);
      ASSERT_EQ(hit != nullptr, expected);
      if (hit != nullptr) {
        ASSERT_TRUE(hit->contains(x));
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// intersects

TEST(IntervalSetTest, IntersectsCountsTouchingEnds) {
  const IntervalSet set = make({{1.0, 2.0}, {4.0, 5.0}});
  EXPECT_TRUE(set.intersects(2.0, 3.0));   // touches [1, 2] at 2
  EXPECT_TRUE(set.intersects(3.0, 4.0));   // touches [4, 5] at 4
  EXPECT_TRUE(set.intersects(0.0, 1.0));
  EXPECT_TRUE(set.intersects(5.0, 9.0));
  EXPECT_TRUE(set.intersects(1.5, 1.5));   // a point inside
  EXPECT_TRUE(set.intersects(0.0, 10.0));  // contains both
  EXPECT_TRUE(set.intersects(1.2, 1.8));   // inside one
  EXPECT_FALSE(set.intersects(2.5, 3.5));  // in the gap
  EXPECT_FALSE(set.intersects(0.0, 0.5));
  EXPECT_FALSE(set.intersects(6.0, 7.0));
  EXPECT_FALSE(set.intersects(std::nextafter(2.0, 3.0), std::nextafter(4.0, 3.0)));
}

TEST(IntervalSetTest, IntersectsIsFalseForReversedOrNaNQuery) {
  const IntervalSet set = make({{1.0, 2.0}, {4.0, 5.0}});
  EXPECT_FALSE(set.intersects(5.0, 1.0));
  EXPECT_FALSE(set.intersects(2.0, 1.0));
  EXPECT_FALSE(set.intersects(kNaN, 10.0));
  EXPECT_FALSE(set.intersects(0.0, kNaN));
  EXPECT_FALSE(set.intersects(kNaN, kNaN));
}

TEST(IntervalSetTest, IntersectsMatchesBruteForceOnRandomQueries) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(0.0, 10.0);
  for (int trial = 0; trial < 100; ++trial) {
    Ends added;
    IntervalSet set;
    for (int i = 0; i < 6; ++i) {
      const double lo = value(rng);
      const double hi = lo + 0.1 * value(rng);
      added.emplace_back(lo, hi);
      set.add(lo, hi);
    }
    for (int i = 0; i < 100; ++i) {
      const double lo = value(rng);
      const double hi = lo + 0.1 * value(rng);
      const bool expected = std::any_of(added.begin(), added.end(), [&](const auto& iv) {
        return std::max(lo, iv.first) <= std::min(hi, iv.second);
      });
      ASSERT_EQ(set.intersects(lo, hi), expected) << "[" << lo << ", " << hi << "]";
    }
  }
}

// ---------------------------------------------------------------------------------------------
// clipped, measure, ==

TEST(IntervalSetTest, ClippedKeepsThePartInsideTheWindow) {
  const IntervalSet set = make({{1.0, 2.0}, {4.0, 5.0}, {7.0, 8.0}});
  EXPECT_EQ(ends(set.clipped(1.5, 7.0)), (Ends{{1.5, 2.0}, {4.0, 5.0}, {7.0, 7.0}}));
  EXPECT_EQ(ends(set.clipped(2.0, 4.0)), (Ends{{2.0, 2.0}, {4.0, 4.0}}));  // closed: ends kept
  EXPECT_EQ(ends(set.clipped(4.2, 4.8)), (Ends{{4.2, 4.8}}));
  EXPECT_EQ(set.clipped(-kInf, kInf), set);
  EXPECT_EQ(set.clipped(0.0, 10.0), set);
  EXPECT_TRUE(set.clipped(2.5, 3.5).empty());
  EXPECT_TRUE(set.clipped(9.0, 10.0).empty());
  // The source is untouched.
  EXPECT_EQ(ends(set), (Ends{{1.0, 2.0}, {4.0, 5.0}, {7.0, 8.0}}));
}

TEST(IntervalSetTest, ClippedToReversedOrNaNWindowIsEmpty) {
  const IntervalSet set = make({{1.0, 2.0}, {4.0, 5.0}});
  EXPECT_TRUE(set.clipped(5.0, 1.0).empty());
  EXPECT_TRUE(set.clipped(kNaN, 10.0).empty());
  EXPECT_TRUE(set.clipped(0.0, kNaN).empty());
}

TEST(IntervalSetTest, ClippedMatchesOracleOnRandomWindows) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> end(0, 40);
  for (int trial = 0; trial < 200; ++trial) {
    IntervalSet set;
    for (int i = 0; i < 6; ++i) {
      const int a = end(rng);
      const int b = end(rng);
      set.add(std::min(a, b), std::max(a, b));
    }
    const int wa = end(rng);
    const int wb = end(rng);
    const double lo = std::min(wa, wb);
    const double hi = std::max(wa, wb);
    const IntervalSet clip = set.clipped(lo, hi);
    ASSERT_TRUE(sorted_and_disjoint(clip));
    for (int q = -4; q <= 164; ++q) {
      const double x = 0.25 * q;
      ASSERT_EQ(clip.contains(x), set.contains(x) && lo <= x && x <= hi)
          << "trial " << trial << ", x = " << x;
    }
  }
}

TEST(IntervalSetTest, MeasureSumsWidthsOfMergedIntervals) {
  EXPECT_DOUBLE_EQ(make({{1.0, 2.0}, {4.0, 5.5}}).measure(), 2.5);
  EXPECT_DOUBLE_EQ(make({{0.0, 2.0}, {1.0, 3.0}}).measure(), 3.0);  // overlap counted once
  EXPECT_DOUBLE_EQ(make({{0.0, 1.0}, {0.25, 0.5}}).measure(), 1.0);
  EXPECT_DOUBLE_EQ(make({{3.0, 3.0}}).measure(), 0.0);
}

TEST(IntervalSetTest, EqualityComparesIntervals) {
  EXPECT_EQ(make({{1.0, 2.0}, {3.0, 4.0}}), make({{3.0, 4.0}, {1.0, 2.0}}));
  EXPECT_EQ(make({{1.0, 2.0}, {2.0, 4.0}}), make({{1.0, 4.0}}));
  EXPECT_FALSE(make({{1.0, 2.0}}) == make({{1.0, 2.5}}));
  EXPECT_FALSE(make({{1.0, 2.0}}) == make({{0.5, 2.0}}));
  EXPECT_FALSE(make({{1.0, 2.0}}) == make({{1.0, 2.0}, {3.0, 4.0}}));
  EXPECT_FALSE(make({{1.0, 2.0}}) == IntervalSet());
}

}  // namespace
}  // namespace collmap
