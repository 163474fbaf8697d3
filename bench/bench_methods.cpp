// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The exact methods against the double grid walk of the report's peers, on the report's workloads: ns per
// ray of TR1 (trace_batch on one thread), the exact grid (docs/grid.md) and the hierarchy (docs/bvh.md) under
// epick and double one ray at a time, the hierarchy's batch (trace_batch on one thread), the double grid +
// DDA peer and Embree when it is installed. Every pass traces a fresh ray set of the same kind (a new seed), and the methods
// are interleaved within each round, so that neither a tracer that learns its rays nor a drifting machine
// favours one. Prints medians and the median of the per-round ratios to the peer, plus build time and bytes.
//
//   bench_methods [--max-n N] [--min-n N] [--rounds R] [--workload W1|W2|W3|W4] [--method NAME,...] [--side-scale S]
//                 [--w3-rays all|corner|axis|integer]
//
// W3 is the report's: the routed and placed layouts of scenes/real with corner-aimed, axis-parallel and
// integer rays, a third each; --w3-rays keeps one of the three kinds.
//
// --side-scale sets W1's rectangle sides (generate_paper_scene's side_scale, 2.5 the paper's): with it the
// cells a ray crosses before its first hit, K (Auto_tracer_2's number, printed with the workload), vary at
// a fixed n, which is how auto's threshold on K is measured (docs/manual.md, "Choosing a method").
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/trace/Auto_tracer_2.h>
#include <staircast/trace/Bvh_tracer_2.h>
#include <staircast/trace/Uniform_grid_tracer_2.h>
#include <staircast/validate/generators.h>
#include <staircast/io/scene_io.h>

#include "../apps/peers/Embree_tracer.h"
#include "../apps/peers/Grid_dda_tracer.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace staircast;

namespace {

std::size_t sink = 0;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

struct Workload {
  std::string name;
  Scene_2<double> scene;
  std::function<std::vector<Query_ray_2<double>>(std::uint64_t)> rays;  // a fresh set per seed
};

// One method: built once, then a pass over a ray set returns ns per ray.
struct Method {
  std::string name;
  double build_seconds = 0;
  std::size_t bytes = 0;
  std::function<double(const std::vector<Query_ray_2<double>>&)> pass;
};

template <class F>
double ns_per_ray(std::size_t count, F f)
{
  const auto a = Clock::now();
  f();
  return seconds_since(a) * 1e9 / static_cast<double>(count);
}

// One ray at a time (first_hit), or the rays as one batch on one thread (`batch`: trace_batch, the report's
// timing).
template <template <class> class Tracer, class K>
Method exact_method(const Scene_2<double>& s0, const char* name, bool batch = false)
{
  using Traits = Ray_shooting_traits_2<K>;
  using FT = typename K::FT;
  auto scene = convert_scene<FT>(s0);
  const auto a = Clock::now();
  auto tracer = std::make_shared<Tracer<Traits>>(std::move(scene));
  Method m{name, seconds_since(a), tracer->bytes(), {}};
  // The batch's answers go to a vector kept across the passes (the peers keep theirs too).
  auto hits = std::make_shared<std::vector<typename Tracer<Traits>::Hit>>();
  m.pass = [tracer, batch, hits](const std::vector<Query_ray_2<double>>& rays) {
    std::vector<Query_ray_2<FT>> converted;
    for (const auto& r : rays) converted.emplace_back(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy));
    return ns_per_ray(rays.size(), [&] {
      if (batch) {
        tracer->trace_batch(converted, *hits, Origin_mode::closed, 1);
        for (const auto& h : *hits) sink += h.is_hit();
      } else
        for (const auto& r : converted) sink += tracer->first_hit(r).is_hit();
    });
  };
  return m;
}

Method tr1_method(const Scene_2<double>& s0)
{
  using Traits = Ray_shooting_traits_2<Kernel_epick>;
  const auto a = Clock::now();
  auto tr1 = std::make_shared<Staircase_tracer_2<Traits>>(s0);
  tr1->build_all();
  Method m{"tr1-epick", seconds_since(a), tr1->bytes(), {}};
  auto hits = std::make_shared<std::vector<Staircase_tracer_2<Traits>::Hit>>();
  m.pass = [tr1, hits](const std::vector<Query_ray_2<double>>& rays) {
    return ns_per_ray(rays.size(), [&] {
      tr1->trace_batch(rays, *hits, Origin_mode::closed, 1);
      for (const auto& h : *hits) sink += h.is_hit();
    });
  };
  return m;
}

Method embree_method(const Scene_2<double>& s0)
{
  const auto a = Clock::now();
  auto embree = std::make_shared<staircast_peers::Embree_tracer>(s0);
  Method m{"embree3", seconds_since(a), embree->bytes(), {}};
  m.pass = [embree](const std::vector<Query_ray_2<double>>& rays) {
    return ns_per_ray(rays.size(), [&] {
      for (const auto& r : rays) sink += embree->first_hit(r).is_hit();
    });
  };
  return m;
}

Method dda_method(const Scene_2<double>& s0)
{
  const auto a = Clock::now();
  auto dda = std::make_shared<staircast_peers::Grid_dda_tracer>(s0);
  Method m{"grid-dda", seconds_since(a), dda->bytes() - s0.size() * sizeof(Rectangle_2<double>), {}};
  m.pass = [dda](const std::vector<Query_ray_2<double>>& rays) {
    return ns_per_ray(rays.size(), [&] {
      for (const auto& r : rays) sink += dda->first_hit(r).is_hit();
    });
  };
  return m;
}

std::string only_workload, only_method;  // only_method: names separated by commas
int w3_kind = -1;  // --w3-rays: -1 all, else the kind of generate_corner_rays kept (k-th ray of kind k % 3)

// W3's rays of the kind --w3-rays names: generate_corner_rays makes its k-th ray corner-aimed when k % 3 is
// 0, axis-parallel when 1, in a random integer direction when 2.
std::vector<Query_ray_2<double>> w3_rays_of_kind(std::vector<Query_ray_2<double>> rays)
{
  if (w3_kind < 0) return rays;
  std::vector<Query_ray_2<double>> kept;
  for (std::size_t k = 0; k < rays.size(); ++k)
    if (static_cast<int>(k % 3) == w3_kind) kept.push_back(rays[k]);
  return kept;
}

// Whether --workload names this workload or family ("W3", "W3 asap7", "W1 K=25.6"): one is a prefix of the other.
bool wanted(const std::string& workload)
{
  return only_workload.empty() || workload.rfind(only_workload, 0) == 0 || only_workload.rfind(workload, 0) == 0;
}

bool chosen(const std::string& name)
{
  return only_method.empty() || ("," + only_method + ",").find("," + name + ",") != std::string::npos;
}

void run(const Workload& w, int rounds)
{
  if (!wanted(w.name)) return;
  std::vector<Method> methods;
  methods.push_back(dda_method(w.scene));
  methods.push_back(exact_method<Uniform_grid_tracer_2, Kernel_epick>(w.scene, "grid-epick"));
  methods.push_back(exact_method<Uniform_grid_tracer_2, Kernel_double>(w.scene, "grid-double"));
  methods.push_back(exact_method<Bvh_tracer_2, Kernel_epick>(w.scene, "bvh-epick"));
  methods.push_back(exact_method<Bvh_tracer_2, Kernel_double>(w.scene, "bvh-double"));
  methods.push_back(exact_method<Bvh_tracer_2, Kernel_epick>(w.scene, "bvh-batch", true));
  if (staircast_peers::Embree_tracer::available()) methods.push_back(embree_method(w.scene));
  if (chosen("tr1-epick")) methods.push_back(tr1_method(w.scene));
  // The peers stay as the baselines of the ratios.
  methods.erase(std::remove_if(methods.begin() + 1, methods.end(), [](const Method& m) { return !chosen(m.name) && m.name != "embree3"; }),
               methods.end());
  const auto embree = std::find_if(methods.begin(), methods.end(), [](const Method& m) { return m.name == "embree3"; });
  const std::size_t peer = embree == methods.end() ? 0 : static_cast<std::size_t>(embree - methods.begin());
  std::vector<std::vector<double>> ns(methods.size()), ratio(methods.size()), to_peer(methods.size());
  for (const auto& m : methods) m.pass(w.rays(1000));  // warm-up
  for (int r = 0; r < rounds; ++r) {
    const auto rays = w.rays(static_cast<std::uint64_t>(r));
    std::vector<double> round(methods.size());
    for (std::size_t k = 0; k < methods.size(); ++k) round[k] = methods[k].pass(rays);
    for (std::size_t k = 0; k < methods.size(); ++k) {
      ns[k].push_back(round[k]);
      ratio[k].push_back(round[k] / round[0]);
      to_peer[k].push_back(round[k] / round[peer]);
    }
  }
  for (std::size_t k = 0; k < methods.size(); ++k)
    std::cout << std::left << std::setw(36) << w.name << std::setw(9) << w.scene.size() << std::setw(13) << methods[k].name << std::right
              << std::fixed << std::setprecision(0) << std::setw(9) << median(ns[k]) << " ns" << std::setprecision(2) << std::setw(8)
              << median(ratio[k]) << "x dda" << std::setw(8) << median(to_peer[k]) << (peer ? "x embree" : "x dda") << std::setprecision(1) << std::setw(10) << methods[k].build_seconds * 1e3 << " ms"
              << std::setw(9) << double(methods[k].bytes) / double(w.scene.size()) << " B/rect\n";
}

}  // namespace

int main(int argc, char** argv)
{
  std::size_t max_n = 1000000, min_n = 1000;
  int rounds = 9;
  double side_scale = 2.5;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--max-n")) max_n = std::stoul(argv[i + 1]);
    if (!std::strcmp(argv[i], "--min-n")) min_n = std::stoul(argv[i + 1]);
    if (!std::strcmp(argv[i], "--rounds")) rounds = std::stoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--workload")) only_workload = argv[i + 1];
    if (!std::strcmp(argv[i], "--method")) only_method = argv[i + 1];
    if (!std::strcmp(argv[i], "--side-scale")) side_scale = std::stod(argv[i + 1]);
    if (!std::strcmp(argv[i], "--w3-rays")) {
      const std::string k = argv[i + 1];
      if (k != "all" && k != "corner" && k != "axis" && k != "integer") {
        std::cerr << "bench_methods: --w3-rays takes all, corner, axis or integer, not " << k << "\n";
        return 2;
      }
      w3_kind = k == "corner" ? 0 : k == "axis" ? 1 : k == "integer" ? 2 : -1;
    }
  }
  std::cout << "workload                            n        method            ns/ray   / dda     build    memory beyond the scene\n";
  for (std::size_t n = min_n; n <= max_n && wanted("W1"); n *= 10) {
    const auto s = generate_paper_scene(n, 11, side_scale);
    std::ostringstream name;
    name << "W1 K=" << std::setprecision(3) << cells_per_free_path(s);
    run({name.str(), s, [box = s.box()](std::uint64_t seed) { return generate_paper_rays(box, 45, 100 + seed, Ray_quadrants::all); }}, rounds);
  }
  for (std::size_t n = min_n; n <= max_n && wanted("W2"); n *= 10) {
    const auto s = generate_dense_scene(n, 13);
    run({"W2 dense", s, [box = s.box()](std::uint64_t seed) { return generate_paper_rays(box, 45, 200 + seed, Ray_quadrants::all); }}, rounds);
  }
  std::vector<std::filesystem::path> layouts;
  for (const auto& e : std::filesystem::directory_iterator(STAIRCAST_SOURCE_DIR "/scenes/real"))
    if (e.path().extension() == ".csv") layouts.push_back(e.path());
  std::sort(layouts.begin(), layouts.end());
  for (const auto& path : layouts) {
    if (!wanted("W3 " + path.stem().string())) continue;
    const auto s = read_scene<double>(path.string());
    run({"W3 " + path.stem().string(), s, [s](std::uint64_t seed) { return w3_rays_of_kind(generate_corner_rays(s, 45, 15 + 1000 * seed)); }}, rounds);
  }
  for (std::int64_t g : {64, 256}) {
    const std::size_t n = g == 64 ? 1000 : 10000;
    run({"W4 grid G = " + std::to_string(g), generate_grid_scene(n, g, 16), [g](std::uint64_t seed) { return generate_grid_rays(g, 2025, 300 + seed); }},
        rounds);
  }
  return sink == 42 ? 1 : 0;
}
