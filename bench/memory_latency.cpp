// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The latency of a dependent load at a random address, by the size of the memory walked: a pointer chase
// through one random cycle of 64-byte records in a block advised as huge pages (as the tracer's arrays
// are, partition/internal/Large_array.h). What one TR1 step costs once a quadrant's structure is out of
// cache is one such load (docs/benchmarks.md).
//   memory_latency [MiB...]   (default 1 2 4 8 16 32 128 512)
#include <staircast/partition/internal/Large_array.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <vector>

namespace {

struct alignas(64) Record {
  std::size_t next;
};

double ns_per_load(std::size_t mib)
{
  const std::size_t count = (mib << 20) / sizeof(Record);
  staircast::internal::Large_vector<Record> records(count);
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::shuffle(order.begin(), order.end(), std::mt19937_64(1));
  for (std::size_t i = 0; i < count; ++i) records[order[i]].next = order[(i + 1) % count];
  std::size_t at = order[0];
  for (std::size_t i = 0; i < count; ++i) at = records[at].next;  // warm-up: one whole cycle
  const std::size_t loads = 20000000;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < loads; ++i) at = records[at].next;
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  if (at == count) std::puts("");  // keeps the chase
  return ns / static_cast<double>(loads);
}

}  // namespace

int main(int argc, char** argv)
{
  std::vector<std::size_t> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::strtoull(argv[i], nullptr, 10));
  if (sizes.empty()) sizes = {1, 2, 4, 8, 16, 32, 128, 512};
  std::printf("%8s %14s\n", "MiB", "ns per load");
  for (std::size_t mib : sizes)
    if (mib > 0) std::printf("%8zu %14.1f\n", mib, ns_per_load(mib));
  return 0;
}
