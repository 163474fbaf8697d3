// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The driver of a same-process A/B (bench/ab/ab_trace.sh): for each n, `passes` passes of A and B
// alternated; prints the medians and B / A. Both sides must count the same hits.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

double ab_variant_a(std::size_t n, std::size_t* hits);
double ab_variant_b(std::size_t n, std::size_t* hits);

int main(int argc, char** argv)
{
  if (argc < 3) {
    std::fprintf(stderr, "usage: ab_trace PASSES N...\n");
    return 2;
  }
  const int passes = std::atoi(argv[1]);
  if (passes < 1) return 2;
  std::printf("%9s %12s %12s %8s\n", "n", "A ns/ray", "B ns/ray", "B/A");
  for (int i = 2; i < argc; ++i) {
    const std::size_t n = std::strtoull(argv[i], nullptr, 10);
    std::vector<double> a, b;
    std::size_t hits_a = 0, hits_b = 0;
    for (int p = 0; p < passes; ++p) {
      a.push_back(ab_variant_a(n, &hits_a));
      b.push_back(ab_variant_b(n, &hits_b));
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
