// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The tracers against expectations derived without them: hand-worked fixtures (tests/data/degenerate/, each
// ray with its answer worked out on paper) and the exact slab oracle (tests/slab_oracle.h) on generated
// scenes full of ties. TR2 and TR3 are also compared with each other on thousands of scenes.
#include "slab_oracle.h"
#include "test_support.h"

#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/io/number_text.h>
#include <staircast/trace/Brute_force_tracer_2.h>
#include <staircast/trace/Sorted_list_tracer_2.h>
#include <staircast/trace/Bvh_tracer_2.h>
#include <staircast/trace/internal/Hits_in_order.h>
#include <staircast/trace/Uniform_grid_tracer_2.h>
#include <staircast/trace/Auto_tracer_2.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/io/scene_io.h>
#include <staircast/validate/generators.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>

using namespace staircast;
using staircast_test::Q;

namespace {

template <class FT>
std::vector<Query_ray_2<FT>> convert_rays(const std::vector<Query_ray_2<double>>& rays)
{
  std::vector<Query_ray_2<FT>> out;
  for (const auto& r : rays) out.emplace_back(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy));
  return out;
}

Q parse_q(const std::string& s)
{
  Q q;
  const auto err = parse_exact_rational(s, q);
  REQUIRE_FALSE(err);
  return q;
}

Hit_feature feature_named(const std::string& s)
{
  for (Hit_feature f : {Hit_feature::left, Hit_feature::right, Hit_feature::bottom, Hit_feature::top,
                        Hit_feature::corner, Hit_feature::inside, Hit_feature::exit, Hit_feature::miss})
    if (s == to_string(f)) return f;
  FAIL("unknown feature name in fixture: " << s);
  return Hit_feature::miss;
}

// t and the point: exactly equal for exact constructions; within a few ulps otherwise (Epick rounds once
// per construction, and each of t, x, y is at most two operations away from the input).
template <class Traits>
void check_number(const typename Traits::FT& computed, const Q& expected)
{
  if constexpr (Traits::has_exact_constructions) {
    CHECK(Q(internal::exact_value(computed)) == expected);
  } else {
    const double e = CGAL::to_double(expected);
    CHECK(std::fabs(computed - e) <= 1e-14 * std::max(1.0, std::fabs(e)));
  }
}

template <class Traits, class Tracer>
void check_fixture_ray(const Tracer& tracer, const Query_ray_2<typename Traits::FT>& ray, Origin_mode mode,
                       const nlohmann::json& expect)
{
  const auto h = tracer.first_hit(ray, mode);
  const long long rect = expect.at("rect").get<long long>();
  const Hit_feature feature = feature_named(expect.at("feature").get<std::string>());
  CHECK(to_string(h.feature()) == std::string(to_string(feature)));
  if (feature == Hit_feature::miss) {
    CHECK(h.is_miss());
    return;
  }
  if (feature == Hit_feature::exit) CHECK(h.is_exit());
  else {
    REQUIRE(h.is_hit());
    CHECK(static_cast<long long>(h.rectangle()) == rect);
  }
  const Q t = parse_q(expect.at("t").get<std::string>());
  check_number<Traits>(h.t(), t);
  // The point is o + t d, in exact arithmetic here from the fixture's own t.
  check_number<Traits>(h.x(), Q(internal::exact_value(ray.ox)) + t * Q(internal::exact_value(ray.dx)));
  check_number<Traits>(h.y(), Q(internal::exact_value(ray.oy)) + t * Q(internal::exact_value(ray.dy)));
}

}  // namespace

// One ctest per fixture file: `staircast_tests [fixture] --fixture NAME` (see tests/CMakeLists.txt).
TEMPLATE_LIST_TEST_CASE("hand-worked degenerate fixture", "[fixture]", Exact_predicates_kernels)
{
  using Traits = Ray_shooting_traits_2<TestType>;
  using FT = typename Traits::FT;
  const std::vector<std::string> paths = staircast_test::fixture_paths();
  REQUIRE_FALSE(paths.empty());
  for (const std::string& path : paths) {
    INFO("fixture " << path);
    const Scene_2<FT> scene = read_scene<FT>(path);
    const Brute_force_tracer_2<Traits> tr2(scene);
    const Sorted_list_tracer_2<Traits> tr3(scene);
    const Staircase_tracer_2<Traits> tr1(scene);
    const Uniform_grid_tracer_2<Traits> grid(scene);
    const Bvh_tracer_2<Traits> bvh(scene);
    std::ifstream in(path);
    const nlohmann::json doc = nlohmann::json::parse(in);
    REQUIRE(doc.contains("rays"));
    for (const auto& item : doc.at("rays")) {
      const auto r = item.at("ray");
      const Query_ray_2<FT> ray(FT(r[0].get<double>()), FT(r[1].get<double>()), FT(r[2].get<double>()),
                                FT(r[3].get<double>()));
      const Origin_mode mode = item.value("mode", std::string("closed")) == "exclude-origin" ? Origin_mode::exclude_origin
                                                                                             : Origin_mode::closed;
      INFO("ray " << r.dump() << " mode " << item.value("mode", std::string("closed")) << " " << item.value("why", ""));
      check_fixture_ray<Traits>(tr2, ray, mode, item.at("expect"));
      check_fixture_ray<Traits>(tr3, ray, mode, item.at("expect"));
      check_fixture_ray<Traits>(tr1, ray, mode, item.at("expect"));
      check_fixture_ray<Traits>(grid, ray, mode, item.at("expect"));
      check_fixture_ray<Traits>(bvh, ray, mode, item.at("expect"));
    }
  }
}

// The three tracers under kernel K on one scene, and the rays in K's number type.
template <class K>
struct Three_tracers {
  using Traits = Ray_shooting_traits_2<K>;
  using FT = typename Traits::FT;
  explicit Three_tracers(const Scene_2<double>& scene0, const std::vector<Query_ray_2<double>>& rays0)
      : scene(convert_scene<FT>(scene0)), rays(convert_rays<FT>(rays0)), tr2(scene), tr3(scene), tr1(scene), grid(scene),
        hybrid(scene, Traits(), 4.0, 2), bvh(scene)
  {
  }
  const Scene_2<FT> scene;
  const std::vector<Query_ray_2<FT>> rays;
  const Brute_force_tracer_2<Traits> tr2;
  const Sorted_list_tracer_2<Traits> tr3;
  const Staircase_tracer_2<Traits> tr1;
  const Uniform_grid_tracer_2<Traits> grid;
  const Uniform_grid_tracer_2<Traits> hybrid;  // local partitions in every cell listing two or more
  const Bvh_tracer_2<Traits> bvh;
};

// The slab oracle is computed once per ray and compared with TR1, TR2, TR3 and the grid under every exact-predicates kernel:
// kind, rectangle, feature, and t (exactly for the exact-construction kernels).
template <class K>
void check_against_oracle(const Scene_2<double>& scene0, const std::vector<Query_ray_2<double>>& rays0,
                          const std::vector<std::vector<staircast_test::Oracle_answer>>& oracle)
{
  using Traits = Ray_shooting_traits_2<K>;
  const Three_tracers<K> tracers(scene0, rays0);
  const auto& rays = tracers.rays;
  const std::vector<Ray_hit_2<typename Traits::FT>> batch[2] = {tracers.bvh.trace_batch(rays, Origin_mode::closed, 1),
                                                                 tracers.bvh.trace_batch(rays, Origin_mode::exclude_origin, 1)};
  for (std::size_t i = 0; i < rays.size(); ++i) {
    for (int m = 0; m < 2; ++m) {
      const Origin_mode mode = m == 0 ? Origin_mode::closed : Origin_mode::exclude_origin;
      const auto& want = oracle[i][m];
      int method = 0;
      for (const auto& h : {tracers.tr2.first_hit(rays[i], mode), tracers.tr3.first_hit(rays[i], mode), tracers.tr1.first_hit(rays[i], mode),
                            tracers.grid.first_hit(rays[i], mode), tracers.hybrid.first_hit(rays[i], mode), tracers.bvh.first_hit(rays[i], mode),
                            batch[m][i]}) {
        const char* method_name = method == 0   ? "tr2"
                                  : method == 1 ? "tr3"
                                  : method == 2 ? "tr1"
                                  : method == 3 ? "grid"
                                  : method == 4 ? "hybrid"
                                  : method == 5 ? "bvh"
                                                : "bvh batch";
        ++method;
        const bool same = h.kind() == want.kind && h.feature() == want.feature &&
                          (!h.is_hit() || h.rectangle() == want.rect);
        if (!same) {
          FAIL_CHECK(Kernel_name<K>::value << " " << method_name << ": ray " << i << " (" << rays0[i].ox << "," << rays0[i].oy << ") d ("
                                           << rays0[i].dx << "," << rays0[i].dy << ") mode " << m << ": got "
                                           << to_string(h.feature()) << " rect "
                                           << (h.is_hit() ? (long long)h.rectangle() : -1LL) << ", oracle "
                                           << to_string(want.feature) << " rect " << (long long)want.rect);
          continue;
        }
        if (!h.is_miss() && Traits::has_exact_constructions) {
          CHECK(Q(internal::exact_value(h.t())) == want.t);
          CHECK(Q(internal::exact_value(h.x())) == want.x);
          CHECK(Q(internal::exact_value(h.y())) == want.y);
        }
        if (!h.is_miss() && !Traits::has_exact_constructions) {
          // Rounded constructions: t = (c - o)/d and o + t d, each a few roundings of numbers no larger
          // than |o| + |t d| (the scenes here are far from underflow and overflow).
          const auto within = [](double computed, const Q& exact, const Q& size) {
            return CGAL::abs(Q(computed) - exact) <= Q(4) * Q(std::ldexp(1.0, -52)) * size;
          };
          const Q t = want.t;
          CHECK(within(CGAL::to_double(h.t()), t, CGAL::abs(t)));
          CHECK(within(CGAL::to_double(h.x()), want.x, CGAL::abs(Q(rays0[i].ox)) + CGAL::abs(t * Q(rays0[i].dx))));
          CHECK(within(CGAL::to_double(h.y()), want.y, CGAL::abs(Q(rays0[i].oy)) + CGAL::abs(t * Q(rays0[i].dy))));
        }
      }
    }
  }
}

template <class K>
void check_any_hit_against_oracle(const Scene_2<double>& scene0, const std::vector<Query_ray_2<double>>& rays0,
                                  const std::vector<std::vector<staircast_test::Oracle_answer>>& oracle)
{
  using Traits = Ray_shooting_traits_2<K>;
  using FT = typename Traits::FT;
  const Three_tracers<K> tracers(scene0, rays0);
  const auto& rays = tracers.rays;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    for (int m = 0; m < 2; ++m) {
      const Origin_mode mode = m == 0 ? Origin_mode::closed : Origin_mode::exclude_origin;
      const auto& want = oracle[i][m];
      // Bounds exactly at the hit parameter (as a double), just below it, and far away.
      std::vector<double> bounds = {0.0, 1e9};
      if (want.kind == Hit_kind::hit) {
        const double t = nearest_double(want.t);
        bounds.push_back(t);
        bounds.push_back(std::nextafter(t, 0.0));
        bounds.push_back(std::nextafter(t, 1e300));
      }
      for (double b : bounds) {
        const bool expected = want.kind == Hit_kind::hit && !(Q(b) < want.t);
        CHECK(tracers.tr2.any_hit(rays[i], FT(b), mode) == expected);
        CHECK(tracers.tr3.any_hit(rays[i], FT(b), mode) == expected);
        CHECK(tracers.tr1.any_hit(rays[i], FT(b), mode) == expected);
        CHECK(tracers.grid.any_hit(rays[i], FT(b), mode) == expected);
        CHECK(tracers.hybrid.any_hit(rays[i], FT(b), mode) == expected);
        CHECK(tracers.bvh.any_hit(rays[i], FT(b), mode) == expected);
      }
      // Under an exact number type, bounds that are not doubles: the hit parameter itself and a hair either
      // side of it (a lazy bound is then decided by its interval, or exactly where that cannot).
      if constexpr (!std::is_same<FT, double>::value) {
        if (want.kind != Hit_kind::hit || !(want.t > 0)) continue;
        const Q hair = want.t / Q(std::ldexp(1.0, 70));
        for (const Q& b : std::vector<Q>{want.t, Q(want.t - hair), Q(want.t + hair)}) {
          const bool expected = !(b < want.t);
          CHECK(tracers.tr2.any_hit(rays[i], FT(b), mode) == expected);
          CHECK(tracers.tr3.any_hit(rays[i], FT(b), mode) == expected);
          CHECK(tracers.tr1.any_hit(rays[i], FT(b), mode) == expected);
          CHECK(tracers.grid.any_hit(rays[i], FT(b), mode) == expected);
          CHECK(tracers.bvh.any_hit(rays[i], FT(b), mode) == expected);
        }
      }
    }
  }
}

namespace {

std::vector<std::vector<staircast_test::Oracle_answer>> oracle_answers(const Scene_2<double>& scene,
                                                                        const std::vector<Query_ray_2<double>>& rays)
{
  std::vector<std::vector<staircast_test::Oracle_answer>> out;
  for (const auto& r : rays)
    out.push_back({staircast_test::slab_oracle(scene, r, Origin_mode::closed),
                   staircast_test::slab_oracle(scene, r, Origin_mode::exclude_origin)});
  return out;
}

void check_all_exact_kernels(const Scene_2<double>& scene, const std::vector<Query_ray_2<double>>& rays)
{
  const auto oracle = oracle_answers(scene, rays);
  check_against_oracle<Kernel_epick>(scene, rays, oracle);
  check_against_oracle<Kernel_epeck>(scene, rays, oracle);
  check_against_oracle<Kernel_exact>(scene, rays, oracle);
}

}  // namespace

TEST_CASE("TR1, TR2, TR3, the grid and the bvh equal the exact slab oracle on degenerate grid scenes", "[oracle]")
{
  for (std::uint64_t seed = 0; seed < 300 * staircast_test::test_scale(); ++seed) {
    const std::int64_t size = 2 + static_cast<std::int64_t>(seed % 9);
    const Scene_2<double> scene = generate_grid_scene(1 + seed % 24, size, seed);
    check_all_exact_kernels(scene, generate_grid_rays(size, 24, seed + 1000));
  }
}

TEST_CASE("TR1, TR2, TR3, the grid and the bvh equal the exact slab oracle on paper scenes", "[oracle]")
{
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    const Scene_2<double> scene = generate_paper_scene(1 + seed * 3, seed);
    check_all_exact_kernels(scene, generate_paper_rays(scene.box(), 6, seed + 7, Ray_quadrants::all));
  }
}

TEST_CASE("any_hit agrees with the exact first-hit parameter", "[oracle][any_hit]")
{
  for (std::uint64_t seed = 0; seed < 80; ++seed) {
    const std::int64_t size = 2 + static_cast<std::int64_t>(seed % 7);
    const Scene_2<double> scene = generate_grid_scene(1 + seed % 16, size, seed);
    const auto rays = generate_grid_rays(size, 16, seed + 77);
    const auto oracle = oracle_answers(scene, rays);
    check_any_hit_against_oracle<Kernel_epick>(scene, rays, oracle);
    check_any_hit_against_oracle<Kernel_epeck>(scene, rays, oracle);
    check_any_hit_against_oracle<Kernel_exact>(scene, rays, oracle);
  }
}

// Every hit in order along the ray (internal::hits_in_order: the hierarchy's and the grids' own traversals,
// TR1's, TR2's and TR3's one query collecting what it passes over) against the slab oracle asked of each rectangle alone, sorted
// by (t, index): on the whole ray and up to t = 1, in both modes.
template <class K>
void check_hits_in_order_against_oracle(const Scene_2<double>& scene0, const std::vector<Query_ray_2<double>>& rays0)
{
  using Traits = Ray_shooting_traits_2<K>;
  using FT = typename Traits::FT;
  const Three_tracers<K> tracers(scene0, rays0);
  for (std::size_t i = 0; i < rays0.size(); ++i)
    for (const Origin_mode mode : {Origin_mode::closed, Origin_mode::exclude_origin})
      for (const bool up_to_one : {false, true}) {
        std::vector<staircast_test::Oracle_answer> want;
        for (std::size_t r = 0; r < scene0.size(); ++r) {
          staircast_test::Oracle_answer a = staircast_test::slab_oracle(Scene_2<double>({scene0.rectangle(r)}), rays0[i], mode);
          if (a.kind != Hit_kind::hit || (up_to_one && a.t > Q(1))) continue;
          a.rect = r;
          want.push_back(a);
        }
        std::stable_sort(want.begin(), want.end(), [](const auto& a, const auto& b) { return a.t < b.t; });  // ties stay by index
        const FT one(1);
        const FT* t_max = up_to_one ? &one : nullptr;
        const auto& ray = tracers.rays[i];
        int method = 0;
        for (const auto& got : {internal::hits_in_order(tracers.tr2, ray, t_max, mode, internal::No_skip()),
                                internal::hits_in_order(tracers.tr3, ray, t_max, mode, internal::No_skip()),
                                internal::hits_in_order(tracers.tr1, ray, t_max, mode, internal::No_skip()),
                                internal::hits_in_order(tracers.grid, ray, t_max, mode, internal::No_skip()),
                                internal::hits_in_order(tracers.hybrid, ray, t_max, mode, internal::No_skip()),
                                internal::hits_in_order(tracers.bvh, ray, t_max, mode, internal::No_skip())}) {
          INFO(Kernel_name<K>::value << " method " << method++ << " (tr2, tr3, tr1, grid, hybrid, bvh): ray " << i << " (" << rays0[i].ox << ","
                                     << rays0[i].oy << ") d (" << rays0[i].dx << "," << rays0[i].dy << ") mode "
                                     << static_cast<int>(mode) << (up_to_one ? " up to t = 1" : ""));
          REQUIRE(got.size() == want.size());
          for (std::size_t k = 0; k < got.size(); ++k) {
            CHECK(got[k].rectangle() == want[k].rect);
            CHECK(got[k].feature() == want[k].feature);
            if constexpr (Traits::has_exact_constructions) CHECK(Q(internal::exact_value(got[k].t())) == want[k].t);
          }
        }
      }
}

TEST_CASE("every hit in order equals the slab oracle asked of each rectangle alone", "[oracle][hits_in_order]")
{
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    const std::int64_t size = 2 + static_cast<std::int64_t>(seed % 7);
    const Scene_2<double> scene = generate_grid_scene(1 + seed % 20, size, seed + 500);
    const auto rays = generate_grid_rays(size, 16, seed + 900);
    check_hits_in_order_against_oracle<Kernel_epick>(scene, rays);
    check_hits_in_order_against_oracle<Kernel_epeck>(scene, rays);
    check_hits_in_order_against_oracle<Kernel_exact>(scene, rays);
  }
}

// TR3 == TR2 ray by ray, on thousands of scenes, in both modes; cheaper than the oracle, so many more.
TEMPLATE_LIST_TEST_CASE("TR1, TR3, the grid and the bvh equal TR2 on thousands of generated scenes", "[cross]", Exact_predicates_kernels)
{
  using Traits = Ray_shooting_traits_2<TestType>;
  using FT = typename Traits::FT;
  const bool slow_kernel = std::is_same<TestType, Kernel_exact>::value;
  const std::uint64_t scale = staircast_test::test_scale();
  const std::uint64_t grid_scenes = (slow_kernel ? 1000 : 2000) * scale, paper_scenes = (slow_kernel ? 500 : 1000) * scale;
  std::size_t compared = 0;
  const auto compare = [&](const Scene_2<double>& s0, const std::vector<Query_ray_2<double>>& r0) {
    const Scene_2<FT> scene = convert_scene<FT>(s0);
    const Brute_force_tracer_2<Traits> tr2(scene);
    const Sorted_list_tracer_2<Traits> tr3(scene);
    const Staircase_tracer_2<Traits> tr1(scene);
    Tracer_options paper_steps;
    paper_steps.narrowing = Narrowing::mf_pieces;  // the paper's step 5 (Mf pieces) instead of the edge spans
    const Staircase_tracer_2<Traits> tr1_pieces(scene, paper_steps);
    // The default grid, and a fine one whose rays cross many cell boundaries through corners and sides.
    const Uniform_grid_tracer_2<Traits> grid(scene), fine_grid(scene, Traits(), 16.0);
    // The section 5 hybrid: every cell listing two rectangles or more traced by its own staircase partition.
    const Uniform_grid_tracer_2<Traits> hybrid(scene, Traits(), 1.0, 2), fine_hybrid(scene, Traits(), 16.0, 2);
    const Bvh_tracer_2<Traits> bvh(scene);
    const std::vector<Query_ray_2<FT>> rays = convert_rays<FT>(r0);
    // The batch interleaves the rays' traversals in lanes: another order of the same visits.
    const std::vector<Ray_hit_2<FT>> batch[2] = {bvh.trace_batch(rays, Origin_mode::closed, 1), bvh.trace_batch(rays, Origin_mode::exclude_origin, 1)};
    for (std::size_t j = 0; j < rays.size(); ++j)
      for (Origin_mode mode : {Origin_mode::closed, Origin_mode::exclude_origin}) {
        const Query_ray_2<FT>& ray = rays[j];
        const auto a = tr2.first_hit(ray, mode), b = tr3.first_hit(ray, mode), c = tr1.first_hit(ray, mode);
        const auto d = tr1_pieces.first_hit(ray, mode);
        for (const auto* g : {&grid, &fine_grid, &hybrid, &fine_hybrid}) {
          const auto e = g->first_hit(ray, mode);
          if (!a.same_answer(e))
            FAIL_CHECK("the grid (" << g->columns() << " x " << g->rows() << ", " << g->local_partitions() << " local partitions) differs from TR2: ray (" << ray.ox << "," << ray.oy << ") d ("
                                    << ray.dx << "," << ray.dy << ") mode " << int(mode) << ": " << to_string(a.feature()) << " rect "
                                    << (a.is_hit() ? (long long)a.rectangle() : -1LL) << " vs " << to_string(e.feature()) << " rect "
                                    << (e.is_hit() ? (long long)e.rectangle() : -1LL));
          else if (!a.is_miss() && Traits::has_exact_constructions) CHECK(a.t() == e.t());
        }
        const auto f = bvh.first_hit(ray, mode);
        if (!a.same_answer(f))
          FAIL_CHECK("the bvh differs from TR2: ray (" << ray.ox << "," << ray.oy << ") d (" << ray.dx << "," << ray.dy << ") mode " << int(mode) << ": "
                                                       << to_string(a.feature()) << " rect " << (a.is_hit() ? (long long)a.rectangle() : -1LL) << " vs "
                                                       << to_string(f.feature()) << " rect " << (f.is_hit() ? (long long)f.rectangle() : -1LL));
        else if (!a.is_miss() && Traits::has_exact_constructions) CHECK(a.t() == f.t());
        const auto& g = batch[mode == Origin_mode::closed ? 0 : 1][j];
        if (!a.same_answer(g))
          FAIL_CHECK("the bvh's batch differs from TR2: ray (" << ray.ox << "," << ray.oy << ") d (" << ray.dx << "," << ray.dy << ") mode " << int(mode)
                                                               << ": " << to_string(a.feature()) << " rect " << (a.is_hit() ? (long long)a.rectangle() : -1LL)
                                                               << " vs " << to_string(g.feature()) << " rect " << (g.is_hit() ? (long long)g.rectangle() : -1LL));
        else if (!a.is_miss() && Traits::has_exact_constructions) CHECK(a.t() == g.t());
        if (!a.same_answer(d)) FAIL_CHECK("TR1 (Mf pieces) differs from TR2: " << to_string(a.feature()) << " vs " << to_string(d.feature()));
        else if (!a.is_miss() && Traits::has_exact_constructions) CHECK(a.t() == d.t());
        ++compared;
        if (!a.same_answer(b)) FAIL_CHECK("TR3 differs from TR2: " << to_string(a.feature()) << " vs " << to_string(b.feature()));
        else if (!a.is_miss() && Traits::has_exact_constructions) CHECK(a.t() == b.t());
        if (!a.same_answer(c))
          FAIL_CHECK("TR1 differs from TR2: ray (" << ray.ox << "," << ray.oy << ") d (" << ray.dx << "," << ray.dy << ") mode "
                                                  << int(mode) << ": " << to_string(a.feature()) << " rect "
                                                  << (a.is_hit() ? (long long)a.rectangle() : -1LL) << " vs "
                                                  << to_string(c.feature()) << " rect " << (c.is_hit() ? (long long)c.rectangle() : -1LL));
        else if (!a.is_miss() && Traits::has_exact_constructions) CHECK(a.t() == c.t());
      }
  };
  for (std::uint64_t seed = 0; seed < grid_scenes; ++seed) {
    const std::int64_t size = 1 + static_cast<std::int64_t>(seed % 12);
    compare(generate_grid_scene(1 + seed % 40, size, seed), generate_grid_rays(size, 10, seed + 5));
  }
  for (std::uint64_t seed = 0; seed < paper_scenes; ++seed) {
    const Scene_2<double> s = generate_paper_scene(1 + seed % 80, seed);
    compare(s, generate_paper_rays(s.box(), 3, seed, Ray_quadrants::all));
  }
  CHECK(compared >= (slow_kernel ? 29000u : 58000u) * scale);  // every ray of every scene, both modes
}

// The double kernel may answer wrongly near ties (that is measured, not asserted), but it must always give
// a well-formed answer: finite numbers, a point inside the box, a valid rectangle index.
TEST_CASE("the double kernel gives well-formed answers on degenerate scenes", "[double]")
{
  using Traits = Ray_shooting_traits_2<Kernel_double>;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    const std::int64_t size = 2 + static_cast<std::int64_t>(seed % 9);
    const Scene_2<double> scene = generate_grid_scene(1 + seed % 30, size, seed);
    const Brute_force_tracer_2<Traits> tr2(scene);
    const Sorted_list_tracer_2<Traits> tr3(scene);
    const Uniform_grid_tracer_2<Traits> grid(scene);
    const Bvh_tracer_2<Traits> bvh(scene);
    for (const auto& ray : generate_grid_rays(size, 20, seed))
      for (const auto& h : {tr2.first_hit(ray), tr3.first_hit(ray), grid.first_hit(ray), bvh.first_hit(ray)}) {
        if (h.is_miss()) continue;
        REQUIRE(std::isfinite(h.t()));
        REQUIRE(h.t() >= 0);
        REQUIRE(scene.box().contains(h.x(), h.y()));
        if (h.is_hit()) REQUIRE(h.rectangle() < scene.size());
      }
  }
}

// The rule of Auto_tracer_2 (docs/manual.md, "Choosing a method") on scenes whose sizes are worked out by
// hand, and its answers equal TR2's whichever method it picks.
TEST_CASE("auto picks the smaller structure that fits, and answers as TR2", "[auto]")
{
  using Traits = Ray_shooting_traits_2<Kernel_epick>;
  std::vector<std::pair<std::string, Scene_2<double>>> scenes;
  scenes.emplace_back("paper", generate_paper_scene(1000, 3));
  // The dense workload: sides U(0, 0.5 / sqrt(n)) make P_sum = 2 (0.5 / sqrt(n)) n = sqrt(n) in a unit box,
  // K = 4 sqrt(A n) / P_sum = 4, over the rule's 3.5; and with sides a third as long, K = 12.
  scenes.emplace_back("dense", generate_dense_scene(4000, 7));
  scenes.emplace_back("dense / 3", generate_paper_scene(4000, 7, 0.5 / 3 * std::sqrt(4000.0)));
  // Sides three times as long: K = 4 / 3, under it.
  scenes.emplace_back("dense x 3", generate_paper_scene(4000, 7, 1.5 * std::sqrt(4000.0)));
  // 2000 nested squares about the centre: the grid lists square k in about (45 (k + 1) / 2000)^2 of its
  // 45 x 45 cells, 1.35 million listings in all (5.4 MB), while nested squares never cross (TR1: 1.8 MB).
  std::vector<Rectangle_2<double>> nested;
  for (int k = 0; k < 2000; ++k) nested.push_back({-(k + 1.0), -(k + 1.0), k + 1.0, k + 1.0});
  scenes.emplace_back("nested", Scene_2<double>(nested));
  // 300 + 300 thin bars: 90,000 crossings for TR1, each bar in one row or column of the 25 x 24 cells.
  std::vector<Rectangle_2<double>> mesh;
  for (int i = 0; i < 300; ++i) {
    mesh.push_back({0, double(i), 300, i + 0.25});
    mesh.push_back({double(i), 0, i + 0.25, 300});
  }
  scenes.emplace_back("mesh", Scene_2<double>(mesh));
  for (const auto& [name, scene] : scenes) {
    INFO(name);
    const Method_choice c = choose_method<Traits>(scene);
    // The estimate covers the structure (and the build's cursors); it is not made when K chose the hierarchy.
    if (c.method == Method_choice::bvh) CHECK(c.grid_bytes == 0);
    else CHECK(c.grid_bytes >= Uniform_grid_tracer_2<Traits>(scene).bytes());
    if (name == "dense" || name == "dense / 3" || name == "dense x 3") {
      const double want = name == "dense" ? 4.0 : name == "dense / 3" ? 12.0 : 4.0 / 3;
      CHECK(std::abs(c.cells_per_free_path - want) < 0.1 * want);  // the box grows by the sides that stick out
      CHECK(c.method == (want >= hierarchy_from_cells ? Method_choice::bvh : Method_choice::grid));
      CHECK(c.probe == (want < hierarchy_from_cells));  // 1 <= K < 1.5 and n = 4000: the grid is timed against the hierarchy
    } else if (name == "paper") {
      // Tiny rectangles far apart: K = 4 sqrt(A n) / P_sum with P_sum about 2 (2.5 + 2.5) / 2 = 5 and A about 1,
      // about 25 cells before the first hit, over the rule's 3.5.
      CHECK(c.cells_per_free_path > 15);
      CHECK(c.cells_per_free_path < 35);
      CHECK(c.method == Method_choice::bvh);
      CHECK(c.bvh_bytes >= Bvh_tracer_2<Traits>(scene).bytes());
    } else if (name == "nested") {
      CHECK(c.cells_per_free_path < c.bvh_from);
      CHECK(c.method == Method_choice::tr1);
      CHECK(c.tr1_crossings == 0);
      CHECK(c.grid_bytes > 5000000);
      CHECK(c.tr1_bytes < c.grid_bytes);
    } else {
      CHECK(c.cells_per_free_path < probe_from_cells);  // the mesh: K about 0.08
      CHECK(c.method == Method_choice::grid);
      CHECK(c.tr1_bytes == 0);  // decided without counting crossings
    }
    if (name != "dense x 3") CHECK(!c.probe);
    CHECK(choose_method<Traits>(scene, 1000).method == Method_choice::tr3);  // nothing fits 1000 bytes
    const Auto_tracer_2<Traits> chosen(scene);
    if (c.probe) {
      // Both timed; the faster kept, the grid on a tie.
      const Method_choice& p = chosen.choice();
      CHECK(p.probe_grid_ns > 0);
      CHECK(p.probe_bvh_ns > 0);
      CHECK(p.method == (p.probe_bvh_ns < p.probe_grid_ns ? Method_choice::bvh : Method_choice::grid));
      CHECK(std::string(chosen.method()) == p.name());
    } else {
      CHECK(std::string(chosen.method()) == c.name());
    }
    // Within a budget that holds one of the two but not both, nothing is timed.
    if (c.probe) CHECK(!choose_method<Traits>(scene, c.grid_bytes + c.bvh_bytes - 1).probe);
    const Brute_force_tracer_2<Traits> tr2(scene);
    const Auto_tracer_2<Traits> small(scene, Traits(), 1000);
    const auto rays = generate_paper_rays(scene.box(), 12, 5, Ray_quadrants::all);
    const auto batch = chosen.trace_batch(rays, Origin_mode::exclude_origin, 2);
    for (std::size_t i = 0; i < rays.size(); ++i)
      for (Origin_mode mode : {Origin_mode::closed, Origin_mode::exclude_origin}) {
        const auto want = tr2.first_hit(rays[i], mode);
        CHECK(want.same_answer(chosen.first_hit(rays[i], mode)));
        CHECK(want.same_answer(small.first_hit(rays[i], mode)));
        if (mode == Origin_mode::exclude_origin) CHECK(want.same_answer(batch[i]));
      }
  }
}

// The hierarchy from K = 1.5 at every size, and below it the grid, timed against the hierarchy only within
// the probe's band (512 to 2^17 rectangles): the paper's generator with the side scale S = 2 sqrt(n) / K
// gives K about 2 and about 1.2, on a scene beyond the band and on one within it.
TEST_CASE("the hierarchy is chosen from K = 1.5, and below it the probe decides within its band", "[auto]")
{
  using Traits = Ray_shooting_traits_2<Kernel_epick>;
  for (const std::size_t n : {(std::size_t(1) << 17) + 5000, std::size_t(20000)})
    for (const double k : {2.0, 1.2}) {
      INFO("n " << n << ", K about " << k);
      const Scene_2<double> scene = generate_paper_scene(n, 9, 2 * std::sqrt(static_cast<double>(n)) / k);
      const Method_choice c = choose_method<Traits>(scene);
      CHECK(std::abs(c.cells_per_free_path - k) < 0.15 * k);
      CHECK(c.bvh_from == 1.5);
      CHECK(c.method == (k > 1.5 ? Method_choice::bvh : Method_choice::grid));
      CHECK(c.probe == (k < 1.5 && n <= probe_up_to));
    }
}

// The probe's rays: side * side of them, origins inside the box on a shifted lattice, row by row, non-zero
// directions of unit length, the same for the same set and different for another.
TEST_CASE("the rule's probe rays", "[auto]")
{
  const Rectangle_2<double> box{-3, 2, 5, 4};
  const auto a = internal::probe_rays(box, 1, 8), again = internal::probe_rays(box, 1, 8), other = internal::probe_rays(box, 2, 8);
  REQUIRE(a.size() == 64);
  for (std::size_t k = 0; k < a.size(); ++k) {
    CHECK(box.contains(a[k].ox, a[k].oy));
    CHECK(std::abs(a[k].dx * a[k].dx + a[k].dy * a[k].dy - 1) < 1e-12);
    CHECK((a[k].ox == again[k].ox && a[k].oy == again[k].oy && a[k].dx == again[k].dx && a[k].dy == again[k].dy));
    CHECK((a[k].ox != other[k].ox || a[k].dx != other[k].dx));
    // Row by row: rays k and k + 1 of a row share their y, and x grows along the row by a lattice step.
    if (k % 8 != 7) {
      CHECK(a[k].oy == a[k + 1].oy);
      CHECK(std::abs(a[k + 1].ox - a[k].ox - 1.0) < 1e-12);
    }
  }
}

// K by hand: the box 10 x 10 (A = 100, perimeter 40), four unit squares (perimeter 16). Free path
// pi 100 / 16 = 19.6, the mean chord pi 100 / 40 = 7.85 is shorter; cells of side sqrt(100 / 4) = 5; K = 7.85
// * 4 / (pi 5) = 2 exactly in real numbers.
TEST_CASE("the rule's cells per free path, worked by hand", "[auto]")
{
  const Scene_2<double> scene({{0, 0, 1, 1}, {9, 9, 10, 10}, {0, 9, 1, 10}, {9, 0, 10, 1}});
  CHECK(std::abs(cells_per_free_path(scene) - 2.0) < 1e-12);
  // Sixteen such squares in a 40 x 40 box: free path pi 1600 / 64 = 78.5, chord pi 1600 / 160 = 31.4,
  // cells of side 10: K = 31.4 * 4 / (pi 10) = 4.
  std::vector<Rectangle_2<double>> spread;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) spread.push_back({13.0 * i, 13.0 * j, 13.0 * i + 1, 13.0 * j + 1});
  spread.push_back({0, 0, 40, 40});  // and one filling the box: P_sum = 64 + 160, free path pi 1600 / 224 = 22.4
  const Scene_2<double> filled(spread);
  // n = 17: cells of side sqrt(1600 / 17); K = (pi 1600 / 224) * 4 / (pi sqrt(1600 / 17)) = 6400 / (224 sqrt(1600 / 17)).
  CHECK(std::abs(cells_per_free_path(filled) - 6400 / (224 * std::sqrt(1600.0 / 17))) < 1e-9);
}

// The hierarchy's node slots (bit 0 towards larger x, bit 1 towards larger y), worked by hand: parts given out
// of order, each part a box and the slot it must get.
TEST_CASE("the hierarchy puts a node's children in slots by position", "[bvh]")
{
  using internal::Double_box_2;
  const auto slots = [](std::vector<Double_box_2> parts) {
    int slot[4] = {-1, -1, -1, -1};
    internal::slots_by_position(static_cast<int>(parts.size()), parts.data(), slot);
    return std::vector<int>(slot, slot + parts.size());
  };
  // Four unit squares at the corners of a 10 x 10 square: top right, bottom left, top left, bottom right.
  CHECK(slots({{10, 10, 11, 11}, {0, 0, 1, 1}, {0, 10, 1, 11}, {10, 0, 11, 1}}) == std::vector<int>{3, 0, 2, 1});
  // Two long vertical wires (a routed layer), the right one first: side by side along x.
  CHECK(slots({{5, 0, 6, 100}, {0, 2, 1, 98}}) == std::vector<int>{1, 0});
  // Two boxes one above the other, slightly apart in x too: the wider gap is along y.
  CHECK(slots({{5, 10, 6, 11}, {4, 0, 5, 1}}) == std::vector<int>{2, 0});
  // Three in an L (top left, bottom right, bottom left): the bottom pair by x, the top one above the left.
  CHECK(slots({{0, 10, 1, 11}, {10, 0, 11, 1}, {0, 0, 1, 1}}) == std::vector<int>{2, 1, 0});
  // Three in a column given middle, top, bottom: the widest gap lies below the top one, which gets the upper
  // row alone; the other two share the lower row (their order along x is a tie).
  const std::vector<int> column = slots({{0, 3, 1, 4}, {0, 10, 1, 11}, {0, 0, 1, 1}});
  CHECK(column[1] == 2);
  CHECK(column[0] + column[2] == 1);
}

// The filter's directed roundings to float, against nextafter: the nearest float on the chosen side of v.
TEST_CASE("the hierarchy's filter rounds doubles to floats in the direction asked", "[bvh]")
{
  constexpr float inf = std::numeric_limits<float>::infinity();
  std::vector<double> values = {0.0, -0.0, 1.0, -1.0, 0.1, -0.1, 1e-45, -1e-45, 1e-300, -1e-300, 3.4028234663852886e38,
                                3.5e38, -3.5e38, 1e300, -1e300, std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-160, 140);
  for (int i = 0; i < 2000; ++i) values.push_back(std::ldexp(mantissa(rng), exponent(rng)));
  for (const double v : values) {
    const float up = internal::float_toward_plus_infinity(v), down = internal::float_toward_minus_infinity(v);
    CHECK(static_cast<double>(up) >= v);
    CHECK(static_cast<double>(down) <= v);
    if (std::isinf(v)) {  // each end of the line is its own rounding
      CHECK(static_cast<double>(up) == v);
      CHECK(static_cast<double>(down) == v);
    } else {
      CHECK(static_cast<double>(std::nextafter(up, -inf)) < v);
      CHECK(static_cast<double>(std::nextafter(down, inf)) > v);
    }
  }
}

// For a double ray with an exact direction the filter takes a shortcut; whatever the ray, its numbers must be
// those its general path computes from the same ray in lazy numbers (point intervals, exact signs).
TEST_CASE("the hierarchy's filter sets the same numbers for a double ray as for its lazy twin", "[bvh]")
{
  using Lazy = CGAL::Epeck::FT;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-70, 70);
  const auto pick = [&](int kind) {
    switch (kind) {
      case 0: return 0.0;
      case 1: return std::ldexp(unit(rng), exponent(rng));
      case 2: return std::ldexp(unit(rng), 10 * exponent(rng));  // beyond the single-precision range, or tiny
      default: return std::round(100 * unit(rng));
    }
  };
  int shortcut_moving = 0, shortcut_still = 0;
  for (int i = 0; i < 20000; ++i) {
    const int kinds = static_cast<int>(rng() % 256);
    const double ox = pick(kinds & 3), oy = pick(kinds >> 2 & 3), dx = pick(kinds >> 4 & 3), dy = pick(kinds >> 6 & 3);
    if (dx == 0 && dy == 0) continue;
    const double magnitude = std::ldexp(1.0, exponent(rng));
    const Query_ray_2<double> ray(ox, oy, dx, dy);
    const Query_ray_2<Lazy> twin(ox, oy, dx, dy);
    const internal::Ray_box_filter_2 a(ray, magnitude), b(twin, magnitude);
    CHECK(a == b);
    const bool in_range = std::fabs(ox) < 0x1p60 && std::fabs(oy) < 0x1p60 && magnitude <= 0x1p60;
    shortcut_moving += in_range && dx != 0 && dy != 0;
    shortcut_still += in_range && (dx == 0 || dy == 0);
  }
  // The shortcut's rays are among them, those still along an axis too.
  CHECK(shortcut_moving > 5000);
  CHECK(shortcut_still > 2000);
}

// An empty slot of a node holds an inverted box (Bvh_wide_node_2): whatever the ray and the bound, the node
// test passes it under none of its forms (single precision moving along both axes or still along one, and
// the double-precision test of rays beyond the single range), while a real box beside it, on the ray, passes.
TEST_CASE("the hierarchy's node test never passes an empty slot", "[bvh]")
{
  constexpr float inf = std::numeric_limits<float>::infinity();
  // Slot 0 a unit box around (5, 5), slots 1 to 3 empty.
  const float bounds[16] = {4.5f, inf, inf, inf, 4.5f, inf, inf, inf, 5.5f, -inf, -inf, -inf, 5.5f, -inf, -inf, -inf};
  const double huge = 0x1p70;  // beyond the single-precision range: the double test
  const struct {
    Query_ray_2<double> ray;
    double magnitude;
  } cases[] = {{{0, 0, 1, 1}, 10},          {{10, 10, -1, -1}, 10},      {{5, 0, 0, 1}, 10},         {{0, 5, 1, 0}, 10},
               {{5, 10, 0, -3}, 10},        {{10, 5, -2, 0}, 10},        {{0, 0, 1, 1}, huge},       {{5, 0, 0, 1}, huge},
               {{0, 0, 1e-30, 1e-30}, 10},  {{-huge, -huge, 1, 1}, huge}};
  for (const auto& c : cases) {
    INFO("ray (" << c.ray.ox << "," << c.ray.oy << ") d (" << c.ray.dx << "," << c.ray.dy << ") scene magnitude " << c.magnitude);
    const internal::Ray_box_filter_2 filter(c.ray, c.magnitude);
    float key[4];
    for (const double h : {std::numeric_limits<double>::infinity(), 1e25}) {  // beyond the real box's entry
      const unsigned mask = filter.meets_node(bounds, h, internal::float_toward_plus_infinity(h), key);
      CHECK(mask == 1u);
    }
  }
}

// Scenes of one to nine rectangles: nodes with one to three empty slots, rays through every corner and along
// both axes, the hierarchy (one ray and the batch) against TR2.
TEMPLATE_LIST_TEST_CASE("the hierarchy's nodes with empty slots answer as TR2", "[bvh]", Exact_predicates_kernels)
{
  using Traits = Ray_shooting_traits_2<TestType>;
  using FT = typename Traits::FT;
  std::mt19937_64 rng(5);
  for (std::size_t n = 1; n <= 9; ++n) {
    std::vector<Rectangle_2<double>> rects;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = static_cast<double>(rng() % 20), y = static_cast<double>(rng() % 20);
      rects.push_back({x, y, x + 1 + static_cast<double>(rng() % 3), y + static_cast<double>(rng() % 3)});
    }
    const Scene_2<FT> scene = convert_scene<FT>(Scene_2<double>(rects));
    const Brute_force_tracer_2<Traits> tr2(scene);
    const Bvh_tracer_2<Traits> bvh(scene);
    std::vector<Query_ray_2<FT>> rays;
    for (const auto& r : rects)
      for (const double ox : {r.xmin - 3, r.xmax + 2})
        for (const double oy : {r.ymin - 2, r.ymax + 3})
          for (const auto& d : {std::pair<double, double>{r.xmin - ox, r.ymin - oy}, {r.xmax - ox, r.ymax - oy}, {0, r.ymin - oy}, {r.xmin - ox, 0}})
            if (d.first != 0 || d.second != 0) rays.emplace_back(FT(ox), FT(oy), FT(d.first), FT(d.second));
    for (const Origin_mode mode : {Origin_mode::closed, Origin_mode::exclude_origin}) {
      const std::vector<Ray_hit_2<FT>> batch = bvh.trace_batch(rays, mode, 1);
      for (std::size_t i = 0; i < rays.size(); ++i) {
        INFO(Kernel_name<TestType>::value << " n " << n << " ray " << i << " mode " << int(mode));
        const Ray_hit_2<FT> expected = tr2.first_hit(rays[i], mode);
        for (const Ray_hit_2<FT>& h : {bvh.first_hit(rays[i], mode), batch[i]}) {
          CHECK(expected.same_answer(h));
          if (expected.same_answer(h) && !h.is_miss() && Traits::has_exact_constructions) CHECK(expected.t() == h.t());
        }
      }
    }
  }
}

// for_each_containing: the set of rectangles holding a point (closed), against a scan of all of them, at
// corners, on sides and inside, for every tracer that answers it.
TEMPLATE_LIST_TEST_CASE("for_each_containing finds exactly the rectangles holding the point", "[oracle]", Exact_predicates_kernels)
{
  using Traits = Ray_shooting_traits_2<TestType>;
  using FT = typename Traits::FT;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    const std::int64_t size = 2 + static_cast<std::int64_t>(seed % 7);
    const Scene_2<FT> scene = convert_scene<FT>(generate_grid_scene(1 + seed % 25, size, seed));
    const Brute_force_tracer_2<Traits> tr2(scene);
    const Uniform_grid_tracer_2<Traits> grid(scene);
    const Bvh_tracer_2<Traits> bvh(scene);
    for (std::int64_t i = -1; i <= 2 * size + 1; ++i)
      for (std::int64_t j = -1; j <= 2 * size + 1; ++j) {
        const FT x = FT(i) / FT(2), y = FT(j) / FT(2);  // lattice points and the midpoints between them
        std::vector<std::size_t> want;
        for (std::size_t k = 0; k < scene.size(); ++k)
          if (scene.rectangles()[k].contains(x, y)) want.push_back(k);
        const auto found_by = [&](const auto& tracer) {
          std::vector<std::size_t> got;
          tracer.for_each_containing(x, y, [&](std::size_t k) { got.push_back(k); });
          std::sort(got.begin(), got.end());
          return got;
        };
        CHECK(found_by(tr2) == want);
        CHECK(found_by(grid) == want);
        CHECK(found_by(bvh) == want);
      }
  }
}

// A batch into a vector the caller keeps: the answers of the rays one by one (TR2), whatever the vector held
// before (more answers, fewer, none), and its storage kept when it is large enough. The rays' node-test forms
// of the hierarchy alternate from ray to ray (moving along both axes, along x only, along y only), and each
// of two threads' shares holds more of them than the hierarchy's lanes take at a time (1,024).
TEST_CASE("a batch into a kept vector answers as TR2 and keeps its storage", "[batch]")
{
  using Traits = Ray_shooting_traits_2<Kernel_epick>;
  using Hit = Ray_hit_2<double>;
  const Scene_2<double> scene = generate_paper_scene(500, 9);
  const auto paper = generate_paper_rays(scene.box(), 40, 3, Ray_quadrants::all);
  std::vector<Query_ray_2<double>> rays;
  for (std::size_t i = 0; i < paper.size(); ++i) {
    rays.push_back(paper[i]);
    const double s = i % 2 == 0 ? 1.0 : -1.0;
    const bool along_x = i % 4 < 2;
    rays.emplace_back(paper[i].ox, paper[i].oy, along_x ? s : 0.0, along_x ? 0.0 : s);
  }
  REQUIRE(rays.size() > 2 * 1024);
  const Brute_force_tracer_2<Traits> tr2(scene);
  const auto check_batch = [&](const char* name, const auto& tracer) {
    INFO(name);
    for (unsigned threads : {1u, 2u})
      for (Origin_mode mode : {Origin_mode::closed, Origin_mode::exclude_origin}) {
        INFO("threads " << threads << ", mode " << (mode == Origin_mode::closed ? "closed" : "exclude_origin"));
        std::vector<Hit> more(rays.size() + 7, Hit::make_miss()), fewer(3, Hit::make_miss()), none;
        const Hit* const storage = more.data();
        tracer.trace_batch(rays, more, mode, threads);
        tracer.trace_batch(rays, fewer, mode, threads);
        tracer.trace_batch(rays, none, mode, threads);
        const std::vector<Hit> returned = tracer.trace_batch(rays, mode, threads);
        CHECK(more.data() == storage);
        REQUIRE(more.size() == rays.size());
        REQUIRE(fewer.size() == rays.size());
        REQUIRE(none.size() == rays.size());
        REQUIRE(returned.size() == rays.size());
        const std::vector<Hit>* const batches[] = {&more, &fewer, &none, &returned};
        std::size_t wrong = 0;
        for (std::size_t i = 0; i < rays.size(); ++i) {
          const Hit want = tr2.first_hit(rays[i], mode);
          for (const std::vector<Hit>* got : batches) wrong += !want.same_answer((*got)[i]);
        }
        CHECK(wrong == 0);
      }
  };
  check_batch("bvh", Bvh_tracer_2<Traits>(scene));
  check_batch("grid", Uniform_grid_tracer_2<Traits>(scene));
  check_batch("tr1", Staircase_tracer_2<Traits>(scene));
  check_batch("auto", Auto_tracer_2<Traits>(scene));
  check_batch("auto, tr3 within a small budget", Auto_tracer_2<Traits>(scene, Traits(), 1000));
}
