// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The searches TR1's walks are made of (docs/algorithm.md, "The tracer"): which edge of a lower chain a
// ray's line crosses, into which candidates of the region below, and whether the crossing lies on the
// owner's wall. Decisions are signs of the side predicate at partition vertices, extended by the symbolic
// rule of the keys; the ranks are read only for ties.
#ifndef STAIRCAST_TRACE_INTERNAL_CHAIN_SEARCH_H
#define STAIRCAST_TRACE_INTERNAL_CHAIN_SEARCH_H

#include <staircast/partition/Staircase_partition_2.h>
#include <staircast/trace/Staircase_tracer_options.h>
#include <staircast/trace/internal/Canonical_query_2.h>
#include <staircast/trace/internal/Partition_prefetch.h>
#include <staircast/trace/internal/Tr1_tuning.h>

#include <CGAL/enum.h>

namespace staircast {
namespace internal {

// A quadrant's partition as the walks read it: the records, how a step narrows the next search, and
// whether the paper's narrowing asks for the crossed edge's pieces ahead (a structure beyond the caches).
template <class FT>
struct Searched_partition {
  Staircase_partition_2<FT> partition;
  Narrowing narrowing;
  bool pieces_ahead = false;
};

template <class Traits>
struct Chain_search {
  using FT = typename Traits::FT;
  using Partition = Staircase_partition_2<FT>;
  using Index = typename Partition::Index;
  using Rank = typename Partition::Rank;
  using Keys = typename Partition::Keys;
  using Query = Canonical_query_2<Traits>;
  static constexpr Index none = Partition::none;

  // The coordinates of the lower-chain vertex at pos, and of its edge's wall end, as callables returning
  // them (for Query::side_of_numbers: exact kernels read a number only when its hint does not decide).
  static auto vertex_x_reader(const Partition& p, Index pos)
  {
    return [&p, pos]() -> const FT& { return p.lower_x_value(pos); };
  }
  static auto vertex_y_reader(const Partition& p, Index pos)
  {
    return [&p, pos]() -> const FT& { return p.lower_y_value(pos); };
  }
  static auto wall_end_reader(const Partition& p, Index pos)
  {
    return [&p, pos]() -> const FT& { return p.lower_edge_wall_value(pos); };
  }

  // Side of the partition vertex (x rank, y rank) with the symbolic rule (docs/algorithm.md, "Symbolic
  // perturbation"): when the real side is zero, the perturbation term of smaller index decides; in the
  // canonical frame it is |dx| s_y e_{r_y} + |dy| s_x e_{r_x}, so only the signs of the keys and which
  // components of d are zero matter. Never zero: x and y symbols have different parity.
  template <class Number_x, class Number_y>
  static CGAL::Sign symbolic_side(const Query& q, const Keys& keys, Rank xr, Rank yr, Number_x xv, Number_y yv, double xh, double yh)
  {
    const CGAL::Sign s = q.side_of_numbers(xv, yv, xh, yh);
    if (s != CGAL::ZERO) return s;
    return symbolic_tie(q, keys, xr, yr);
  }
  // The side of the lower-chain vertex at pos; its ranks are read only for a tie.
  static CGAL::Sign symbolic_side_at(const Query& q, const Partition& p, Index pos)
  {
    const CGAL::Sign s = q.side_of_numbers(vertex_x_reader(p, pos), vertex_y_reader(p, pos), p.lower_x_hint(pos), p.lower_y_hint(pos));
    if (s != CGAL::ZERO) return s;
    return symbolic_tie(q, p.keys(), p.lower_x(pos), p.lower_y(pos));
  }
  static CGAL::Sign symbolic_tie(const Query& q, const Keys& keys, Rank xr, Rank yr)
  {
    const auto kx = keys.x_key(xr), ky = keys.y_key(yr);
    const bool y_term_first = ky.symbol < kx.symbol;
    const int sign = y_term_first ? (q.moves_x() ? ky.sign : kx.sign) : (q.moves_y() ? kx.sign : ky.sign);
    return sign > 0 ? CGAL::POSITIVE : CGAL::NEGATIVE;
  }

  // The El(k) edge, among the candidate positions lo..hi, that the ray's line crosses: side < 0 at w_lo and
  // > 0 at w_{hi+1} (docs/algorithm.md, "Monotone chains"); binary search, the last few candidates counted.
  // With `ask_ahead` (a structure out of the caches), every probe asks for the record the next search will
  // probe first if this probe is the crossing. A template argument, not a test: the extra branch and code
  // cost every walk of a small structure.
  template <bool ask_ahead = false>
  static Index crossing_position(const Query& q, const Searched_partition<FT>& sp, Index lo, Index hi)
  {
    const Partition& p = sp.partition;
    const auto below = [&](Index mid) { return symbolic_side_at(q, p, mid) == CGAL::NEGATIVE; };
    if (sp.narrowing == Narrowing::edge_span) {
      if constexpr (ask_ahead) {
        return count_or_search(q, p, lo, hi + 1, [&](Index mid) {
          prefetch_first_probe_below(p, mid);
          return below(mid);
        });
      } else {
        return count_or_search(q, p, lo, hi + 1, below);
      }
    }
    // With pieces, the crossed edge's pieces are the next read; their address is in the records the
    // search reads, so the pieces of every probe are requested on the way (the crossed edge is a probe or
    // the first).
    const bool pieces_ahead = ask_ahead || sp.pieces_ahead;
    if (pieces_ahead) prefetch_pieces(p, lo);
    return last_below(lo, hi + 1, [&](Index mid) {
      if (pieces_ahead) prefetch_pieces(p, mid);
      return below(mid);
    });
  }
  // last_below(first, end, below) over lower-chain positions: binary search until at most counted_run
  // candidates are left, then count them, or, when the count refuses, search on.
  template <class Below>
  static Index count_or_search(const Query& q, const Partition& p, Index first, Index end, Below below)
  {
    bisect_to(first, end, Tr1_tuning::counted_run, below);
    const Index counted = count_below(q, p, first, end);
    return counted != none ? counted : last_below(first, end, below);
  }
  // last_below(first, end, below) for the lower-chain vertices, by counting: the line crosses the chain
  // once, so the vertices w_{first+1..end-1} below it are a prefix of them, and the crossing is first plus
  // their number. The tests are independent, so their loads overlap and no branch waits on a sign (a binary
  // search mispredicts about every other probe). none when the doubles do not decide every test (a vertex
  // on or near the line, whose symbolic or exact sign the search then finds; an exact kernel's number that
  // is not a double).
  static Index count_below(const Query& q, const Partition& p, Index first, Index end)
  {
    const Index from = first + 1;
    const int negative = q.count_negative(
        static_cast<int>(end - from), [&](int i) { return p.lower_x_hint(from + i); }, [&](int i) { return p.lower_y_hint(from + i); });
    return negative < 0 ? none : first + negative;
  }
  // The last i in [first, end) with below(i), given below(first) and a monotone below: the binary search
  // every walk step is made of (over candidate positions, over Mf pieces).
  template <class Below>
  static Index last_below(Index first, Index end, Below below)
  {
    bisect_to(first, end, 1, below);
    return first;
  }
  // Binary search steps of last_below until [first, end) holds at most `run` candidates.
  template <class Below>
  static void bisect_to(Index& first, Index& end, Index run, Below below)
  {
    while (end - first > run) {
      const Index mid = first + (end - first) / 2;
      if (below(mid)) first = mid;
      else end = mid;
    }
  }

  // Through the El edge at pos into the region below it; the candidate range there: the edge's span, or
  // (mf_pieces) the range of the Mf piece that holds the crossing (the last piece whose breakpoint lies
  // before the crossing).
  static void enter_below(const Query& q, const Searched_partition<FT>& sp, Index pos, Index& k, Index& lo, Index& hi)
  {
    const Partition& p = sp.partition;
    k = p.lower_edge_below(pos);
    if (sp.narrowing == Narrowing::edge_span) {
      lo = p.lower_edge_span_first(pos);
      hi = p.lower_edge_span_last(pos);
      return;
    }
    const bool vertical = p.lower_edge_is_vertical(pos);
    const Index piece = last_below(p.lower_edge_piece_begin(pos), p.lower_edge_piece_end(pos), [&](Index mid) {
      const Index at = p.piece_vertex(mid);  // the breakpoint is a vertex of the chain below
      const CGAL::Sign s = vertical ? symbolic_side(q, p.keys(), p.lower_x(pos), p.lower_y(at), vertex_x_reader(p, pos),
                                                    vertex_y_reader(p, at), p.lower_x_hint(pos), p.lower_y_hint(at))
                                    : symbolic_side(q, p.keys(), p.lower_x(at), p.lower_y(pos), vertex_x_reader(p, at),
                                                    vertex_y_reader(p, pos), p.lower_x_hint(at), p.lower_y_hint(pos));
      return s == CGAL::NEGATIVE;
    });
    lo = p.piece_s(piece);
    hi = p.piece_t(piece);
  }

  // The candidate positions of a walk starting inside region k: every edge of El(k).
  static Index first_candidate(const Partition& p, Index k) { return p.lower_position_begin(k); }
  static Index last_candidate(const Partition& p, Index k) { return p.lower_position_end(k) - 2; }

  // Does the crossing of the El edge at pos lie on the wall part of its owner's line (the paper's step 4)?
  // On h_i: X.x <= H_i.x, i.e. H_i left of the ray; on v_i: X.y >= V_i.y, i.e. V_i right of the ray.
  static bool is_wall_crossing(const Query& q, const Partition& p, Index pos)
  {
    const bool vertical = p.lower_edge_is_vertical(pos);
    // The wall end as a point, decided by its doubles when they suffice: selects, not a branch on whether
    // the edge is vertical, which follows no pattern along a walk.
    const double wall = p.lower_edge_wall_hint(pos);
    // (Indexed: GCC turns the conditional operator on loaded values back into a branch.)
    const double xs[2] = {wall, p.lower_x_hint(pos)}, ys[2] = {p.lower_y_hint(pos), wall};
    const double hx = xs[vertical], hy = ys[vertical];
    const int below = q.count_negative(1, [&](int) { return hx; }, [&](int) { return hy; });
    if (below >= 0) return (below == 1) == vertical;  // v_i: side(V_i) < 0; h_i: side(H_i) > 0
    const Keys& keys = p.keys();
    const Rank wall_end = p.lower_edge_wall_end(pos);  // V_i.y on v_i, H_i.x on h_i
    if (vertical)
      return symbolic_side(q, keys, p.lower_x(pos), wall_end, vertex_x_reader(p, pos), wall_end_reader(p, pos), p.lower_x_hint(pos),
                           p.lower_edge_wall_hint(pos)) == CGAL::NEGATIVE;
    return symbolic_side(q, keys, wall_end, p.lower_y(pos), wall_end_reader(p, pos), vertex_y_reader(p, pos), p.lower_edge_wall_hint(pos),
                         p.lower_y_hint(pos)) == CGAL::POSITIVE;
  }
};

}  // namespace internal
}  // namespace staircast

#endif
