// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Partition build time and memory on the paper's workload (corners U(0,1)^2, sides U(0, 2.5/n)) for
// n = 10^3 .. 10^6, per kernel number type, for one quadrant and for all four; the growth per decade of n is
// printed next to n log n's. Timing: one warm-up build, then the median of several, one thread.
//
//   bench_partition [--max-n N] [--reps R] [--kernel epick|epeck|exact]
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/partition/Staircase_partition_2.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/validate/generators.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace staircast;

namespace {

struct Measure {
  double one_quadrant_s = 0, four_quadrants_s = 0, tracer_quadrants_s = 0, tracer_s = 0, bytes_per_rect = 0, graph_bytes_per_rect = 0, tracer_bytes_per_rect = 0;
  // Medians over the timed builds: the phases of one quadrant; what TR1's build_all spent on each part (the
  // two threads' times added up).
  double sweep_s = 0, walk_s = 0, layout_s = 0, division_s = 0;
  double keys_s = 0, stabbing_s = 0, partitions_s = 0, anchors_s = 0;
};

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

template <class F>
double median_seconds(int reps, F f)
{
  f();  // warm-up
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto a = std::chrono::steady_clock::now();
    f();
    const auto b = std::chrono::steady_clock::now();
    t.push_back(std::chrono::duration<double>(b - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

template <class K>
Measure measure(const Scene_2<double>& scene0, int reps)
{
  using FT = typename K::FT;
  const Scene_2<FT> scene = convert_scene<FT>(scene0);
  Measure m;
  std::size_t sink = 0;
  std::vector<double> sweep, walk, layout, division, keys, stabbing, partitions, anchors;
  m.one_quadrant_s = median_seconds(reps, [&] {
    const Staircase_partition_2<FT> p(scene, Quadrant_2(false, false));
    sink += p.region_count();
    const Partition_timings& t = p.timings();
    sweep.push_back(t.sweep);
    walk.push_back(t.chains_walk);
    layout.push_back(t.chains_layout);
    division.push_back(t.division);
  });
  m.four_quadrants_s = median_seconds(reps, [&] {
    for (Quadrant_2 q : Quadrant_2::all()) {
      const Staircase_partition_2<FT> p(scene, q);
      sink += p.region_count();
    }
  });
  // The four quadrant structures as TR1 builds them: one key sort, four partitions and anchor grids, on 2
  // threads; then with the stabbing grid as well (all that a user of TR1 waits for).
  m.tracer_quadrants_s = median_seconds(reps, [&] {
    const Staircase_tracer_2<Ray_shooting_traits_2<K>> tracer(scene);
    tracer.build_quadrants(true);
    sink += tracer.partition(Quadrant_2(true, true)).region_count();
  });
  m.tracer_s = median_seconds(reps, [&] {
    const Staircase_tracer_2<Ray_shooting_traits_2<K>> tracer(scene);
    tracer.build_all(true);
    sink += tracer.partition(Quadrant_2(true, true)).region_count();
    const Build_statistics b = tracer.build_statistics();
    keys.push_back(b.keys);
    stabbing.push_back(b.stabbing);
    partitions.push_back(b.partition[0] + b.partition[1] + b.partition[2] + b.partition[3]);
    anchors.push_back(b.location[0] + b.location[1] + b.location[2] + b.location[3]);
  });
  m.sweep_s = median(sweep);
  m.walk_s = median(walk);
  m.layout_s = median(layout);
  m.division_s = median(division);
  m.keys_s = median(keys);
  m.stabbing_s = median(stabbing);
  m.partitions_s = median(partitions);
  m.anchors_s = median(anchors);
  {
    const Staircase_tracer_2<Ray_shooting_traits_2<K>> tracer(scene);
    tracer.build_all(true);
    m.tracer_bytes_per_rect = static_cast<double>(tracer.bytes()) / 4.0 / static_cast<double>(scene.size());
  }
  const Staircase_partition_2<FT> p(scene, Quadrant_2(false, false), Partition_options{true});
  m.bytes_per_rect = static_cast<double>(p.bytes()) / static_cast<double>(scene.size());
  m.graph_bytes_per_rect = static_cast<double>(p.graph_bytes()) / static_cast<double>(scene.size());
  if (sink == 0) std::cerr << "";
  return m;
}

}  // namespace

int main(int argc, char** argv)
{
  std::size_t max_n = 1000000;
  int reps = 5;
  std::string only;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--max-n")) max_n = std::strtoull(argv[i + 1], nullptr, 10);
    if (!std::strcmp(argv[i], "--reps")) reps = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--kernel")) only = argv[i + 1];
  }
  std::cout << "partition build, paper workload, median of " << reps << " builds after a warm-up, one thread\n"
            << "growth = time(n) / time(n/10); n log n would give " << std::fixed << std::setprecision(2)
            << 10.0 * std::log(1e4) / std::log(1e3) << " .. " << 10.0 * std::log(1e6) / std::log(1e5) << "\n\n";
  std::cout << std::left << std::setw(10) << "kernel" << std::right << std::setw(9) << "n" << std::setw(13) << "1 quad ms"
            << std::setw(9) << "growth" << std::setw(13) << "4 quads ms" << std::setw(9) << "growth" << std::setw(16)
            << "TR1 quads 2 thr" << std::setw(15) << "TR1 all 2 thr" << std::setw(12)
            << "B/rect/q" << std::setw(14) << "+graph B/rect" << std::setw(14) << "TR1 B/rect/q" << '\n';
  std::vector<std::string> phase_rows;
  const auto row = [&](const char* name, auto tag) {
    using K = decltype(tag);
    if (!only.empty() && only != name) return;
    double prev1 = 0, prev4 = 0;
    for (std::size_t n = 1000; n <= max_n; n *= 10) {
      const Scene_2<double> scene = generate_paper_scene(n, 1);
      const Measure m = measure<K>(scene, n >= 1000000 ? std::max(1, (reps / 2) | 1) : reps);  // odd: a true median
      std::ostringstream phases;
      phases << std::left << std::setw(10) << name << std::right << std::setw(9) << n << std::fixed << std::setprecision(1);
      for (double v : {m.sweep_s, m.walk_s, m.layout_s, m.division_s, m.keys_s, m.stabbing_s, m.partitions_s, m.anchors_s})
        phases << std::setw(11) << v * 1e3;
      phase_rows.push_back(phases.str());
      std::cout << std::left << std::setw(10) << name << std::right << std::setw(9) << n << std::setw(13) << std::setprecision(2)
                << m.one_quadrant_s * 1e3 << std::setw(9);
      if (prev1 > 0) std::cout << m.one_quadrant_s / prev1; else std::cout << "-";
      std::cout << std::setw(13) << m.four_quadrants_s * 1e3 << std::setw(9);
      if (prev4 > 0) std::cout << m.four_quadrants_s / prev4; else std::cout << "-";
      std::cout << std::setw(16) << std::setprecision(2) << m.tracer_quadrants_s * 1e3 << std::setw(15) << m.tracer_s * 1e3 << std::setw(12) << std::setprecision(1) << m.bytes_per_rect << std::setw(14) << m.graph_bytes_per_rect
                << std::setw(14) << m.tracer_bytes_per_rect << '\n';
      prev1 = m.one_quadrant_s;
      prev4 = m.four_quadrants_s;
    }
  };
  row("epick", Kernel_epick());  // FT = double, as for the double kernel: the same partition
  row("epeck", Kernel_epeck());
  row("exact", Kernel_exact());
  std::cout << "\nwhere the time goes, ms (medians): one quadrant's build (AL1 sweep, AL2 chain walk, chain layout,\n"
               "Mf division) and TR1 all's parts: key sort and stabbing grid (wall time, each on both cores), 4 partitions\n"
               "and 4 anchor grids (the two threads' times added)\n";
  std::cout << std::left << std::setw(10) << "kernel" << std::right << std::setw(9) << "n";
  for (const char* h : {"sweep", "walk", "layout", "division", "keys", "stabbing", "partitions", "anchors"}) std::cout << std::setw(11) << h;
  std::cout << '\n';
  for (const std::string& r : phase_rows) std::cout << r << '\n';
  std::cout << "\nepick has the number type of the double kernel (double): the partition compares input coordinates\n"
               "only, so it is the same build for both. 1 quad / 4 quads: Staircase_partition_2 alone, each quadrant\n"
               "sorting its own keys; TR1 quads: Staircase_tracer_2 construction + build_quadrants(parallel): one key\n"
               "sort shared by the quadrants, four partitions with anchor grids, 2 threads; TR1 all: build_all(parallel),\n"
               "the same and the stabbing grid (t = 0 answers). B/rect/q: the traversal structure\n"
               "(keys, lower chains, edge records, Mf pieces) per rectangle and quadrant; +graph: the planar graph\n"
               "kept only for validation (Partition_options::keep_graph). TR1 B/rect/q: all that Staircase_tracer_2 keeps\n"
               "(four partitions sharing one sorted key table per axis, anchor grids, stabbing grid) / 4 quadrants.\n";
  return 0;
}
