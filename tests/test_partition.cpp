// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The staircase partition against independent checks: the paper's naive AL1 (list for list), CGAL's
// Arrangement_2 (counts, faces, sides; docs/partition.md section 4) and the formulas m_p, m_e, m_b, on
// thousands of generated degenerate scenes in all four quadrants, under every kernel's number type, and on
// the real VLSI scenes.
#include "test_support.h"

#include <staircast/validate/naive_al1.h>
#include <staircast/partition/Crossing_count_2.h>

#include <staircast/kernel/Supported_kernels.h>
#include <staircast/kernel/number_conversions.h>
#include <staircast/partition/Staircase_partition_2.h>
#include <staircast/io/scene_io.h>
#include <staircast/validate/Arrangement_check_2.h>
#include <staircast/validate/generators.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <functional>

using namespace staircast;
using Q = CGAL::Exact_rational;
using Point = staircast::Al1_lists::Point;

namespace {
const Partition_options keep_graph{true};
}

namespace {

// Lh(i), Lv(i) and the box-side lists read back from the partition's graph.
template <class FT>
staircast::Al1_lists lists_of(const Staircase_partition_2<FT>& part)
{
  using Part = Staircase_partition_2<FT>;
  staircast::Al1_lists out;
  const std::size_t n = part.counters().n;
  out.horizontal.resize(n);
  out.vertical.resize(n);
  const auto at = [&](typename Part::Index v) { return Point{part.vertex_x(v), part.vertex_y(v)}; };
  for (std::size_t i = 0; i < n; ++i) {
    const auto owner = static_cast<typename Part::Index>(i);
    for (auto v = part.top_left_vertex(i); v != Part::none && part.horizontal_owner(v) == owner;
         v = part.neighbor(v, Direction::east))
      out.horizontal[i].push_back(at(v));
    for (auto v = part.top_left_vertex(i); v != Part::none && part.vertical_owner(v) == owner;
         v = part.neighbor(v, Direction::south))
      out.vertical[i].push_back(at(v));
  }
  // Bottom side from O1 to O2, right side from O2 to O3, without the corners.
  for (auto v = part.neighbor(part.corner_o1(), Direction::east); part.neighbor(v, Direction::east) != Part::none;
       v = part.neighbor(v, Direction::east))
    out.bottom.push_back(at(v));
  for (auto v = part.neighbor(part.corner_o2(), Direction::north); part.neighbor(v, Direction::north) != Part::none;
       v = part.neighbor(v, Direction::north))
    out.right.push_back(at(v));
  out.n1 = part.counters().n1;
  out.n2 = part.counters().n2;
  return out;
}

void require_same_lists(const staircast::Al1_lists& naive, const staircast::Al1_lists& sweep)
{
  REQUIRE(naive.n1 == sweep.n1);
  REQUIRE(naive.n2 == sweep.n2);
  REQUIRE(naive.horizontal == sweep.horizontal);
  REQUIRE(naive.vertical == sweep.vertical);
  REQUIRE(naive.bottom == sweep.bottom);
  REQUIRE(naive.right == sweep.right);
}

using Scene_generator = std::function<Scene_2<double>(std::uint64_t seed)>;

std::vector<std::pair<std::string, Scene_generator>> generators()
{
  return {
      {"paper", [](std::uint64_t s) { return generate_paper_scene(1 + s % 40, s); }},
      {"grid", [](std::uint64_t s) { return generate_grid_scene(1 + s % 30, 1 + static_cast<std::int64_t>(s % 8), s); }},
      {"nested", [](std::uint64_t s) { return generate_nested_scene(1 + s % 25, 2 + static_cast<std::int64_t>(s % 10), s); }},
      // Sides U(0, 10/n): many overlaps, many crossings.
      {"overlapping", [](std::uint64_t s) { return generate_paper_scene(1 + s % 30, s + 99, 10.0); }},
  };
}

}  // namespace

TEST_CASE("the sweep gives the naive AL1's lists, list for list", "[partition][al1]")
{
  for (const auto& [name, gen] : generators())
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
      const Scene_2<double> scene = gen(seed);
      for (Quadrant_2 q : Quadrant_2::all()) {
        INFO(name << " seed " << seed << " quadrant " << q.name());
        const Staircase_partition_2<double> part(scene, q, keep_graph);
        require_same_lists(staircast::naive_al1(part.keys(), scene.size()), lists_of(part));
      }
    }
}

TEST_CASE("crossing_bound bounds n1 from above, and equals it on scenes in general position", "[partition][al1]")
{
  // The bound a memory budget is checked against before any structure is built: never below the
  // partition's n1 (degenerate scenes: shared coordinates, touching sides, nesting), n1 itself when no two
  // coordinates coincide (the paper's scenes).
  std::size_t strict = 0;
  for (std::uint64_t s = 0; s < 300; ++s) {
    const Scene_2<double> degenerate = s % 2 ? generate_grid_scene(1 + s % 40, 1 + static_cast<std::int64_t>(s % 9), s)
                                             : generate_nested_scene(1 + s % 30, 2 + static_cast<std::int64_t>(s % 10), s);
    const Scene_2<double> general = generate_paper_scene(1 + s % 200, s, 2.5 * double(1 + s % 40));
    for (Quadrant_2 q : Quadrant_2::all()) {
      const std::size_t n1 = Staircase_partition_2<double>(degenerate, q).counters().n1;
      REQUIRE(crossing_bound(degenerate, q) >= n1);
      strict += crossing_bound(degenerate, q) > n1;
      REQUIRE(crossing_bound(general, q) == Staircase_partition_2<double>(general, q).counters().n1);
    }
  }
  CHECK(strict > 0);  // ties were met, where the bound counts touching sides too
}

TEST_CASE("the partition agrees with Arrangement_2 and the formulas on 1000 scenes per generator", "[partition][arrangement]")
{
  for (const auto& [name, gen] : generators()) {
    std::size_t checked = 0;
    for (std::uint64_t seed = 0; seed < 1000; ++seed) {
      const Scene_2<double> scene = gen(seed);
      for (Quadrant_2 q : Quadrant_2::all()) {
        const Staircase_partition_2<double> part(scene, q, keep_graph);
        const Arrangement_check_report r = check_with_arrangement(part);
        INFO(name << " seed " << seed << " quadrant " << q.name() << ": " << (r.problems.empty() ? "" : r.problems.front()));
        REQUIRE(r.counts_match);
        REQUIRE(r.faces_match);
        REQUIRE(r.sides_match);
        // Every region is a staircase: its two chains climb (x and y never decrease).
        for (std::size_t k = 0; k < part.region_count(); ++k)
          for (auto chain : {std::make_pair(part.upper_begin(k), part.upper_end(k)), std::make_pair(part.lower_begin(k), part.lower_end(k))})
            for (auto v = chain.first; v + 1 != chain.second; ++v)
              REQUIRE((part.vertex_x(v[1]) >= part.vertex_x(v[0]) && part.vertex_y(v[1]) >= part.vertex_y(v[0])));
        ++checked;
      }
    }
    CHECK(checked == 4000);
  }
}

// The partition depends on the number type alone (double for the double and epick kernels, lazy-exact for
// epeck), and every decision of its build compares input coordinates: each must build exactly the
// partition of the exact rational number type (ranks, graph, regions, the traversal records, pieces).
TEMPLATE_TEST_CASE("every number type builds the exact kernel's partition", "[partition][kernels]", double, Kernel_epeck::FT)
{
  using FT = TestType;
  using Exact_FT = Kernel_exact::FT;
  for (const auto& [name, gen] : generators())
    for (std::uint64_t seed = 0; seed < 150; ++seed) {
      const Scene_2<double> scene = gen(seed);
      const Scene_2<FT> converted = convert_scene<FT>(scene);
      const Scene_2<Exact_FT> exact = convert_scene<Exact_FT>(scene);
      for (Quadrant_2 q : Quadrant_2::all()) {
        INFO(name << " seed " << seed << " quadrant " << q.name());
        const Staircase_partition_2<Exact_FT> a(exact, q, keep_graph);
        const Staircase_partition_2<FT> b(converted, q, keep_graph);
        REQUIRE(a.vertex_count() == b.vertex_count());
        REQUIRE(a.region_count() == b.region_count());
        for (std::size_t v = 0; v < a.vertex_count(); ++v) {
          const auto i = static_cast<std::int32_t>(v);
          REQUIRE(a.vertex_x(i) == b.vertex_x(i));
          REQUIRE(a.vertex_y(i) == b.vertex_y(i));
          for (Direction d : {Direction::north, Direction::east, Direction::south, Direction::west})
            REQUIRE(a.neighbor(i, d) == b.neighbor(i, d));
        }
        for (std::size_t e = 0; e < 2 * a.vertex_count(); ++e) {
          const auto id = static_cast<std::int32_t>(e);
          REQUIRE(a.region_below(id) == b.region_below(id));
          REQUIRE(a.piece_end(id) == b.piece_end(id));
        }
        for (std::int32_t k = 0; k < static_cast<std::int32_t>(a.region_count()); ++k) {
          REQUIRE(a.lower_position_begin(k) == b.lower_position_begin(k));
          REQUIRE(a.lower_position_end(k) == b.lower_position_end(k));
          for (std::int32_t pos = a.lower_position_begin(k); pos + 1 < a.lower_position_end(k); ++pos) {
            REQUIRE(a.lower_x(pos) == b.lower_x(pos));
            REQUIRE(a.lower_y(pos) == b.lower_y(pos));
            REQUIRE(a.lower_edge_owner(pos) == b.lower_edge_owner(pos));
            REQUIRE(a.lower_edge_below(pos) == b.lower_edge_below(pos));
            REQUIRE(a.lower_edge_span_first(pos) == b.lower_edge_span_first(pos));
            REQUIRE(a.lower_edge_span_last(pos) == b.lower_edge_span_last(pos));
            REQUIRE(Q(internal::exact_value(a.lower_x_value(pos))) == Q(internal::exact_value(b.lower_x_value(pos))));
          }
        }
      }
    }
}

TEST_CASE("keys derived by reflection equal keys sorted for the quadrant", "[partition][keys]")
{
  for (const auto& [name, gen] : generators())
    for (std::uint64_t seed = 0; seed < 200; ++seed) {
      const Scene_2<double> scene = gen(seed);
      const Symbolic_keys_2<double> reference(scene, Quadrant_2(false, false));
      for (Quadrant_2 q : Quadrant_2::all()) {
        INFO(name << " seed " << seed << " quadrant " << q.name());
        const Symbolic_keys_2<double> sorted(scene, q), derived(reference, q);
        for (std::size_t i = 0; i < scene.size(); ++i) {
          REQUIRE(sorted.near_x(i) == derived.near_x(i));
          REQUIRE(sorted.far_x(i) == derived.far_x(i));
          REQUIRE(sorted.near_y(i) == derived.near_y(i));
          REQUIRE(sorted.far_y(i) == derived.far_y(i));
        }
        REQUIRE(sorted.box_near_x() == derived.box_near_x());
        REQUIRE(sorted.box_far_y() == derived.box_far_y());
        for (std::int32_t r = 0; r < static_cast<std::int32_t>(sorted.rank_count()); ++r) {
          REQUIRE(sorted.x_value(r) == derived.x_value(r));
          REQUIRE(sorted.x_key(r).sign == derived.x_key(r).sign);
          REQUIRE(sorted.y_key(r).symbol == derived.y_key(r).symbol);
        }
      }
    }
}

TEST_CASE("Mf pieces cover every upper edge and bound the candidates within the lower chain", "[partition][mf]")
{
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    const Scene_2<double> scene = generators()[seed % 4].second(seed);
    for (Quadrant_2 q : Quadrant_2::all()) {
      const Staircase_partition_2<double> part(scene, q, keep_graph);
      for (std::int32_t k = 0; k < static_cast<std::int32_t>(part.region_count()); ++k) {
        const auto m = static_cast<std::int32_t>(part.lower_end(k) - part.lower_begin(k)) - 1;
        for (auto u = part.upper_begin(k); u + 1 != part.upper_end(k); ++u) {
          const auto e = part.edge_between(u[0], u[1]);
          REQUIRE(part.region_below(e) == k);
          if (part.edge_owner(e) == Staircase_partition_2<double>::box_top || part.edge_owner(e) == Staircase_partition_2<double>::box_left) {
            REQUIRE(part.position_of_edge(e) == Staircase_partition_2<double>::none);  // never crossed from inside
            continue;
          }
          REQUIRE(part.piece_end(e) > part.piece_begin(e));
          const auto base = part.lower_position_begin(k);  // pieces name positions; the chain's offsets here
          // The edge's span: from its first piece's s (checked below against the definition) to its last
          // piece's t, and it holds every piece's range.
          const auto pos_e = part.position_of_edge(e);
          REQUIRE(part.lower_edge_span_first(pos_e) == part.piece_s(part.piece_begin(e)));
          REQUIRE(part.lower_edge_span_last(pos_e) == part.piece_t(part.piece_end(e) - 1));
          for (auto p = part.piece_begin(e); p < part.piece_end(e); ++p) {
            REQUIRE(0 <= part.piece_s(p) - base);
            REQUIRE(part.piece_s(p) <= part.piece_t(p));
            REQUIRE(part.piece_t(p) - base < m);
            const auto pos = part.position_of_edge(e);
            if (p > part.piece_begin(e) + 1) REQUIRE(part.piece_breakpoint(p, pos) > part.piece_breakpoint(p - 1, pos));
            // (s, t) by their definition (docs/algorithm.md section 7) at a point Q inside the piece, in rank
            // coordinates: s = min{j : w_{j+1}.x > Q.x}, t = max{j : w_j.y < Q.y}.
            const bool vertical = Staircase_partition_2<double>::edge_is_vertical(e);
            const double lo = p > part.piece_begin(e) ? part.piece_breakpoint(p, pos)
                                                      : (vertical ? part.vertex_y(u[0]) : part.vertex_x(u[0]));
            const double hi = p + 1 < part.piece_end(e) ? part.piece_breakpoint(p + 1, pos)
                                                        : (vertical ? part.vertex_y(u[1]) : part.vertex_x(u[1]));
            const double qx = vertical ? part.vertex_x(u[0]) : (lo + hi) / 2, qy = vertical ? (lo + hi) / 2 : part.vertex_y(u[0]);
            const auto w = part.lower_begin(k);
            std::int32_t s = 0, t = 0;
            while (!(part.vertex_x(w[s + 1]) > qx)) ++s;
            for (std::int32_t j = 0; j < m; ++j)
              if (part.vertex_y(w[j]) < qy) t = j;
            REQUIRE(part.piece_s(p) - base == s);
            REQUIRE(part.piece_t(p) - base == t);
            REQUIRE(part.lower_edge_span_first(pos_e) <= part.piece_s(p));
            REQUIRE(part.piece_t(p) <= part.lower_edge_span_last(pos_e));
          }
        }
      }
    }
  }
}

TEST_CASE("a partition built without Mf pieces keeps the same spans and reports no pieces", "[partition][mf]")
{
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Scene_2<double> scene = generators()[seed % 4].second(seed);
    for (Quadrant_2 q : Quadrant_2::all()) {
      Partition_options spans_only = keep_graph;
      spans_only.keep_pieces = false;
      const Staircase_partition_2<double> with(scene, q, keep_graph), without(scene, q, spans_only);
      REQUIRE(with.has_pieces());
      REQUIRE_FALSE(without.has_pieces());
      REQUIRE(without.bytes() < with.bytes());
      REQUIRE(without.region_count() == with.region_count());
      for (std::int32_t k = 0; k < static_cast<std::int32_t>(with.region_count()); ++k)
        for (auto pos = with.lower_position_begin(k); pos + 1 < with.lower_position_end(k); ++pos) {
          REQUIRE(without.lower_edge_below(pos) == with.lower_edge_below(pos));
          REQUIRE(without.lower_edge_span_first(pos) == with.lower_edge_span_first(pos));
          REQUIRE(without.lower_edge_span_last(pos) == with.lower_edge_span_last(pos));
        }
      for (std::size_t v = 0; v < without.vertex_count(); ++v)
        for (Direction d : {Direction::east, Direction::north}) {
          const auto e = Staircase_partition_2<double>::edge_id(static_cast<std::int32_t>(v), d);
          if (!without.edge_exists(e)) continue;
          REQUIRE(without.piece_begin(e) == 0);
          REQUIRE(without.piece_end(e) == 0);
        }
    }
  }
}

TEST_CASE("the real VLSI scenes give consistent partitions in all quadrants", "[partition][data]")
{
  const std::filesystem::path dir = staircast_test::real_scene_dir();
  if (!std::filesystem::exists(dir)) {
    FAIL("scenes/real/ not found: the real scenes are part of the repository");
    return;
  }
  for (const char* name : {"gcd_nangate45_routed_metal2.csv", "gcd_nangate45_routed_metal3.csv", "asap7_aes_placed.csv"}) {
    const Scene_2<double> scene = read_scene<double>((dir / name).string());
    for (Quadrant_2 q : Quadrant_2::all()) {
      INFO(name << " quadrant " << q.name());
      const Staircase_partition_2<double> part(scene, q, keep_graph);
      const Partition_counters& c = part.counters();
      CHECK(c.m_p == c.formula_m_p());
      CHECK(c.m_e == c.formula_m_e());
      CHECK(c.m_b == c.formula_m_b());
      if (scene.size() < 5000 || q.index() == 0) {  // the arrangement of the 22k-cell placement once
        const Arrangement_check_report r = check_with_arrangement(part);
        INFO((r.problems.empty() ? "" : r.problems.front()));
        CHECK(r.consistent());
      }
      if (scene.size() < 2000) require_same_lists(staircast::naive_al1(part.keys(), scene.size()), lists_of(part));
    }
  }
}
