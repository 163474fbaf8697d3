// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// One side of a same-process A/B of TR1 (bench/ab/ab_trace.sh): compiled twice, against the headers of two
// revisions, with -Dstaircast=<a namespace of its own> and -DAB_VARIANT=<the entry point's name>, so that
// both versions live in one process and their passes can alternate (the machine's speed drifts by 15-25%
// within minutes: only ratios from one process mean anything).
#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/validate/generators.h>

#include <chrono>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

namespace {

#if defined(AB_KERNEL_EPECK)
using Kernel = staircast::Kernel_epeck;  // AB_KERNEL=epeck bench/ab/ab_trace.sh ...
#else
using Kernel = staircast::Kernel_epick;
#endif
using Tracer = staircast::Staircase_tracer_2<staircast::Ray_shooting_traits_2<Kernel>>;
using FT = typename Tracer::FT;

struct State {
  std::size_t n = 0;
  std::unique_ptr<Tracer> tracer;
  std::vector<staircast::Query_ray_2<FT>> rays;
  std::size_t hits = 0;
};
State state;

}  // namespace

// One build of TR1's four quadrant structures (build_quadrants(true): 2 threads) on the paper scene of n
// rectangles: ms. The scene is made once per n.
double AB_BUILD(std::size_t n)
{
  static std::unique_ptr<staircast::Scene_2<double>> scene;
  if (!scene || scene->size() != n) {
    state.tracer.reset();
    state.n = 0;
    scene = std::make_unique<staircast::Scene_2<double>>(staircast::generate_paper_scene(n, 1));
  }
  const auto start = std::chrono::steady_clock::now();
  {
    const Tracer tracer(staircast::convert_scene<FT>(*scene));
    tracer.build_quadrants(true);
  }
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// One pass of the paper's 45 x 45 rays on the paper scene of n rectangles (built on the first call for n,
// with a warm-up pass): ns per ray. The rays are in one quadrant, or in all four with AB_RAYS=all; traced one
// after another, or with AB_METHOD=batch as one trace_batch on one thread. `hits` counts the rays that hit,
// so that both sides can be compared.
double AB_VARIANT(std::size_t n, std::size_t* hits)
{
  if (state.n != n) {
    state.tracer.reset();
    const auto scene = staircast::generate_paper_scene(n, 1);
    const char* which = std::getenv("AB_RAYS");
    const bool all = which != nullptr && std::strcmp(which, "all") == 0;
    state.rays.clear();
    const auto quadrants = all ? staircast::Ray_quadrants::all : staircast::Ray_quadrants::canonical;
    for (const auto& r : staircast::generate_paper_rays(scene.box(), 45, 2, quadrants))
      state.rays.emplace_back(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy));
    state.tracer = std::make_unique<Tracer>(staircast::convert_scene<FT>(scene));
    state.tracer->build_all(true);
    state.n = n;
    for (const auto& r : state.rays) state.tracer->first_hit(r);
  }
  std::size_t count = 0;
  const char* method = std::getenv("AB_METHOD");
  const bool batch = method != nullptr && std::strcmp(method, "batch") == 0;
  const auto start = std::chrono::steady_clock::now();
  if (batch) {
    for (const auto& h : state.tracer->trace_batch(state.rays, staircast::Origin_mode::closed, 1)) count += h.is_hit();
  } else {
    for (const auto& r : state.rays) count += state.tracer->first_hit(r).is_hit();
  }
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  *hits = count;
  return ns / static_cast<double>(state.rays.size());
}
