// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Staircase_partition_2: the space partition of Taguchi & Iijima (1986) for one direction quadrant, in its
// canonical (x+, y-) frame (docs/partition.md; ALGORITHM.md sections 4 to 7, 10, 11).
//   AL1     one sweep over the rectangles by near x rank, O(n log n + n1)
//   graph   vertices (x rank, y rank) with N/E/S/W neighbours, linked while the sweep runs
//   AL2     the regions as staircase polygons: upper chain Eu(k), lower chain El(k); per edge the region
//           below/right (B_e), the region above/left and the owner R_e, O(m_e)
//   Mf      per upper edge, the breakpoints where the candidate range [s, t] of El changes, O(m_e)
// All decisions compare integer ranks of symbolic keys (Symbolic_keys_2): exact for every kernel.
#ifndef STAIRCAST_PARTITION_STAIRCASE_PARTITION_2_H
#define STAIRCAST_PARTITION_STAIRCASE_PARTITION_2_H

#include <staircast/partition/Symbolic_keys_2.h>
#include <staircast/kernel/internal/Large_array.h>
#include <staircast/partition/internal/Rank_set.h>

#include <algorithm>
#include <cassert>
#include <chrono>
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

enum class Direction : std::uint8_t { north = 0, east = 1, south = 2, west = 3 };

struct Partition_counters {
  std::size_t n = 0;       // rectangles
  std::size_t n1 = 0;      // crossings of a top side with a left side (AL1 step 2)
  std::size_t n2 = 0;      // drops that land in free space (AL1 step 4, type D)
  std::size_t chains = 0;  // drops that reach the bottom side
  std::size_t m_p = 0, m_e = 0, m_b = 0;  // vertices, edges, bounded regions
  double mean_candidate_range = 0;        // mean of t - s + 1 over all Mf pieces
  double mean_span_range = 0;             // mean of the span's t - s + 1 over the edges with pieces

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
  // From this size of the traversal structure on (its records and pieces), its readers ask for memory ahead
  // of use (prefetch_pieces; is_large()): below it the structure stays in the caches and the requests are
  // pure overhead. Tests set 0 to run those paths on small scenes.
  std::size_t large_from_bytes = std::size_t(8) << 20;
};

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
    timed(timings_.sweep, [&] { sweep(); });
    timed(timings_.chains, [&] { regions(options.keep_graph); });
    timed(timings_.division, [&] { edge_division(); });
    decltype(upper_entries_)().swap(upper_entries_);
    if (!options.keep_graph) free_graph();
    if (!options.keep_pieces) free_pieces();
    shrink();
    // The ranks count although a walk rarely reads them: the threshold was measured on 56-byte records that
    // held them, and the walk's records alone would now stay under it up to n = 10^5 (where asking ahead
    // measured 0.92 of the time for one quadrant's rays and 0.85 for all quadrants': docs/tr1.md).
    large_ = capacity_bytes(positions_, ranks_, pieces_, piece_begin_) >= options.large_from_bytes;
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
  // Asks for the cache line of the pieces of the edge at pos, ahead of knowing whether that edge is crossed;
  // only in a structure too large for the caches (below, the request is measurably pure overhead: 5% at
  // n = 100).
  void prefetch_pieces(Index pos) const
  {
    if (large_ && has_pieces()) internal::prefetch(&pieces_[static_cast<std::size_t>(lower_edge_piece_begin(pos))]);
  }
  // The same for the records a binary search over the candidate positions lo..hi reads: its first probes,
  // or, when the range is short, every cache line of lo..hi + 1 (the crossed edge's record and the vertex
  // that ends it are read after the search).
  void prefetch_positions(Index lo, Index hi) const
  {
    if (!piece_begin_.empty()) {  // kept pieces: the paper's narrowing reads the crossed edge's first piece next
      internal::prefetch(&piece_begin_[static_cast<std::size_t>(lo)]);
      internal::prefetch(&piece_begin_[static_cast<std::size_t>(hi)]);
    }
    const Index count = hi - lo + 1;
    if (count <= 8) {
      prefetch_records(static_cast<std::size_t>(lo), static_cast<std::size_t>(hi) + 1);
      return;
    }
    for (Index at : {lo, lo + count / 4, lo + count / 2, lo + (3 * count) / 4, hi}) internal::prefetch(&position(at));
  }
  // Asks for the record that the search of the region below the edge at pos probes first (the middle of the
  // edge's span), before it is known whether that edge is crossed: a search's probes ask for it, so that
  // whichever probe turns out to be the crossing, its successor's first record is on the way. For walks
  // out of the caches (the caller decides: below, it is pure overhead, 4-10% at n <= 1000).
  void prefetch_first_probe_below(Index pos) const
  {
    const Lower_position& r = position(pos);
    if (r.span_first == none) return;  // a box side: no region below, no next search
    internal::prefetch(&position(r.span_first + (r.span_last + 1 - r.span_first) / 2));
  }
  // Asks for the records of the positions around pos (pos - 1 .. pos + 3, within the array): where a walk
  // is guessed to cross a chain near the edge at pos, before it knows (Staircase_tracer_2's looking ahead).
  void prefetch_around(Index pos) const
  {
    const std::size_t last = positions_.size() - 1;
    const std::size_t first = pos > 0 ? static_cast<std::size_t>(pos) - 1 : 0;
    prefetch_records(std::min(first, last), std::min(first + 4, last));
  }
  // Every cache line of the records first..last.
  void prefetch_records(std::size_t first, std::size_t last) const
  {
    assert(first <= last && last < positions_.size());
    // Addresses as integers: a pointer stepped past the array's end would be undefined even unread.
    const std::uintptr_t from = reinterpret_cast<std::uintptr_t>(&positions_[first]);
    const std::uintptr_t to = reinterpret_cast<std::uintptr_t>(&positions_[last]) + sizeof(Lower_position) - 1;
    for (std::uintptr_t at = from; at < to; at += 64) internal::prefetch(reinterpret_cast<const void*>(at));
    internal::prefetch(reinterpret_cast<const void*>(to));
  }
  // Whether the traversal structure is too large for the caches (Partition_options::large_from_bytes), so
  // that asking for memory ahead pays.
  bool is_large() const { return large_; }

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
  Index corner_o3() const { return 2; }  // top-right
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
  bool edge_on_box(Index e) const { return edge_owner(e) < 0; }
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

 private:
  // ================= the build =================
  // Hot records of the traversal, each one read as a unit: a position (vertex and edge), a piece. A walk's
  // step reads the records of its candidates (counting them: docs/tr1.md), so their size is cache lines per
  // step out of the caches: 40 bytes (ranks and Mf pieces, which only ties and the paper's narrowing read,
  // are kept apart; 56 bytes with them, and 96 measured 1.3x slower at 10^5 and 10^6; 64 bytes 1.2x at
  // 10^5 and 1.24-1.32x at 10^6). Exact kernels keep each coordinate's double hint in the record and find
  // the number by rank: the side test then reads no number object, and only a hint that does not decide
  // (not a double, or a point near the line) costs the two reads.
  using Record_number = std::conditional_t<std::is_floating_point<FT>::value, FT, double>;
  struct Lower_position {
    Record_number x, y;  // the vertex: its coordinates (double), else their hints
    Record_number wall;  // the edge's wall end (owner >= 0)
    Index owner_and_direction;  // 2 * R_e + 1 when the edge is vertical, 2 * R_e when horizontal
    Index below;
    Index span_first, span_last;  // the edge's candidates in El(below)
  };
  // The ranks of a position's vertex and of its edge's wall end: the symbolic rule's ties, the builds.
  struct Position_ranks {
    Rank x, y, wall;
  };
  struct Piece {
    Index vertex;  // breakpoint: the position of a vertex of El(below); the first piece: the count
    Index s, t;    // the candidate positions
  };
  // One vertex of the planar graph while it is built: its ranks, owners and neighbours from the sweep and
  // the labels AL2's chains give its edges, in one cache line: a chain step reads and writes it as a unit,
  // and each separate per-vertex array would be one more cache miss per step.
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
  const Build_vertex& vertex(Index v) const { return vertices_[static_cast<std::size_t>(v)]; }
  Build_vertex& vertex(Index v) { return vertices_[static_cast<std::size_t>(v)]; }
  static std::size_t out_slot(Direction d) { return d == Direction::north ? 1 : 0; }

  // A coordinate as the traversal records hold it (Lower_position): the number for double, else its
  // double hint. The sweep carries it to the records (Vertex_values); an exact number is never copied (an
  // mpq_class is 32 bytes, and copying a lazy-exact handle updates a reference count that the other build
  // thread updates too: measured, it made the two-thread build of four quadrants under epeck no faster
  // than one thread).
  using Coordinate = Record_number;
  // (Keys' hints are the values themselves for double.)
  Coordinate x_coordinate(Rank r) const { return static_cast<Coordinate>(keys_.x_hint(r)); }
  Coordinate y_coordinate(Rank r) const { return static_cast<Coordinate>(keys_.y_hint(r)); }
  // A wall end (rank and coordinate) as the sweep knows it when it creates a vertex.
  struct Wall {
    Rank rank;
    Coordinate at;
  };
  // What the traversal records of a vertex carry beyond its ranks, found by the sweep where it has them at
  // hand (the rectangle in sweep order, the open line): found later by rank, each would be a cache miss
  // in a table of 2n entries (measured: the key tables' misses were 30% of laying out the chains).
  struct Vertex_values {
    Coordinate x, y;
    Coordinate wall[2];  // per edge leaving v (east: 0, north: 1): the owner's wall end, if it has one
    Rank wall_rank[2];
  };

  Index add_vertex(Rank x, Rank y, Index h_owner, Index v_owner, Coordinate cx, Coordinate cy, Wall east_wall, Wall north_wall)
  {
    const Index id = static_cast<Index>(vertices_.size());
    vertices_.push_back(Build_vertex{x, y, h_owner, v_owner, {none, none, none, none}, {none, none}, {none, none}, {none, none}, {none, none}});
    vertex_values_.push_back(Vertex_values{cx, cy, {east_wall.at, north_wall.at}, {east_wall.rank, north_wall.rank}});
    return id;
  }
  Index add_box_vertex(Rank x, Rank y, Index h_owner, Index v_owner)
  {
    const Coordinate cx = x_coordinate(x);
    return add_vertex(x, y, h_owner, v_owner, cx, y_coordinate(y), Wall{0, cx}, Wall{0, cx});
  }
  Index& adj(Index v, Direction d) { return vertex(v).adjacent[static_cast<std::size_t>(d)]; }
  // west_v lies west of east_v on one horizontal line
  void link_east(Index west_v, Index east_v)
  {
    adj(west_v, Direction::east) = east_v;
    adj(east_v, Direction::west) = west_v;
    ++counters_.m_e;
  }
  void link_north(Index south_v, Index north_v)
  {
    adj(south_v, Direction::north) = north_v;
    adj(north_v, Direction::south) = south_v;
    ++counters_.m_e;
  }

  // AL1 as one left-to-right sweep (ALGORITHM.md section 11); the graph is linked on the way.
  void sweep()
  {
    const std::size_t n = counters_.n;
    vertices_.reserve(3 * n + 4);  // 3n + 4 vertices without crossings (AN section 5); more where rectangles overlap
    vertex_values_.reserve(3 * n + 4);
    const Rank near_x = keys_.box_near_x(), far_x = keys_.box_far_x(), near_y = keys_.box_near_y(), far_y = keys_.box_far_y();
    const Index o1 = add_box_vertex(near_x, far_y, box_bottom, box_left);
    const Index o2 = add_box_vertex(far_x, far_y, box_bottom, box_right);
    const Index o3 = add_box_vertex(far_x, near_y, box_top, box_right);
    const Index o4 = add_box_vertex(near_x, near_y, box_top, box_left);
    const Coordinate box_far_x = x_coordinate(far_x), box_far_y = y_coordinate(far_y);
    const Rank universe = static_cast<Rank>(keys_.rank_count());
    // The rectangles in sweep order with the ranks and coordinates the sweep needs, gathered first: a loop
    // of independent loads keeps many cache misses in flight, where the sweep itself would wait for each.
    struct Item {
      Index a;
      Rank px, py, vy, hx;  // near x and y (P_a), far y (V_a.y), far x (H_a.x)
      Coordinate x, y, far_y, far_x;
    };
    internal::Large_vector<Item> items;
    items.reserve(n);
    for (Rank x = 0; x < universe; ++x) {
      if (!keys_.is_rectangle_near_x(x)) continue;  // the box or a far side
      const std::size_t a = static_cast<std::size_t>(keys_.owner_of_x(x));
      Item item;
      item.a = static_cast<Index>(a);
      item.px = x;
      item.py = keys_.near_y(a);
      item.vy = keys_.far_y(a);
      item.hx = keys_.far_x(a);
      items.push_back(item);
    }
    // The coordinates in a second loop: their addresses are known at once there, not behind a rank lookup.
    for (Item& item : items) {
      item.x = x_coordinate(item.px);
      item.y = y_coordinate(item.py);
      item.far_y = y_coordinate(item.vy);
      item.far_x = x_coordinate(item.hx);
    }
    // The open line at each y rank (a top side's rank): its rectangle, its easternmost vertex so far, its
    // y and the end of its top side (far x, the wall end of its edges); one record, since the sweep reads
    // them together.
    struct Line {
      Index owner, last;
      Coordinate y;
      Wall end;
    };
    internal::Large_vector<Line> line(static_cast<std::size_t>(universe));
    p_vertex_.assign(n, none);
    internal::Rank_set open_lines(universe);
    Index last_on_bottom = o1;
    constexpr std::size_t ahead = 8;  // rectangles whose line slot is prefetched

    for (std::size_t j = 0; j < items.size(); ++j) {
      if (j + ahead < items.size()) internal::prefetch(&line[static_cast<std::size_t>(items[j + ahead].py)]);
      const Item& item = items[j];
      const Index a = item.a;
      const std::size_t ai = static_cast<std::size_t>(a);
      const Rank px = item.px, py = item.py, vy = item.vy, hx = item.hx;
      const Wall left_wall{vy, item.far_y}, top_wall{hx, item.far_x};  // V_a.y, H_a.x
      const Index p = add_vertex(px, py, a, a, item.x, item.y, top_wall, left_wall);
      p_vertex_[ai] = p;
      Index last_on_v = p;
      // Open lines between V_a and P_a meet the left side of a: a crossing while their top side still spans
      // x (step 2), else the end Qbar_i of their extension (steps 3 and 5). Top to bottom.
      for (Rank y = open_lines.predecessor(py); y != internal::Rank_set::none && y > vy;) {
        const Rank next = open_lines.predecessor(y);
        Line& l = line[static_cast<std::size_t>(y)];
        const Index w = add_vertex(px, y, l.owner, a, item.x, l.y, l.end, left_wall);
        link_east(l.last, w);
        l.last = w;
        link_north(w, last_on_v);
        last_on_v = w;
        if (px < l.end.rank) ++counters_.n1;
        else open_lines.erase(y);
        y = next;
      }
      // Step 4: the drop from V_a lands on the highest open line below V_a, or on the bottom side.
      const Rank below = open_lines.predecessor(vy);
      if (below == internal::Rank_set::none) {
        const Index q = add_vertex(px, far_y, box_bottom, a, item.x, box_far_y, Wall{0, item.x}, left_wall);
        link_east(last_on_bottom, q);
        last_on_bottom = q;
        link_north(q, last_on_v);
        ++counters_.chains;
      } else {
        Line& l = line[static_cast<std::size_t>(below)];
        const Index q = add_vertex(px, below, l.owner, a, item.x, l.y, l.end, left_wall);
        link_east(l.last, q);
        l.last = q;
        link_north(q, last_on_v);
        if (px > l.end.rank) {  // beyond H_b: free space, line b ends here
          open_lines.erase(below);
          ++counters_.n2;
        }
      }
      open_lines.insert(py);
      line[static_cast<std::size_t>(py)] = Line{a, p, item.y, top_wall};
    }
    // Lines still open end on the right side of the box (step 5 with r_i = none).
    Index last_on_right = o2;
    open_lines.for_each_ascending([&](Rank y) {
      Line& l = line[static_cast<std::size_t>(y)];
      const Index w = add_vertex(far_x, y, l.owner, box_right, box_far_x, l.y, l.end, Wall{0, box_far_x});
      link_east(l.last, w);
      link_north(last_on_right, w);
      last_on_right = w;
    });
    link_north(last_on_right, o3);
    link_east(last_on_bottom, o2);
    link_north(o1, o4);
    link_east(o4, o3);
    counters_.m_p = vertices_.size();
  }

  // AL2 (ALGORITHM.md section 6): from each start vertex, the upper chain turns east whenever it can and
  // stops on arriving east at a vertex with a south edge; the lower chain turns north whenever it can, stops
  // on arriving north at a vertex with a west edge, and starts a region at every vertex where it arrives east
  // and could go both north and east (the region in that vertex's NE sector).
  //
  // The chains are walked in the order of the vertices they stand on, not region by region. A chain's step
  // east jumps over every vertex the sweep created in between (a region of the paper workload spans the
  // box), so a walk region by region waits for memory at each step. But vertex ids follow the sweep's x
  // order and chains only move to larger x (north: the same x), so the vertices are cut into blocks of
  // consecutive ids, each chain waits in the bucket of the block it stands in, and the blocks are taken in
  // increasing order: a block's records come from memory about once, while its chains all pass through.
  // Correctness does not depend on the order (a step reads only the vertex it stands on and labels one edge
  // that no other chain of its kind may label), locality does. Every step labels a new edge or throws, so
  // the walk ends on any graph.
  // A step labels its edge with the chain's region and its index in the chain; the chains are laid out
  // afterwards in one pass over the vertices in id order (lay_out_chains).
  struct Chain {
    Index k;               // its region
    Index v;               // the vertex it has arrived at, not yet read
    Index j;               // the edges it has labelled
    Direction arrived;     // the direction of its last edge
    bool upper;
  };
  static constexpr unsigned block_bits = 8;  // 256 vertices, 16 KiB of records (measured best of 2^5..2^15)
  static std::size_t block_of(Index v) { return static_cast<std::size_t>(v) >> block_bits; }
  using Buckets = std::vector<std::vector<Chain>>;

  void regions(bool keep_graph)
  {
    const auto walk_start = std::chrono::steady_clock::now();
    const std::size_t max_regions = counters_.formula_m_b();
    region_end_.assign(max_regions, none);
    upper_length_.assign(max_regions, none);
    lower_length_.assign(max_regions, none);
    const std::size_t blocks = block_of(static_cast<Index>(vertices_.size())) + 1;
    Buckets bucket(blocks);
    Index started = 0;
    start_region(started, corner_o1(), 0, bucket);
    constexpr std::size_t ahead = 8;  // chains whose vertex record is prefetched
    for (std::size_t b = 0; b < blocks; ++b) {
      // By index and by value: walking adds chains (regions starting in this block) to this bucket.
      for (std::size_t i = 0; i < bucket[b].size(); ++i) {
        if (i + ahead < bucket[b].size()) internal::prefetch(&vertex(bucket[b][i + ahead].v));
        walk(bucket[b][i], b, started, bucket);
      }
      std::vector<Chain>().swap(bucket[b]);
    }
    for (Index k = 0; k < started; ++k)
      if (upper_length_[static_cast<std::size_t>(k)] == none || lower_length_[static_cast<std::size_t>(k)] == none)
        throw Partition_error("AL2: region " + std::to_string(k) + " was not completed");
    counters_.m_b = static_cast<std::size_t>(started);
    timings_.chains_walk = seconds_since(walk_start);
    timed(timings_.chains_layout, [&] { lay_out_chains(keep_graph); });
  }

  // Region k = started starts at vertex s (read now: the lower chain that found it has just read it): both
  // chains take their first edge, the upper one north, the lower one east.
  void start_region(Index& started, Index s, std::size_t b, Buckets& bucket)
  {
    if (static_cast<std::size_t>(started) >= counters_.formula_m_b()) throw Partition_error("AL2: more regions than Euler's formula allows");
    const Index k = started++;
    Build_vertex& bv = vertex(s);
    if (!has(bv, Direction::north) || !has(bv, Direction::east))
      throw Partition_error("AL2: start vertex " + std::to_string(s) + " lacks a north or east edge");
    for (const bool upper : {true, false}) {
      Chain c{k, s, 0, upper ? Direction::north : Direction::east, upper};
      take_edge(c, bv, c.arrived);
      bucket[std::max(block_of(c.v), b)].push_back(c);
    }
  }
  // Labels the edge leaving bv in direction go as the chain's next and moves the chain to its far end.
  void take_edge(Chain& c, Build_vertex& bv, Direction go)
  {
    const std::size_t d = out_slot(go);
    Index& label = c.upper ? bv.below[d] : bv.above[d];
    if (label != none) throw Partition_error(c.upper ? "AL2: edge in two upper chains" : "AL2: edge in two lower chains");
    label = c.k;
    (c.upper ? bv.upper_index[d] : bv.lower_index[d]) = c.j++;
    c.v = bv.adjacent[static_cast<std::size_t>(go)];
    c.arrived = go;
  }
  // Walks chain c while it stays in block b or before; then it waits in its block's bucket, or has ended.
  void walk(Chain c, std::size_t b, Index& started, Buckets& bucket)
  {
    for (;;) {
      if (!(c.upper ? upper_step(c) : lower_step(c, started, b, bucket))) return;
      const std::size_t at = block_of(c.v);
      if (at > b) {
        bucket[at].push_back(c);
        return;
      }
    }
  }
  // The upper chain at the vertex it has arrived at: it ends there on arriving east at a vertex with a south
  // edge, else turns east if it can. Returns whether it goes on.
  bool upper_step(Chain& c)
  {
    Build_vertex& bv = vertex(c.v);
    if (c.arrived == Direction::east && has(bv, Direction::south)) return close_chain(c);
    const bool east = has(bv, Direction::east);
    if (!east && !has(bv, Direction::north)) throw Partition_error("AL2: upper chain of region " + std::to_string(c.k) + " is stuck");
    take_edge(c, bv, east ? Direction::east : Direction::north);
    return true;
  }
  // The lower chain at the vertex it has arrived at: it ends there on arriving north at a vertex with a west
  // edge, else turns north if it can; arriving east where it could go both ways, it starts a region there.
  bool lower_step(Chain& c, Index& started, std::size_t b, Buckets& bucket)
  {
    Build_vertex& bv = vertex(c.v);
    if (c.arrived == Direction::north && has(bv, Direction::west)) return close_chain(c);
    const bool north = has(bv, Direction::north), east = has(bv, Direction::east);
    if (!north && !east) throw Partition_error("AL2: lower chain of region " + std::to_string(c.k) + " is stuck");
    if (c.arrived == Direction::east && north && east) start_region(started, c.v, b, bucket);
    take_edge(c, bv, north ? Direction::north : Direction::east);
    return true;
  }
  // The chain has ended at c.v; the region's other chain must end at the same vertex. Returns false.
  bool close_chain(const Chain& c)
  {
    const std::size_t k = static_cast<std::size_t>(c.k);
    (c.upper ? upper_length_ : lower_length_)[k] = c.j;
    if (region_end_[k] == none) region_end_[k] = c.v;
    else if (region_end_[k] != c.v) throw Partition_error("AL2: the chains of region " + std::to_string(c.k) + " end apart");
    return false;
  }
  static bool has(const Build_vertex& v, Direction d) { return v.adjacent[static_cast<std::size_t>(d)] != none; }

  // The chains from the labels, in one pass over the vertices in id order: the traversal records of each
  // El(k) (each vertex's coordinates, each edge's owner, B_e and wall end from the key tables), the entries
  // of each Eu(k) that edge_division reads, and (keep_graph) both chains as vertex ids. Region k's chains
  // take the lengths their walks counted, plus their end vertex.
  void lay_out_chains(bool keep_graph)
  {
    const std::size_t regions = counters_.m_b;
    lower_offset_.assign(regions + 1, 0);
    upper_offset_.assign(regions + 1, 0);
    for (std::size_t k = 0; k < regions; ++k) {
      lower_offset_[k + 1] = lower_offset_[k] + lower_length_[k] + 1;
      upper_offset_[k + 1] = upper_offset_[k] + upper_length_[k] + 1;
    }
    const std::size_t lower_total = static_cast<std::size_t>(lower_offset_[regions]);
    const std::size_t upper_total = static_cast<std::size_t>(upper_offset_[regions]);
    // Every edge but the box's top and left sides (nothing ends on them) is in one lower chain, every edge
    // but its bottom and right sides (nothing starts below them) in one upper chain: the labels say which.
    if (lower_total + 2 != counters_.m_e + regions) throw Partition_error("AL2: the lower chains do not hold every edge once");
    positions_.resize(lower_total + 1);  // and a sentinel record after the last region
    ranks_.resize(lower_total + 1);
    upper_entries_.resize(upper_total);
    if (keep_graph) {
      upper_.resize(upper_total);
      lower_.resize(lower_total);
    }
    const std::size_t count = vertices_.size();
    for (std::size_t v = 0; v < count; ++v) {
      const Build_vertex& bv = vertices_[v];
      const Vertex_values& values = vertex_values_[v];
      for (const Direction go : {Direction::east, Direction::north}) {
        if (!has(bv, go)) continue;
        const std::size_t d = out_slot(go);
        const Index below = bv.below[d], owner = d == 1 ? bv.v_owner : bv.h_owner;
        if ((below == none) != (owner == box_bottom || owner == box_right)) throw Partition_error("AL2: an edge is in no upper chain");
        if ((bv.above[d] == none) != (owner == box_top || owner == box_left)) throw Partition_error("AL2: an edge is in no lower chain");
        Index pos = none;
        if (bv.above[d] != none) {
          pos = lower_offset_[static_cast<std::size_t>(bv.above[d])] + bv.lower_index[d];
          set_vertex(pos, bv, values);
          Lower_position& rec = position(pos);
          rec.below = below;
          rec.owner_and_direction = 2 * owner + (go == Direction::north ? 1 : 0);
          if (owner >= 0) {
            ranks_[static_cast<std::size_t>(pos)].wall = values.wall_rank[d];
            rec.wall = values.wall[d];
          }
          if (keep_graph) lower_[static_cast<std::size_t>(pos)] = static_cast<Index>(v);
        }
        if (below == none) continue;
        const std::size_t at = static_cast<std::size_t>(upper_offset_[static_cast<std::size_t>(below)] + bv.upper_index[d]);
        upper_entries_[at] = Upper_entry{bv.x, bv.y, pos};
        if (keep_graph) upper_[at] = static_cast<Index>(v);
      }
    }
    for (std::size_t k = 0; k < regions; ++k) {  // the end vertices
      const Index end = region_end_[k];
      const Build_vertex& bv = vertex(end);
      const Index pos = lower_offset_[k + 1] - 1, at = upper_offset_[k + 1] - 1;
      set_vertex(pos, bv, vertex_values_[static_cast<std::size_t>(end)]);
      upper_entries_[static_cast<std::size_t>(at)] = Upper_entry{bv.x, bv.y, none};
      if (keep_graph) {
        lower_[static_cast<std::size_t>(pos)] = end;
        upper_[static_cast<std::size_t>(at)] = end;
      }
    }
    positions_.back() = sentinel_position();
    ranks_.back() = Position_ranks{0, 0, 0};
    for (auto* v : {&region_end_, &upper_length_, &lower_length_}) std::remove_reference_t<decltype(*v)>().swap(*v);
    decltype(vertex_values_)().swap(vertex_values_);
  }
  // The records of a chain vertex with no edge yet (the vertex's ranks and coordinates).
  void set_vertex(Index pos, const Build_vertex& bv, const Vertex_values& values)
  {
    ranks_[static_cast<std::size_t>(pos)] = Position_ranks{bv.x, bv.y, 0};
    Lower_position& rec = position(pos);
    rec = sentinel_position();
    rec.x = values.x;
    rec.y = values.y;
  }

  // A record with no vertex and no edge (no pieces: piece 0 is the empty list).
  Lower_position sentinel_position() const
  {
    Lower_position rec{};
    rec.x = rec.y = rec.wall = x_coordinate(0);
    rec.owner_and_direction = 2 * none;
    rec.below = none;
    rec.span_first = rec.span_last = none;
    return rec;
  }
  // Every index formed, also one only handed to a prefetch, lies in the array (forming another is undefined).
  Lower_position& position(Index pos)
  {
    assert(pos >= 0 && static_cast<std::size_t>(pos) < positions_.size());
    return positions_[static_cast<std::size_t>(pos)];
  }
  const Lower_position& position(Index pos) const
  {
    assert(pos >= 0 && static_cast<std::size_t>(pos) < positions_.size());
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

  void shrink()
  {
    // No-ops when the reservations were exact (they are, by the counts of section 5 of the AN).
    positions_.shrink_to_fit();
    lower_offset_.shrink_to_fit();
  }

  template <class... V>
  static std::size_t capacity_bytes(const V&... v)
  {
    return ((v.capacity() * sizeof(typename V::value_type)) + ... + 0);
  }

  // Mf/Ms/Mt (ALGORITHM.md section 7) by one merge per region: along Eu(k) and El(k) both coordinates are
  // non-decreasing, so the candidate bounds s and t and the breakpoint scans only move forward.
  // Pieces are stored as the merge emits them, region by region in upper-chain order: an edge's pieces are
  // consecutive, its El position names the first, and the first (whose breakpoint is unused) holds their
  // count. Piece 0 is an empty list (count 0) for the positions no region lies below.
  // Every piece after an edge's first consumes a breakpoint, a vertex of El(k) that the merge's x or y scan
  // then passes: so there are at most (upper edges) + 2 (El vertices) pieces, reserved up front.
  void edge_division()
  {
    internal::Large_vector<Piece> emitted;
    emitted.reserve(1 + upper_entries_.size() + 2 * positions_.size());
    emitted.push_back(Piece{0, none, none});
    piece_begin_.assign(positions_.size(), 0);  // piece 0: the empty list (chain ends, the sentinel)
    Division_sums sums;
    for (Index k = 0; k < static_cast<Index>(region_count()); ++k) divide_region(k, emitted, sums);
    pieces_.assign(emitted.begin(), emitted.end());  // exactly sized
    if (pieces_.size() > 1) counters_.mean_candidate_range = sums.range / static_cast<double>(pieces_.size() - 1);
    if (sums.spans > 0) counters_.mean_span_range = sums.span / static_cast<double>(sums.spans);
  }

  // The sums behind the counters' mean candidate range and mean span.
  struct Division_sums {
    double range = 0, span = 0;
    std::size_t spans = 0;
  };
  void divide_region(Index k, internal::Large_vector<Piece>& emitted, Division_sums& sums)
  {
    const Upper_entry* u = upper_entries_.data() + upper_offset_[static_cast<std::size_t>(k)];
    const std::size_t upper_size = static_cast<std::size_t>(upper_offset_[static_cast<std::size_t>(k) + 1] - upper_offset_[static_cast<std::size_t>(k)]);
    const Index base = lower_position_begin(k);
    const Index m = lower_position_end(k) - base - 1;  // El has edges 0..m-1
    const Position_ranks* const w = ranks_.data() + base;
    const auto wx = [&](Index j) { return w[j].x; };
    const auto wy = [&](Index j) { return w[j].y; };
    Index s = 0, t = 0;          // candidate bounds, monotone
    Index scan_x = 0, scan_y = 0;  // next El vertex to consider as a breakpoint
    // s = min{ j : w_{j+1}.x >= bound }, t = max{ j : w_j.y < bound }
    const auto advance_s = [&](Rank bound) { while (s < m - 1 && wx(s + 1) < bound) ++s; };
    const auto advance_t = [&](Rank bound) { while (t < m - 1 && wy(t + 1) < bound) ++t; };
    for (std::size_t j = 0; j + 1 < upper_size; ++j) {
      const Upper_entry& a = u[j];
      const Upper_entry& b = u[j + 1];
      const bool vertical = a.x == b.x;
      // The box's top and left sides are in Eu(0) but in no lower chain: no ray crosses them from inside,
      // so they need no pieces (the merge still runs over them to keep its pointers right).
      const Index pos = a.pos;
      const std::size_t first = emitted.size();
      Index pieces = 0;
      // A piece starting at the El vertex w[breakpoint_vertex] (none for the first piece of the edge).
      const auto emit = [&](Index breakpoint_vertex) {
        if (s > t) throw Partition_error("Mf: empty candidate range in region " + std::to_string(k));
        if (pos != none) {
          emitted.push_back(Piece{breakpoint_vertex == none ? none : base + breakpoint_vertex, base + s, base + t});
          sums.range += t - s + 1;
        }
        ++pieces;
      };
      if (vertical) {
        // x = b fixed: s fixed (first El edge reaching beyond b); t changes at El vertex y in (lo, hi).
        const Rank xb = a.x, lo = a.y, hi = b.y;
        advance_s(xb + 1);
        while (scan_y <= m && wy(scan_y) <= lo) ++scan_y;
        advance_t(lo + 1);
        emit(none);
        while (scan_y <= m && wy(scan_y) < hi) {
          const Index breakpoint_vertex = scan_y;
          const Rank start = wy(scan_y);
          while (scan_y <= m && wy(scan_y) == start) ++scan_y;
          advance_t(start + 1);
          emit(breakpoint_vertex);
        }
      } else {
        // y = c fixed: t fixed (last El vertex below c); s changes at El vertex x in (left, right).
        const Rank c = a.y, left = a.x, right = b.x;
        advance_t(c);
        while (scan_x <= m && wx(scan_x) <= left) ++scan_x;
        // The piece (its start, next breakpoint or right): s from its right end.
        const auto next_x = [&]() { return scan_x <= m && wx(scan_x) < right ? wx(scan_x) : right; };
        advance_s(next_x());
        emit(none);
        while (scan_x <= m && wx(scan_x) < right) {
          const Index breakpoint_vertex = scan_x;
          const Rank start = wx(scan_x);
          while (scan_x <= m && wx(scan_x) == start) ++scan_x;
          advance_s(next_x());
          emit(breakpoint_vertex);
        }
      }
      if (pos != none) {
        emitted[first].vertex = pieces;
        Lower_position& rec = position(pos);
        piece_begin_[static_cast<std::size_t>(pos)] = static_cast<Index>(first);
        // s and t only move forward along the edge: its first piece's s, its last piece's t.
        rec.span_first = emitted[first].s;
        rec.span_last = emitted.back().t;
        sums.span += rec.span_last - rec.span_first + 1;
        ++sums.spans;
      }
    }
  }

  template <class F>
  static void timed(double& seconds, F f)
  {
    const auto start = std::chrono::steady_clock::now();
    f();
    seconds = seconds_since(start);
  }
  static double seconds_since(std::chrono::steady_clock::time_point start)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  Keys keys_;
  Partition_counters counters_;
  Partition_timings timings_;
  bool has_graph_ = true;
  // The planar graph (freed after the build unless kept).
  internal::Large_vector<Build_vertex> vertices_;
  internal::Large_vector<Index> p_vertex_;
  internal::Large_vector<Index> upper_, lower_, upper_offset_;  // Eu(k) / El(k) as vertex ids
  // While building: per region, its chains' lengths and end vertex (AL2); Eu(k) as edge_division reads it.
  struct Upper_entry {
    Rank x, y;  // the vertex
    Index pos;  // the El position of the edge leaving it along Eu(k) (none: the box's top and left sides)
  };
  internal::Large_vector<Vertex_values> vertex_values_;
  internal::Large_vector<Index> region_end_, upper_length_, lower_length_;
  internal::Large_vector<Upper_entry> upper_entries_;
  // The traversal structure.
  internal::Large_vector<Index> lower_offset_;
  bool large_ = false;  // the traversal structure has at least large_from_bytes (prefetching pays)
  internal::Large_vector<Lower_position> positions_;  // one per position, plus a sentinel
  internal::Large_vector<Position_ranks> ranks_;       // the same
  internal::Large_vector<Index> piece_begin_;          // the same, while the pieces are kept (first piece)
  internal::Large_vector<Piece> pieces_;
};

}  // namespace staircast

#endif
