// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The report's peers and its judge. The peers are double-precision programs, so they are held to the exact
// oracle only where double arithmetic cannot matter (general-position scenes and rays); the judge is checked
// on hand-worked ties.
#include "../apps/peers/Grid_dda_tracer.h"
#include "../apps/peers/Rtree_tracer.h"
#include "../apps/report/judge.h"

#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/trace/Brute_force_tracer_2.h>
#include <staircast/validate/generators.h>

#include <catch2/catch.hpp>

using namespace staircast;
using staircast_app::Answer;

namespace {

using Oracle = Brute_force_tracer_2<Ray_shooting_traits_2<Kernel_epick>>;

Answer oracle_answer(const Oracle& tr2, const Query_ray_2<double>& r)
{
  const auto h = tr2.first_hit(r);
  return {h.kind(), h.feature(), h.is_hit() ? h.rectangle() : Ray_hit_2<double>::no_rectangle};
}

Answer peer_answer(const staircast_peers::Peer_hit& h)
{
  return {h.is_hit() ? Hit_kind::hit : Hit_kind::exit, Hit_feature::miss, h.is_hit() ? h.rect : Ray_hit_2<double>::no_rectangle};
}

// Rays of every kind the peers must handle: the paper's, random in all quadrants, axis-parallel, from
// outside the box, from inside rectangles.
std::vector<Query_ray_2<double>> mixed_rays(const Scene_2<double>& s, std::uint64_t seed)
{
  auto rays = generate_paper_rays(s.box(), 30, seed, Ray_quadrants::all);
  Random_source rng(seed + 1);
  for (int i = 0; i < 200; ++i) {
    const double ox = rng.uniform() * 1.4 - 0.2, oy = rng.uniform() * 1.4 - 0.2;
    const int k = i % 5;
    rays.emplace_back(ox, oy, k == 0 ? 1 : k == 1 ? -1 : rng.uniform() - 0.5, k == 2 ? 1 : k == 3 ? -1 : rng.uniform() - 0.5);
  }
  for (std::size_t i = 0; i < s.size(); i += 7) {
    const auto& r = s.rectangle(i);
    rays.emplace_back(0.5 * (r.xmin + r.xmax), 0.5 * (r.ymin + r.ymax), rng.uniform() - 0.5, rng.uniform() - 0.5);
  }
  return rays;
}

template <class Peer>
void check_peer_on_generic_scenes(const char* name)
{
  for (std::uint64_t seed = 1; seed <= 6; ++seed)
    for (const bool dense : {false, true}) {
      const Scene_2<double> s = dense ? generate_dense_scene(400, seed) : generate_paper_scene(400, seed);
      const auto rays = mixed_rays(s, seed);
      const Oracle tr2(s);
      const Peer peer(s);
      std::vector<Answer> answers, oracle;
      for (const auto& r : rays) {
        answers.push_back(peer_answer(peer.first_hit(r)));
        oracle.push_back(oracle_answer(tr2, r));
      }
      const auto j = staircast_app::judge_first_rectangle(s, rays, answers, oracle);
      INFO(name << " seed " << seed << (dense ? " dense" : " paper"));
      CHECK(j.rays == rays.size());
      CHECK(j.wrong == 0);
    }
}

}  // namespace

TEST_CASE("peers: the grid DDA agrees with the exact oracle on general-position scenes", "[peers]")
{
  check_peer_on_generic_scenes<staircast_peers::Grid_dda_tracer>("grid-dda");
}

TEST_CASE("peers: the Boost R-tree path query agrees with the exact oracle on general-position scenes", "[peers]")
{
  check_peer_on_generic_scenes<staircast_peers::Rtree_tracer>("boost-rtree");
}

TEST_CASE("peers: the judge accepts tied rectangles and nothing else", "[peers]")
{
  // Two squares sharing the corner (1,1); a ray from (0,2) with direction (1,-1) reaches it at t = 1.
  // A third square further along the ray, at (2,-1)..(3,0), is reached at t = 2.
  const Scene_2<double> s({{0, 0, 1, 1}, {1, 1, 2, 2}, {2, -1, 3, 0}}, Rectangle_2<double>{-1, -2, 4, 4});
  const std::vector<Query_ray_2<double>> rays = {{0, 2, 1, -1}, {0, 2, 1, -1}, {0, 2, 1, -1}, {0, 2, 1, -1}, {0.5, 0.5, 1, 0}, {0.5, 0.5, 1, 0}};
  const Oracle tr2(s);
  std::vector<Answer> oracle;
  for (const auto& r : rays) oracle.push_back(oracle_answer(tr2, r));
  const auto hit = [](std::size_t i) { return Answer{Hit_kind::hit, Hit_feature::miss, i}; };
  const Answer none{Hit_kind::exit, Hit_feature::miss, Ray_hit_2<double>::no_rectangle};
  // Rays 0-3 through the shared corner: 0 and 1 both right (a tie), 2 too far, 3 claims no hit. Rays 4-5
  // start inside square 0 (t = 0) and run east at y = 0.5: square 0 is right, square 1 is not on the ray.
  const std::vector<Answer> answers = {hit(0), hit(1), hit(2), none, hit(0), hit(1)};
  const auto j = staircast_app::judge_first_rectangle(s, rays, answers, oracle);
  CHECK(j.rays == 6);
  CHECK(j.wrong == 3);
  CHECK(j.wrong_origin_in_rectangle == 1);
  // The strict judge wants the exact answer: the shared corner (1, 1) at t = 1, least index 0, and t = 0
  // inside square 0, worked out by hand; hit(0) with feature miss is not it.
  std::vector<double> t;
  for (const auto& r : rays) t.push_back(tr2.first_hit(r).t());
  const Answer corner{Hit_kind::hit, Hit_feature::corner, 0}, inside{Hit_kind::hit, Hit_feature::inside, 0};
  const std::vector<Answer> by_hand = {corner, corner, corner, corner, inside, inside};
  const auto strict = staircast_app::judge_strict(by_hand, oracle, t);
  CHECK(strict.wrong == 0);
  CHECK(t == std::vector<double>{1, 1, 1, 1, 0, 0});
  const auto strict_peer = staircast_app::judge_strict(answers, oracle, t);
  CHECK(strict_peer.wrong == 6);
  CHECK(strict_peer.wrong_origin_in_rectangle == 2);
}
