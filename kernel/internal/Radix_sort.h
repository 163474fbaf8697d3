// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// A stable least-significant-digit radix sort of records by a 64-bit key: 8 passes of one byte, the
// histograms of all passes in one read, and every pass whose byte is the same in all records skipped (the
// exponent bytes of coordinates of one scale). The sort of the symbolic keys is the first step of every
// build. Why not Boost.Sort's spreadsort or std::sort: the README's dependency notes and docs/benchmarks.md,
// "Sorting the keys".
#ifndef STAIRCAST_KERNEL_INTERNAL_RADIX_SORT_H
#define STAIRCAST_KERNEL_INTERNAL_RADIX_SORT_H

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

namespace staircast {
namespace internal {

// Sorts `items` by key(item) (std::uint64_t), keeping the input order of equal keys. O(n) with 8 passes at
// most; `scratch` is resized to items.size() and left holding garbage.
template <class Vector, class Key>
void stable_radix_sort(Vector& items, Vector& scratch, Key key)
{
  using T = typename Vector::value_type;
  constexpr int passes = 8, buckets = 256;
  std::vector<std::array<std::uint32_t, buckets>> count(passes);
  for (auto& c : count) c.fill(0);
  for (const T& item : items) {
    const std::uint64_t k = key(item);
    for (int p = 0; p < passes; ++p) ++count[p][(k >> (8 * p)) & 0xff];
  }
  scratch.resize(items.size());
  T* from = items.data();
  T* to = scratch.data();
  bool in_scratch = false;
  for (int p = 0; p < passes; ++p) {
    auto& c = count[p];
    bool trivial = false;
    for (std::uint32_t v : c)
      if (v == items.size()) trivial = true;
    if (trivial) continue;
    std::uint32_t sum = 0;
    for (std::uint32_t& v : c) {
      const std::uint32_t here = v;
      v = sum;
      sum += here;
    }
    for (std::size_t i = 0; i < items.size(); ++i) to[c[(key(from[i]) >> (8 * p)) & 0xff]++] = from[i];
    std::swap(from, to);
    in_scratch = !in_scratch;
  }
  if (in_scratch) items.swap(scratch);
}

// An unsigned integer whose order is the order of the doubles (-0 and +0 equal; no NaN).
inline std::uint64_t double_order_bits(double v)
{
  if (v == 0) v = 0;  // -0 == +0
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return (u >> 63) != 0 ? ~u : (u | (std::uint64_t(1) << 63));
}
// The inverse of double_order_bits (a zero comes back as +0).
inline double double_from_order_bits(std::uint64_t u)
{
  u = (u >> 63) != 0 ? (u & ~(std::uint64_t(1) << 63)) : ~u;
  double v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

}  // namespace internal
}  // namespace staircast

#endif
