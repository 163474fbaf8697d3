// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Staircase_partition_2: the space partition of Taguchi & Iijima (1986) for one direction quadrant, in its
// canonical (x+, y-) frame (docs/partition.md; docs/algorithm.md sections 4 to 7, 10, 11).
//   AL1     one sweep over the rectangles by near x rank, O(n log n + n1)
//   graph   vertices (x rank, y rank) with N/E/S/W neighbours, linked while the sweep runs
//   AL2     the regions as staircase polygons: upper chain Eu(k), lower chain El(k); per edge the region
//           below/right (B_e), the region above/left and the owner R_e, O(m_e)
//   Mf      per upper edge, the breakpoints where the candidate range [s, t] of El changes, O(m_e)
// All decisions compare integer ranks of symbolic keys (Symbolic_keys_2): exact for every kernel.
#ifndef STAIRCAST_PARTITION_STAIRCASE_PARTITION_2_H
#define STAIRCAST_PARTITION_STAIRCASE_PARTITION_2_H

#include <staircast/partition/Symbolic_keys_2.h>
#include <staircast/kernel/internal/Checks.h>
#include <staircast/kernel/internal/Large_array.h>
#include <staircast/partition/internal/Partition_records.h>

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <stdexcept>
#include <string>
#include <vector>

namespace staircast {

// The build found its own structure inconsistent (possible only with a broken comparison, never with a
// total order of keys); raised instead of returning garbage.
class Partition_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Partition_counters {
  std::size_t n = 0;       // rectangles
  std::size_t n1 = 0;      // crossings of a top side with a left side (AL1 step 2)
  std::size_t n2 = 0;      // drops that land in free space (AL1 step 4, type D)
  std::size_t chains = 0;  // drops that reach the bottom side
  std::size_t m_p = 0, m_e = 0, m_b = 0;  // vertices, edges, bounded regions
  double mean_candidate_range = 0;        // mean of t - s + 1 over all Mf pieces

  std::size_t formula_m_p() const { return 3 * n + n1 - n2 + 4; }
  std::size_t formula_m_e() const { return 4 * n + 2 * n1 - 2 * n2 + 4; }
  std::size_t formula_m_b() const { return n + n1 - n2 + 1; }
};

// Wall-clock seconds of the build's phases (benchmarks report the split).
struct Partition_timings {
  double sweep = 0;          // AL1 and the graph
  double chains = 0;         // AL2: walking the chains and laying them out
  double chains_walk = 0, chains_layout = 0;
  double division = 0;       // Mf/Ms/Mt
};

// Build options. The planar graph (vertex adjacency, upper chains, per-edge region records) is needed to
// build the partition and to validate it, not to trace rays; it is freed after the build unless kept.
struct Partition_options {
  bool keep_graph = false;  // keep vertices, adjacency, Eu(k), B_e and the above/below records (validation)
  // Keep the Mf pieces (the paper's step 5). A tracer that narrows by the edge spans alone (each edge's
  // pieces merged into one candidate range, kept in its position record) does not read them.
  bool keep_pieces = true;
};

namespace internal {
template <class FT>
class Staircase_partition_build;  // partition/internal/Partition_build.h
}  // namespace internal

template <class FT_>
class Staircase_partition_2 {
 public:
  using FT = FT_;
  using Rank = std::int32_t;
  using Index = std::int32_t;
  using Keys = Symbolic_keys_2<FT>;
  static constexpr Index none = -1;
  // Owners of edges on the box sides (rectangles own their lines with their index >= 0).
  static constexpr Index box_bottom = -2, box_right = -3, box_left = -4, box_top = -5;

  // Builds the partition of `scene` for `quadrant`. O(n log n + n1) for the keys and AL1, O(m_e) for AL2
  // and Mf. The partition copies what it needs; the scene need not outlive it.
  Staircase_partition_2(const Scene_2<FT>& scene, Quadrant_2 quadrant, Partition_options options = Partition_options())
      : keys_(scene, quadrant)
  {
    build(scene, options);
  }
  // The same, with the keys derived from those of another quadrant of the same scene (no sorting).
  Staircase_partition_2(const Scene_2<FT>& scene, const Keys& reference_keys, Quadrant_2 quadrant,
                        Partition_options options = Partition_options())
      : keys_(reference_keys, quadrant)
  {
    build(scene, options);
  }

 private:
  void build(const Scene_2<FT>& scene, Partition_options options)
  {
    counters_.n = scene.size();
    internal::Staircase_partition_build<FT>(*this, options.keep_graph);
    if (!options.keep_graph) free_graph();
    if (!options.keep_pieces) free_pieces();
    // No-ops when the reservations were exact (they are, by the counts of the paper's section 5).
    positions_.shrink_to_fit();
    lower_offset_.shrink_to_fit();
  }

 public:

  const Keys& keys() const { return keys_; }
  Quadrant_2 quadrant() const { return keys_.quadrant(); }
  const Partition_counters& counters() const { return counters_; }
  const Partition_timings& timings() const { return timings_; }

  // ================= the traversal structure (always present) =================
  // Region k's lower chain El(k) is the run of positions [lower_position_begin(k), lower_position_end(k));
  // the edge from position j to j+1 carries its records at position j. What a walk reads of a position is
  // one record (the vertex's coordinates, the edge's direction, links, owner and wall end): a tracer
  // crossing a region reads it together, and each separate array would be one more cache miss per region.
  // The ranks (ties of the symbolic rule) and the Mf pieces' first index are kept apart.
  Index lower_position_begin(Index k) const { return lower_offset_[static_cast<std::size_t>(k)]; }
  Index lower_position_end(Index k) const { return lower_offset_[static_cast<std::size_t>(k) + 1]; }
  Rank lower_x(Index pos) const { return ranks_[static_cast<std::size_t>(pos)].x; }
  Rank lower_y(Index pos) const { return ranks_[static_cast<std::size_t>(pos)].y; }
  // The coordinates of the vertex at pos (its keys' values): in the record for double, else found by rank
  // in the key tables (two more reads: exact kernels read a number only when its hint does not decide).
  const FT& lower_x_value(Index pos) const
  {
    if constexpr (std::is_floating_point<FT>::value) return position(pos).x;
    else return keys_.x_value(lower_x(pos));
  }
  const FT& lower_y_value(Index pos) const
  {
    if constexpr (std::is_floating_point<FT>::value) return position(pos).y;
    else return keys_.y_value(lower_y(pos));
  }
  // The same as doubles when they are exactly doubles, else NaN (exact kernels: Keys::hint_of).
  double lower_x_hint(Index pos) const { return position(pos).x; }
  double lower_y_hint(Index pos) const { return position(pos).y; }
  // Whether the El edge at pos is vertical (the ranks of its ends: lower_x(pos) == lower_x(pos + 1)), from
  // the record itself.
  bool lower_edge_is_vertical(Index pos) const { return (position(pos).owner_and_direction & 1) != 0; }
  // B_e of the El edge at pos: the region it leads into (none: the box boundary).
  Index lower_edge_below(Index pos) const { return position(pos).below; }
  // R_e: the rectangle whose line contains the edge, or a box side (< 0).
  Index lower_edge_owner(Index pos) const
  {
    const Index packed = position(pos).owner_and_direction;
    return (packed - (packed & 1)) / 2;  // exact for the negative box sides too
  }
  // The owner's wall end on the edge's line: H_i.x on a horizontal edge of h_i, V_i.y on a vertical edge of
  // v_i (the wall test compares the crossing with it): its rank, its value and the value's double hint.
  Rank lower_edge_wall_end(Index pos) const { return ranks_[static_cast<std::size_t>(pos)].wall; }
  const FT& lower_edge_wall_value(Index pos) const
  {
    if constexpr (std::is_floating_point<FT>::value) {
      return position(pos).wall;
    } else {
      const Rank r = lower_edge_wall_end(pos);
      return lower_edge_is_vertical(pos) ? keys_.y_value(r) : keys_.x_value(r);
    }
  }
  double lower_edge_wall_hint(Index pos) const { return position(pos).wall; }
  // Its span: the candidate positions El(B_e)[first..last] of all its Mf pieces together, i.e. from the
  // s of its first piece to the t of its last (both bounds are monotone along the edge). A ray entering B_e
  // through the edge leaves it through one of them (none: no region below). Always present.
  Index lower_edge_span_first(Index pos) const { return position(pos).span_first; }
  Index lower_edge_span_last(Index pos) const { return position(pos).span_last; }
  // Its Mf pieces (as an upper edge of the region below); only with Partition_options::keep_pieces.
  Index lower_edge_piece_begin(Index pos) const { return piece_begin_[static_cast<std::size_t>(pos)]; }
  Index lower_edge_piece_end(Index pos) const
  {
    const Index first = lower_edge_piece_begin(pos);
    return first + pieces_[static_cast<std::size_t>(first)].vertex;  // the first piece holds the count
  }
  bool has_pieces() const { return !pieces_.empty(); }
  // Memory of the traversal structure (what a tracer keeps), and of the graph if kept.
  std::size_t bytes() const
  {
    return keys_.bytes() + capacity_bytes(lower_offset_, positions_, ranks_, pieces_, piece_begin_);
  }
  std::size_t graph_bytes() const { return capacity_bytes(vertices_, p_vertex_, upper_, lower_, upper_offset_); }
  bool has_graph() const { return has_graph_; }

  // ================= the planar graph (only with Partition_options::keep_graph) =================
  // ---- vertices ----
  std::size_t vertex_count() const { return vertices_.size(); }
  Rank vertex_x(Index v) const { return vertex(v).x; }
  Rank vertex_y(Index v) const { return vertex(v).y; }
  Index neighbor(Index v, Direction d) const { return vertex(v).adjacent[static_cast<std::size_t>(d)]; }
  // The rectangle (or box side) whose horizontal / vertical line passes through v.
  Index horizontal_owner(Index v) const { return vertex(v).h_owner; }
  Index vertical_owner(Index v) const { return vertex(v).v_owner; }
  Index corner_o1() const { return 0; }  // canonical bottom-left box corner, the start of region 0
  Index corner_o2() const { return 1; }  // bottom-right
  // P_i, the canonical top-left corner of rectangle i.
  Index top_left_vertex(std::size_t i) const { return p_vertex_[i]; }

  // ---- edges: the edge leaving v eastwards has id 2v, northwards 2v+1 ----
  static Index edge_id(Index v, Direction d) { return 2 * v + (d == Direction::north ? 1 : 0); }
  static Index edge_source(Index e) { return e / 2; }
  static bool edge_is_vertical(Index e) { return (e & 1) != 0; }
  bool edge_exists(Index e) const
  {
    return neighbor(edge_source(e), edge_is_vertical(e) ? Direction::north : Direction::east) != none;
  }
  Index edge_target(Index e) const { return neighbor(edge_source(e), edge_is_vertical(e) ? Direction::north : Direction::east); }
  // The edge between two consecutive chain vertices u -> w (w north or east of u).
  Index edge_between(Index u, Index w) const { return edge_id(u, vertex_x(u) == vertex_x(w) ? Direction::north : Direction::east); }
  Index edge_owner(Index e) const
  {
    return edge_is_vertical(e) ? vertical_owner(edge_source(e)) : horizontal_owner(edge_source(e));
  }
  // B_e: the region right of / below e (e in its upper chain), or none outside the box.
  Index region_below(Index e) const { return vertex(edge_source(e)).below[e & 1]; }
  // The region left of / above e (e in its lower chain), or none outside the box.
  Index region_above(Index e) const
  {
    const Index pos = position_of_edge(e);
    if (pos == none) return none;
    return static_cast<Index>(std::upper_bound(lower_offset_.begin(), lower_offset_.end(), pos) - lower_offset_.begin()) - 1;
  }

  // ---- regions ----
  std::size_t region_count() const { return lower_offset_.size() - 1; }
  // Vertex ids of Eu(k) / El(k), from the start vertex to the end vertex.
  const Index* upper_begin(Index k) const { return upper_.data() + upper_offset_[static_cast<std::size_t>(k)]; }
  const Index* upper_end(Index k) const { return upper_.data() + upper_offset_[static_cast<std::size_t>(k) + 1]; }
  const Index* lower_begin(Index k) const { return lower_.data() + lower_offset_[static_cast<std::size_t>(k)]; }
  const Index* lower_end(Index k) const { return lower_.data() + lower_offset_[static_cast<std::size_t>(k) + 1]; }
  // The position in the traversal structure of a graph edge (each edge is in at most one lower chain; the
  // box's top and left sides are in none).
  Index position_of_edge(Index e) const
  {
    const Build_vertex& bv = vertex(edge_source(e));
    const Index k = bv.above[e & 1];
    return k == none ? none : lower_offset_[static_cast<std::size_t>(k)] + bv.lower_index[e & 1];
  }

  // ---- Mf / Ms / Mt: pieces of an upper edge; piece p covers Q from breakpoint(p) (exclusive, p > 0) to
  //      breakpoint(p + 1); candidate edges El(B_e)[s..t], as positions (absolute, not offsets in the
  //      chain: the tracer goes from a piece to the candidates without looking up the region) ----
  // An edge in no lower chain (the box's top and left sides) has none, and so has every edge of a
  // partition built without Partition_options::keep_pieces.
  Index piece_begin(Index e) const
  {
    const Index pos = position_of_edge(e);
    return pos == none || !has_pieces() ? 0 : lower_edge_piece_begin(pos);
  }
  Index piece_end(Index e) const
  {
    const Index pos = position_of_edge(e);
    return pos == none || !has_pieces() ? 0 : lower_edge_piece_end(pos);
  }
  // The breakpoint of piece p (p > first) is a vertex of El(B_e), here its position; its x (horizontal e)
  // or y (vertical e) is the breakpoint: no copy, and the tracer reads it from the chain it is about to
  // search anyway. The first piece of an edge has no breakpoint: there the field holds the edge's count
  // of pieces.
  Index piece_vertex(Index p) const { return pieces_[static_cast<std::size_t>(p)].vertex; }
  Index piece_s(Index p) const { return pieces_[static_cast<std::size_t>(p)].s; }
  Index piece_t(Index p) const { return pieces_[static_cast<std::size_t>(p)].t; }
  // The breakpoint's rank, given the edge's position (graph-free; for tests and tools).
  Rank piece_breakpoint(Index p, Index edge_pos) const
  {
    const Index at = piece_vertex(p);
    return lower_edge_is_vertical(edge_pos) ? lower_y(at) : lower_x(at);
  }


  // ================= the records as arrays (for readers that ask for memory ahead) =================
  using Records = internal::Partition_records<FT>;
  using Lower_position = typename Records::Lower_position;
  using Mf_piece = typename Records::Mf_piece;
  const Lower_position* lower_records() const { return positions_.data(); }
  std::size_t lower_record_count() const { return positions_.size(); }  // the positions and a sentinel
  const Index* first_piece_indices() const { return piece_begin_.data(); }  // empty without pieces
  const Mf_piece* mf_pieces() const { return pieces_.data(); }
  std::size_t mf_piece_count() const { return pieces_.size(); }

 private:
  friend class internal::Staircase_partition_build<FT>;
  using Position_ranks = typename Records::Position_ranks;
  using Build_vertex = typename Records::Build_vertex;

  const Build_vertex& vertex(Index v) const { return vertices_[static_cast<std::size_t>(v)]; }
  // Every index formed lies in the array (forming another is undefined, even for an address only handed
  // to a prefetch).
  const Lower_position& position(Index pos) const
  {
    STAIRCAST_CHECK(pos >= 0 && static_cast<std::size_t>(pos) < positions_.size());
    return positions_[static_cast<std::size_t>(pos)];
  }

  void free_graph()
  {
    decltype(vertices_)().swap(vertices_);
    for (auto* v : {&p_vertex_, &upper_, &lower_, &upper_offset_}) std::remove_reference_t<decltype(*v)>().swap(*v);
    has_graph_ = false;
  }
  void free_pieces()
  {
    decltype(pieces_)().swap(pieces_);
    decltype(piece_begin_)().swap(piece_begin_);
  }
  template <class... V>
  static std::size_t capacity_bytes(const V&... v)
  {
    return ((v.capacity() * sizeof(typename V::value_type)) + ... + 0);
  }

  Keys keys_;
  Partition_counters counters_;
  Partition_timings timings_;
  bool has_graph_ = true;
  // The planar graph (freed after the build unless kept).
  internal::Large_vector<Build_vertex> vertices_;
  internal::Large_vector<Index> p_vertex_;
  internal::Large_vector<Index> upper_, lower_, upper_offset_;  // Eu(k) / El(k) as vertex ids
  // The traversal structure.
  internal::Large_vector<Index> lower_offset_;
  internal::Large_vector<Lower_position> positions_;  // one per position, plus a sentinel
  internal::Large_vector<Position_ranks> ranks_;       // the same
  internal::Large_vector<Index> piece_begin_;          // the same, while the pieces are kept (first piece)
  internal::Large_vector<Mf_piece> pieces_;
};

}  // namespace staircast

#include <staircast/partition/internal/Partition_build.h>

#endif
