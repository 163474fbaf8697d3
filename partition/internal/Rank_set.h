// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// A set of integers in [0, universe) as a 64-ary tree of bit words: insert, erase, contains and predecessor
// in O(log_64 universe) word operations, no allocation after construction. The sweep's active set of open
// lines (keyed by y rank) lives here: a std::set would allocate a node per line and chase pointers.
#ifndef STAIRCAST_PARTITION_INTERNAL_RANK_SET_H
#define STAIRCAST_PARTITION_INTERNAL_RANK_SET_H

#include <cassert>
#include <cstdint>
#include <vector>

namespace staircast {
namespace internal {

class Rank_set {
 public:
  static constexpr std::int32_t none = -1;

  explicit Rank_set(std::int32_t universe)
  {
    std::size_t words = (static_cast<std::size_t>(universe) + 63) / 64;
    for (;;) {
      levels_.emplace_back(words == 0 ? 1 : words, 0);
      if (words <= 1) break;
      words = (words + 63) / 64;
    }
  }

  void insert(std::int32_t x)
  {
    std::size_t i = static_cast<std::size_t>(x);
    for (auto& level : levels_) {
      const bool was_empty = level[i / 64] == 0;
      level[i / 64] |= std::uint64_t(1) << (i % 64);
      if (!was_empty) break;  // ancestors already mark this word
      i /= 64;
    }
  }

  void erase(std::int32_t x)
  {
    std::size_t i = static_cast<std::size_t>(x);
    for (auto& level : levels_) {
      level[i / 64] &= ~(std::uint64_t(1) << (i % 64));
      if (level[i / 64] != 0) break;  // the word is still non-empty: ancestors stay marked
      i /= 64;
    }
  }

  bool contains(std::int32_t x) const
  {
    const std::size_t i = static_cast<std::size_t>(x);
    return (levels_[0][i / 64] >> (i % 64)) & 1;
  }

  // The largest element < x, or none.
  std::int32_t predecessor(std::int32_t x) const
  {
    if (x <= 0) return none;
    std::size_t i = static_cast<std::size_t>(x);  // look strictly below i
    std::size_t level = 0;
    // Climb until a word holds a set bit below position i.
    for (;; ++level) {
      if (level == levels_.size()) return none;
      const std::uint64_t word = levels_[level][i / 64];
      const std::uint64_t below = (i % 64) == 0 ? 0 : word & ((std::uint64_t(1) << (i % 64)) - 1);
      if (below != 0) {
        i = (i / 64) * 64 + (63 - static_cast<std::size_t>(__builtin_clzll(below)));
        break;
      }
      if (i / 64 == 0) return none;
      i /= 64;  // search strictly below this word at the next level
    }
    // Descend taking the highest set bit each time.
    while (level > 0) {
      --level;
      const std::uint64_t word = levels_[level][i];
      assert(word != 0);
      i = i * 64 + (63 - static_cast<std::size_t>(__builtin_clzll(word)));
    }
    return static_cast<std::int32_t>(i);
  }

  // Elements in increasing order (for the lines left open at the end of the sweep).
  template <class F>
  void for_each_ascending(F f) const
  {
    const auto& bottom = levels_[0];
    for (std::size_t w = 0; w < bottom.size(); ++w)
      for (std::uint64_t word = bottom[w]; word != 0; word &= word - 1)
        f(static_cast<std::int32_t>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(word))));
  }

 private:
  std::vector<std::vector<std::uint64_t>> levels_;  // levels_[0]: one bit per element
};

}  // namespace internal
}  // namespace staircast

#endif
