// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Single rays on paper scenes, walked in pieces of different spacings or in one walk, all in one process
// with their passes alternated, over the scenes of every n given as well (the machine's speed drifts
// 1.5-2x between runs: only ratios from one process compare code paths, or sizes). Each (n, variant) is a
// tracer of its own; only the quadrant the rays need is built (x+y-), so n = 10^7 fits in about 7 GB. The
// answers of every variant must equal the first's. Prints the median ns per ray, the ratio to the first
// variant, and the growth from the previous n against sqrt(n)'s.
//   bench_pieces N[,N...] PASSES SPACING...   (SPACING: anchor rows per piece, Tr1_tuning::piece_lines;
//                                              0: pieces off, the one walk looking ahead along the line)
//   bench_pieces 1000000 7 0 16 32 64
//   bench_pieces 100000,1000000,10000000 5 0 32
#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/validate/generators.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace {

using Tracer = staircast::Staircase_tracer_2<staircast::Ray_shooting_traits_2<staircast::Kernel_epick>>;

bool parse_count(const char* text, long min, long& out)
{
  char* end = nullptr;
  out = std::strtol(text, &end, 10);
  return end != text && *end == '\0' && out >= min;
}

}  // namespace

bool parse_sizes(const std::string& text, std::vector<long>& out)
{
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    long n = 0;
    if (!parse_count(text.substr(at, comma - at).c_str(), 1, n)) return false;
    out.push_back(n);
    at = comma + 1;
  }
  return !out.empty();
}

int main(int argc, char** argv)
{
  std::vector<long> sizes;
  long passes = 0;
  if (argc < 4 || !parse_sizes(argv[1], sizes) || !parse_count(argv[2], 1, passes)) {
    std::fprintf(stderr, "usage: bench_pieces N[,N...] PASSES SPACING...  (SPACING: rows per piece, 0: one walk)\n");
    return 2;
  }
  std::vector<long> spacing;
  for (int i = 3; i < argc; ++i) {
    long s = 0;
    if (!parse_count(argv[i], 0, s)) {
      std::fprintf(stderr, "bench_pieces: spacing '%s' is not a count\n", argv[i]);
      return 2;
    }
    spacing.push_back(s);
  }
  struct Size {
    long n;
    std::vector<staircast::Query_ray_2<double>> rays;
    std::vector<std::unique_ptr<Tracer>> tracers;  // one per spacing
    std::vector<std::vector<double>> ns;
  };
  std::vector<Size> runs;
  std::size_t differences = 0;
  for (long n : sizes) {
    Size size{n, {}, {}, {}};
    const auto scene = staircast::generate_paper_scene(static_cast<std::size_t>(n), 1);
    size.rays = staircast::generate_paper_rays(scene.box(), 45, 2, staircast::Ray_quadrants::canonical);
    for (long s : spacing) {
      staircast::internal::Tr1_tuning o;
      if (s == 0) o.pieces_from_bytes = static_cast<std::size_t>(-1);
      else {
        o.pieces_from_bytes = 0;
        o.piece_lines = static_cast<std::size_t>(s);
      }
      size.tracers.push_back(std::make_unique<Tracer>(scene, Tracer::Traits(), staircast::Tracer_options(), o));
      for (const auto& r : size.rays) size.tracers.back()->first_hit(r);  // builds the quadrant, warms the caches
    }
    for (const auto& r : size.rays) {
      const auto want = size.tracers[0]->first_hit(r);
      for (std::size_t v = 1; v < size.tracers.size(); ++v) differences += !size.tracers[v]->first_hit(r).same_answer(want);
    }
    size.ns.resize(spacing.size());
    runs.push_back(std::move(size));
  }
  std::size_t hits = 0;  // printed: the traces cannot be optimised away
  for (long p = 0; p < passes; ++p)
    for (Size& size : runs)
      for (std::size_t v = 0; v < size.tracers.size(); ++v) {
        const auto start = std::chrono::steady_clock::now();
        for (const auto& r : size.rays) hits += size.tracers[v]->first_hit(r).is_hit();
        size.ns[v].push_back(std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() /
                             static_cast<double>(size.rays.size()));
      }
  std::printf("paper rays (45 x 45, x+y-), epick, median of %ld passes alternated over all n and variants, %zu hits in all\n", passes, hits);
  std::printf("%10s %10s %12s %8s %8s %8s\n", "n", "rows/piece", "ns/ray", "ratio", "growth", "sqrt");
  std::vector<double> previous(spacing.size(), 0);
  long previous_n = 0;
  for (Size& size : runs) {
    double first = 0;
    for (std::size_t v = 0; v < spacing.size(); ++v) {
      std::sort(size.ns[v].begin(), size.ns[v].end());
      const double median = size.ns[v][size.ns[v].size() / 2];
      if (v == 0) first = median;
      const std::string label = spacing[v] == 0 ? "one walk" : std::to_string(spacing[v]);
      if (previous_n > 0)
        std::printf("%10ld %10s %12.0f %8.3f %8.2f %8.2f\n", size.n, label.c_str(), median, median / first, median / previous[v],
                    std::sqrt(double(size.n) / double(previous_n)));
      else std::printf("%10ld %10s %12.0f %8.3f %8s %8s\n", size.n, label.c_str(), median, median / first, "", "");
      previous[v] = median;
    }
    previous_n = size.n;
  }
  if (differences != 0) {
    std::fprintf(stderr, "bench_pieces: %zu answers differ from the first variant's\n", differences);
    return 1;
  }
  return 0;
}
