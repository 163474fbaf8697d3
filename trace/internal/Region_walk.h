// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// TR1's walk (the paper's steps 3 to 6; docs/algorithm.md, "The tracer"): from the region holding the
// origin, one region per step, each step split in two halves so that a batch can interleave the walks of
// several rays (Interleaved_lanes) and one ray's line can be walked in pieces (Walk_in_pieces) with exactly
// the steps of a single walk. cross: the crossed edge of El(k) and the wall test; enter: into the region
// below that edge, with its candidates.
#ifndef STAIRCAST_TRACE_INTERNAL_REGION_WALK_H
#define STAIRCAST_TRACE_INTERNAL_REGION_WALK_H

#include <staircast/kernel/Ray_hit_2.h>
#include <staircast/kernel/Scene_2.h>
#include <staircast/trace/Ray_tracer_concept.h>
#include <staircast/trace/Staircase_tracer_options.h>
#include <staircast/trace/internal/Chain_search.h>

namespace staircast {
namespace internal {

// What every walk reads besides the partition: the kernel's traits, the scene (the owners' rectangles) and
// the unit numbers of the axis-parallel rays that point location walks, made once (a lazy-exact number
// allocates a node for every FT(1)).
template <class Traits>
struct Walk_context {
  using FT = typename Traits::FT;
  using Ray = Query_ray_2<FT>;
  using Query = Canonical_query_2<Traits>;

  Walk_context(const Traits& t, const Scene_2<FT>& s) : traits(t), scene(s) {}

  // A query of `ray` in quadrant q's frame, its side tests filtered for the scene box. The ray must outlive
  // the query.
  Query query(const Ray& ray, Quadrant_2 q) const { return Query(traits, ray, q, &scene.box()); }
  // Axis-parallel rays of quadrant q (in original coordinates): canonical +x and canonical -y.
  Ray canonical_east(Quadrant_2 q, const FT& x, const FT& y) const { return Ray(x, y, q.flip_x() ? minus_one : one, zero); }
  Ray canonical_south(Quadrant_2 q, const FT& x, const FT& y) const { return Ray(x, y, zero, q.flip_y() ? one : minus_one); }

  const Traits& traits;
  const Scene_2<FT>& scene;
  const FT zero = FT(0), one = FT(1), minus_one = FT(-1);
};

// Where a walk starts: the region, the candidates of its lower chain that hold the ray's exit, and whether
// the walk is already past the origin (the line walk starts before it). The anchor grid also names the
// anchor it started from.
template <class Index>
struct Walk_start {
  Index region = 0, first = 0, last = 0;
  bool past_origin = true;
  std::size_t column = 0, row = 0;
};

template <class Traits>
struct Region_walk {
  using FT = typename Traits::FT;
  using Partition = Staircase_partition_2<FT>;
  using Index = typename Partition::Index;
  using Query = Canonical_query_2<Traits>;
  using Search = Chain_search<Traits>;

  // One walk in progress.
  struct State {
    Index region = 0, first = 0, last = 0;  // the current region and its candidate positions
    bool past_origin = true;                // the line walk starts before the origin
    std::size_t steps = 0;
    Index crossed = 0;                      // the edge crossed last
  };
  static State begin(const Walk_start<Index>& s) { return State{s.region, s.first, s.last, s.past_origin, 0, 0}; }

  // The first half of a step: the crossed edge of the region's chain and the wall test. True when the walk
  // has ended, with the wall entered in `e` (invalid: the ray leaves the box). A wall whose owner `skip`
  // names (skip(owner) true) is crossed like an edge that is no wall: the partition covers the inside of
  // every rectangle, so the walk goes on through it.
  template <bool ask_ahead = false, class Skip = No_skip>
  static bool cross(const Query& q, const Searched_partition<FT>& sp, const Scene_2<FT>& scene, Origin_mode mode, Trace_statistics* stats,
                    State& w, Entry<FT>& e, const Skip& skip = Skip())
  {
    const Partition& p = sp.partition;
    if (w.steps++ >= p.region_count() + 2) {  // a ray visits each region at most once; only an inconsistent (rounded) predicate gets here
      e = Entry<FT>();
      return true;
    }
    const Index pos = Search::template crossing_position<ask_ahead>(q, sp, w.first, w.last);
    if (stats) {
      (w.past_origin ? stats->traversal_regions : stats->location_regions) += 1;
      if (w.past_origin) {
        stats->candidate_edges += static_cast<std::size_t>(w.last - w.first + 1);
        stats->chain_edges += static_cast<std::size_t>(Search::last_candidate(p, w.region) - Search::first_candidate(p, w.region) + 1);
      }
    }
    if (!w.past_origin && origin_before(q, p, pos)) w.past_origin = true;
    const Index owner = p.lower_edge_owner(pos);
    if (owner < 0) {  // the box boundary: the ray exits
      e = Entry<FT>();
      return true;
    }
    if (w.past_origin && Search::is_wall_crossing(q, p, pos) &&
        !(mode == Origin_mode::exclude_origin && q.origin_in(scene.rectangle(static_cast<std::size_t>(owner)))) &&
        !skip(static_cast<std::size_t>(owner))) {
      e = wall_entry(q, p, scene, pos, owner);
      return true;
    }
    w.crossed = pos;
    return false;
  }
  // The second half: into the region below the crossed edge.
  static void enter(const Query& q, const Searched_partition<FT>& sp, State& w)
  {
    Search::enter_below(q, sp, w.crossed, w.region, w.first, w.last);
  }
  // A whole walk, step after step; after_enter(w) runs after each region entered (a scheme's requests).
  template <bool ask_ahead, class After_enter, class Skip = No_skip>
  static Entry<FT> to_end(const Query& q, const Searched_partition<FT>& sp, const Scene_2<FT>& scene, Origin_mode mode,
                          Trace_statistics* stats, State& w, After_enter after_enter, const Skip& skip = Skip())
  {
    Entry<FT> e;
    while (!cross<ask_ahead>(q, sp, scene, mode, stats, w, e, skip)) {
      enter(q, sp, w);
      after_enter(w);
    }
    return e;
  }

 private:
  // Is the origin before the crossing of the El edge at pos (the line walk: has the walk passed the origin)?
  static bool origin_before(const Query& q, const Partition& p, Index pos)
  {
    const auto& r = q.ray();
    const auto& keys = p.keys();
    if (p.lower_edge_is_vertical(pos)) {  // r.ox before the x key of the vertex, in the canonical order
      const auto key = keys.x_key(p.lower_x(pos));
      const CGAL::Comparison_result c = q.compare_x(r.ox, *key.value);
      return c == CGAL::SMALLER || (c == CGAL::EQUAL && key.sign > 0);
    }
    const auto key = keys.y_key(p.lower_y(pos));  // r.oy not before the y key
    const CGAL::Comparison_result c = q.compare_y(r.oy, *key.value);
    return !(c == CGAL::SMALLER || (c == CGAL::EQUAL && key.sign > 0));
  }

  static Entry<FT> wall_entry(const Query& q, const Partition& p, const Scene_2<FT>& scene, Index pos, Index owner)
  {
    const Rectangle_2<FT>& r = scene.rectangle(static_cast<std::size_t>(owner));
    Entry<FT> e;
    e.rect = &r;
    e.index = static_cast<std::size_t>(owner);
    e.vertical = p.lower_edge_is_vertical(pos);
    e.coordinate = e.vertical ? &q.near_x(r) : &q.near_y(r);
    e.at_near_corner = q.side(q.near_x(r), q.near_y(r)) == CGAL::ZERO;
    return e;
  }
};

}  // namespace internal
}  // namespace staircast

#endif
