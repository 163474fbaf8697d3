// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// TR1's work per ray, counted instead of timed: run under callgrind (bench/work_per_ray.sh does), it
// traces the paper rays twice, collecting only the second pass (the first warms the simulated caches),
// so callgrind's totals are the instructions, simulated cache misses and mispredicted branches of one
// pass. The counts do not depend on the machine's load, so growth with n can be read from them decade by
// decade, where timings on a shared machine drift by 1.5x (docs/benchmarks.md).
//   work_per_ray N default|walk   (walk: one walk per ray, no asking ahead, no pieces, whatever the size)
// Prints the rays' mean regions crossed (traversal plus point location) and the number of rays; outside
// callgrind the client requests are no-ops and the program just traces.
#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/validate/generators.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_TOGGLE_COLLECT
#endif

using Tracer = staircast::Staircase_tracer_2<staircast::Ray_shooting_traits_2<staircast::Kernel_epick>>;

int main(int argc, char** argv)
{
  char* end = nullptr;
  const long n = argc == 3 ? std::strtol(argv[1], &end, 10) : 0;
  const bool walk = argc == 3 && std::strcmp(argv[2], "walk") == 0;
  if (n < 1 || end == argv[1] || *end != '\0' || (!walk && std::strcmp(argv[2], "default") != 0)) {
    std::fprintf(stderr, "usage: work_per_ray N default|walk\n");
    return 2;
  }
  const auto scene = staircast::generate_paper_scene(static_cast<std::size_t>(n), 1);
  const auto rays = staircast::generate_paper_rays(scene.box(), 45, 2, staircast::Ray_quadrants::canonical);
  staircast::internal::Tr1_tuning tuning;
  if (walk) {
    const std::size_t never = std::numeric_limits<std::size_t>::max();
    tuning.ask_ahead_from_bytes = tuning.look_ahead_from_bytes = tuning.pieces_from_bytes = never;
  }
  const Tracer tracer(scene, Tracer::Traits(), staircast::Tracer_options(), tuning);
  double regions = 0;
  for (const auto& r : rays) {  // builds the quadrant; the statistics are the single walk's
    const staircast::Trace_statistics stats = tracer.statistics(r);
    regions += static_cast<double>(stats.traversal_regions + stats.location_regions);
  }
  std::size_t hits = 0;
  CALLGRIND_START_INSTRUMENTATION;
  for (const auto& r : rays) hits += tracer.first_hit(r).is_hit();
  CALLGRIND_TOGGLE_COLLECT;
  for (const auto& r : rays) hits += tracer.first_hit(r).is_hit();
  CALLGRIND_TOGGLE_COLLECT;
  std::printf("n %ld rays %zu regions_per_ray %.2f hits %zu bytes %zu\n", n, rays.size(), regions / static_cast<double>(rays.size()), hits,
              tracer.bytes());
  return 0;
}
