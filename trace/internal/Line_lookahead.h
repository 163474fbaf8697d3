// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Looking ahead along the line (docs/tr1.md, "Memory-access schemes"), for walks of structures far beyond
// the caches.
#ifndef STAIRCAST_TRACE_INTERNAL_LINE_LOOKAHEAD_H
#define STAIRCAST_TRACE_INTERNAL_LINE_LOOKAHEAD_H

#include <staircast/trace/Anchor_grid_point_location_2.h>
#include <staircast/trace/internal/Partition_prefetch.h>
#include <staircast/trace/internal/Tr1_tuning.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace staircast {
namespace internal {

// Looking ahead along the line (docs/tr1.md). Each step's address is in the record the step before read,
// so no request within the walk can be more than one region early. But the chains the ray will meet are
// known roughly from its line alone: near each anchor it passes lies the anchor's west edge, in the lower
// chain of the region up-left of the anchor. A cursor runs over the anchor grid's cells along the line, in
// rounded doubles (it only guesses), a dozen cells ahead of the walk, and asks for the records around each
// new west edge it sees. Nothing here changes an answer: it reads the grid and issues prefetches.
template <class Traits>
class Line_lookahead {
 public:
  using FT = typename Traits::FT;
  using Partition = Staircase_partition_2<FT>;
  using Index = typename Partition::Index;
  using Ray = Query_ray_2<FT>;
  using Grid = typename Anchor_grid_point_location_2<Traits>::Grid;

  Line_lookahead(const Canonical_query_2<Traits>& q, const Grid& g)
      : column_at_(g.column_at.data()), row_at_(g.row_at.data()), west_edge_(g.west_edge.data()), columns_(g.column_at.size())
  {
    const Ray& r = q.ray();
    flip_x_ = q.quadrant().flip_x();
    flip_y_ = q.quadrant().flip_y();
    ox_ = Anchor_grid_point_location_2<Traits>::canonical_double(r.ox, flip_x_);
    oy_ = Anchor_grid_point_location_2<Traits>::canonical_double(r.oy, flip_y_);
    const double dx = std::abs(CGAL::to_double(r.dx)), dy = -std::abs(CGAL::to_double(r.dy));
    const std::size_t columns = g.column_at.size(), rows = g.row_at.size();
    if (columns == 0 || rows == 0 || !std::isfinite(ox_) || !std::isfinite(oy_) || !std::isfinite(dx) || !std::isfinite(dy)) return;
    const double width = g.column_at.back() - g.column_at.front(), height = g.row_at.back() - g.row_at.front();
    // The walk's progress is read off the crossed vertex's coordinate on the line's major axis.
    by_x_ = dx >= -dy;
    const double major = by_x_ ? dx : -dy;
    // One cell along the line, in t: it crosses about G dx / width + G |dy| / height cell borders per unit t.
    const double borders_per_t =
        static_cast<double>(columns) * (width > 0 ? dx / width : 0) + static_cast<double>(rows) * (height > 0 ? -dy / height : 0);
    if (!(major > 0) || !(borders_per_t > 0) || !std::isfinite(borders_per_t)) return;
    per_major_ = 1 / major;
    reach_ = cells_ahead / borders_per_t;
    inverse_dx_ = dx > 0 ? 1 / dx : 0;
    inverse_dy_ = dy < 0 ? 1 / dy : 0;
    // The cell of the line's first point in the grid's box (the origin's, for an origin inside).
    double t = 0;
    if (dx > 0 && ox_ < g.column_at.front()) t = std::max(t, (g.column_at.front() - ox_) * inverse_dx_);
    if (dy < 0 && oy_ > g.row_at.back()) t = std::max(t, (g.row_at.back() - oy_) * inverse_dy_);
    if (!std::isfinite(t)) return;
    const double x = ox_ + t * dx, y = oy_ + t * dy;
    const std::size_t after = static_cast<std::size_t>(std::upper_bound(g.column_at.begin(), g.column_at.end(), x) - g.column_at.begin());
    c_ = after == 0 ? 0 : after - 1;
    r_ = std::min(rows - 1, static_cast<std::size_t>(std::lower_bound(g.row_at.begin(), g.row_at.end(), y) - g.row_at.begin()));
    next_column_ = column_border();
    next_row_ = row_border();
    cursor_ = t;
    live_ = true;
  }
  // The walk has crossed the El edge at pos: keep the cursor a dozen cells ahead of it.
  void advance(const Partition& p, Index pos)
  {
    if (!live_) return;
    double v;  // exact kernels: the vertex's double hint (NaN when it is not a double: no progress known)
    if constexpr (std::is_floating_point<FT>::value) v = by_x_ ? p.lower_x_value(pos) : p.lower_y_value(pos);
    else v = by_x_ ? p.lower_x_hint(pos) : p.lower_y_hint(pos);
    if (by_x_ ? flip_x_ : flip_y_) v = -v;
    const double walked = (by_x_ ? v - ox_ : oy_ - v) * per_major_;
    while (cursor_ < walked + reach_ && step()) {
      const Index e = west_edge_[r_ * columns_ + c_];
      if (e == Partition::none || e == last_edge_) continue;
      last_edge_ = e;
      prefetch_around(p, e);
    }
  }

 private:
  static constexpr double cells_ahead = Tr1_tuning::cells_ahead;
  static double infinity() { return std::numeric_limits<double>::infinity(); }
  double column_border() const
  {
    return inverse_dx_ > 0 && c_ + 1 < columns_ ? (column_at_[c_ + 1] - ox_) * inverse_dx_ : infinity();
  }
  double row_border() const { return inverse_dy_ < 0 && r_ > 0 ? (row_at_[r_ - 1] - oy_) * inverse_dy_ : infinity(); }
  // Into the next cell along the line; false past the grid.
  bool step()
  {
    if (next_column_ <= next_row_) {
      if (!(next_column_ < infinity())) return live_ = false;
      cursor_ = next_column_;
      ++c_;
      next_column_ = column_border();
    } else {
      if (!(next_row_ < infinity())) return live_ = false;
      cursor_ = next_row_;
      --r_;
      next_row_ = row_border();
    }
    return true;
  }

  const double* column_at_;  // the grid's arrays (read at every cell: no indirection through the vectors)
  const double* row_at_;
  const Index* west_edge_;
  std::size_t columns_;
  bool live_ = false, by_x_ = true, flip_x_ = false, flip_y_ = false;
  double ox_ = 0, oy_ = 0, inverse_dx_ = 0, inverse_dy_ = 0, per_major_ = 0, reach_ = 0;
  double cursor_ = 0, next_column_ = 0, next_row_ = 0;  // the cursor's t and where it leaves its cell
  std::size_t c_ = 0, r_ = 0;
  Index last_edge_ = Partition::none;
};

}  // namespace internal
}  // namespace staircast

#endif
