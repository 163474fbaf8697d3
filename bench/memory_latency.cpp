// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// What a dependent load at a random address costs on this machine, by the size of the memory walked: pointer
// chases through random cycles of 64-byte records in a block advised as huge pages (as the tracer's arrays
// are, kernel/internal/Large_array.h). What one TR1 step costs once a quadrant's structure is out of
// cache is about one such load (docs/benchmarks.md). Three tables:
//   latency:     one chase over the whole block;
//   locality:    the cycle visits the lines of one group of G consecutive lines (in random order) before it
//                moves to another group: the cost of a miss that stays near the previous one (G = 64: one
//                4 KiB page; G = 512: 32 KiB), against one that lands anywhere (G = 1);
//   parallelism: K independent chases advanced in turn (what interleaved walks can overlap): ns per load.
// Huge pages in the guest do not make the latency flat when the host backs the guest's memory with small
// pages (a virtual machine): the locality table tells whether address translation or the memory itself is
// the cost, the parallelism table how many misses the machine keeps in flight.
//   memory_latency [MiB...]   (default 1 2 4 8 16 32 128 512)
#include <staircast/kernel/internal/Large_array.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <random>
#include <vector>

namespace {

struct alignas(64) Record {
  std::size_t next;
};

using Block = staircast::internal::Large_vector<Record>;

// One random cycle through all records, visiting the lines of a group of `group` consecutive records (in
// random order) before moving to the next group (groups in random order); returns the cycle's order.
std::vector<std::size_t> link_cycle(Block& records, std::size_t group)
{
  const std::size_t count = records.size() / group * group;
  std::mt19937_64 rng(1);
  std::vector<std::size_t> groups(count / group), order;
  std::iota(groups.begin(), groups.end(), std::size_t(0));
  std::shuffle(groups.begin(), groups.end(), rng);
  order.reserve(count);
  std::vector<std::size_t> inside(group);
  for (std::size_t g : groups) {
    std::iota(inside.begin(), inside.end(), std::size_t(0));
    std::shuffle(inside.begin(), inside.end(), rng);
    for (std::size_t i : inside) order.push_back(g * group + i);
  }
  for (std::size_t i = 0; i < count; ++i) records[order[i]].next = order[(i + 1) % count];
  return order;
}

// ns per load of `chases` independent chases advanced in turn, starting at evenly spaced points of the
// cycle (after one warm-up pass over the whole cycle).
template <std::size_t chases>
double ns_per_load(const Block& records, const std::vector<std::size_t>& order)
{
  std::array<std::size_t, chases> at;
  for (std::size_t k = 0; k < chases; ++k) at[k] = order[k * (order.size() / chases)];
  std::size_t warm = order[0];
  for (std::size_t i = 0; i < order.size(); ++i) warm = records[warm].next;
  const std::size_t rounds = 8000000 / chases;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < rounds; ++i)
    for (std::size_t k = 0; k < chases; ++k) at[k] = records[at[k]].next;
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  std::size_t sum = warm;
  for (std::size_t a : at) sum += a;
  if (sum == 1) std::puts("");  // keeps the chases
  return ns / static_cast<double>(rounds * chases);
}

}  // namespace

int main(int argc, char** argv)
{
  std::vector<std::size_t> sizes;
  for (int i = 1; i < argc; ++i) {
    char* end = nullptr;
    const unsigned long long mib = std::strtoull(argv[i], &end, 10);
    if (end == argv[i] || *end != '\0' || mib == 0 || mib > (std::size_t(1) << 20)) {
      std::fprintf(stderr, "usage: memory_latency [MiB...]  ('%s' is not a size in MiB)\n", argv[i]);
      return 2;
    }
    sizes.push_back(static_cast<std::size_t>(mib));
  }
  if (sizes.empty()) sizes = {1, 2, 4, 8, 16, 32, 128, 512};
  std::printf("ns per dependent load, 64-byte records, huge-page advised blocks\n");
  std::printf("%8s %10s | %-36s | %-44s\n", "", "latency", "locality: G lines in turn", "parallelism: K chases in turn");
  std::printf("%8s %10s | %8s %8s %8s %8s | %8s %8s %8s %8s %8s\n", "MiB", "G=1 K=1", "G=8", "G=64", "G=512", "", "K=2", "K=4",
              "K=8", "K=16", "K=32");
  for (std::size_t mib : sizes) {
    Block records((mib << 20) / sizeof(Record));
    const std::vector<std::size_t> random = link_cycle(records, 1);
    const double one = ns_per_load<1>(records, random);
    const double k2 = ns_per_load<2>(records, random), k4 = ns_per_load<4>(records, random), k8 = ns_per_load<8>(records, random);
    const double k16 = ns_per_load<16>(records, random), k32 = ns_per_load<32>(records, random);
    double g[3] = {0, 0, 0};
    const std::size_t groups[3] = {8, 64, 512};
    for (int i = 0; i < 3; ++i) g[i] = ns_per_load<1>(records, link_cycle(records, groups[i]));
    std::printf("%8zu %10.1f | %8.1f %8.1f %8.1f %8s | %8.1f %8.1f %8.1f %8.1f %8.1f\n", mib, one, g[0], g[1], g[2], "", k2, k4, k8, k16,
                k32);
  }
  return 0;
}
