// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The walks of several rays interleaved step by step (docs/tr1.md, "Memory-access schemes"), for batches
// on structures beyond the caches: each step reads memory at a random place (the candidates' records; with
// mf_pieces, in a half-step of its own, the crossed edge's pieces), which the same lane's step before,
// `lanes` steps earlier, has asked for; walks of different rays are independent. The answers are those of
// single walks: the same steps in another order.
#ifndef STAIRCAST_TRACE_INTERNAL_INTERLEAVED_LANES_H
#define STAIRCAST_TRACE_INTERNAL_INTERLEAVED_LANES_H

#include <staircast/trace/internal/Partition_prefetch.h>
#include <staircast/trace/internal/Region_walk.h>
#include <staircast/trace/internal/Tr1_tuning.h>

#include <array>
#include <optional>
#include <vector>

namespace staircast {
namespace internal {

// One ray's walk in a lane. Structure is the ray's quadrant structure (a Searched_partition).
template <class Traits, class Structure>
struct Lane {
  using FT = typename Traits::FT;
  Lane(std::size_t i_, const Canonical_query_2<Traits>& q_, const Entry<FT>& exit_, const Structure& st_,
       const typename Region_walk<Traits>::State& w_)
      : i(i_), q(q_), exit(exit_), st(&st_), w(w_)
  {
  }
  std::size_t i;
  Canonical_query_2<Traits> q;
  Entry<FT> exit;
  const Structure* st;
  typename Region_walk<Traits>::State w;
  bool entering = false;  // the next half-step enters the region below w.crossed
};

// Answers rays [begin, end) into `out`. fill_lane(i, lane) either answers ray i at once (a miss, an origin
// in a rectangle: it writes out[i] and returns false) or places its walk in the lane (returns true).
template <class Traits, class Structure, class Fill_lane>
void trace_interleaved(std::size_t begin, std::size_t end, const Scene_2<typename Traits::FT>& scene, Origin_mode mode,
                       std::vector<Ray_hit_2<typename Traits::FT>>& out, Fill_lane fill_lane)
{
  using Walk = Region_walk<Traits>;
  using Slot = std::optional<Lane<Traits, Structure>>;
  std::array<Slot, Tr1_tuning::lanes> lanes;
  std::size_t next = begin;
  const auto fill = [&](Slot& l) {
    l.reset();
    while (next < end)
      if (fill_lane(next++, l)) return;
  };
  for (Slot& l : lanes) fill(l);
  for (bool any = true; any;) {
    any = false;
    for (Slot& l : lanes) {
      if (!l) continue;
      any = true;
      const auto& p = l->st->partition;
      if (l->entering) {
        Walk::enter(l->q, *l->st, l->w);
        prefetch_search(p, l->w.first, l->w.last);
        l->entering = false;
        continue;
      }
      Entry<typename Traits::FT> e;
      if (!Walk::cross(l->q, *l->st, scene, mode, nullptr, l->w, e)) {
        if (l->st->narrowing == Narrowing::edge_span) {  // the crossed record holds the next range: on at once
          Walk::enter(l->q, *l->st, l->w);
          prefetch_search(p, l->w.first, l->w.last);
        } else {
          prefetch_pieces(p, l->w.crossed);
          l->entering = true;
        }
        continue;
      }
      out[l->i] = l->q.make_hit(e.valid() ? e : l->exit);
      fill(l);
    }
  }
}

}  // namespace internal
}  // namespace staircast

#endif
