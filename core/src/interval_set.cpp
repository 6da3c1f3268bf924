// SPDX-License-Identifier: MIT
#include <collmap/core/interval_set.hpp>

#include <algorithm>
#include <cmath>

namespace collmap {

void IntervalSet::add(double lo, double hi) {
  if (std::isnan(lo) || std::isnan(hi) || lo > hi) return;
  // First interval whose upper end reaches lo: everything before it stays untouched.
  auto first = std::lower_bound(intervals_.begin(), intervals_.end(), lo,
                                [](const Interval& iv, double x) { return iv.hi < x; });
  auto last = first;
  while (last != intervals_.end() && last->lo <= hi) {
    lo = std::min(lo, last->lo);
    hi = std::max(hi, last->hi);
    ++last;
  }
  first = intervals_.erase(first, last);
  intervals_.insert(first, Interval{lo, hi});
}

void IntervalSet::add(const IntervalSet& other) {
  // A set united with itself is unchanged; iterating over our own vector while add() erases from
  // and inserts into it would be undefined behaviour.
  if (&other == this) return;
  for (const Interval& iv : other.intervals_) add(iv.lo, iv.hi);
}

const Interval* IntervalSet::find(double x) const {
  auto it = std::lower_bound(intervals_.begin(), intervals_.end(), x,
                             [](const Interval& iv, double v) { return iv.hi < v; });
  if (it != intervals_.end() && it->lo <= x) return &*it;
  return nullptr;
}

bool IntervalSet::contains(double x) const { return find(x) != nullptr; }

bool IntervalSet::intersects(double lo, double hi) const {
  if (!(lo <= hi)) return false;  // reversed or NaN: the query interval is empty
  auto it = std::lower_bound(intervals_.begin(), intervals_.end(), lo,
                             [](const Interval& iv, double v) { return iv.hi < v; });
  return it != intervals_.end() && it->lo <= hi;
}

IntervalSet IntervalSet::clipped(double lo, double hi) const {
  IntervalSet out;
  for (const Interval& iv : intervals_) {
    const double a = std::max(lo, iv.lo);
    const double b = std::min(hi, iv.hi);
    if (a <= b) out.intervals_.push_back(Interval{a, b});
  }
  return out;
}

double IntervalSet::measure() const {
  double sum = 0.0;
  for (const Interval& iv : intervals_) sum += iv.width();
  return sum;
}

bool IntervalSet::operator==(const IntervalSet& other) const {
  if (intervals_.size() != other.intervals_.size()) return false;
  for (std::size_t i = 0; i < intervals_.size(); ++i) {
    if (intervals_[i].lo != other.intervals_[i].lo || intervals_[i].hi != other.intervals_[i].hi) {
      return false;
    }
  }
  return true;
}

}  // namespace collmap
