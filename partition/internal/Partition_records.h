// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The records the staircase partition is stored in (Staircase_partition_2) and built from
// (Staircase_partition_build): plain data, each laid out for the loop that reads it as a unit.
#ifndef STAIRCAST_PARTITION_INTERNAL_PARTITION_RECORDS_H
#define STAIRCAST_PARTITION_INTERNAL_PARTITION_RECORDS_H

#include <cstdint>
#include <type_traits>

namespace staircast {

enum class Direction : std::uint8_t { north = 0, east = 1, south = 2, west = 3 };

namespace internal {

template <class FT>
struct Partition_records {
  using Rank = std::int32_t;
  using Index = std::int32_t;

  // A walk's step reads the records of its candidates (counting them: docs/tr1.md), so a record's size is
  // cache lines per step out of the caches: 40 bytes, with the ranks and the Mf pieces (read only by ties
  // and the paper's narrowing) kept apart (docs/partition.md, "Storage"). Exact kernels keep each
  // coordinate's double hint in the record and find the number by rank: the side test then reads no number
  // object, and only a hint that does not decide (not a double, or a point near the line) costs the reads.
  using Record_number = std::conditional_t<std::is_floating_point<FT>::value, FT, double>;

  // A position of a lower chain: its vertex and the edge leaving it along the chain.
  struct Lower_position {
    Record_number x, y;         // the vertex: its coordinates (double), else their hints
    Record_number wall;         // the edge's wall end (owner >= 0)
    Index owner_and_direction;  // 2 * R_e + 1 when the edge is vertical, 2 * R_e when horizontal
    Index below;
    Index span_first, span_last;  // the edge's candidates in El(below)
  };
  // The ranks of a position's vertex and of its edge's wall end: the symbolic rule's ties, the builds.
  struct Position_ranks {
    Rank x, y, wall;
  };
  // One piece of an upper edge's division (Mf/Ms/Mt).
  struct Mf_piece {
    Index vertex;  // breakpoint: the position of a vertex of El(below); an edge's first piece: the count
    Index s, t;    // the candidate positions
  };
  // One vertex of the planar graph: its ranks, owners and neighbours from the sweep and the labels AL2's
  // chains give its edges, in one cache line: a chain step reads and writes it as a unit, and each
  // separate per-vertex array would be one more cache miss per step.
  struct Build_vertex {
    Rank x, y;
    Index h_owner, v_owner;  // the rectangle or box side whose horizontal / vertical line passes through v
    Index adjacent[4];       // N, E, S, W
    // Per edge leaving v (east: 0, north: 1), set by the chains that walk it (AL2): the region whose upper
    // chain holds it (B_e) and its index there; the region whose lower chain holds it and its index there.
    Index below[2], upper_index[2];
    Index above[2], lower_index[2];
  };
  static_assert(sizeof(Build_vertex) == 64, "one cache line per vertex");
};

}  // namespace internal
}  // namespace staircast

#endif
