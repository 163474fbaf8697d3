// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The build of Staircase_partition_2 (docs/partition.md): AL1 as one sweep that links the planar graph,
// AL2's chains walked in the order of the vertices they stand on and laid out as the traversal records,
// and the division Mf/Ms/Mt of every upper edge. All decisions compare integer ranks of symbolic keys.
#ifndef STAIRCAST_PARTITION_INTERNAL_PARTITION_BUILD_H
#define STAIRCAST_PARTITION_INTERNAL_PARTITION_BUILD_H

#include <staircast/kernel/internal/Large_array.h>
#include <staircast/kernel/internal/Stopwatch.h>
#include <staircast/partition/Staircase_partition_2.h>
#include <staircast/partition/internal/Partition_records.h>
#include <staircast/partition/internal/Rank_set.h>

#include <algorithm>
#include <string>
#include <vector>

namespace staircast {

namespace internal {

template <class FT>
class Staircase_partition_build {
 public:
  using Partition = Staircase_partition_2<FT>;
  using Records = Partition_records<FT>;
  using Rank = typename Records::Rank;
  using Index = typename Records::Index;
  using Lower_position = typename Records::Lower_position;
  using Position_ranks = typename Records::Position_ranks;
  using Mf_piece = typename Records::Mf_piece;
  using Build_vertex = typename Records::Build_vertex;
  static constexpr Index none = -1;
  static constexpr Index box_bottom = -2, box_right = -3, box_left = -4, box_top = -5;

  // Builds the partition p of the scene of p's keys (counters_.n rectangles): the graph and the traversal
  // structure; the graph is kept with `keep_graph`.
  Staircase_partition_build(Partition& p, bool keep_graph) : p_(p)
  {
    time_into(p_.timings_.sweep, [&] { sweep(); });
    time_into(p_.timings_.chains, [&] { regions(keep_graph); });
    time_into(p_.timings_.division, [&] { edge_division(); });
  }

 private:
  static constexpr Index first_box_corner = 0;  // canonical bottom-left box corner, the start of region 0
  const Build_vertex& vertex(Index v) const { return p_.vertices_[static_cast<std::size_t>(v)]; }
  Build_vertex& vertex(Index v) { return p_.vertices_[static_cast<std::size_t>(v)]; }
  Lower_position& position(Index pos) { return p_.positions_[static_cast<std::size_t>(pos)]; }
  static std::size_t out_slot(Direction d) { return d == Direction::north ? 1 : 0; }

  // A coordinate as the traversal records hold it (Lower_position): the number for double, else its
  // double hint. The sweep carries it to the records (Vertex_values); an exact number is never copied (an
  // mpq_class is 32 bytes, and copying a lazy-exact handle updates a reference count that the other build
  // thread updates too, which serialises the two build threads).
  using Coordinate = typename Records::Record_number;
  // (Keys' hints are the values themselves for double.)
  Coordinate x_coordinate(Rank r) const { return static_cast<Coordinate>(p_.keys_.x_hint(r)); }
  Coordinate y_coordinate(Rank r) const { return static_cast<Coordinate>(p_.keys_.y_hint(r)); }
  // A wall end (rank and coordinate) as the sweep knows it when it creates a vertex.
  struct Wall {
    Rank rank;
    Coordinate at;
  };
  // What the traversal records of a vertex carry beyond its ranks, found by the sweep where it has them at
  // hand (the rectangle in sweep order, the open line): found later by rank, each would be a cache miss
  // in a table of 2n entries.
  struct Vertex_values {
    Coordinate x, y;
    Coordinate wall[2];  // per edge leaving v (east: 0, north: 1): the owner's wall end, if it has one
    Rank wall_rank[2];
  };

  Index add_vertex(Rank x, Rank y, Index h_owner, Index v_owner, Coordinate cx, Coordinate cy, Wall east_wall, Wall north_wall)
  {
    const Index id = static_cast<Index>(p_.vertices_.size());
    p_.vertices_.push_back(Build_vertex{x, y, h_owner, v_owner, {none, none, none, none}, {none, none}, {none, none}, {none, none}, {none, none}});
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
    ++p_.counters_.m_e;
  }
  void link_north(Index south_v, Index north_v)
  {
    adj(south_v, Direction::north) = north_v;
    adj(north_v, Direction::south) = south_v;
    ++p_.counters_.m_e;
  }

  // AL1 as one left-to-right sweep (docs/algorithm.md section 11); the graph is linked on the way.
  void sweep()
  {
    const std::size_t n = p_.counters_.n;
    p_.vertices_.reserve(3 * n + 4);  // 3n + 4 vertices without crossings (docs/algorithm.md section 5); more where rectangles overlap
    vertex_values_.reserve(3 * n + 4);
    const Rank near_x = p_.keys_.box_near_x(), far_x = p_.keys_.box_far_x(), near_y = p_.keys_.box_near_y(), far_y = p_.keys_.box_far_y();
    const Index o1 = add_box_vertex(near_x, far_y, box_bottom, box_left);
    const Index o2 = add_box_vertex(far_x, far_y, box_bottom, box_right);
    const Index o3 = add_box_vertex(far_x, near_y, box_top, box_right);
    const Index o4 = add_box_vertex(near_x, near_y, box_top, box_left);
    const Coordinate box_far_x = x_coordinate(far_x), box_far_y = y_coordinate(far_y);
    const Rank universe = static_cast<Rank>(p_.keys_.rank_count());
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
      if (!p_.keys_.is_rectangle_near_x(x)) continue;  // the box or a far side
      const std::size_t a = static_cast<std::size_t>(p_.keys_.owner_of_x(x));
      Item item;
      item.a = static_cast<Index>(a);
      item.px = x;
      item.py = p_.keys_.near_y(a);
      item.vy = p_.keys_.far_y(a);
      item.hx = p_.keys_.far_x(a);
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
    p_.p_vertex_.assign(n, none);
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
      p_.p_vertex_[ai] = p;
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
        if (px < l.end.rank) ++p_.counters_.n1;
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
        ++p_.counters_.chains;
      } else {
        Line& l = line[static_cast<std::size_t>(below)];
        const Index q = add_vertex(px, below, l.owner, a, item.x, l.y, l.end, left_wall);
        link_east(l.last, q);
        l.last = q;
        link_north(q, last_on_v);
        if (px > l.end.rank) {  // beyond H_b: free space, line b ends here
          open_lines.erase(below);
          ++p_.counters_.n2;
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
    p_.counters_.m_p = p_.vertices_.size();
  }

  // AL2 (docs/algorithm.md section 6): from each start vertex, the upper chain turns east whenever it can and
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
  static constexpr unsigned block_bits = 8;  // 256 vertices, 16 KiB of records: within the first-level cache
  static std::size_t block_of(Index v) { return static_cast<std::size_t>(v) >> block_bits; }
  using Buckets = std::vector<std::vector<Chain>>;

  void regions(bool keep_graph)
  {
    const Stopwatch walk_clock;
    const std::size_t max_regions = p_.counters_.formula_m_b();
    region_end_.assign(max_regions, none);
    upper_length_.assign(max_regions, none);
    lower_length_.assign(max_regions, none);
    const std::size_t blocks = block_of(static_cast<Index>(p_.vertices_.size())) + 1;
    Buckets bucket(blocks);
    Index started = 0;
    start_region(started, first_box_corner, 0, bucket);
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
    p_.counters_.m_b = static_cast<std::size_t>(started);
    p_.timings_.chains_walk = walk_clock.seconds();
    time_into(p_.timings_.chains_layout, [&] { lay_out_chains(keep_graph); });
  }

  // Region k = started starts at vertex s (read now: the lower chain that found it has just read it): both
  // chains take their first edge, the upper one north, the lower one east.
  void start_region(Index& started, Index s, std::size_t b, Buckets& bucket)
  {
    if (static_cast<std::size_t>(started) >= p_.counters_.formula_m_b()) throw Partition_error("AL2: more regions than Euler's formula allows");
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
    const std::size_t regions = p_.counters_.m_b;
    p_.lower_offset_.assign(regions + 1, 0);
    p_.upper_offset_.assign(regions + 1, 0);
    for (std::size_t k = 0; k < regions; ++k) {
      p_.lower_offset_[k + 1] = p_.lower_offset_[k] + lower_length_[k] + 1;
      p_.upper_offset_[k + 1] = p_.upper_offset_[k] + upper_length_[k] + 1;
    }
    const std::size_t lower_total = static_cast<std::size_t>(p_.lower_offset_[regions]);
    const std::size_t upper_total = static_cast<std::size_t>(p_.upper_offset_[regions]);
    // Every edge but the box's top and left sides (nothing ends on them) is in one lower chain, every edge
    // but its bottom and right sides (nothing starts below them) in one upper chain: the labels say which.
    if (lower_total + 2 != p_.counters_.m_e + regions) throw Partition_error("AL2: the lower chains do not hold every edge once");
    p_.positions_.resize(lower_total + 1);  // and a sentinel record after the last region
    p_.ranks_.resize(lower_total + 1);
    upper_entries_.resize(upper_total);
    if (keep_graph) {
      p_.upper_.resize(upper_total);
      p_.lower_.resize(lower_total);
    }
    const std::size_t count = p_.vertices_.size();
    for (std::size_t v = 0; v < count; ++v) {
      const Build_vertex& bv = p_.vertices_[v];
      const Vertex_values& values = vertex_values_[v];
      for (const Direction go : {Direction::east, Direction::north}) {
        if (!has(bv, go)) continue;
        const std::size_t d = out_slot(go);
        const Index below = bv.below[d], owner = d == 1 ? bv.v_owner : bv.h_owner;
        if ((below == none) != (owner == box_bottom || owner == box_right)) throw Partition_error("AL2: an edge is in no upper chain");
        if ((bv.above[d] == none) != (owner == box_top || owner == box_left)) throw Partition_error("AL2: an edge is in no lower chain");
        Index pos = none;
        if (bv.above[d] != none) {
          pos = p_.lower_offset_[static_cast<std::size_t>(bv.above[d])] + bv.lower_index[d];
          set_vertex(pos, bv, values);
          Lower_position& rec = position(pos);
          rec.below = below;
          rec.owner_and_direction = 2 * owner + (go == Direction::north ? 1 : 0);
          if (owner >= 0) {
            p_.ranks_[static_cast<std::size_t>(pos)].wall = values.wall_rank[d];
            rec.wall = values.wall[d];
          }
          if (keep_graph) p_.lower_[static_cast<std::size_t>(pos)] = static_cast<Index>(v);
        }
        if (below == none) continue;
        const std::size_t at = static_cast<std::size_t>(p_.upper_offset_[static_cast<std::size_t>(below)] + bv.upper_index[d]);
        upper_entries_[at] = Upper_entry{bv.x, bv.y, pos};
        if (keep_graph) p_.upper_[at] = static_cast<Index>(v);
      }
    }
    for (std::size_t k = 0; k < regions; ++k) {  // the end vertices
      const Index end = region_end_[k];
      const Build_vertex& bv = vertex(end);
      const Index pos = p_.lower_offset_[k + 1] - 1, at = p_.upper_offset_[k + 1] - 1;
      set_vertex(pos, bv, vertex_values_[static_cast<std::size_t>(end)]);
      upper_entries_[static_cast<std::size_t>(at)] = Upper_entry{bv.x, bv.y, none};
      if (keep_graph) {
        p_.lower_[static_cast<std::size_t>(pos)] = end;
        p_.upper_[static_cast<std::size_t>(at)] = end;
      }
    }
    p_.positions_.back() = sentinel_position();
    p_.ranks_.back() = Position_ranks{0, 0, 0};
    for (auto* v : {&region_end_, &upper_length_, &lower_length_}) std::remove_reference_t<decltype(*v)>().swap(*v);
    decltype(vertex_values_)().swap(vertex_values_);
  }
  // The records of a chain vertex with no edge yet (the vertex's ranks and coordinates).
  void set_vertex(Index pos, const Build_vertex& bv, const Vertex_values& values)
  {
    p_.ranks_[static_cast<std::size_t>(pos)] = Position_ranks{bv.x, bv.y, 0};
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

  // Mf/Ms/Mt (docs/algorithm.md section 7) by one merge per region: along Eu(k) and El(k) both coordinates are
  // non-decreasing, so the candidate bounds s and t and the breakpoint scans only move forward.
  // Pieces are stored as the merge emits them, region by region in upper-chain order: an edge's pieces are
  // consecutive, its El position names the first, and the first (whose breakpoint is unused) holds their
  // count. Piece 0 is an empty list (count 0) for the positions no region lies below.
  // Every piece after an edge's first consumes a breakpoint, a vertex of El(k) that the merge's x or y scan
  // then passes: so there are at most (upper edges) + 2 (El vertices) pieces, reserved up front.
  void edge_division()
  {
    internal::Large_vector<Mf_piece> emitted;
    emitted.reserve(1 + upper_entries_.size() + 2 * p_.positions_.size());
    emitted.push_back(Mf_piece{0, none, none});
    p_.piece_begin_.assign(p_.positions_.size(), 0);  // piece 0: the empty list (chain ends, the sentinel)
    double range_sum = 0;  // of t - s + 1 over the pieces: the counters' mean candidate range
    for (Index k = 0; k < static_cast<Index>(p_.region_count()); ++k) divide_region(k, emitted, range_sum);
    p_.pieces_.assign(emitted.begin(), emitted.end());  // exactly sized
    if (p_.pieces_.size() > 1) p_.counters_.mean_candidate_range = range_sum / static_cast<double>(p_.pieces_.size() - 1);
  }

  void divide_region(Index k, internal::Large_vector<Mf_piece>& emitted, double& range_sum)
  {
    const Upper_entry* u = upper_entries_.data() + p_.upper_offset_[static_cast<std::size_t>(k)];
    const std::size_t upper_size = static_cast<std::size_t>(p_.upper_offset_[static_cast<std::size_t>(k) + 1] - p_.upper_offset_[static_cast<std::size_t>(k)]);
    const Index base = p_.lower_position_begin(k);
    const Index m = p_.lower_position_end(k) - base - 1;  // El has edges 0..m-1
    const Position_ranks* const w = p_.ranks_.data() + base;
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
          emitted.push_back(Mf_piece{breakpoint_vertex == none ? none : base + breakpoint_vertex, base + s, base + t});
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
        emitted[first].vertex = pieces;
        Lower_position& rec = position(pos);
        p_.piece_begin_[static_cast<std::size_t>(pos)] = static_cast<Index>(first);
        // s and t only move forward along the edge: its first piece's s, its last piece's t.
        rec.span_first = emitted[first].s;
        rec.span_last = emitted.back().t;
      }
    }
  }

  Partition& p_;
  // While building: the values the records need per vertex, per region its chains' lengths and end vertex
  // (AL2), and Eu(k) as edge_division reads it.
  struct Upper_entry {
    Rank x, y;  // the vertex
    Index pos;  // the El position of the edge leaving it along Eu(k) (none: the box's top and left sides)
  };
  internal::Large_vector<Vertex_values> vertex_values_;
  internal::Large_vector<Index> region_end_, upper_length_, lower_length_;
  internal::Large_vector<Upper_entry> upper_entries_;
};

}  // namespace internal
}  // namespace staircast

#endif
