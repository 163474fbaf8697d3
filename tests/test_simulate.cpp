// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The simulator (docs/simulate.md) against expectations worked out by hand (two facing mirrors, a corner
// reflector, Snell's law, the critical angle, a shadow) and against a brute-force path tracer: the same
// simulator on TR2 under the exact kernel, event by event, on generated mirror scenes.
#include "test_support.h"

#include <staircast/io/optical_scene_io.h>
#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/io/number_text.h>
#include <staircast/trace/Brute_force_tracer_2.h>
#include <staircast/simulate/Simulator_2.h>
#include <staircast/validate/generators.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace staircast;

namespace {

using Q = CGAL::Exact_rational;
using Exact_traits = Ray_shooting_traits_2<Kernel_exact>;
using FT = Kernel_exact::FT;

Optical_scene_2<FT> optical(std::vector<Rectangle_2<FT>> rects, std::vector<std::size_t> materials, Rectangle_2<FT> box)
{
  Optical_scene_2<FT> s;
  s.geometry = Scene_2<FT>(std::move(rects), box);
  s.materials = {{"absorber", Material_type::absorber, FT(1)}, {"mirror", Material_type::mirror, FT(1)},
                 {"glass", Material_type::glass, FT(3) / FT(2)}};
  s.material_of = std::move(materials);
  return s;
}

std::string write_temp(const std::string& name, const std::string& text)
{
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace

TEST_CASE("simulate: a ray between two facing mirrors, worked by hand", "[simulate]")
{
  // Mirrors x in [-1,0] and [10,11], y in [0,100]; from (5,0) with d = (7,3) the k-th hit (k = 0, 1, ...)
  // is at x = 10 (k even) or 0 (k odd), y = (15 + 30k)/7, while that is below 100: k = 0..22, then the
  // ray leaves through the top of the box.
  auto s = optical({{-1, 0, 0, 100}, {10, 0, 11, 100}}, {1, 1}, {-1, -1, 11, 101});
  s.max_depth = 1000;
  const Simulator_2<Exact_traits> sim(s);
  const auto path = sim.trace_path(Query_ray_2<FT>(5, 0, 7, 3));
  REQUIRE(path.end == Path_end::exit);
  REQUIRE(path.events.size() == 24);
  for (int k = 0; k < 23; ++k) {
    const auto& e = path.events[static_cast<std::size_t>(k)];
    CHECK(e.rect == static_cast<std::size_t>(k % 2 == 0 ? 1 : 0));
    CHECK(e.feature == (k % 2 == 0 ? Hit_feature::left : Hit_feature::right));
    CHECK(e.x == FT(k % 2 == 0 ? 10 : 0));
    CHECK(e.y == FT(15 + 30 * k) / FT(7));
    CHECK(e.exact);
  }
  CHECK(path.events.back().y == FT(101));
}

TEST_CASE("simulate: the hall of mirrors scene diverges under epick exactly where the exact path meets a corner", "[simulate]")
{
  // scenes/hall_of_mirrors.json: the mirrors end at y = 4275 = (15 + 30 * 997)/7: the exact path's hit 997
  // is the mirror's top corner, which it only grazes (nothing of the mirror lies ahead of it), so it passes
  // on and leaves the box; the rounded path misses the corner by rounding.
  const std::string path = staircast_test::data_dir() + "/../../scenes/hall_of_mirrors.json";
  const auto exact_scene = read_optical_scene<FT>(path);
  const auto exact = Simulator_2<Exact_traits>(exact_scene).trace_path(exact_scene.emitted_rays()[0]);
  REQUIRE(exact.events.size() > 998);
  CHECK(exact.events[997].feature == Hit_feature::corner);
  CHECK(exact.events[997].y == FT(4275));
  REQUIRE(exact.events.size() == 999);
  CHECK(exact.end == Path_end::exit);
  // Passing on: the exit point lies on the line through the corner with the direction unchanged.
  const auto& corner = exact.events[997];
  const auto& exit = exact.events[998];
  const auto& before = exact.events[996];
  CHECK((exit.x - corner.x) * (corner.y - before.y) == (exit.y - corner.y) * (corner.x - before.x));
  const auto rounded_scene = read_optical_scene<double>(path);
  const auto rounded = Simulator_2<Ray_shooting_traits_2<Kernel_epick>>(rounded_scene).trace_path(rounded_scene.emitted_rays()[0]);
  REQUIRE(rounded.events.size() > 997);
  for (std::size_t k = 0; k < 997; ++k) {
    CHECK(rounded.events[k].rect == exact.events[k].rect);
    CHECK(rounded.events[k].feature == exact.events[k].feature);
  }
  CHECK(rounded.events[997].feature != Hit_feature::corner);
}

TEST_CASE("simulate: a corner reflector sends the ray back parallel", "[simulate]")
{
  // An L of two mirrors; the ray comes in from the upper right and leaves along a parallel line.
  auto s = optical({{2, 2, 3, 12}, {2, 2, 12, 3}}, {1, 1}, {0, 0, 20, 20});
  const Simulator_2<Exact_traits> sim(s);
  for (const auto& d : std::vector<std::pair<int, int>>{{-3, -2}, {-2, -1}, {-3, -4}}) {
    const Query_ray_2<FT> ray(10, 10, d.first, d.second);
    const auto p = sim.trace_path(ray);
    REQUIRE(p.end == Path_end::exit);
    REQUIRE(p.events.size() == 3);
    const auto& b = p.events[1];
    const auto& out = p.events[2];
    // (out - b) is a positive multiple of -d: cross product zero, dot product negative.
    const FT ex = out.x - b.x, ey = out.y - b.y;
    CHECK(ex * FT(d.second) - ey * FT(d.first) == FT(0));
    CHECK(ex * FT(d.first) + ey * FT(d.second) < FT(0));
  }
  // Straight into the inner corner (3,3), where the two mirrors overlap: the tracer reports a side of one
  // of them, the point lies on a vertical side of one and a horizontal side of the other, so both components
  // are negated and the ray goes back along the same line.
  const auto p = sim.trace_path(Query_ray_2<FT>(10, 10, -1, -1));
  REQUIRE(p.events.size() == 2);
  CHECK(p.events[0].x == FT(3));
  CHECK(p.events[0].y == FT(3));
  CHECK(p.events[1].x == FT(20));
  CHECK(p.events[1].y == FT(20));
}

TEST_CASE("simulate: abutting mirrors reflect as one, a corner met head-on sends the ray back, a graze passes on", "[simulate]")
{
  const auto last_point = [](const Path_2<FT>& p) { return std::make_pair(p.events.back().x, p.events.back().y); };
  // A floor of two mirrors meeting at x = 5: the ray meets the seam (5, 1) and goes on as off a flat floor.
  for (const bool split : {false, true}) {
    auto s = split ? optical({{0, 0, 5, 1}, {5, 0, 10, 1}}, {1, 1}, {0, 0, 10, 10}) : optical({{0, 0, 10, 1}}, {1}, {0, 0, 10, 10});
    const auto p = Simulator_2<Exact_traits>(s).trace_path(Query_ray_2<FT>(3, 3, 1, -1));
    REQUIRE(p.events.size() == 2);
    CHECK(p.events[0].x == FT(5));
    CHECK(p.events[0].y == FT(1));
    CHECK(last_point(p) == std::make_pair(FT(10), FT(6)));
  }
  // A wall of two mirrors meeting at y = 5, met at the seam (9, 5) from (5, 1): x negated, on to (4, 10).
  {
    auto s = optical({{9, 0, 10, 5}, {9, 5, 10, 10}}, {1, 1}, {0, 0, 10, 10});
    const auto p = Simulator_2<Exact_traits>(s).trace_path(Query_ray_2<FT>(5, 1, 1, 1));
    REQUIRE(p.events.size() == 2);
    CHECK(last_point(p) == std::make_pair(FT(4), FT(10)));
  }
  // A convex corner met head-on: back the way the ray came.
  {
    auto s = optical({{4, 4, 6, 6}}, {1}, {-1, -1, 10, 10});
    const auto p = Simulator_2<Exact_traits>(s).trace_path(Query_ray_2<FT>(0, 0, 1, 1));
    REQUIRE(p.events.size() == 2);
    CHECK(p.events[0].feature == Hit_feature::corner);
    CHECK(last_point(p) == std::make_pair(FT(-1), FT(-1)));
  }
  // Touching the corner (4, 3) of a mirror and passing below it: the direction is kept, exit (10, 0).
  {
    auto s = optical({{4, 3, 6, 6}}, {1}, {-2, -2, 10, 10});
    const auto p = Simulator_2<Exact_traits>(s).trace_path(Query_ray_2<FT>(0, 5, 2, -1));
    REQUIRE(p.events.size() == 2);
    CHECK(p.events[0].x == FT(4));
    CHECK(p.events[0].y == FT(3));
    CHECK(last_point(p) == std::make_pair(FT(10), FT(0)));
  }
  // Running along a mirror's side from its corner: a graze too; straight into a wall: back.
  {
    auto s = optical({{4, 0, 6, 3}}, {1}, {0, 0, 10, 10});
    const auto along = Simulator_2<Exact_traits>(s).trace_path(Query_ray_2<FT>(0, 3, 1, 0));
    CHECK(last_point(along) == std::make_pair(FT(10), FT(3)));
    const auto into = Simulator_2<Exact_traits>(s).trace_path(Query_ray_2<FT>(0, 1, 1, 0));
    CHECK(last_point(into) == std::make_pair(FT(0), FT(1)));
  }
}

TEST_CASE("simulate: max_depth bounds the events with glass as with mirrors, and glass sides see the lights", "[simulate]")
{
  // A glass slab and a mirror behind it, max_depth 1: the entry (bounce 0) and the exit (bounce 1), no more.
  auto s = optical({{2, -50, 4, 50}, {8, -50, 9, 50}}, {2, 1}, {0, -60, 10, 60});
  s.max_depth = 1;
  const auto p = Simulator_2<Exact_traits>(s).trace_path(Query_ray_2<FT>(0, 0, 1, FT(1) / FT(2)));
  CHECK(p.events.size() == 2);
  CHECK(p.end == Path_end::depth);
  for (const int depth : {0, 2, 3, 5}) {
    s.max_depth = depth;
    const auto q = Simulator_2<Exact_traits>(s).trace_path(Query_ray_2<FT>(0, 0, 1, FT(1) / FT(2)));
    CHECK(q.events.size() <= static_cast<std::size_t>(depth) + 1);
  }
  // A light beyond the slab sees the point where the ray leaves it, on the side facing the light.
  auto g = optical({{2, -50, 4, 50}}, {2}, {0, -60, 10, 60});
  g.lights = {{FT(8), FT(0)}};
  const Simulator_2<Ray_shooting_traits_2<Kernel_exact>, Brute_force_tracer_2<Ray_shooting_traits_2<Kernel_exact>>> sim(g);
  const auto lit = sim.trace_path(Query_ray_2<FT>(0, 0, 1, FT(1) / FT(2)));
  REQUIRE(lit.events.size() == 3);
  CHECK(lit.events[1].x == FT(4));
  CHECK(lit.events[1].lit == 1u);
  CHECK(lit.events[0].lit == 0u);  // the entry side faces away from the light
}

TEST_CASE("simulate: refraction follows Snell's law, total internal reflection at and beyond the critical angle", "[simulate]")
{
  // The function itself, exactly: d = (3, 4) leaving glass of index 5/4 through a vertical side has
  // sin(theta) = 4/5 = 1/n: exactly the critical angle, which counts as total internal reflection.
  bool exact = true;
  FT dx = 3, dy = 4;
  const FT critical = FT(5) / FT(4), below = FT(124) / FT(100);
  bool rational = true;
  CHECK_FALSE(internal::refract_direction(dx, dy, true, critical, exact, rational));
  CHECK(dx == FT(3));
  CHECK(dy == FT(4));
  FT dx2 = 3, dy2 = 4;
  CHECK(internal::refract_direction(dx2, dy2, true, below, exact, rational));  // just below: refracted, grazing
  // Through a glass slab: Snell at the entry, at the exit the original direction again (parallel sides).
  for (const double ior : {1.33, 1.5, 2.4}) {
    Optical_scene_2<double> s;
    s.geometry = Scene_2<double>({{2, -50, 4, 50}}, Rectangle_2<double>{0, -60, 10, 60});
    s.materials = {{"glass", Material_type::glass, ior}};
    s.material_of = {0};
    const Simulator_2<Ray_shooting_traits_2<Kernel_epick>> sim(s);
    for (const double slope : {0.1, 0.5, 1.0, 3.0}) {
      const Query_ray_2<double> ray(0, 0, 1, slope);
      const auto p = sim.trace_path(ray);
      REQUIRE(p.events.size() == 3);  // entry, exit, leaving the box
      const double sin_in = slope / std::hypot(1.0, slope);
      const double ix = p.events[1].x - p.events[0].x, iy = p.events[1].y - p.events[0].y;
      const double sin_inside = iy / std::hypot(ix, iy);
      CHECK(sin_in == Approx(ior * sin_inside).epsilon(1e-12));
      const double ox = p.events[2].x - p.events[1].x, oy = p.events[2].y - p.events[1].y;
      CHECK(oy / ox == Approx(slope).epsilon(1e-12));
    }
  }
  // Entering through the left side and meeting the top side inside: for n = 1.5 the inside angle to the top
  // normal exceeds the critical angle, so the ray reflects there (dy changes sign) and stays in the glass.
  Optical_scene_2<double> s;
  s.geometry = Scene_2<double>({{0, 0, 10, 1}}, Rectangle_2<double>{-2, -2, 12, 3});
  s.materials = {{"glass", Material_type::glass, 1.5}};
  s.material_of = {0};
  const Simulator_2<Ray_shooting_traits_2<Kernel_epick>> sim(s);
  const auto p = sim.trace_path(Query_ray_2<double>(-1, 0.1, 1, 0.8));
  REQUIRE(p.events.size() >= 3);
  CHECK(p.events[0].feature == Hit_feature::left);
  CHECK(p.events[1].feature == Hit_feature::top);
  CHECK(p.events[2].feature == Hit_feature::bottom);  // reflected at the top, not out of it
}

TEST_CASE("simulate: shadows, worked by hand, and against TR2's any_hit", "[simulate]")
{
  // A mirror floor y in [0,1]; a ray coming down hits its top side at (5,1). Light at (5,10): lit, unless
  // the absorber [4,5] x [4,6] stands in between; a light below the floor is on the wrong side.
  for (const bool blocker : {false, true}) {
    std::vector<Rectangle_2<FT>> rects = {{0, 0, 10, 1}};
    std::vector<std::size_t> mats = {1};
    if (blocker) {
      rects.push_back({4, 4, 6, 6});
      mats.push_back(0);
    }
    auto s = optical(rects, mats, {-1, -1, 11, 11});
    s.lights = {{FT(5), FT(10)}, {FT(5), FT(-0.5)}};
    const Simulator_2<Exact_traits> sim(s);
    const auto p = sim.trace_path(Query_ray_2<FT>(3, 3, 1, -1));
    REQUIRE(p.events.size() >= 1);
    CHECK(p.events[0].x == FT(5));
    CHECK(p.events[0].y == FT(1));
    CHECK(p.events[0].lit == (blocker ? 0u : 1u));
  }
  // Generated mirror scenes with lights: TR1 and TR2 give the same lit counts at every event.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto g = convert_scene<FT>(generate_grid_scene(40, 16, seed));
    std::vector<std::size_t> mats(g.size());
    for (std::size_t i = 0; i < g.size(); ++i) mats[i] = i % 3 == 0 ? 0 : 1;
    auto s = optical(g.rectangles(), mats, g.box());
    s.lights = {{FT(1) / FT(3), FT(15)}, {FT(8), FT(8)}};
    s.max_depth = 30;
    const Simulator_2<Exact_traits> tr1(s);
    const Simulator_2<Exact_traits, Brute_force_tracer_2<Exact_traits>> tr2(s);
    for (const auto& r : generate_grid_rays(16, 40, seed + 100)) {
      const Query_ray_2<FT> ray(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy));
      const auto a = tr1.trace_path(ray), b = tr2.trace_path(ray);
      REQUIRE(a.events.size() == b.events.size());
      for (std::size_t k = 0; k < a.events.size(); ++k) CHECK(a.events[k].lit == b.events[k].lit);
    }
  }
}

TEMPLATE_TEST_CASE("simulate: TR1 paths equal the brute-force path tracer (TR2 under exact) event by event", "[simulate]",
                   Kernel_epeck, Kernel_exact)
{
  using K = TestType;
  using KFT = typename K::FT;
  using Traits = Ray_shooting_traits_2<K>;
  std::size_t events = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Scene_2<double> g = seed % 2 ? generate_grid_scene(60, 24, seed) : generate_nested_scene(40, 24, seed);
    Optical_scene_2<KFT> s;
    s.geometry = convert_scene<KFT>(g);
    s.materials = {{"absorber", Material_type::absorber, KFT(1)}, {"mirror", Material_type::mirror, KFT(1)}};
    for (std::size_t i = 0; i < g.size(); ++i) s.material_of.push_back(i % 4 == 0 ? 0 : 1);
    s.max_depth = 50;
    auto reference = optical(convert_scene<FT>(g).rectangles(), s.material_of, convert_scene<FT>(g).box());
    reference.max_depth = 50;
    const Simulator_2<Traits> tr1(s);
    const Simulator_2<Exact_traits, Brute_force_tracer_2<Exact_traits>> tr2(reference);
    for (const auto& r : generate_grid_rays(24, 60, seed + 7)) {
      const auto a = tr1.trace_path(Query_ray_2<KFT>(KFT(r.ox), KFT(r.oy), KFT(r.dx), KFT(r.dy)));
      const auto b = tr2.trace_path(Query_ray_2<FT>(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy)));
      REQUIRE(a.events.size() == b.events.size());
      CHECK(a.end == b.end);
      for (std::size_t k = 0; k < a.events.size(); ++k) {
        CHECK(a.events[k].rect == b.events[k].rect);
        CHECK(a.events[k].feature == b.events[k].feature);
        CHECK(exact_fraction(a.events[k].x) == exact_fraction(b.events[k].x));
        CHECK(exact_fraction(a.events[k].y) == exact_fraction(b.events[k].y));
      }
      events += a.events.size();
    }
  }
  CHECK(events > 2500);
}

TEST_CASE("simulate: scene files with materials are read, and an absorber-only scene asks one query per ray", "[simulate]")
{
  const std::string path = write_temp("staircast_sim_ok.json",
                                      "{\"rectangles\": [{\"box\": [0,0,1,1], \"material\": \"g\"}, [2,0,3,1]],\n"
                                      " \"materials\": {\"g\": {\"type\": \"glass\", \"ior\": 1.25}},\n"
                                      " \"emitters\": [{\"type\": \"fan\", \"origin\": [1.5, 3], \"count\": 8}],\n"
                                      " \"lights\": [{\"position\": [5, 5]}], \"max_depth\": 3}\n");
  const auto s = read_optical_scene<double>(path);
  CHECK(s.material(0).type == Material_type::glass);
  CHECK(s.material(0).ior == 1.25);
  CHECK(s.material(1).type == Material_type::absorber);
  CHECK(s.emitted_rays().size() == 8);
  CHECK(s.emitted_rays()[2].dx == 0.0);  // the fan's right angles are exact axis directions
  CHECK(s.emitted_rays()[2].dy == 1.0);
  CHECK(s.max_depth == 3);
  Optical_scene_2<double> absorbers = s;
  absorbers.material_of = {0, 0};
  absorbers.materials = {{"absorber", Material_type::absorber, 1.0}};
  absorbers.lights.clear();
  Simulation_statistics stats;
  Simulator_2<Ray_shooting_traits_2<Kernel_epick>>(absorbers).simulate(&stats);
  CHECK(stats.queries == 8);
  CHECK(stats.shadow_queries == 0);
  std::filesystem::remove(path);
}
