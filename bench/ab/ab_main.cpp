// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The driver of a same-process A/B (bench/ab/ab_trace.sh): for each n, `passes` passes of A and B
// alternated (rays traced, or with --build, TR1's four quadrants built); prints the medians and B / A.
// Both sides must count the same hits.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

double ab_variant_a(std::size_t n, std::size_t* hits);
double ab_variant_b(std::size_t n, std::size_t* hits);
double ab_build_a(std::size_t n);
double ab_build_b(std::size_t n);

int main(int argc, char** argv)
{
  const bool build = argc > 1 && std::string(argv[1]) == "--build";
  if (argc < 3 + build) {
    std::fprintf(stderr, "usage: ab_trace [--build] PASSES N...\n");
    return 2;
  }
  const int passes = std::atoi(argv[1 + build]);
  if (passes < 1) return 2;
  if (build) std::printf("%9s %12s %12s %8s\n", "n", "A build ms", "B build ms", "B/A");
  else std::printf("%9s %12s %12s %8s\n", "n", "A ns/ray", "B ns/ray", "B/A");
  for (int i = 2 + build; i < argc; ++i) {
    const std::size_t n = std::strtoull(argv[i], nullptr, 10);
    std::vector<double> a, b;
    std::size_t hits_a = 0, hits_b = 0;
    for (int p = 0; p < passes; ++p) {
      a.push_back(build ? ab_build_a(n) : ab_variant_a(n, &hits_a));
      b.push_back(build ? ab_build_b(n) : ab_variant_b(n, &hits_b));
    }
    if (hits_a != hits_b) {
      std::fprintf(stderr, "n = %zu: A hits %zu rays, B %zu\n", n, hits_a, hits_b);
      return 1;
    }
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    const double ma = a[a.size() / 2], mb = b[b.size() / 2];
    std::printf("%9zu %12.0f %12.0f %8.3f\n", n, ma, mb, mb / ma);
  }
  return 0;
}
