// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Ray tracing time on the paper's workload: ns per ray for TR1, TR2, TR3 per kernel for n = 10^2 .. 10^6,
// the 45 x 45 rays of the paper (canonical quadrant) and a larger random batch (all quadrants). TR1 with
// both narrowings (edge spans, the default; the paper's Mf pieces), its regions crossed per ray, their ratio
// to sqrt(n), and the time split into point location and traversal.
// Structures are built before timing; median of repetitions after a warm-up; one thread.
//
//   bench_trace [--max-n N] [--reps R] [--kernels double,epick,epeck,exact]
#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/trace/Brute_force_tracer_2.h>
#include <staircast/trace/Sorted_list_tracer_2.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/validate/generators.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

using namespace staircast;

namespace {

template <class F>
double median_ns(int reps, std::size_t count, F f)
{
  f();
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto a = std::chrono::steady_clock::now();
    f();
    const auto b = std::chrono::steady_clock::now();
    t.push_back(std::chrono::duration<double, std::nano>(b - a).count() / static_cast<double>(count));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

std::size_t sink = 0;

template <class Tracer, class Ray>
double time_tracer(const Tracer& tracer, const std::vector<Ray>& rays, int reps)
{
  return median_ns(reps, rays.size(), [&] {
    for (const auto& r : rays) sink += tracer.first_hit(r).is_hit();
  });
}

template <class K>
void run(const char* name, std::size_t n, const Scene_2<double>& scene0, const std::vector<Query_ray_2<double>>& paper_rays,
         const std::vector<Query_ray_2<double>>& batch, int reps, bool slow_kernel)
{
  using Traits = Ray_shooting_traits_2<K>;
  using FT = typename K::FT;
  const Scene_2<FT> scene = convert_scene<FT>(scene0);
  const auto conv = [](const std::vector<Query_ray_2<double>>& v, std::size_t limit) {
    std::vector<Query_ray_2<FT>> out;
    for (std::size_t i = 0; i < v.size() && i < limit; ++i) out.emplace_back(FT(v[i].ox), FT(v[i].oy), FT(v[i].dx), FT(v[i].dy));
    return out;
  };
  const auto rays = conv(paper_rays, slow_kernel ? 400 : paper_rays.size());
  const auto big = conv(batch, slow_kernel ? 2000 : batch.size());
  const Staircase_tracer_2<Traits> tr1(scene);
  tr1.build_all();
  Tracer_options paper_steps;  // the paper's step 5: the Mf piece holding the crossing, then its range
  paper_steps.narrowing = Narrowing::mf_pieces;
  const Staircase_tracer_2<Traits> tr1_mf(scene, paper_steps);
  tr1_mf.build_all();
  Trace_statistics stats;
  for (const auto& r : rays) stats += tr1.statistics(r);
  const double regions = double(stats.traversal_regions) / double(rays.size());
  const double t1 = time_tracer(tr1, rays, reps);
  const double t1_mf = time_tracer(tr1_mf, rays, reps);
  const double loc = median_ns(reps, rays.size(), [&] {
    for (const auto& r : rays) sink += static_cast<std::size_t>(tr1.locate_origin(r));
  });
  const double t1_big = time_tracer(tr1, big, reps);
  // The same rays through trace_batch on one thread: interleaved walks from Tr1_tuning::interleave_from on.
  const double t1_lanes = median_ns(reps, big.size(), [&] {
    for (const auto& h : tr1.trace_batch(big, Origin_mode::closed, 1)) sink += h.is_hit();
  });
  // TR2 and TR3 are Theta(n) per ray: fewer rays for large n.
  const std::size_t baseline_rays = std::max<std::size_t>(50, std::min<std::size_t>(rays.size(), 4e7 / double(n) / (slow_kernel ? 20 : 1)));
  const std::vector<Query_ray_2<FT>> few(rays.begin(), rays.begin() + std::min(rays.size(), baseline_rays));
  const double t2 = time_tracer(Brute_force_tracer_2<Traits>(scene), few, std::max(1, reps / 2));
  const double t3 = time_tracer(Sorted_list_tracer_2<Traits>(scene), few, std::max(1, reps / 2));
  std::cout << std::left << std::setw(8) << name << std::right << std::setw(9) << n << std::fixed << std::setprecision(0)
            << std::setw(11) << t1 << std::setw(11) << t1_mf << std::setw(11) << loc << std::setw(11) << (t1 - loc) << std::setw(12) << t1_big
            << std::setw(12) << t1_lanes
            << std::setw(13) << t2 << std::setw(12) << t3 << std::setprecision(1) << std::setw(9) << t2 / t1 << std::setw(9)
            << regions << std::setprecision(3) << std::setw(10) << regions / std::sqrt(double(n)) << std::setprecision(2)
            << std::setw(8) << double(stats.candidate_edges) / double(std::max<std::size_t>(1, stats.traversal_regions)) << '\n';
}

}  // namespace

int main(int argc, char** argv)
{
  std::size_t max_n = 1000000;
  int reps = 5;
  std::string kernels = "double,epick,epeck,exact";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--max-n")) max_n = std::strtoull(argv[i + 1], nullptr, 10);
    if (!std::strcmp(argv[i], "--reps")) reps = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--kernels")) kernels = argv[i + 1];
  }
  std::cout << "TR1/TR2/TR3 on the paper workload (corners U(0,1)^2, sides U(0,2.5/n)); ns per ray, median of " << reps
            << " passes\n"
            << "tr1: 45x45 paper rays (x+y-), candidates from the crossed edge's span; tr1 mf: the same rays with the paper's\n"
            << "step 5 (the Mf piece holding the crossing, then its range); loc/trav: point location / traversal split of tr1;\n"
            << "tr1 batch: 20000 random rays, all quadrants, one first_hit after another; batch lanes: the same through\n"
            << "trace_batch on one thread (interleaved walks from n = 2e4); range: mean candidates searched per region (tr1)\n"
            << "tr2, tr3: on a prefix of the paper rays (Theta(n) each); reg/ray: regions TR1 crosses from the origin\n\n";
  std::cout << std::left << std::setw(8) << "kernel" << std::right << std::setw(9) << "n" << std::setw(11) << "tr1" << std::setw(11) << "tr1 mf"
            << std::setw(11) << "tr1 loc" << std::setw(11) << "tr1 trav" << std::setw(12) << "tr1 batch" << std::setw(12) << "batch lanes" << std::setw(13) << "tr2" << std::setw(12)
            << "tr3" << std::setw(9) << "tr2/tr1" << std::setw(9) << "reg/ray" << std::setw(10) << "/sqrt(n)" << std::setw(8)
            << "range" << '\n';
  for (std::size_t n = 100; n <= max_n; n *= 10) {
    const Scene_2<double> scene = generate_paper_scene(n, 1);
    const auto paper_rays = generate_paper_rays(scene.box(), 45, 2, Ray_quadrants::canonical);
    Random_source rng(3);
    std::vector<Query_ray_2<double>> batch;
    for (int i = 0; i < 20000; ++i) {
      double dx = rng.uniform() * 2 - 1, dy = rng.uniform() * 2 - 1;
      if (dx == 0 && dy == 0) dx = 1;
      batch.emplace_back(rng.uniform(), rng.uniform(), dx, dy);
    }
    if (kernels.find("double") != std::string::npos) run<Kernel_double>("double", n, scene, paper_rays, batch, reps, false);
    if (kernels.find("epick") != std::string::npos) run<Kernel_epick>("epick", n, scene, paper_rays, batch, reps, false);
    if (kernels.find("epeck") != std::string::npos) run<Kernel_epeck>("epeck", n, scene, paper_rays, batch, reps, false);
    if (kernels.find("exact") != std::string::npos && n <= 100000) run<Kernel_exact>("exact", n, scene, paper_rays, batch, reps, true);
  }
  std::cout << "\n(exact: 400 paper rays and 2000 batch rays; stopped at n = 10^5)\n";
  return sink == 42 ? 1 : 0;
}
