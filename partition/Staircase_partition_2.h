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
#include <staircast/partition/internal/Large_array.h>
#include <staircast/partition/internal/Rank_set.h>

#include <algorithm>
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

  std::size_t formula_m_p() const { return 3 * n + n1 - n2 + 4; }
  std::size_t formula_m_e() const { return 4 * n + 2 * n1 - 2 * n2 + 4; }
  std::size_t formula_m_b() const { return n + n1 - n2 + 1; }
};

// Build options. The planar graph (vertex adjacency, upper chains, per-edge region records) is needed to
// build the partition and to validate it, not to trace rays; it is freed after the build unless kept.
struct Partition_options {
  bool keep_graph = false;  // keep vertices, adjacency, Eu(k), B_e and the above/below records (validation)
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
    sweep();
    regions();
    edge_division();
    if (!options.keep_graph) free_graph();
    shrink();
    large_ = capacity_bytes(positions_, pieces_) > (std::size_t(8) << 20);
  }

 public:

  const Keys& keys() const { return keys_; }
  Quadrant_2 quadrant() const { return keys_.quadrant(); }
  const Partition_counters& counters() const { return counters_; }

  // ================= the traversal structure (always present) =================
  // Region k's lower chain El(k) is the run of positions [lower_position_begin(k), lower_position_end(k));
  // the edge from position j to j+1 carries its records at position j. All of a position is one record
  // (the vertex's ranks and coordinates, the edge's links, owner, wall end and pieces): a tracer crossing a
  // region reads it together, and each separate array would be one more cache miss per region.
  Index lower_position_begin(Index k) const { return lower_offset_[static_cast<std::size_t>(k)]; }
  Index lower_position_end(Index k) const { return lower_offset_[static_cast<std::size_t>(k) + 1]; }
  Rank lower_x(Index pos) const { return position(pos).x_rank; }
  Rank lower_y(Index pos) const { return position(pos).y_rank; }
  // The coordinates of the vertex at pos (its keys' values).
  const FT& lower_x_value(Index pos) const { return value_of(position(pos).x); }
  const FT& lower_y_value(Index pos) const { return value_of(position(pos).y); }
  // The same as doubles when they are exactly doubles, else NaN (exact kernels: Keys::hint_of).
  double lower_x_hint(Index pos) const
  {
    if constexpr (std::is_floating_point<FT>::value) return position(pos).x;
    else return position(pos).hx;
  }
  double lower_y_hint(Index pos) const
  {
    if constexpr (std::is_floating_point<FT>::value) return position(pos).y;
    else return position(pos).hy;
  }
  bool lower_edge_is_vertical(Index pos) const { return lower_x(pos) == lower_x(pos + 1); }
  // B_e of the El edge at pos: the region it leads into (none: the box boundary).
  Index lower_edge_below(Index pos) const { return position(pos).below; }
  // R_e: the rectangle whose line contains the edge, or a box side (< 0).
  Index lower_edge_owner(Index pos) const { return position(pos).owner; }
  // The owner's wall end on the edge's line: H_i.x on a horizontal edge of h_i, V_i.y on a vertical edge of
  // v_i (the wall test compares the crossing with it): its rank, its value and the value's double hint.
  Rank lower_edge_wall_end(Index pos) const { return position(pos).wall_rank; }
  const FT& lower_edge_wall_value(Index pos) const { return value_of(position(pos).wall); }
  double lower_edge_wall_hint(Index pos) const
  {
    if constexpr (std::is_floating_point<FT>::value) return position(pos).wall;
    else return position(pos).hwall;
  }
  // Its Mf pieces (as an upper edge of the region below).
  Index lower_edge_piece_begin(Index pos) const { return position(pos).piece_begin; }
  Index lower_edge_piece_end(Index pos) const { return position(pos + 1).piece_begin; }
  // Asks for the cache line of the pieces of the edge at pos, ahead of knowing whether that edge is crossed;
  // only in a structure too large for the caches (below, the request is measurably pure overhead: 5% at
  // n = 100).
  void prefetch_pieces(Index pos) const
  {
    if (large_) internal::prefetch(&pieces_[static_cast<std::size_t>(position(pos).piece_begin)]);
  }
  // The same for the records a binary search over the candidate positions lo..hi reads first: its first
  // probes (the whole range when it is short).
  void prefetch_positions(Index lo, Index hi) const
  {
    const Index count = hi - lo + 1;
    if (count <= 4) {
      internal::prefetch(&position(lo));
      internal::prefetch(&position(hi + 1));
      return;
    }
    for (Index at : {lo, lo + count / 4, lo + count / 2, lo + (3 * count) / 4, hi}) internal::prefetch(&position(at));
  }

  // Memory of the traversal structure (what a tracer keeps), and of the graph if kept.
  std::size_t bytes() const
  {
    return keys_.bytes() + capacity_bytes(lower_offset_, positions_, pieces_);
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
  Index position_of_edge(Index e) const { return vertex(edge_source(e)).position[e & 1]; }

  // ---- Mf / Ms / Mt: pieces of an upper edge; piece p covers Q from breakpoint(p) (exclusive, p > 0) to
  //      breakpoint(p + 1); candidate edges El(B_e)[s..t], as positions (absolute, not offsets in the
  //      chain: the tracer goes from a piece to the candidates without looking up the region) ----
  Index piece_begin(Index e) const { return lower_edge_piece_begin(position_of_edge(e)); }
  Index piece_end(Index e) const { return lower_edge_piece_end(position_of_edge(e)); }
  // The breakpoint of piece p (p > first) is a vertex of El(B_e), here its position; its x (horizontal e)
  // or y (vertical e) is the breakpoint: no copy, and the tracer reads it from the chain it is about to
  // search anyway. Unused for the first piece.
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
  // Coordinate values as copies for double, else as pointers into the key tables, which never move their
  // contents after the build: an mpq_class is 32 bytes, and copying a lazy-exact handle is an atomic
  // reference count update on a counter that the other build thread updates too (measured: it made the
  // two-thread build of four quadrants under epeck no faster than one thread). Exact kernels read the
  // value only when the double hint beside it cannot decide.
  using Stored_value = std::conditional_t<std::is_floating_point<FT>::value, FT, const FT*>;
  static Stored_value stored(const FT& v)
  {
    if constexpr (std::is_pointer<Stored_value>::value) return &v;
    else return v;
  }
  static const FT& value_of(const Stored_value& v)
  {
    if constexpr (std::is_pointer<Stored_value>::value) return *v;
    else return v;
  }
  // Hot records of the traversal, each one read as a unit: a position (vertex and edge), a piece. Exact
  // kernels keep each coordinate's double hint beside it: the side test then reads no number object.
  struct No_hints {};
  struct Position_hints {
    double hx, hy, hwall;
  };
  struct Lower_position : std::conditional_t<std::is_floating_point<FT>::value, No_hints, Position_hints> {
    Stored_value x, y;  // the vertex
    Stored_value wall;  // the edge's wall end (owner >= 0)
    Rank x_rank, y_rank, wall_rank;
    Index owner, below, piece_begin;
  };
  struct Piece {
    Index vertex;  // breakpoint: the position of a vertex of El(below); unused for the first piece
    Index s, t;    // the candidate positions
  };
  // One vertex of the planar graph while it is built: all the sweep knows of it and all that AL2 and the
  // Mf division ask of it, in one record. The chains visit vertices in an order far from their ids (a step
  // east along a line jumps over every vertex created in between), so each separate per-vertex array would
  // cost a cache miss per step.
  struct Build_vertex {
    Rank x, y;
    Index h_owner, v_owner;  // the rectangle or box side whose horizontal / vertical line passes through v
    Index adjacent[4];       // N, E, S, W
    Index below[2];          // per edge leaving v (east: 0, north: 1): B_e, set by the upper chain holding e
    Index position[2];       // per edge leaving v: its El position, set by the lower chain holding e
  };
  const Build_vertex& vertex(Index v) const { return vertices_[static_cast<std::size_t>(v)]; }
  Build_vertex& vertex(Index v) { return vertices_[static_cast<std::size_t>(v)]; }
  static std::size_t out_slot(Direction d) { return d == Direction::north ? 1 : 0; }

  Index add_vertex(Rank x, Rank y, Index h_owner, Index v_owner)
  {
    const Index id = static_cast<Index>(vertices_.size());
    vertices_.push_back(Build_vertex{x, y, h_owner, v_owner, {none, none, none, none}, {none, none}, {none, none}});
    return id;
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
    const Rank near_x = keys_.box_near_x(), far_x = keys_.box_far_x(), near_y = keys_.box_near_y(), far_y = keys_.box_far_y();
    const Index o1 = add_vertex(near_x, far_y, box_bottom, box_left);
    const Index o2 = add_vertex(far_x, far_y, box_bottom, box_right);
    const Index o3 = add_vertex(far_x, near_y, box_top, box_right);
    const Index o4 = add_vertex(near_x, near_y, box_top, box_left);
    const Rank universe = static_cast<Rank>(keys_.rank_count());
    // The rectangles in sweep order with the ranks the sweep needs, gathered first: a loop of independent
    // loads keeps many cache misses in flight, where the sweep itself would wait for each.
    struct Item {
      Index a;
      Rank px, py, vy, hx;  // near x and y (P_a), far y (V_a.y), far x (H_a.x)
    };
    internal::Large_vector<Item> items;
    items.reserve(n);
    for (Rank x = 0; x < universe; ++x) {
      if (!keys_.is_rectangle_near_x(x)) continue;  // the box or a far side
      const std::size_t a = static_cast<std::size_t>(keys_.owner_of_x(x));
      items.push_back(Item{static_cast<Index>(a), x, keys_.near_y(a), keys_.far_y(a), keys_.far_x(a)});
    }
    // The open line at each y rank (a top side's rank): its rectangle, its easternmost vertex so far and the
    // end of its top side (far x); one record, since the sweep reads them together.
    struct Line {
      Index owner, last;
      Rank far_x;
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
      const Index p = add_vertex(px, py, a, a);
      p_vertex_[ai] = p;
      Index last_on_v = p;
      // Open lines between V_a and P_a meet the left side of a: a crossing while their top side still spans
      // x (step 2), else the end Qbar_i of their extension (steps 3 and 5). Top to bottom.
      for (Rank y = open_lines.predecessor(py); y != internal::Rank_set::none && y > vy;) {
        const Rank next = open_lines.predecessor(y);
        Line& l = line[static_cast<std::size_t>(y)];
        const Index w = add_vertex(px, y, l.owner, a);
        link_east(l.last, w);
        l.last = w;
        link_north(w, last_on_v);
        last_on_v = w;
        if (px < l.far_x) ++counters_.n1;
        else open_lines.erase(y);
        y = next;
      }
      // Step 4: the drop from V_a lands on the highest open line below V_a, or on the bottom side.
      const Rank below = open_lines.predecessor(vy);
      if (below == internal::Rank_set::none) {
        const Index q = add_vertex(px, far_y, box_bottom, a);
        link_east(last_on_bottom, q);
        last_on_bottom = q;
        link_north(q, last_on_v);
        ++counters_.chains;
      } else {
        Line& l = line[static_cast<std::size_t>(below)];
        const Index q = add_vertex(px, below, l.owner, a);
        link_east(l.last, q);
        l.last = q;
        link_north(q, last_on_v);
        if (px > l.far_x) {  // beyond H_b: free space, line b ends here
          open_lines.erase(below);
          ++counters_.n2;
        }
      }
      open_lines.insert(py);
      line[static_cast<std::size_t>(py)] = Line{a, p, hx};
    }
    // Lines still open end on the right side of the box (step 5 with r_i = none).
    Index last_on_right = o2;
    open_lines.for_each_ascending([&](Rank y) {
      Line& l = line[static_cast<std::size_t>(y)];
      const Index w = add_vertex(far_x, y, l.owner, box_right);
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
  // on arriving north at a vertex with a west edge, and pushes every vertex where it arrives east and could go
  // both north and east (a start of the region in that vertex's NE sector).
  //
  // Each step of a chain waits for one vertex record from memory (a step east jumps over every vertex the
  // sweep created in between), and the chains of different regions are independent: so up to `lanes`
  // regions are walked at once, each with its two chains in lockstep, and their loads overlap. Regions are
  // numbered as they start (region 0 starts at O1) and their chains appended to the structure in that order.
  struct Region_walk {
    Index k = 0;
    Index upper_v = 0, lower_v = 0;
    Direction upper_go = Direction::north, lower_go = Direction::east;
    bool upper_open = false, lower_open = false;
    std::size_t steps = 0;
    std::vector<Index> upper;  // Eu(k) from its start
    std::vector<Index> lower;  // El(k) from its start, each vertex with the out-slot of its edge in the low bit
  };

  void regions()
  {
    upper_offset_.assign(1, 0);
    lower_offset_.assign(1, 0);
    internal::Large_vector<Index> starts = {corner_o1()};
    // Each chain holds its start plus one vertex per edge. Every edge is in one upper chain, and every edge
    // but the box's top and left sides (one edge each: nothing ends on them) in one lower chain.
    const std::size_t chain_slots = counters_.m_e + counters_.formula_m_b();
    upper_.reserve(chain_slots);
    lower_.reserve(chain_slots - 2);
    positions_.reserve(chain_slots - 1);
    const std::size_t step_limit = counters_.m_e + 1;
    constexpr std::size_t lanes = 4;  // more measured no faster on the paper workload
    std::vector<std::unique_ptr<Region_walk>> lane(lanes), spare;
    std::vector<std::unique_ptr<Region_walk>> finished;  // by k - appended, waiting for the regions before
    Index started = 0, appended = 0;
    std::size_t active = 0;
    for (;;) {
      for (auto& w : lane) {
        if (w || starts.empty()) continue;
        w = start_region(started++, starts, spare);
        ++active;
      }
      if (active == 0) break;
      for (auto& w : lane) {
        if (!w) continue;
        if (++w->steps > step_limit) throw Partition_error("AL2: a chain of region " + std::to_string(w->k) + " does not close");
        if (w->upper_open) w->upper_open = upper_step(*w);
        if (w->lower_open) w->lower_open = lower_step(*w, starts);
        if (w->upper_open || w->lower_open) continue;
        if (w->upper_v != w->lower_v) throw Partition_error("AL2: the chains of region " + std::to_string(w->k) + " end apart");
        w->lower.push_back(2 * w->lower_v);  // the end vertex: no edge of this chain leaves it
        const std::size_t slot = static_cast<std::size_t>(w->k - appended);
        if (finished.size() <= slot) finished.resize(slot + 1);
        finished[slot] = std::move(w);
        --active;
        std::size_t ready = 0;
        while (ready < finished.size() && finished[ready]) {
          append_region(*finished[ready]);
          spare.push_back(std::move(finished[ready]));
          ++ready;
          ++appended;
        }
        finished.erase(finished.begin(), finished.begin() + static_cast<std::ptrdiff_t>(ready));
      }
    }
    if (appended != started) throw Partition_error("AL2: a region was not completed");
    counters_.m_b = region_count();
    positions_.push_back(sentinel_position());  // the end of the last position's pieces
  }

  std::unique_ptr<Region_walk> start_region(Index k, internal::Large_vector<Index>& starts, std::vector<std::unique_ptr<Region_walk>>& spare)
  {
    if (static_cast<std::size_t>(k) >= counters_.formula_m_b()) throw Partition_error("AL2: more regions than Euler's formula allows");
    const Index s = starts.back();
    starts.pop_back();
    if (!has(vertex(s), Direction::north) || !has(vertex(s), Direction::east))
      throw Partition_error("AL2: start vertex " + std::to_string(s) + " lacks a north or east edge");
    std::unique_ptr<Region_walk> w;
    if (spare.empty()) {
      w = std::make_unique<Region_walk>();
    } else {
      w = std::move(spare.back());
      spare.pop_back();
    }
    w->k = k;
    w->upper_v = w->lower_v = s;
    w->upper_go = Direction::north;
    w->lower_go = Direction::east;
    w->upper_open = w->lower_open = true;
    w->steps = 0;
    w->upper.assign(1, s);
    w->lower.clear();
    return w;
  }

  // One edge of the upper chain: it turns east whenever it can and stops on arriving east at a vertex with
  // a south edge. Returns whether the chain goes on.
  bool upper_step(Region_walk& w)
  {
    Build_vertex& bv = vertex(w.upper_v);
    const std::size_t d = out_slot(w.upper_go);
    if (bv.below[d] != none) throw Partition_error("AL2: edge in two upper chains");
    bv.below[d] = w.k;
    if (bv.position[d] != none) position(bv.position[d]).below = w.k;
    const Index v = bv.adjacent[static_cast<std::size_t>(w.upper_go)];
    w.upper_v = v;
    w.upper.push_back(v);
    const Build_vertex& next = vertex(v);
    if (w.upper_go == Direction::east && has(next, Direction::south)) return false;
    const bool east = has(next, Direction::east);
    if (!east && !has(next, Direction::north)) throw Partition_error("AL2: upper chain of region " + std::to_string(w.k) + " is stuck");
    // Arithmetic, not a branch: the turn is unpredictable, and a mispredicted branch would also discard
    // the other chains' loads issued behind it.
    w.upper_go = static_cast<Direction>(east ? 1 : 0);
    return true;
  }
  // One edge of the lower chain: it turns north whenever it can, stops on arriving north at a vertex with a
  // west edge, and pushes every vertex where it arrives east and could go both north and east.
  bool lower_step(Region_walk& w, internal::Large_vector<Index>& starts)
  {
    const Build_vertex& bv = vertex(w.lower_v);
    const Direction arrived = w.lower_go;
    w.lower.push_back(2 * w.lower_v + static_cast<Index>(out_slot(arrived)));
    const Index v = bv.adjacent[static_cast<std::size_t>(arrived)];
    w.lower_v = v;
    const Build_vertex& next = vertex(v);
    if (arrived == Direction::north && has(next, Direction::west)) return false;
    const bool north = has(next, Direction::north), east = has(next, Direction::east);
    if (arrived == Direction::east && north && east) starts.push_back(v);
    if (!north && !east) throw Partition_error("AL2: lower chain of region " + std::to_string(w.k) + " is stuck");
    w.lower_go = static_cast<Direction>(north ? 0 : 1);  // arithmetic, as in upper_step
    return true;
  }
  static bool has(const Build_vertex& v, Direction d) { return v.adjacent[static_cast<std::size_t>(d)] != none; }

  // Appends region w's chains to the structure and writes the traversal records of El(k): each vertex's
  // coordinates and each edge's owner and wall end (the owner's far side) from the key tables; B_e now if
  // the edge's upper chain was walked before, else that walk writes it (upper_step).
  // The chain's vertex ids are known, so their records are prefetched far ahead and, once they are in, the
  // key table entries they point to a little less far ahead.
  void append_region(const Region_walk& w)
  {
    upper_.insert(upper_.end(), w.upper.begin(), w.upper.end());
    // Prefetch stages: the vertex record, then the key entries it names (coordinates, the owner's far
    // rank), then the coordinate of that far rank (the wall end).
    constexpr std::size_t ahead_vertex = 16, ahead_keys = 8, ahead_wall = 4;
    const std::size_t count = w.lower.size();
    const auto vertex_at = [&](std::size_t j) -> const Build_vertex& { return vertex(w.lower[j] / 2); };
    const auto slot_at = [&](std::size_t j) { return static_cast<std::size_t>(w.lower[j] & 1); };
    for (std::size_t j = 0; j < ahead_vertex && j < count; ++j) internal::prefetch(&vertex_at(j));
    for (std::size_t j = 0; j < ahead_keys && j < count; ++j) prefetch_keys(vertex_at(j), slot_at(j));
    for (std::size_t j = 0; j < ahead_wall && j < count; ++j) prefetch_wall(vertex_at(j), slot_at(j));
    for (std::size_t j = 0; j < count; ++j) {
      if (j + ahead_vertex < count) internal::prefetch(&vertex_at(j + ahead_vertex));
      if (j + ahead_keys < count) prefetch_keys(vertex_at(j + ahead_keys), slot_at(j + ahead_keys));
      if (j + ahead_wall < count) prefetch_wall(vertex_at(j + ahead_wall), slot_at(j + ahead_wall));
      const Index v = w.lower[j] / 2;
      Build_vertex& bv = vertex(v);
      const Index pos = static_cast<Index>(lower_.size());
      lower_.push_back(v);
      Lower_position rec = sentinel_position();
      rec.x_rank = bv.x;
      rec.y_rank = bv.y;
      rec.x = stored(keys_.x_value(bv.x));
      rec.y = stored(keys_.y_value(bv.y));
      if constexpr (!std::is_floating_point<FT>::value) {
        rec.hx = keys_.x_hint(bv.x);
        rec.hy = keys_.y_hint(bv.y);
      }
      if (j + 1 < count) {  // not the end vertex: the chain's edge leaves v
        const std::size_t d = slot_at(j);
        if (bv.position[d] != none) throw Partition_error("AL2: edge in two lower chains");
        bv.position[d] = pos;
        rec.below = bv.below[d];  // none until its upper chain is walked (none for ever on the box's bottom and right)
        rec.owner = d == 1 ? bv.v_owner : bv.h_owner;
        if (rec.owner >= 0) set_wall(rec, d == 1);
      }
      positions_.push_back(rec);
    }
    upper_offset_.push_back(static_cast<Index>(upper_.size()));
    lower_offset_.push_back(static_cast<Index>(lower_.size()));
  }

  // A record with no vertex and no edge (its piece_begin is the running count until edge_division).
  Lower_position sentinel_position() const
  {
    Lower_position rec{};
    rec.x = rec.y = rec.wall = stored(keys_.x_value(0));
    rec.x_rank = rec.y_rank = rec.wall_rank = 0;
    rec.owner = rec.below = none;
    rec.piece_begin = 0;
    return rec;
  }
  // The owner's wall end: far y of a vertical edge's owner (V_i.y), far x of a horizontal one's (H_i.x).
  void set_wall(Lower_position& rec, bool vertical) const
  {
    const std::size_t i = static_cast<std::size_t>(rec.owner);
    rec.wall_rank = vertical ? keys_.far_y(i) : keys_.far_x(i);
    rec.wall = stored(vertical ? keys_.y_value(rec.wall_rank) : keys_.x_value(rec.wall_rank));
    if constexpr (!std::is_floating_point<FT>::value) rec.hwall = vertical ? keys_.y_hint(rec.wall_rank) : keys_.x_hint(rec.wall_rank);
  }
  void prefetch_keys(const Build_vertex& bv, std::size_t d) const
  {
    internal::prefetch(&keys_.x_value(bv.x));
    internal::prefetch(&keys_.y_value(bv.y));
    const Index owner = d == 1 ? bv.v_owner : bv.h_owner;
    if (owner >= 0) internal::prefetch(keys_.far_rank_address(static_cast<std::size_t>(owner), d == 1));
  }
  void prefetch_wall(const Build_vertex& bv, std::size_t d) const
  {
    const Index owner = d == 1 ? bv.v_owner : bv.h_owner;
    if (owner < 0) return;
    const std::size_t i = static_cast<std::size_t>(owner);
    internal::prefetch(d == 1 ? &keys_.y_value(keys_.far_y(i)) : &keys_.x_value(keys_.far_x(i)));
  }
  Lower_position& position(Index pos) { return positions_[static_cast<std::size_t>(pos)]; }
  const Lower_position& position(Index pos) const { return positions_[static_cast<std::size_t>(pos)]; }

  void free_graph()
  {
    decltype(vertices_)().swap(vertices_);
    for (auto* v : {&p_vertex_, &upper_, &lower_, &upper_offset_}) std::remove_reference_t<decltype(*v)>().swap(*v);
    has_graph_ = false;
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
  // Pieces are stored in the order of the El positions of their edges (each edge is in one El), so that a
  // tracer crossing El edge j reads its pieces from positions_[j].piece_begin to positions_[j + 1]'s.
  // The merge emits them region by region in upper-chain order; a counting scatter puts them in place.
  void edge_division()
  {
    internal::Large_vector<Piece> emitted;
    internal::Large_vector<Index> emitted_position;  // per upper edge with pieces, in emission order
    emitted.reserve(positions_.size());
    emitted_position.reserve(positions_.size());
    double range_sum = 0;
    for (Index k = 0; k < static_cast<Index>(region_count()); ++k) divide_region(k, emitted, emitted_position, range_sum);
    // piece_begin holds each position's count so far: make it the prefix sum.
    Index begin = 0;
    for (Lower_position& rec : positions_) {
      const Index count = rec.piece_begin;
      rec.piece_begin = begin;
      begin += count;
    }
    pieces_.resize(emitted.size());
    std::size_t from = 0;
    for (const Index pos : emitted_position) {
      const Index first = position(pos).piece_begin;
      const Index last = position(pos + 1).piece_begin;
      for (Index p = first; p < last; ++p) pieces_[static_cast<std::size_t>(p)] = emitted[from++];
    }
    if (!pieces_.empty()) counters_.mean_candidate_range = range_sum / static_cast<double>(pieces_.size());
  }

  void divide_region(Index k, internal::Large_vector<Piece>& emitted, internal::Large_vector<Index>& emitted_position, double& range_sum)
  {
    const Index* u = upper_begin(k);
    const std::size_t upper_size = static_cast<std::size_t>(upper_end(k) - u);
    const Index base = lower_position_begin(k);
    const Index m = lower_position_end(k) - base - 1;  // El has edges 0..m-1
    const Lower_position* const w = positions_.data() + base;
    const auto wx = [&](Index j) { return w[j].x_rank; };
    const auto wy = [&](Index j) { return w[j].y_rank; };
    Index s = 0, t = 0;          // candidate bounds, monotone
    Index scan_x = 0, scan_y = 0;  // next El vertex to consider as a breakpoint
    // s = min{ j : w_{j+1}.x >= bound }, t = max{ j : w_j.y < bound }
    const auto advance_s = [&](Rank bound) { while (s < m - 1 && wx(s + 1) < bound) ++s; };
    const auto advance_t = [&](Rank bound) { while (t < m - 1 && wy(t + 1) < bound) ++t; };
    const Build_vertex* a_vertex = &vertex(u[0]);
    constexpr std::size_t ahead = 16;  // vertices prefetched ahead: the upper chain is a list of ids known now
    for (std::size_t j = 0; j < ahead && j < upper_size; ++j) internal::prefetch(&vertex(u[j]));
    for (std::size_t j = 0; j + 1 < upper_size; ++j) {
      if (j + ahead < upper_size) internal::prefetch(&vertex(u[j + ahead]));
      const Build_vertex& a = *a_vertex;
      const Build_vertex& b = vertex(u[j + 1]);
      a_vertex = &b;
      const bool vertical = a.x == b.x;
      // The box's top and left sides are in Eu(0) but in no lower chain: no ray crosses them from inside,
      // so they need no pieces (the merge still runs over them to keep its pointers right).
      const Index pos = a.position[vertical ? 1 : 0];
      Index pieces = 0;
      // A piece starting at the El vertex w[breakpoint_vertex] (none for the first piece of the edge).
      const auto emit = [&](Index breakpoint_vertex) {
        if (s > t) throw Partition_error("Mf: empty candidate range in region " + std::to_string(k));
        if (pos != none) {
          emitted.push_back(Piece{breakpoint_vertex == none ? none : base + breakpoint_vertex, base + s, base + t});
          range_sum += t - s + 1;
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
        position(pos).piece_begin = pieces;  // a count until edge_division's prefix sum
        emitted_position.push_back(pos);
      }
    }
  }

  Keys keys_;
  Partition_counters counters_;
  bool has_graph_ = true;
  // The planar graph (freed after the build unless kept).
  internal::Large_vector<Build_vertex> vertices_;
  internal::Large_vector<Index> p_vertex_;
  internal::Large_vector<Index> upper_, lower_, upper_offset_;  // Eu(k) / El(k) as vertex ids
  // The traversal structure.
  internal::Large_vector<Index> lower_offset_;
  bool large_ = false;  // the traversal structure exceeds 8 MiB (prefetching pays)
  internal::Large_vector<Lower_position> positions_;  // one per position, plus a sentinel ending the last piece range
  internal::Large_vector<Piece> pieces_;
};

}  // namespace staircast

#endif
