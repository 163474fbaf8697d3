// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// One axis of the exact uniform grid (docs/grid.md, "The cells"): count + 1 non-decreasing boundaries, the
// ends the box's own coordinates, the inner ones doubles. Every question about a coordinate is answered by
// exact comparisons with boundaries; the double guess only says where to look first.
#ifndef STAIRCAST_TRACE_INTERNAL_GRID_AXIS_2_H
#define STAIRCAST_TRACE_INTERNAL_GRID_AXIS_2_H

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace staircast {
namespace internal {

template <class FT>
class Grid_axis_2 {
 public:
  Grid_axis_2() = default;
  // Precondition: lo <= hi, count >= 1.
  Grid_axis_2(const FT& lo, const FT& hi, std::size_t count) : count_(count)
  {
    const double a = CGAL::to_double(lo), b = CGAL::to_double(hi);
    width_ = (b - a) / static_cast<double>(count);
    if (!std::isfinite(width_)) width_ = b / static_cast<double>(count) - a / static_cast<double>(count);
    origin_ = a;
    bounds_.reserve(count + 1);
    bounds_.push_back(lo);
    for (std::size_t k = 1; k < count; ++k) {
      const double f = static_cast<double>(k) / static_cast<double>(count);
      double v = a + (b - a) * f;
      if (!std::isfinite(v)) v = a * (1 - f) + b * f;  // b - a overflows: the form whose terms stay finite
      FT bound(v);
      if (bound < bounds_.back()) bound = bounds_.back();  // non-decreasing, and inside [lo, hi]
      if (hi < bound) bound = hi;
      bounds_.push_back(bound);
    }
    bounds_.push_back(hi);
    scale_ = width_ > 0 && std::isfinite(width_) ? 1.0 / width_ : 0.0;
  }

  std::size_t count() const { return count_; }
  const FT& bound(std::size_t k) const { return bounds_[k]; }
  std::size_t bytes() const { return bounds_.capacity() * sizeof(FT); }

  // The least cell c with bound(c + 1) >= v: the first cell a closed interval starting at v meets, and the
  // cell an origin at v moving to -infinity starts in.
  std::size_t first_meeting(const FT& v) const
  {
    const std::size_t g = guess(v);
    if (!(bounds_[g + 1] < v) && (g == 0 || bounds_[g] < v)) return g;
    const auto it = std::lower_bound(bounds_.begin() + 1, bounds_.end(), v);  // first k >= 1 with bound(k) >= v
    return std::min<std::size_t>(static_cast<std::size_t>(it - bounds_.begin()) - 1, count_ - 1);
  }
  // The greatest cell c with bound(c) <= v: the last cell a closed interval ending at v meets, and the cell
  // an origin at v moving to +infinity starts in.
  std::size_t last_meeting(const FT& v) const
  {
    const std::size_t g = guess(v);
    if (!(v < bounds_[g]) && (g + 1 == count_ || v < bounds_[g + 1])) return g;
    const auto it = std::upper_bound(bounds_.begin() + 1, bounds_.end() - 1, v);  // first k in [1, count) with bound(k) > v
    return static_cast<std::size_t>(it - bounds_.begin()) - 1;
  }

 private:
  std::size_t guess(const FT& v) const
  {
    const double g = (CGAL::to_double(v) - origin_) * scale_;
    if (!(g > 0)) return 0;  // also NaN
    return g >= static_cast<double>(count_) ? count_ - 1 : static_cast<std::size_t>(g);
  }

  std::vector<FT> bounds_;
  std::size_t count_ = 1;
  double origin_ = 0, width_ = 0, scale_ = 0;
};

}  // namespace internal
}  // namespace staircast

#endif
