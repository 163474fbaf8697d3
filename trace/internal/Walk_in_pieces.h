// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// One ray's line walked in pieces (docs/tr1.md, "Memory-access schemes"), for structures far beyond the
// caches: the same answer as the single walk of Region_walk.
//
// Out of the caches every region costs a wait for memory, and one walk cannot ask for its next region
// before it has read this one. But walks of the same line from several starts are independent: every
// anchor row the line crosses after the origin (or every anchor column, for a line that crosses more
// columns) is such a start. Its crossing S with the line is reached from the anchor next to it by the
// axis-parallel walk of point location, along the row (column) up to the first edge past S; from the
// region holding S, the walk of the line goes on as from an origin. Pieces of the line walk interleaved,
// a step each in turn, so their waits overlap. Piece i stops where it enters the region piece i + 1 started
// in: the line meets a region in one interval (it crosses each chain once, docs/algorithm.md), so from
// there on both cross the same edges and piece i's answer is piece i + 1's. The answer is the first
// piece's. No answer depends on a piece meeting its successor: one that does not is a whole walk of the
// line from its own start, and simply walks on to its own end.
#ifndef STAIRCAST_TRACE_INTERNAL_WALK_IN_PIECES_H
#define STAIRCAST_TRACE_INTERNAL_WALK_IN_PIECES_H

#include <staircast/trace/Anchor_grid_point_location_2.h>
#include <staircast/trace/internal/Partition_prefetch.h>
#include <staircast/trace/internal/Region_walk.h>
#include <staircast/trace/internal/Tr1_tuning.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>

namespace staircast {
namespace internal {

template <class Traits>
class Walk_in_pieces {
 public:
  using FT = typename Traits::FT;
  using Partition = Staircase_partition_2<FT>;
  using Index = typename Partition::Index;
  using Ray = Query_ray_2<FT>;
  using Query = Canonical_query_2<Traits>;
  using Location = Anchor_grid_point_location_2<Traits>;
  using Walk = Region_walk<Traits>;
  using Search = Chain_search<Traits>;

  // The walk of q's line from the origin's region (the origin lies in the box) to its end, in pieces that
  // start at every `every`-th anchor row (column) after the origin's.
  static Entry<FT> trace(const Query& q, const Searched_partition<FT>& sp, const Location& location, const Walk_context<Traits>& cx,
                         Origin_mode mode, std::size_t every)
  {
    const Partition& p = sp.partition;
    constexpr std::size_t slots = Tr1_tuning::pieces;
    std::array<std::optional<Line_piece>, slots> ring;
    std::size_t front = 0, count = 0;
    const auto at = [&](std::size_t i) -> Line_piece& { return *ring[(front + i) % slots]; };
    const auto drop_from = [&](std::size_t i) {
      for (std::size_t j = i; j < count; ++j) ring[(front + j) % slots].reset();
      count = i;
    };
    const Walk_start<Index> origin = location.locate(q, sp, cx, nullptr);
    {
      Line_piece& first = ring[0].emplace();
      first.w = Walk::begin(origin);
      first.start_region = first.w.region;
      count = 1;
    }
    Piece_starts lines = piece_starts(q, location.grid(), origin.column, origin.row, every);
    const auto add_pieces = [&] {
      while (count < slots && lines.more()) {
        Line_piece& piece = ring[(front + count) % slots].emplace();
        if (!start_piece(q, location, cx, lines.by_row, lines.take(), piece)) {
          ring[(front + count) % slots].reset();
          lines.stop();
          return;
        }
        ++count;
      }
    };
    add_pieces();
    for (;;) {
      for (std::size_t i = 0; i < count; ++i) {
        Line_piece& piece = at(i);
        if (piece.phase == Line_piece::merged || piece.phase == Line_piece::ended) continue;
        if (piece.phase != Line_piece::walk) {
          if (!locate_step(q, sp, location, cx, lines.by_row, piece)) {
            drop_from(i);  // S and every later start lie outside the box
            lines.stop();
          }
          continue;
        }
        if (i + 1 < count) {
          const Line_piece& next = at(i + 1);
          if (next.phase >= Line_piece::walk && piece.w.region == next.start_region) {
            piece.phase = Line_piece::merged;
            continue;
          }
        } else if (lines.more()) {
          continue;  // waits for a successor to stop at
        }
        if (Walk::cross(q, sp, cx.scene, mode, nullptr, piece.w, piece.e)) {
          piece.phase = Line_piece::ended;
          drop_from(i + 1);  // the answer lies no further than this piece's end
          lines.stop();
          continue;
        }
        Walk::enter(q, sp, piece.w);
        prefetch_search(p, piece.w.first, piece.w.last);  // used a turn later (the probes' own requests add nothing then)
      }
      while (at(0).phase == Line_piece::merged) {
        ring[front].reset();
        front = (front + 1) % slots;
        --count;
      }
      if (at(0).phase == Line_piece::ended) return at(0).e;
      add_pieces();
    }
  }

 private:
  // One piece of the line: on its way from an anchor to its start S, then walking the line.
  struct Line_piece {
    enum Phase : std::uint8_t { anchor_cell, west_record, toward_s, walk, merged, ended };
    Line_piece() = default;
    Line_piece(const Line_piece&) = delete;  // `along` refers to `along_ray`
    Line_piece& operator=(const Line_piece&) = delete;
    Phase phase = walk;
    std::size_t cell = 0;           // the anchor's cell in the grid
    Index west = Partition::none;   // its west edge
    Index start_region = 0;         // from phase walk on: the region holding S
    typename Walk::State w;         // the axis-parallel walk to S, then the walk of the line
    std::size_t along_steps = 0;
    Entry<FT> e;                    // phase ended: the wall entered (invalid: the box exit)
    std::optional<Ray> along_ray;
    std::optional<Query> along;
  };
  // Which lines start pieces: every `every`-th anchor row below the origin's, or column east of its.
  struct Piece_starts {
    bool by_row = true;
    std::ptrdiff_t next = -1, step = 0, end = 0;
    bool more() const { return step != 0 && next != end && (step > 0 ? next < end : next > end); }
    std::size_t take()
    {
      const std::size_t line = static_cast<std::size_t>(next);
      next += step;
      return line;
    }
    void stop() { step = 0; }
  };

  // (c0, r0): the origin's anchor.
  static Piece_starts piece_starts(const Query& q, const typename Location::Grid& g, std::size_t c0, std::size_t r0, std::size_t every_line)
  {
    Piece_starts lines;
    const std::size_t columns = g.columns.size(), rows = g.rows.size();
    // The axis whose lines the ray crosses more often, from rounded numbers (a choice of speed only).
    const double width = g.column_at.back() - g.column_at.front(), height = g.row_at.back() - g.row_at.front();
    const double dx = std::abs(CGAL::to_double(q.ray().dx)), dy = std::abs(CGAL::to_double(q.ray().dy));
    const double per_column = width > 0 ? dx * static_cast<double>(columns) / width : 0;
    const double per_row = height > 0 ? dy * static_cast<double>(rows) / height : 0;
    lines.by_row = q.moves_y() && (!q.moves_x() || !(per_column > per_row));  // columns only for a ray moving in x
    const std::ptrdiff_t every = static_cast<std::ptrdiff_t>(std::max<std::size_t>(1, every_line));
    // Rows before r0 lie strictly below the origin, columns after c0 strictly east of it: their crossings
    // with the line come after the origin.
    if (lines.by_row) {
      lines.next = static_cast<std::ptrdiff_t>(r0) - every;
      lines.step = -every;
      lines.end = -1;
    } else {
      lines.next = static_cast<std::ptrdiff_t>(c0) + every;
      lines.step = every;
      lines.end = static_cast<std::ptrdiff_t>(columns);
    }
    return lines;
  }
  // Starts a piece at the crossing S of the line with anchor row (column) `line`: picks the anchor on that
  // line before S (exact side tests, from a rounded guess) and asks for its cell. False when S lies outside
  // the box.
  static bool start_piece(const Query& q, const Location& location, const Walk_context<Traits>& cx, bool by_row, std::size_t line,
                          Line_piece& piece)
  {
    const typename Location::Grid& g = location.grid();
    const std::size_t columns = g.columns.size(), rows = g.rows.size();
    const Ray& r = q.ray();
    const bool fx = q.quadrant().flip_x(), fy = q.quadrant().flip_y();
    const double ox = Location::canonical_double(r.ox, fx), oy = Location::canonical_double(r.oy, fy);
    const double dx = std::abs(CGAL::to_double(r.dx)), dy = -std::abs(CGAL::to_double(r.dy));
    std::size_t c = line, rr = line;
    if (by_row) {
      // The last column whose anchor lies on or before S (west: side not positive).
      const auto after_s = [&](std::size_t i) {
        return q.side(g.columns[i], g.rows[line], location.column_hint(i), location.row_hint(line)) == CGAL::POSITIVE;
      };
      const double x = ox + (g.row_at[line] - oy) * (dx / dy);
      c = static_cast<std::size_t>(std::upper_bound(g.column_at.begin(), g.column_at.end(), x) - g.column_at.begin());
      c = std::min(columns - 1, c == 0 ? 0 : c - 1);
      while (c + 1 < columns && !after_s(c + 1)) ++c;
      while (c > 0 && after_s(c)) --c;
      if (after_s(c)) return false;
    } else {
      // The first row whose anchor lies on or above S (north: side not negative).
      const auto below_s = [&](std::size_t i) {
        return q.side(g.columns[line], g.rows[i], location.column_hint(line), location.row_hint(i)) == CGAL::NEGATIVE;
      };
      const double y = oy + (g.column_at[line] - ox) * (dy / dx);
      rr = static_cast<std::size_t>(std::lower_bound(g.row_at.begin(), g.row_at.end(), y) - g.row_at.begin());
      rr = std::min(rows - 1, rr);
      while (rr > 0 && !below_s(rr - 1)) --rr;
      while (rr + 1 < rows && below_s(rr)) ++rr;
      if (below_s(rr)) return false;
    }
    piece.cell = rr * columns + c;
    piece.along_ray.emplace(by_row ? cx.canonical_east(q.quadrant(), g.columns[c], g.rows[rr]) : cx.canonical_south(q.quadrant(), g.columns[c], g.rows[rr]));
    piece.along.emplace(cx.query(*piece.along_ray, q.quadrant()));
    piece.w.past_origin = true;
    piece.phase = Line_piece::anchor_cell;
    prefetch(&g.west_edge[piece.cell]);
    return true;
  }
  // Is the edge the axis-parallel walk to S crossed at pos past S? Along a row: its vertical edge (x key,
  // row) lies east of the line (the row is a plain value: a tie falls to the x key's sign, the ray moving
  // in y); along a column: its horizontal edge (column, y key) lies south of it. On a tie the line passes
  // through the edge at S, so both regions the edge separates meet the line there, and a piece may start in
  // either: from the earlier one it crosses that edge first (tested: flipping the tie's rule changes no
  // answer of the suite; starting one anchor too far does).
  static bool past_s(const Query& q, const Partition& p, const Location& location, bool by_row, const Line_piece& piece, Index pos)
  {
    const typename Location::Grid& g = location.grid();
    const std::size_t columns = g.columns.size();
    if (by_row) {
      const std::size_t rr = piece.cell / columns;
      const CGAL::Sign s = q.side_of_numbers(Search::vertex_x_reader(p, pos), Location::line_reader(g.rows, rr), p.lower_x_hint(pos),
                                             location.row_hint(rr));
      if (s != CGAL::ZERO) return s == CGAL::POSITIVE;
      return p.keys().x_key(p.lower_x(pos)).sign > 0;
    }
    const std::size_t c = piece.cell % columns;
    const CGAL::Sign s = q.side_of_numbers(Location::line_reader(g.columns, c), Search::vertex_y_reader(p, pos), location.column_hint(c),
                                           p.lower_y_hint(pos));
    if (s != CGAL::ZERO) return s == CGAL::NEGATIVE;
    return p.keys().y_key(p.lower_y(pos)).sign < 0;
  }
  // One step of a piece still on its way to S; false when S turns out to lie outside the box.
  static bool locate_step(const Query& q, const Searched_partition<FT>& sp, const Location& location, const Walk_context<Traits>& cx, bool by_row,
                          Line_piece& piece)
  {
    const Partition& p = sp.partition;
    typename Walk::State& w = piece.w;
    switch (piece.phase) {
      case Line_piece::anchor_cell:
        piece.west = location.grid().west_edge[piece.cell];
        if (piece.west == Partition::none) {  // region 0
          w.region = 0;
          w.first = Search::first_candidate(p, 0);
          w.last = Search::last_candidate(p, 0);
          prefetch_search(p, w.first, w.last);
          piece.phase = Line_piece::toward_s;
        } else {
          prefetch_records(p, static_cast<std::size_t>(piece.west), static_cast<std::size_t>(piece.west));
          piece.phase = Line_piece::west_record;
        }
        return true;
      case Line_piece::west_record:
        enter_west_edge(sp, cx, by_row, piece);
        prefetch_search(p, w.first, w.last);
        piece.phase = Line_piece::toward_s;
        return true;
      default: {
        if (piece.along_steps++ > p.region_count()) return false;  // only a rounded predicate gets here
        const Index pos = Search::crossing_position(*piece.along, sp, w.first, w.last);
        if (past_s(q, p, location, by_row, piece, pos)) {
          piece.start_region = w.region;
          piece.phase = Line_piece::walk;
          return true;
        }
        if (p.lower_edge_owner(pos) < 0) return false;  // the box side lies before S
        Search::enter_below(*piece.along, sp, pos, w.region, w.first, w.last);
        prefetch_search(p, w.first, w.last);
        return true;
      }
    }
  }
  // Into the anchor's region through its west edge, with the eastward ray's candidates (for mf_pieces, the
  // piece that holds the eastward ray's crossing: found with that ray, as point location does).
  static void enter_west_edge(const Searched_partition<FT>& sp, const Walk_context<Traits>& cx, bool by_row, Line_piece& piece)
  {
    typename Walk::State& w = piece.w;
    if (sp.narrowing == Narrowing::edge_span || by_row) {  // the span needs no ray; along a row, `along` is the eastward ray
      Search::enter_below(*piece.along, sp, piece.west, w.region, w.first, w.last);
      return;
    }
    const Quadrant_2 quadrant = piece.along->quadrant();
    const Ray east = cx.canonical_east(quadrant, piece.along_ray->ox, piece.along_ray->oy);
    const Query qe = cx.query(east, quadrant);
    Search::enter_below(qe, sp, piece.west, w.region, w.first, w.last);
  }
};

}  // namespace internal
}  // namespace staircast

#endif
