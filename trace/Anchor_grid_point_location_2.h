// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Anchor_grid_point_location_2: TR1's default point location (docs/tr1.md, "Point location"), a model of
// StaircasePointLocation_2 (docs/concepts/StaircasePointLocation_2.md). Per quadrant, G x G anchor points
// at key values, G = anchor_density * sqrt(n), each with the edge whose region below holds it, found by one
// pass over the lower chains. A query walks from the anchor up-left of the origin east along the anchor's
// row to the origin's x, then south to the origin: axis-parallel walks through the same machinery as the
// ray's, so exact in every kernel, and O(1) regions expected.
#ifndef STAIRCAST_TRACE_ANCHOR_GRID_POINT_LOCATION_2_H
#define STAIRCAST_TRACE_ANCHOR_GRID_POINT_LOCATION_2_H

#include <staircast/trace/internal/Region_walk.h>
#include <staircast/trace/internal/Tr1_tuning.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

namespace staircast {

template <class Traits_>
class Anchor_grid_point_location_2 {
 public:
  using Traits = Traits_;
  using FT = typename Traits::FT;
  using Partition = Staircase_partition_2<FT>;
  using Index = typename Partition::Index;
  using Rank = typename Partition::Rank;
  using Start = internal::Walk_start<Index>;
  static constexpr bool has_anchor_grid = true;

  // The anchors of one quadrant: canonical columns (ascending) and rows (ascending), and per anchor the El
  // position of its west edge: the last vertical edge spanning its row west of it, whose B_e holds the
  // anchor (none: the anchor lies in region 0, whose upper chain is the box's west side).
  struct Grid {
    std::vector<FT> columns, rows;
    std::vector<double> column_hints, row_hints;  // exact kernels: the anchors as doubles (Keys::hint_of)
    std::vector<Index> west_edge;                 // rows.size() x columns.size(), row-major
    std::vector<double> column_at, row_at;        // the columns and rows in the canonical frame, rounded (for guesses)
  };

  Anchor_grid_point_location_2() = default;
  // Columns at evenly spaced x ranks (the first is the box's near side), rows at evenly spaced y ranks (the
  // last is the box's near side, the top); every anchor's west edge from one pass over the lower chains.
  // O(m_e log G + G * regions crossed by a row + G^2).
  Anchor_grid_point_location_2(const Partition& p, std::size_t scene_size, const internal::Tr1_tuning& tuning)
  {
    const std::size_t ranks = p.keys().rank_count();
    const std::size_t count = std::max<std::size_t>(
        1, std::min(ranks, static_cast<std::size_t>(tuning.anchor_density * std::sqrt(static_cast<double>(scene_size)))));
    build(p, count);
  }

  const Grid& grid() const { return grid_; }
  std::size_t bytes() const
  {
    const Grid& g = grid_;
    return (g.columns.capacity() + g.rows.capacity()) * sizeof(FT) +
           (g.column_hints.capacity() + g.row_hints.capacity() + g.column_at.capacity() + g.row_at.capacity()) * sizeof(double) +
           g.west_edge.capacity() * sizeof(Index);
  }

  // The region containing the origin (inside the closed box): from the anchor up-left of it, east along the
  // anchor's row to the origin's x, then south to the origin.
  // Neither walk searches a whole chain. The anchor lies east of its west edge e, at a height e spans: the
  // eastward ray from it leaves B_e at a point X with X.x > e.x and X.y = the height of the crossing Q of
  // e with the row, so X lies in El(B_e)[s(Q)..t(Q)] (docs/algorithm.md, "The division of an edge"), which
  // is within e's span and is the range enter_below gives for the row's line in either narrowing. Each later
  // region of the east walk is entered through such an edge the same way. The southward ray from (o.x,
  // row), o.x after the last edge the east walk passed, leaves the final region at X with X.x = o.x > Q.x
  // and X.y <= Q.y: in the same range again, so the south walk starts with the east walk's last candidates.
  // And the ray itself leaves the origin's region at X with X.x >= o.x >= Q.x and X.y <= o.y <= Q.y for the
  // crossing Q of the last edge passed: its walk starts with the south walk's last candidates.
  Start locate(const internal::Canonical_query_2<Traits>& q, const internal::Searched_partition<FT>& sp, const internal::Walk_context<Traits>& cx,
               Trace_statistics* stats) const
  {
    using Search = internal::Chain_search<Traits>;
    const Partition& p = sp.partition;
    const Grid& g = grid_;
    const auto [c, r] = origin_anchor(q);
    const auto east = cx.canonical_east(q.quadrant(), g.columns[c], g.rows[r]);
    const auto qe = cx.query(east, q.quadrant());
    Index k = 0, lo = Search::first_candidate(p, 0), hi = Search::last_candidate(p, 0);  // region 0: no west edge
    if (const Index west = g.west_edge[r * g.columns.size() + c]; west != Partition::none) Search::enter_below(qe, sp, west, k, lo, hi);
    for (std::size_t step = 0; step <= p.region_count(); ++step) {
      const Index pos = Search::crossing_position(qe, sp, lo, hi);
      if (origin_before_vertex_x(q, p, pos) || p.lower_edge_owner(pos) < 0) break;
      Search::enter_below(qe, sp, pos, k, lo, hi);
      if (stats) ++stats->location_regions;
    }
    const auto south = cx.canonical_south(q.quadrant(), q.ray().ox, g.rows[r]);
    const auto qs = cx.query(south, q.quadrant());
    for (std::size_t step = 0; step <= p.region_count(); ++step) {
      const Index pos = Search::crossing_position(qs, sp, lo, hi);
      if (!origin_before_vertex_y(q, p, pos) || p.lower_edge_owner(pos) < 0) break;
      Search::enter_below(qs, sp, pos, k, lo, hi);
      if (stats) ++stats->location_regions;
    }
    return Start{k, lo, hi, true, c, r};
  }

  // The anchors' coordinates as doubles for the exact kernels' side tests (NaN: none kept).
  double column_hint(std::size_t i) const
  {
    return grid_.column_hints.empty() ? std::numeric_limits<double>::quiet_NaN() : grid_.column_hints[i];
  }
  double row_hint(std::size_t i) const { return grid_.row_hints.empty() ? std::numeric_limits<double>::quiet_NaN() : grid_.row_hints[i]; }
  // An anchor column's or row's coordinate as a callable returning it (for Query::side_of_numbers).
  static auto line_reader(const std::vector<FT>& lines, std::size_t i)
  {
    return [&lines, i]() -> const FT& { return lines[i]; };
  }
  static double canonical_double(const FT& v, bool flip) { return flip ? -CGAL::to_double(v) : CGAL::to_double(v); }

 private:
  using Query = internal::Canonical_query_2<Traits>;

  void build(const Partition& p, std::size_t count)
  {
    const auto& keys = p.keys();
    const Quadrant_2 quadrant = p.quadrant();
    Grid& g = grid_;
    const std::size_t ranks = keys.rank_count();
    for (std::size_t j = 0; j < count; ++j) g.columns.push_back(keys.x_value(static_cast<Rank>(j * ranks / count)));
    for (std::size_t j = 1; j <= count; ++j) g.rows.push_back(keys.y_value(static_cast<Rank>(j * ranks / count - (j == count ? 1 : 0))));
    if constexpr (!std::is_floating_point<FT>::value) {
      for (const FT& x : g.columns) g.column_hints.push_back(Partition::Keys::hint_of(x));
      for (const FT& y : g.rows) g.row_hints.push_back(Partition::Keys::hint_of(y));
    }
    for (const FT& x : g.columns) g.column_at.push_back(canonical_double(x, quadrant.flip_x()));
    for (const FT& y : g.rows) g.row_at.push_back(canonical_double(y, quadrant.flip_y()));
    // The anchors' coordinates are key values, so every decision compares ranks, never numbers: a vertex
    // lies below the eastward line at height Y iff its y rank is before the first key after Y, and the x
    // key at rank r lies after the column C iff r >= the first key after C.
    const std::size_t columns = g.columns.size(), rows = g.rows.size();
    std::vector<Rank> column_cut(columns), row_cut(rows);
    for (std::size_t c = 0; c < columns; ++c) column_cut[c] = first_key_after(keys, g.columns[c], quadrant, false);
    for (std::size_t r = 0; r < rows; ++r) row_cut[r] = first_key_after(keys, g.rows[r], quadrant, true);
    // The eastward line through a row crosses exactly the vertical edges that span it (symbolically it
    // meets no vertex), each from the region west of it into the one east of it (B_e); every vertical edge
    // but the box's left side is in one lower chain. So the anchor (c, r) lies in B_e of the last vertical
    // edge spanning row r west of column c (its west edge), or in region 0 (its upper chain is the box's
    // west side) when there is none. One pass over the lower chains notes, per row and per first column
    // east of each spanning edge, the easternmost such edge; one pass per row carries it eastwards. Memory
    // is read in order, where walking each row region by region would wait for memory at every region.
    g.west_edge.assign(rows * columns, Partition::none);
    std::vector<Rank> west_x(rows * columns, -1);  // per anchor: x rank of the easternmost edge noted there
    for (Index k = 0; k < static_cast<Index>(p.region_count()); ++k) {
      const Index end = p.lower_position_end(k) - 1;  // the chain's end vertex has no edge
      for (Index pos = p.lower_position_begin(k); pos < end; ++pos) {
        const Rank x = p.lower_x(pos);
        if (x != p.lower_x(pos + 1)) continue;  // horizontal
        const Rank y0 = p.lower_y(pos), y1 = p.lower_y(pos + 1);
        // rows with y0 < cut <= y1
        const std::size_t r0 = count_at_most(row_cut, y0);
        if (r0 == rows || row_cut[r0] > y1) continue;
        const std::size_t c0 = count_at_most(column_cut, x);
        if (c0 == columns) continue;  // east of every column
        for (std::size_t r = r0; r < rows && row_cut[r] <= y1; ++r) {
          const std::size_t cell = r * columns + c0;
          if (x > west_x[cell]) {
            west_x[cell] = x;
            g.west_edge[cell] = pos;
          }
        }
      }
    }
    for (std::size_t r = 0; r < rows; ++r) {
      Index current = Partition::none;
      for (std::size_t c = 0; c < columns; ++c) {
        const std::size_t cell = r * columns + c;
        if (west_x[cell] >= 0) current = g.west_edge[cell];
        g.west_edge[cell] = current;
      }
    }
  }

  // The number of entries <= v of a sorted, non-empty array (std::upper_bound's index), without branches:
  // the build asks it for every edge, with answers that follow no pattern.
  static std::size_t count_at_most(const std::vector<Rank>& sorted, Rank v)
  {
    const Rank* base = sorted.data();
    std::size_t length = sorted.size();
    while (length > 1) {
      const std::size_t half = length / 2;
      base = base[half] <= v ? base + half : base;
      length -= half;
    }
    return static_cast<std::size_t>(base - sorted.data()) + (*base <= v ? 1 : 0);
  }

  // The first rank whose key lies after the plain value v on its axis in the canonical order (a greater
  // value, or an equal one with sign +1: the symbolic rule for a tie). Binary search, exact comparisons.
  static Rank first_key_after(const typename Partition::Keys& keys, const FT& v, Quadrant_2 quadrant, bool y_axis)
  {
    Rank lo = 0, hi = static_cast<Rank>(keys.rank_count());
    while (lo < hi) {
      const Rank mid = lo + (hi - lo) / 2;
      const auto key = y_axis ? keys.y_key(mid) : keys.x_key(mid);
      const CGAL::Comparison_result c = y_axis ? canonical_compare_y(*key.value, v, quadrant) : canonical_compare_x(*key.value, v, quadrant);
      if (c == CGAL::LARGER || (c == CGAL::EQUAL && key.sign > 0)) hi = mid;
      else lo = mid + 1;
    }
    return lo;
  }

  // The canonical comparison of a coordinate (a callable returning it, and its double hint) with the
  // origin's x (or y): by the doubles when the kernel is exact and both are exactly doubles, else by the
  // numbers.
  template <class Number>
  static CGAL::Comparison_result compare_with_origin_x(const Query& q, Number a, double hint)
  {
    if constexpr (!std::is_floating_point<FT>::value) {
      if (q.prepared().doubles && hint == hint) return canonical_compare_x(hint, q.prepared().ox, q.quadrant());
    }
    return q.compare_x(a(), q.ray().ox);
  }
  template <class Number>
  static CGAL::Comparison_result compare_with_origin_y(const Query& q, Number a, double hint)
  {
    if constexpr (!std::is_floating_point<FT>::value) {
      if (q.prepared().doubles && hint == hint) return canonical_compare_y(hint, q.prepared().oy, q.quadrant());
    }
    return q.compare_y(a(), q.ray().oy);
  }
  // Is the origin before the x (y) key of the vertex at pos? By the value and hint in the vertex's record;
  // its rank (a separate array) and key only for a tie.
  static bool origin_before_vertex_x(const Query& q, const Partition& p, Index pos)
  {
    using Search = internal::Chain_search<Traits>;
    const CGAL::Comparison_result c = compare_with_origin_x(q, Search::vertex_x_reader(p, pos), p.lower_x_hint(pos));
    return c == CGAL::LARGER || (c == CGAL::EQUAL && p.keys().x_key(p.lower_x(pos)).sign > 0);
  }
  static bool origin_before_vertex_y(const Query& q, const Partition& p, Index pos)
  {
    using Search = internal::Chain_search<Traits>;
    const CGAL::Comparison_result c = compare_with_origin_y(q, Search::vertex_y_reader(p, pos), p.lower_y_hint(pos));
    return c == CGAL::LARGER || (c == CGAL::EQUAL && p.keys().y_key(p.lower_y(pos)).sign > 0);
  }

  // The anchor up-left of the origin: the last column with x <= o.x and the first row with y >= o.y
  // (canonical), both of which exist for an origin in the box.
  std::pair<std::size_t, std::size_t> origin_anchor(const Query& q) const
  {
    const Grid& g = grid_;
    std::size_t c_lo = 0, c_hi = g.columns.size();  // first column with x > o.x
    while (c_lo < c_hi) {
      const std::size_t mid = c_lo + (c_hi - c_lo) / 2;
      if (compare_with_origin_x(q, line_reader(g.columns, mid), column_hint(mid)) != CGAL::LARGER) c_lo = mid + 1;
      else c_hi = mid;
    }
    std::size_t r_lo = 0, r_hi = g.rows.size();  // first row with y >= o.y
    while (r_lo < r_hi) {
      const std::size_t mid = r_lo + (r_hi - r_lo) / 2;
      if (compare_with_origin_y(q, line_reader(g.rows, mid), row_hint(mid)) == CGAL::SMALLER) r_lo = mid + 1;
      else r_hi = mid;
    }
    return {c_lo - 1, r_lo};
  }

  Grid grid_;
};

}  // namespace staircast

#endif
