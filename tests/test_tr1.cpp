// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// TR1 on the real VLSI scenes (scenes/real/, copied from ../shared/data/) against TR2, with the rays that stress them: aimed exactly at
// cell corners, grazing every row boundary, axis-parallel, from origins on sides, at corners, inside cells and
// outside the box; both modes; under epick, epeck and exact. Plus: batches equal one-by-one tracing, lazy
// quadrants, and both point-location schemes.
#include "test_support.h"

#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/partition/Staircase_partition_2.h>
#include <staircast/trace/Brute_force_tracer_2.h>
#include <staircast/trace/Line_walk_point_location_2.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/io/scene_io.h>
#include <staircast/validate/generators.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <set>

using namespace staircast;

namespace {

std::filesystem::path real_scene_dir_path() { return staircast_test::real_scene_dir(); }

// Degenerate rays for a scene with integer coordinates (all differences below are exact in doubles).
std::vector<Query_ray_2<double>> stress_rays(const Scene_2<double>& s, std::size_t per_kind, std::uint64_t seed)
{
  Random_source rng(seed);
  const auto& r = s.rectangles();
  const auto cell = [&] { return r[static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(r.size()) - 1))]; };
  const auto corner = [&](const Rectangle_2<double>& c, int k) {
    return std::make_pair(k & 1 ? c.xmax : c.xmin, k & 2 ? c.ymax : c.ymin);
  };
  std::vector<Query_ray_2<double>> rays;
  const Rectangle_2<double>& box = s.box();
  // 1. Aimed exactly at a corner of a cell, from a corner of another cell (ties at shared corners).
  for (std::size_t i = 0; i < per_kind; ++i) {
    const auto from = corner(cell(), static_cast<int>(rng.integer(0, 3)));
    const auto to = corner(cell(), static_cast<int>(rng.integer(0, 3)));
    if (from == to) continue;
    rays.emplace_back(from.first, from.second, to.first - from.first, to.second - from.second);
  }
  // 2. Grazing every row boundary: horizontal rays along each distinct y, from outside the box on both sides.
  std::set<double> ys;
  for (const auto& c : r) {
    ys.insert(c.ymin);
    ys.insert(c.ymax);
  }
  std::size_t k = 0;
  for (double y : ys)
    if (k++ % std::max<std::size_t>(1, ys.size() / per_kind) == 0) {
      rays.emplace_back(box.xmin - 7, y, 1, 0);
      rays.emplace_back(box.xmax + 7, y, -1, 0);
    }
  // 3. Axis-parallel rays from corners and from inside cells; 4. origins on sides and inside cells with
  //    small integer directions (through further corners); 5. origins outside the box.
  for (std::size_t i = 0; i < per_kind; ++i) {
    const auto c = cell();
    const auto p = corner(c, static_cast<int>(rng.integer(0, 3)));
    const double dirs[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    const auto& d = dirs[rng.integer(0, 3)];
    rays.emplace_back(p.first, p.second, d[0], d[1]);
    const double mx = std::floor((c.xmin + c.xmax) / 2), my = std::floor((c.ymin + c.ymax) / 2);
    rays.emplace_back(mx, my, d[1], d[0]);                    // inside (or on) the cell, axis-parallel
    rays.emplace_back(c.xmin, my, double(rng.integer(-4, 4)) * 27, double(rng.integer(1, 4)) * 54);  // on a side
    rays.emplace_back(box.xmin - double(rng.integer(1, 1000)), box.ymax + double(rng.integer(1, 1000)),
                      double(rng.integer(1, 9)) * 100, -double(rng.integer(1, 9)) * 100);  // outside, upper left
    rays.emplace_back(box.xmax + 5, my, -1, double(rng.integer(-2, 2)) / 64);  // outside, right
  }
  return rays;
}

template <class K>
void compare_on_scene(const Scene_2<double>& scene0, const std::vector<Query_ray_2<double>>& rays0,
                      const std::vector<Ray_hit_2<double>>& oracle_closed, const std::vector<Ray_hit_2<double>>& oracle_excl)
{
  using Traits = Ray_shooting_traits_2<K>;
  using FT = typename K::FT;
  const Scene_2<FT> scene = convert_scene<FT>(scene0);
  Tracer_options paper_steps;
  paper_steps.narrowing = Narrowing::mf_pieces;
  internal::Tr1_tuning line_in_pieces;  // single rays walked in pieces, one from every fourth anchor row (column)
  line_in_pieces.ask_ahead_from_bytes = 0;
  line_in_pieces.pieces_from_bytes = 0;
  line_in_pieces.piece_lines = 4;
  const Staircase_tracer_2<Traits> by_span(scene), by_pieces(scene, paper_steps), in_pieces(scene, Traits(), Tracer_options(), line_in_pieces);
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < rays0.size(); ++i) {
    const Query_ray_2<FT> ray(FT(rays0[i].ox), FT(rays0[i].oy), FT(rays0[i].dx), FT(rays0[i].dy));
    for (int m = 0; m < 6; ++m) {
      const auto& tr1 = m < 2 ? by_span : m < 4 ? by_pieces : in_pieces;
      const auto h = tr1.first_hit(ray, m % 2 ? Origin_mode::exclude_origin : Origin_mode::closed);
      const auto& want = m % 2 ? oracle_excl[i] : oracle_closed[i];
      if (h.kind() != want.kind() || h.feature() != want.feature() || (h.is_hit() && h.rectangle() != want.rectangle())) {
        if (++mismatches <= 5)
          FAIL_CHECK(Kernel_name<K>::value << " ray " << i << " (" << rays0[i].ox << "," << rays0[i].oy << ") d (" << rays0[i].dx
                                           << "," << rays0[i].dy << ") mode " << m % 2 << (m < 2 ? " span" : m < 4 ? " Mf pieces" : " line in pieces") << ": tr1 " << to_string(h.feature())
                                           << " " << (h.is_hit() ? (long long)h.rectangle() : -1LL) << ", tr2 "
                                           << to_string(want.feature()) << " " << (want.is_hit() ? (long long)want.rectangle() : -1LL));
      }
    }
  }
  CHECK(mismatches == 0);
}

}  // namespace

TEST_CASE("TR1 equals TR2 on the real VLSI scenes with degenerate rays", "[tr1][data]")
{
  if (!std::filesystem::exists(real_scene_dir_path())) {
    FAIL("scenes/real/ not found: the real scenes are part of the repository");
    return;
  }
  using Oracle = Brute_force_tracer_2<Ray_shooting_traits_2<Kernel_epick>>;  // exact decisions (unit.oracle)
  std::size_t total = 0;
  for (const char* name : {"asap7_aes_placed.csv", "gcd_nangate45_routed_metal2.csv", "gcd_nangate45_routed_metal3.csv"}) {
    INFO(name);
    const Scene_2<double> scene = read_scene<double>((real_scene_dir_path() / name).string());
    const auto rays = stress_rays(scene, 150, 17);
    const Oracle tr2(scene);
    std::vector<Ray_hit_2<double>> closed, excl;
    for (const auto& r : rays) {
      closed.push_back(tr2.first_hit(r, Origin_mode::closed));
      excl.push_back(tr2.first_hit(r, Origin_mode::exclude_origin));
    }
    compare_on_scene<Kernel_epick>(scene, rays, closed, excl);
    compare_on_scene<Kernel_epeck>(scene, rays, closed, excl);
    compare_on_scene<Kernel_exact>(scene, rays, closed, excl);
    total += rays.size();
  }
  CHECK(total > 2000);
}

TEMPLATE_LIST_TEST_CASE("TR1 batches equal one-by-one tracing", "[tr1][batch]", Exact_predicates_kernels)
{
  using Traits = Ray_shooting_traits_2<TestType>;
  using FT = typename TestType::FT;
  const Scene_2<double> s0 = generate_grid_scene(300, 40, 5);
  const Scene_2<FT> scene = convert_scene<FT>(s0);
  std::vector<Query_ray_2<FT>> rays;
  for (const auto& r : generate_grid_rays(40, 3000, 6)) rays.emplace_back(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy));
  const Staircase_tracer_2<Traits> sequential(scene), parallel(scene);
  std::vector<Ray_hit_2<FT>> one_by_one;
  for (const auto& r : rays) one_by_one.push_back(sequential.first_hit(r));
  // The parallel tracer builds its quadrants lazily from several threads at once.
  const auto batch = parallel.trace_batch(rays, Origin_mode::closed, 4);
  REQUIRE(batch.size() == one_by_one.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    REQUIRE(batch[i].same_answer(one_by_one[i]));
    if (!batch[i].is_miss()) REQUIRE(batch[i].t() == one_by_one[i].t());
  }
  for (Quadrant_2 q : Quadrant_2::all()) CHECK(parallel.is_built(q));
}

// The memory-access schemes take the steps of the plain walk, so they give its answers; on small scenes
// they are off (they pay only beyond the caches), so here they are forced on through the tuning: trace_batch
// with interleaved walks, walks asking for memory ahead and looking ahead along the line, and single rays
// walked in pieces from every anchor row (every third row), each checked against the exact oracle and
// against the plain walk, whose prefetches then also run under the sanitizers.
TEMPLATE_LIST_TEST_CASE("TR1's memory-access schemes give the plain walk's answers", "[tr1][batch][lanes]", Exact_predicates_kernels)
{
  using Traits = Ray_shooting_traits_2<TestType>;
  using FT = typename TestType::FT;
  using Oracle = Brute_force_tracer_2<Ray_shooting_traits_2<Kernel_epick>>;  // exact decisions on double input
  std::vector<Scene_2<double>> scenes = {generate_grid_scene(400, 30, 8), generate_grid_scene(150, 12, 9), generate_paper_scene(500, 3)};
  scenes.push_back(read_scene<double>((real_scene_dir_path() / "gcd_nangate45_routed_metal2.csv").string()));
  std::size_t total = 0;
  for (Narrowing narrowing : {Narrowing::edge_span, Narrowing::mf_pieces}) {
    for (const Scene_2<double>& scene0 : scenes) {
      const Tracer_options options{narrowing};
      internal::Tr1_tuning interleaved;
      interleaved.interleave_from = 0;
      interleaved.ask_ahead_from_bytes = 0;
      internal::Tr1_tuning ahead_tuning;
      ahead_tuning.ask_ahead_from_bytes = 0;
      ahead_tuning.look_ahead_from_bytes = 0;
      internal::Tr1_tuning pieces_tuning = ahead_tuning;  // single rays walked in pieces, a piece every row or third row
      pieces_tuning.pieces_from_bytes = 0;
      pieces_tuning.piece_lines = narrowing == Narrowing::edge_span ? 1 : 3;
      const auto rays0 = stress_rays(scene0, 120, 23);
      const Scene_2<FT> scene = convert_scene<FT>(scene0);
      std::vector<Query_ray_2<FT>> rays;
      for (const auto& r : rays0) rays.emplace_back(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy));
      const Oracle tr2(scene0);
      const Staircase_tracer_2<Traits> one(scene, options), lanes(scene, Traits(), options, interleaved), ahead(scene, Traits(), options, ahead_tuning),
          pieces(scene, Traits(), options, pieces_tuning);
      for (Origin_mode mode : {Origin_mode::closed, Origin_mode::exclude_origin}) {
        const auto batch = lanes.trace_batch(rays, mode, 2);
        REQUIRE(batch.size() == rays.size());
        for (std::size_t i = 0; i < rays.size(); ++i) {
          const auto want = tr2.first_hit(rays0[i], mode);
          const auto single = one.first_hit(rays[i], mode);
          INFO("ray " << i << " mode " << (mode == Origin_mode::closed ? "closed" : "exclude-origin")
                      << (narrowing == Narrowing::edge_span ? " span" : " pieces"));
          REQUIRE(batch[i].kind() == want.kind());
          REQUIRE(batch[i].feature() == want.feature());
          if (batch[i].is_hit()) REQUIRE(batch[i].rectangle() == want.rectangle());
          REQUIRE(batch[i].same_answer(single));
          if (!batch[i].is_miss()) REQUIRE(batch[i].t() == single.t());
          const auto looking_ahead = ahead.first_hit(rays[i], mode);
          REQUIRE(looking_ahead.same_answer(single));
          if (!single.is_miss()) REQUIRE(looking_ahead.t() == single.t());
          const auto in_pieces = pieces.first_hit(rays[i], mode);
          REQUIRE(in_pieces.same_answer(single));
          if (!single.is_miss()) REQUIRE(in_pieces.t() == single.t());
        }
        total += rays.size();
      }
    }
  }
  CHECK(total > 4000);
}

// Coordinates that are not doubles (thirds) take the comparison sorts of the keys and of the stabbing grid
// instead of the radix sorts on doubles. Scaling by a positive 1/3 keeps every order, so the partition
// must be the one of the unscaled scene, rank for rank, and TR1 must answer as TR2 under the same kernel.
TEMPLATE_TEST_CASE("TR1 on coordinates that are not doubles equals TR2", "[tr1][rational]", Kernel_epeck, Kernel_exact)
{
  using Traits = Ray_shooting_traits_2<TestType>;
  using FT = typename TestType::FT;
  std::size_t total = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Scene_2<double> g = generate_grid_scene(200, 24, seed);  // ties, duplicates, zero-size rectangles
    const auto third = [](double v) { return FT(FT(v) / FT(3)); };  // FT(...): no mpq expression template of temporaries
    std::vector<Rectangle_2<FT>> rects;
    for (const auto& r : g.rectangles()) rects.push_back({third(r.xmin), third(r.ymin), third(r.xmax), third(r.ymax)});
    const Rectangle_2<double>& b = g.box();
    const Scene_2<FT> scaled(std::move(rects), Rectangle_2<FT>{third(b.xmin), third(b.ymin), third(b.xmax), third(b.ymax)});
    const Scene_2<FT> plain = convert_scene<FT>(g);
    for (Quadrant_2 q : Quadrant_2::all()) {
      const Staircase_partition_2<FT> ps(scaled, q), pp(plain, q);
      REQUIRE(ps.counters().m_b == pp.counters().m_b);
      REQUIRE(ps.counters().n1 == pp.counters().n1);
      REQUIRE(ps.counters().n2 == pp.counters().n2);
      for (std::size_t i = 0; i < g.size(); ++i) {
        REQUIRE(ps.keys().near_x(i) == pp.keys().near_x(i));
        REQUIRE(ps.keys().far_y(i) == pp.keys().far_y(i));
      }
    }
    const Staircase_tracer_2<Traits> tr1(scaled);
    const Brute_force_tracer_2<Traits> tr2(scaled);
    for (const auto& r : generate_grid_rays(24, 150, seed + 50)) {
      const Query_ray_2<FT> ray(third(r.ox), third(r.oy), FT(r.dx), FT(r.dy));
      for (Origin_mode mode : {Origin_mode::closed, Origin_mode::exclude_origin}) {
        const auto a = tr1.first_hit(ray, mode), want = tr2.first_hit(ray, mode);
        REQUIRE(a.same_answer(want));
        if (!a.is_miss()) REQUIRE(a.t() == want.t());
        ++total;
      }
    }
  }
  CHECK(total > 3000);
}

TEST_CASE("TR1 builds only the quadrants its rays need", "[tr1][lazy]")
{
  using Traits = Ray_shooting_traits_2<Kernel_epick>;
  const Staircase_tracer_2<Traits> tr1(generate_paper_scene(200, 1));
  tr1.first_hit({0.5, 0.5, 1, -1});
  tr1.first_hit({0.5, 0.5, 0, -1});  // dx = 0 counts as x+: the same quadrant
  CHECK(tr1.is_built(Quadrant_2(false, false)));
  CHECK_FALSE(tr1.is_built(Quadrant_2(true, false)));
  CHECK_FALSE(tr1.is_built(Quadrant_2(false, true)));
  CHECK_FALSE(tr1.is_built(Quadrant_2(true, true)));
  tr1.first_hit({0.5, 0.5, -1, 1});
  CHECK(tr1.is_built(Quadrant_2(true, true)));
}

TEST_CASE("both point-location schemes give TR2's answers", "[tr1][location]")
{
  using Traits = Ray_shooting_traits_2<Kernel_epeck>;
  using FT = Kernel_epeck::FT;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    const Scene_2<FT> scene = convert_scene<FT>(seed % 2 ? generate_grid_scene(60, 12, seed) : generate_nested_scene(40, 10, seed));
    const Brute_force_tracer_2<Traits> tr2(scene);
    for (double density : {0.2, 1.0, 4.0}) {
      internal::Tr1_tuning tuning;
      tuning.anchor_density = density;
      const Staircase_tracer_2<Traits> grid(scene, Traits(), Tracer_options(), tuning);
      const Staircase_tracer_2<Traits, Line_walk_point_location_2<Traits>> walk(scene);
      for (const auto& r : generate_grid_rays(12, 100, seed + 3)) {
        const Query_ray_2<FT> ray(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy));
        for (Origin_mode mode : {Origin_mode::closed, Origin_mode::exclude_origin}) {
          const auto want = tr2.first_hit(ray, mode);
          REQUIRE(grid.first_hit(ray, mode).same_answer(want));
          REQUIRE(walk.first_hit(ray, mode).same_answer(want));
        }
      }
    }
  }
}

// Point location starts from the anchor grid, whose anchors lie at key values (rectangle and box sides):
// origins at every pair of a scene's side coordinates include every anchor, for any density, and the
// points where the symbolic rules decide which region holds an anchor on an edge's line. TR1 must give
// TR2's answer from each of them in each quadrant (epick: exact on doubles), also with the line walked in
// pieces from every anchor row or column it crosses (its crossings there are anchors and side lines).
TEST_CASE("TR1 from every pair of side coordinates equals TR2", "[tr1][location][anchors]")
{
  using Traits = Ray_shooting_traits_2<Kernel_epick>;
  std::size_t origins = 0;
  for (std::uint64_t seed = 0; seed < 24; ++seed) {
    const Scene_2<double> scene = seed % 3 == 0 ? generate_grid_scene(30, 8, seed)
                                  : seed % 3 == 1 ? generate_nested_scene(25, 8, seed)
                                                  : generate_paper_scene(30, seed);
    std::set<double> xs = {scene.box().xmin, scene.box().xmax}, ys = {scene.box().ymin, scene.box().ymax};
    for (const auto& r : scene.rectangles()) {
      xs.insert({r.xmin, r.xmax});
      ys.insert({r.ymin, r.ymax});
    }
    const Brute_force_tracer_2<Traits> tr2(scene);
    for (double density : {0.5, 1.0, 3.0}) {
      internal::Tr1_tuning tuning;
      tuning.anchor_density = density;
      const Staircase_tracer_2<Traits> tr1(scene, Traits(), Tracer_options(), tuning);
      // Walked in pieces from every anchor row (column) the line crosses: its lines pass through anchors.
      internal::Tr1_tuning every_line = tuning;
      every_line.pieces_from_bytes = 0;
      every_line.piece_lines = 1;
      const Staircase_tracer_2<Traits> in_pieces(scene, Traits(), Tracer_options(), every_line);
      for (double x : xs)
        for (double y : ys) {
          ++origins;
          for (const auto& [dx, dy] :
               {std::make_pair(1.0, -1.0), {1.0, 1.0}, {-1.0, 1.0}, {-1.0, -1.0}, {3.0, -1.0}, {-1.0, 5.0}, {0.0, -1.0}, {1.0, 0.0}}) {
            const Query_ray_2<double> ray(x, y, dx, dy);
            for (Origin_mode mode : {Origin_mode::closed, Origin_mode::exclude_origin}) {
              INFO("seed " << seed << " density " << density << " origin " << x << ", " << y << " direction " << dx << ", " << dy);
              const auto want = tr2.first_hit(ray, mode);
              REQUIRE(tr1.first_hit(ray, mode).same_answer(want));
              REQUIRE(in_pieces.first_hit(ray, mode).same_answer(want));
            }
          }
        }
    }
  }
  CHECK(origins > 10000);
}
