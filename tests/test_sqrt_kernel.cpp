// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Refraction under the square-root kernel (kernel/Kernel_with_sqrt.h): Snell's law holds exactly, and the
// TR1 path equals the brute-force (TR2) path point for point. Its own translation unit: CORE is costly.
#include <staircast/kernel/Kernel_with_sqrt.h>
#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/trace/Brute_force_tracer_2.h>
#include <staircast/simulate/Simulator_2.h>
#include <staircast/validate/generators.h>

#include <catch2/catch.hpp>

using namespace staircast;

TEST_CASE("simulate: under the square-root kernel Snell's law holds exactly and TR1 == TR2", "[simulate_sqrt]")
{
  using K = Kernel_epeck_sqrt;
  using FT = K::FT;
  using Traits = Ray_shooting_traits_2<K>;
  Optical_scene_2<FT> s;
  s.geometry = Scene_2<FT>({{2, -50, 4, 50}, {6, -50, 7, 50}}, Rectangle_2<FT>{0, -60, 10, 60});
  s.materials = {{"glass", Material_type::glass, FT(3) / FT(2)}, {"mirror", Material_type::mirror, FT(1)}};
  s.material_of = {0, 1};
  s.max_depth = 20;
  const Simulator_2<Traits> tr1(s);
  const Simulator_2<Traits, Brute_force_tracer_2<Traits>> tr2(s);
  for (const int slope_num : {1, 3, 7, 20}) {
    const FT slope = FT(slope_num) / FT(10);
    const Query_ray_2<FT> ray(0, 0, 1, slope);
    const auto p = tr1.trace_path(ray);
    REQUIRE(p.events.size() >= 4);
    // Inside the glass, between the entry (event 0) and the exit (event 1): sin_in = 1.5 sin_inside, squared.
    const FT ix = p.events[1].x - p.events[0].x, iy = p.events[1].y - p.events[0].y;
    const FT lhs = slope * slope * (ix * ix + iy * iy);
    const FT rhs = FT(9) / FT(4) * iy * iy * (FT(1) + slope * slope);
    CHECK(lhs == rhs);
    CHECK(p.events[1].exact);
    CHECK_FALSE(p.events[1].rational);
    // Out of the parallel slab: the original slope again, exactly.
    const FT ox = p.events[2].x - p.events[1].x, oy = p.events[2].y - p.events[1].y;
    CHECK(oy == slope * ox);
    const auto q = tr2.trace_path(ray);
    REQUIRE(q.events.size() == p.events.size());
    for (std::size_t k = 0; k < p.events.size(); ++k) {
      CHECK(p.events[k].rect == q.events[k].rect);
      CHECK(p.events[k].feature == q.events[k].feature);
      CHECK(p.events[k].x == q.events[k].x);
      CHECK(p.events[k].y == q.events[k].y);
    }
  }
}

TEST_CASE("simulate: glass and mirrors on degenerate grid scenes, square-root kernel, TR1 == TR2 event by event", "[simulate_sqrt]")
{
  using K = Kernel_epeck_sqrt;
  using FT = K::FT;
  using Traits = Ray_shooting_traits_2<K>;
  std::size_t events = 0, refracted = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Scene_2<double> g = generate_grid_scene(30, 16, seed);  // ties, duplicates, zero-size rectangles
    Optical_scene_2<FT> s;
    s.geometry = convert_scene<FT>(g);
    s.materials = {{"absorber", Material_type::absorber, FT(1)}, {"mirror", Material_type::mirror, FT(1)},
                   {"glass", Material_type::glass, FT(3) / FT(2)}};
    for (std::size_t i = 0; i < g.size(); ++i) s.material_of.push_back(i % 3);
    s.max_depth = 12;
    const Simulator_2<Traits> tr1(s);
    const Simulator_2<Traits, Brute_force_tracer_2<Traits>> tr2(s);
    for (const auto& r : generate_grid_rays(16, 25, seed + 3)) {
      const Query_ray_2<FT> ray(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy));
      const auto a = tr1.trace_path(ray), b = tr2.trace_path(ray);
      REQUIRE(a.events.size() == b.events.size());
      CHECK(a.end == b.end);
      for (std::size_t k = 0; k < a.events.size(); ++k) {
        CHECK(a.events[k].rect == b.events[k].rect);
        CHECK(a.events[k].feature == b.events[k].feature);
        CHECK(a.events[k].x == b.events[k].x);
        CHECK(a.events[k].y == b.events[k].y);
        refracted += !a.events[k].rational;
      }
      events += a.events.size();
    }
  }
  CHECK(events > 150);
  CHECK(refracted > 0);  // some paths went through glass
}
