// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Symbolic_keys_2: the index-ordered symbolic enlargement of ALGORITHM.md section 10, realised as ranks
// (docs/partition.md, section 1). For one quadrant, every canonical coordinate of the box and of every
// rectangle becomes a key (value, sign, rank); the 2n+2 x keys and the 2n+2 y keys are sorted once with exact
// comparisons of input coordinates, and each coordinate is replaced by its position in that order.
// O(n log n) comparisons; no arithmetic.
#ifndef STAIRCAST_PARTITION_SYMBOLIC_KEYS_2_H
#define STAIRCAST_PARTITION_SYMBOLIC_KEYS_2_H

#include <staircast/kernel/Quadrant_2.h>
#include <staircast/trace/Scene_2.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace staircast {

// One perturbed canonical coordinate: the original number it is the image of, the sign of its infinitesimal
// term, and the index of that infinitesimal (0, 1 for the box; 2+2i, 3+2i for rectangle i).
template <class FT>
struct Symbolic_key {
  const FT* value;
  std::int8_t sign;
  std::uint32_t symbol;
};

template <class FT>
class Symbolic_keys_2 {
 public:
  using Rect = Rectangle_2<FT>;
  using Key = Symbolic_key<FT>;
  using Rank = std::int32_t;

  // Keys of `scene` in the canonical frame of `quadrant`. The scene must outlive this object (keys point
  // into it).
  Symbolic_keys_2(const Scene_2<FT>& scene, Quadrant_2 quadrant) : quadrant_(quadrant)
  {
    const std::size_t n = scene.size();
    using Sides = Canonical_sides<FT>;
    x_keys_.reserve(2 * n + 2);
    y_keys_.reserve(2 * n + 2);
    // Enlargement: near x (canonical left) -e, far x +e, near y (canonical top) +e', far y (bottom) -e'.
    x_keys_.push_back({&Sides::near_x(scene.box(), quadrant), -1, 0});
    x_keys_.push_back({&Sides::far_x(scene.box(), quadrant), +1, 0});
    y_keys_.push_back({&Sides::near_y(scene.box(), quadrant), +1, 1});
    y_keys_.push_back({&Sides::far_y(scene.box(), quadrant), -1, 1});
    for (std::size_t i = 0; i < n; ++i) {
      const Rect& r = scene.rectangle(i);
      const std::uint32_t sx = static_cast<std::uint32_t>(2 + 2 * i), sy = sx + 1;
      x_keys_.push_back({&Sides::near_x(r, quadrant), -1, sx});
      x_keys_.push_back({&Sides::far_x(r, quadrant), +1, sx});
      y_keys_.push_back({&Sides::near_y(r, quadrant), +1, sy});
      y_keys_.push_back({&Sides::far_y(r, quadrant), -1, sy});
    }
    x_rank_ = rank_keys(x_keys_, [q = quadrant](const FT& a, const FT& b) { return canonical_compare_x(a, b, q); },
                        x_order_);
    y_rank_ = rank_keys(y_keys_, [q = quadrant](const FT& a, const FT& b) { return canonical_compare_y(a, b, q); },
                        y_order_);
  }

  Quadrant_2 quadrant() const { return quadrant_; }
  std::size_t rank_count() const { return x_keys_.size(); }  // same for x and y: 2n + 2

  // Ranks of the canonical sides of rectangle i and of the box.
  Rank near_x(std::size_t i) const { return x_rank_[2 + 2 * i]; }
  Rank far_x(std::size_t i) const { return x_rank_[3 + 2 * i]; }
  Rank near_y(std::size_t i) const { return y_rank_[2 + 2 * i]; }
  Rank far_y(std::size_t i) const { return y_rank_[3 + 2 * i]; }
  Rank box_near_x() const { return x_rank_[0]; }
  Rank box_far_x() const { return x_rank_[1]; }
  Rank box_near_y() const { return y_rank_[0]; }
  Rank box_far_y() const { return y_rank_[1]; }

  // The key of a rank. y ranks grow upwards in the canonical frame (rank order = canonical y order).
  const Key& x_key(Rank r) const { return x_keys_[static_cast<std::size_t>(x_order_[static_cast<std::size_t>(r)])]; }
  const Key& y_key(Rank r) const { return y_keys_[static_cast<std::size_t>(y_order_[static_cast<std::size_t>(r)])]; }

  // Which rectangle (or -1 for the box) a rank belongs to, and whether it is its near side.
  std::int32_t owner_of_x(Rank r) const { return owner(x_order_[static_cast<std::size_t>(r)]); }
  std::int32_t owner_of_y(Rank r) const { return owner(y_order_[static_cast<std::size_t>(r)]); }

  std::size_t bytes() const
  {
    return (x_keys_.capacity() + y_keys_.capacity()) * sizeof(Key) +
           (x_rank_.capacity() + y_rank_.capacity() + x_order_.capacity() + y_order_.capacity()) * sizeof(Rank);
  }

 private:
  static std::int32_t owner(Rank slot) { return slot < 2 ? -1 : (slot - 2) / 2; }

  // Sorts key slots by (value, then the symbolic rule) and returns rank per slot; `order` gets slot per rank.
  template <class Compare_value>
  static std::vector<Rank> rank_keys(const std::vector<Key>& keys, Compare_value compare_value, std::vector<Rank>& order)
  {
    order.resize(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) order[i] = static_cast<Rank>(i);
    std::sort(order.begin(), order.end(), [&](Rank a, Rank b) {
      return compare_keys(keys[static_cast<std::size_t>(a)], keys[static_cast<std::size_t>(b)], compare_value) ==
             CGAL::SMALLER;
    });
    std::vector<Rank> rank(keys.size());
    for (std::size_t r = 0; r < order.size(); ++r) rank[static_cast<std::size_t>(order[r])] = static_cast<Rank>(r);
    return rank;
  }

 public:
  // The total order of keys (AN section 10): by value; on equal values the infinitesimal of smaller index
  // decides by its sign; on the same index (two sides of one rectangle) the signs decide.
  template <class Compare_value>
  static CGAL::Comparison_result compare_keys(const Key& a, const Key& b, Compare_value compare_value)
  {
    const CGAL::Comparison_result c = compare_value(*a.value, *b.value);
    if (c != CGAL::EQUAL) return c;
    if (a.symbol == b.symbol) return a.sign < b.sign ? CGAL::SMALLER : (b.sign < a.sign ? CGAL::LARGER : CGAL::EQUAL);
    if (a.symbol < b.symbol) return a.sign > 0 ? CGAL::LARGER : CGAL::SMALLER;
    return b.sign > 0 ? CGAL::SMALLER : CGAL::LARGER;
  }

 private:
  Quadrant_2 quadrant_;
  std::vector<Key> x_keys_, y_keys_;   // slot 0, 1: box near, far; slot 2+2i, 3+2i: rectangle i near, far
  std::vector<Rank> x_rank_, y_rank_;  // rank of each slot
  std::vector<Rank> x_order_, y_order_;  // slot of each rank
};

}  // namespace staircast

#endif
