// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Line_walk_point_location_2: point location by walking the ray's own line from where it enters the box
// (region 0), reporting only once the walk has passed the origin; a model of StaircasePointLocation_2
// (docs/concepts/StaircasePointLocation_2.md). No structure of its own; about twice the regions of the
// anchor grid per ray (O(sqrt n) before the origin).
#ifndef STAIRCAST_TRACE_LINE_WALK_POINT_LOCATION_2_H
#define STAIRCAST_TRACE_LINE_WALK_POINT_LOCATION_2_H

#include <staircast/trace/internal/Region_walk.h>
#include <staircast/trace/internal/Tr1_tuning.h>

namespace staircast {

template <class Traits_>
class Line_walk_point_location_2 {
 public:
  using Traits = Traits_;
  using FT = typename Traits::FT;
  using Partition = Staircase_partition_2<FT>;
  using Index = typename Partition::Index;
  using Start = internal::Walk_start<Index>;
  static constexpr bool has_anchor_grid = false;

  Line_walk_point_location_2() = default;
  Line_walk_point_location_2(const Partition&, std::size_t, const internal::Tr1_tuning&) {}

  std::size_t bytes() const { return 0; }

  // Region 0, whose chain the line crosses first, before the origin.
  Start locate(const internal::Canonical_query_2<Traits>&, const internal::Searched_partition<FT>& sp, const internal::Walk_context<Traits>&,
               Trace_statistics*) const
  {
    using Search = internal::Chain_search<Traits>;
    return Start{0, Search::first_candidate(sp.partition, 0), Search::last_candidate(sp.partition, 0), false};
  }
};

}  // namespace staircast

#endif
