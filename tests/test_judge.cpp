// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// staircast::judge (validate/Judge_2.h) on a hand-worked scene: every verdict, the tie rules, the t tolerance
// and the origin-on-a-rectangle count, each expectation worked out on paper; and the exact methods on the
// hard families it ships.
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/trace/Bvh_tracer_2.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/trace/Uniform_grid_tracer_2.h>
#include <staircast/validate/Judge_2.h>
#include <staircast/validate/hard_cases.h>

#include "slab_oracle.h"

#include <catch2/catch.hpp>

#include <vector>

using namespace staircast;

namespace {

// R0 = [2,3]x[0,1] and R1 = [2,4]x[1,2] touch along y = 1; R2 = [5,6]x[0,2] lies beyond; R3 = [0,1]x[5,6] off
// every ray below.
Scene_2<double> hand_scene()
{
  return Scene_2<double>({{2, 0, 3, 1}, {2, 1, 4, 2}, {5, 0, 6, 2}, {0, 5, 1, 6}});
}

const Query_ray_2<double> along_y1(0, 1, 1, 0);     // meets R0 and R1 together at (2, 1), t = 2; R2 at t = 5
const Query_ray_2<double> above(0, 10, 1, 0);       // meets nothing
const Query_ray_2<double> inside_r0(2.5, 0.5, 1, 0);  // starts in R0 (t = 0); R2 at t = 2.5

Verdict verdict_of(const Query_ray_2<double>& ray, Claimed_hit claim, Judge_options o = Judge_options())
{
  return judge(hand_scene(), {ray}, {claim}, o).front().verdict;
}

}  // namespace

TEST_CASE("judge: every verdict on hand-worked rays", "[judge]")
{
  CHECK(verdict_of(along_y1, {0, std::nullopt}) == Verdict::right);
  CHECK(verdict_of(along_y1, {1, std::nullopt}) == Verdict::other_at_same_t);  // R1 is met at t = 2 too
  CHECK(verdict_of(along_y1, {2, std::nullopt}) == Verdict::wrong_rect);       // met later, t = 5
  CHECK(verdict_of(along_y1, {3, std::nullopt}) == Verdict::wrong_rect);       // never met
  CHECK(verdict_of(along_y1, {Claimed_hit::none, std::nullopt}) == Verdict::missed);
  CHECK(verdict_of(above, {Claimed_hit::none, std::nullopt}) == Verdict::right);
  CHECK(verdict_of(above, {0, std::nullopt}) == Verdict::phantom);
  CHECK(verdict_of(along_y1, {0, 2.5}) == Verdict::t_off);
  CHECK(verdict_of(along_y1, {0, 2.0 * (1 + 1e-12)}) == Verdict::right);       // within the relative 1e-9
  CHECK(verdict_of(along_y1, {1, 2.0}) == Verdict::other_at_same_t);
  Judge_options tight;
  tight.t_tolerance = 0;
  CHECK(verdict_of(along_y1, {0, 2.0 * (1 + 1e-12)}, tight) == Verdict::t_off);
  CHECK(verdict_of(inside_r0, {0, 0.0}) == Verdict::right);
  CHECK(verdict_of(inside_r0, {2, 2.5}) == Verdict::wrong_rect);  // the far rectangle, as a tracer with walls says
}

TEST_CASE("judge: exact t, tie rules and the summary", "[judge]")
{
  const std::vector<Query_ray_2<double>> rays = {along_y1, along_y1, above, inside_r0, inside_r0};
  const std::vector<Claimed_hit> claims = {{0, std::nullopt}, {1, std::nullopt}, {0, std::nullopt}, {0, std::nullopt}, {2, std::nullopt}};
  const auto judged = judge(hand_scene(), rays, claims);
  REQUIRE(judged.size() == 5);
  CHECK(*judged[0].t_exact == CGAL::Exact_rational(2));
  CHECK(judged[0].rect == 0);
  CHECK(judged[1].their_rect == 1);
  CHECK_FALSE(judged[2].t_exact);
  CHECK(judged[3].origin_on_rectangle);
  CHECK(CGAL::is_zero(*judged[4].t_exact));
  Judge_options any, least;
  least.ties = Tie_rule::least;
  const Judge_summary s_any = summarize(judged, any), s_least = summarize(judged, least);
  CHECK(s_any.rays == 5);
  CHECK(s_any.by_verdict[static_cast<std::size_t>(Verdict::right)] == 2);
  CHECK(s_any.by_verdict[static_cast<std::size_t>(Verdict::other_at_same_t)] == 1);
  CHECK(s_any.by_verdict[static_cast<std::size_t>(Verdict::phantom)] == 1);
  CHECK(s_any.by_verdict[static_cast<std::size_t>(Verdict::wrong_rect)] == 1);
  CHECK(s_any.origin_on_rectangle[static_cast<std::size_t>(Verdict::wrong_rect)] == 1);
  CHECK(s_any.wrong == 2);  // the phantom and the far wall
  CHECK(s_any.wrong_origin_on_rectangle == 1);
  CHECK(s_least.wrong == 3);  // and the tied rectangle
  REQUIRE_THROWS_AS(judge(hand_scene(), rays, {claims.begin(), claims.begin() + 2}), std::invalid_argument);
  REQUIRE_THROWS_AS(judge(hand_scene(), {above}, {{9, std::nullopt}}), std::invalid_argument);
}

// A direction kept as a rounded difference and its residual (Query_ray_2::through) is judged with both.
TEST_CASE("judge: the ray through two points, exactly", "[judge]")
{
  // From (0.1, 0) through (1.1, 1): in double 1.1 - 0.1 rounds to 1, and the rounded direction (1, 1) would
  // pass above the corner (1.1, 1.0) of [1.1, 2] x [-1, 1], which the exact ray meets.
  const Scene_2<double> scene({{1.1, -1, 2, 1}});
  const auto ray = Query_ray_2<double>::through(0.1, 0.0, 1.1, 1.0);
  CHECK(judge(scene, {ray}, {{0, std::nullopt}}).front().verdict == Verdict::right);
  CHECK(judge(scene, {ray}, {{Claimed_hit::none, std::nullopt}}).front().verdict == Verdict::missed);
}

// Every family of `generate hard`, every ray: the oracle's answer (TR2 under exact rationals, what
// expected.csv holds) equals the independent slab oracle, and the judge finds it right.
TEST_CASE("generate hard: every answer equals the slab oracle", "[judge]")
{
  using Exact = Ray_shooting_traits_2<Kernel_exact>;
  using Q = CGAL::Exact_rational;
  const auto families = hard_families(1);
  REQUIRE(families.size() >= 9);
  for (const auto& f : families) {
    INFO("family " << f.name);
    const Scene_2<double> scene(f.scene.rectangles());  // as scene.csv reads back
    const Brute_force_tracer_2<Exact> tr2(convert_scene<Q>(scene));
    std::vector<Claimed_hit> claims;
    std::size_t differ = 0;
    for (const auto& r : f.rays) {
      const auto h = tr2.first_hit(Query_ray_2<Q>(Q(r.ox), Q(r.oy), Q(r.dx), Q(r.dy)));
      const staircast_test::Oracle_answer want = staircast_test::slab_oracle(scene, r, Origin_mode::closed);
      if (h.kind() != want.kind || h.feature() != want.feature || (h.is_hit() && (h.rectangle() != want.rect || h.t() != want.t))) ++differ;
      claims.push_back({h.is_hit() ? h.rectangle() : Claimed_hit::none, std::nullopt});
    }
    CHECK(differ == 0);
    CHECK(summarize(judge(scene, f.rays, claims)).wrong == 0);
  }
}

// The exact methods on every family of `generate hard` (scales from subnormal to overflow, large offsets,
// rays along sides and through corners): each equals TR2 under exact rationals, rectangle and feature,
// under epick and epeck.
template <class K>
void check_exact_methods_on_hard_families()
{
  using Traits = Ray_shooting_traits_2<K>;
  using FT = typename K::FT;
  using Exact = Ray_shooting_traits_2<Kernel_exact>;
  using Q = CGAL::Exact_rational;
  for (const auto& f : hard_families(1)) {
    INFO("family " << f.name);
    const Scene_2<double> scene0(f.scene.rectangles());
    const Brute_force_tracer_2<Exact> oracle(convert_scene<Q>(scene0));
    const Scene_2<FT> scene = convert_scene<FT>(scene0);
    const Staircase_tracer_2<Traits> tr1(scene);
    const Uniform_grid_tracer_2<Traits> grid(scene);
    const Bvh_tracer_2<Traits> bvh(scene);
    std::size_t differ[4] = {0, 0, 0, 0};
    std::vector<Query_ray_2<FT>> rays;
    for (const auto& r : f.rays) rays.emplace_back(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy));
    const auto batch = bvh.trace_batch(rays, Origin_mode::closed, 1);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const auto& r = f.rays[i];
      const auto want = oracle.first_hit(Query_ray_2<Q>(Q(r.ox), Q(r.oy), Q(r.dx), Q(r.dy)));
      const Query_ray_2<FT>& ray = rays[i];
      int k = 0;
      for (const auto& h : {tr1.first_hit(ray), grid.first_hit(ray), bvh.first_hit(ray), batch[i]}) {
        if (h.kind() != want.kind() || h.feature() != want.feature() || (h.is_hit() && h.rectangle() != want.rectangle())) ++differ[k];
        ++k;
      }
    }
    CHECK(differ[0] == 0);  // tr1
    CHECK(differ[1] == 0);  // grid
    CHECK(differ[2] == 0);  // bvh
    CHECK(differ[3] == 0);  // bvh, the batch's lanes
  }
}

TEST_CASE("generate hard: TR1, the grid and the bvh equal the exact oracle under epick and epeck", "[judge]")
{
  check_exact_methods_on_hard_families<Kernel_epick>();
  check_exact_methods_on_hard_families<Kernel_epeck>();
}
