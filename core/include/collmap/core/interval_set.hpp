// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

namespace collmap {

/// A closed interval [lo, hi] of the real line, lo <= hi.
struct Interval {
  double lo = 0.0;  //!< lower end (inclusive)
  double hi = 0.0;  //!< upper end (inclusive)

  /// True when lo <= x <= hi.
  bool contains(double x) const { return lo <= x && x <= hi; }
  /// hi - lo.
  double width() const { return hi - lo; }
};

/// A finite union of closed intervals, kept sorted and disjoint (touching intervals are merged).
class IntervalSet {
 public:
  IntervalSet() = default;

  /// Adds [lo, hi]; does nothing when lo > hi or either end is NaN.
  void add(double lo, double hi);
  /// Adds every interval of other.
  void add(const IntervalSet& other);

  /// True when no interval is held.
  bool empty() const { return intervals_.empty(); }
  /// True when some interval contains x (ends included).
  bool contains(double x) const;
  /// The interval containing x, or nullptr.
  const Interval* find(double x) const;
  /// Sorted disjoint intervals.
  const std::vector<Interval>& intervals() const { return intervals_; }
  /// Smallest lower end; the set must not be empty.
  double min() const { return intervals_.front().lo; }
  /// Largest upper end; the set must not be empty.
  double max() const { return intervals_.back().hi; }
  /// True when some interval meets [lo, hi].
  bool intersects(double lo, double hi) const;
  /// The part of this set inside [lo, hi].
  IntervalSet clipped(double lo, double hi) const;
  /// Sum of widths.
  double measure() const;

  bool operator==(const IntervalSet& other) const;

 private:
  std::vector<Interval> intervals_;
};

}  // namespace collmap
