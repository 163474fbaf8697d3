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
#include <limits>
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

  // Keys of `scene` in the canonical frame of `quadrant`. Copies the coordinate values it needs (one FT per
  // key), so the scene need not outlive it.
  Symbolic_keys_2(const Scene_2<FT>& scene, Quadrant_2 quadrant) : quadrant_(quadrant)
  {
    const std::size_t n = scene.size();
    using Sides = Canonical_sides<FT>;
    std::vector<Key> x_keys, y_keys;
    x_keys.reserve(2 * n + 2);
    y_keys.reserve(2 * n + 2);
    // Slot 0, 1: box near, far; slot 2+2i, 3+2i: rectangle i near, far. Enlargement: near x (canonical
    // left) -e, far x +e, near y (canonical top) +e', far y (bottom) -e'.
    x_keys.push_back({&Sides::near_x(scene.box(), quadrant), x_sign(0), x_symbol(0)});
    x_keys.push_back({&Sides::far_x(scene.box(), quadrant), x_sign(1), x_symbol(1)});
    y_keys.push_back({&Sides::near_y(scene.box(), quadrant), y_sign(0), y_symbol(0)});
    y_keys.push_back({&Sides::far_y(scene.box(), quadrant), y_sign(1), y_symbol(1)});
    for (std::size_t i = 0; i < n; ++i) {
      const Rect& r = scene.rectangle(i);
      const Rank near = static_cast<Rank>(2 + 2 * i), far = near + 1;
      x_keys.push_back({&Sides::near_x(r, quadrant), x_sign(near), x_symbol(near)});
      x_keys.push_back({&Sides::far_x(r, quadrant), x_sign(far), x_symbol(far)});
      y_keys.push_back({&Sides::near_y(r, quadrant), y_sign(near), y_symbol(near)});
      y_keys.push_back({&Sides::far_y(r, quadrant), y_sign(far), y_symbol(far)});
    }
    x_rank_ = rank_keys(x_keys, [q = quadrant](const FT& a, const FT& b) { return canonical_compare_x(a, b, q); },
                        x_order_, x_value_, false);
    y_rank_ = rank_keys(y_keys, [q = quadrant](const FT& a, const FT& b) { return canonical_compare_y(a, b, q); },
                        y_order_, y_value_, true);
    make_hints();
  }

  // The keys of another quadrant of the same scene, derived from `reference` in O(n) without sorting: a
  // reflection reverses the order of one axis and swaps the near and far key of every rectangle (and of the
  // box), since the enlarged reflected rectangle is the reflected enlarged one.
  Symbolic_keys_2(const Symbolic_keys_2& reference, Quadrant_2 quadrant) : quadrant_(quadrant)
  {
    derive(reference.x_order_, reference.x_value_, reference.quadrant_.flip_x() != quadrant.flip_x(), x_order_, x_value_, x_rank_);
    derive(reference.y_order_, reference.y_value_, reference.quadrant_.flip_y() != quadrant.flip_y(), y_order_, y_value_, y_rank_);
    make_hints();
  }

  Quadrant_2 quadrant() const { return quadrant_; }
  std::size_t rank_count() const { return x_order_.size(); }  // same for x and y: 2n + 2

  // Ranks of the canonical sides of rectangle i and of the box.
  Rank near_x(std::size_t i) const { return x_rank_[2 + 2 * i]; }
  Rank far_x(std::size_t i) const { return x_rank_[3 + 2 * i]; }
  Rank near_y(std::size_t i) const { return y_rank_[2 + 2 * i]; }
  Rank far_y(std::size_t i) const { return y_rank_[3 + 2 * i]; }
  Rank box_near_x() const { return x_rank_[0]; }
  Rank box_far_x() const { return x_rank_[1]; }
  Rank box_near_y() const { return y_rank_[0]; }
  Rank box_far_y() const { return y_rank_[1]; }

  // The key of a rank: its original coordinate, infinitesimal sign and index. y ranks grow upwards in the
  // canonical frame (rank order = canonical y order).
  const FT& x_value(Rank r) const { return x_value_[static_cast<std::size_t>(r)]; }
  const FT& y_value(Rank r) const { return y_value_[static_cast<std::size_t>(r)]; }
  // The value as a double when it is exactly one, else NaN (hint_of): lets the side test of an exact kernel
  // take the double filter without touching the number itself.
  double x_hint(Rank r) const
  {
    if constexpr (std::is_floating_point<FT>::value) return x_value(r);
    else return x_hint_[static_cast<std::size_t>(r)];
  }
  double y_hint(Rank r) const
  {
    if constexpr (std::is_floating_point<FT>::value) return y_value(r);
    else return y_hint_[static_cast<std::size_t>(r)];
  }
  static double hint_of(const FT& v)
  {
    if constexpr (std::is_floating_point<FT>::value) {
      return v;
    } else {
      const std::pair<double, double> iv = CGAL::to_interval(v);
      return iv.first == iv.second ? iv.first : std::numeric_limits<double>::quiet_NaN();
    }
  }
  Key x_key(Rank r) const
  {
    const Rank slot = x_order_[static_cast<std::size_t>(r)];
    return {&x_value(r), x_sign(slot), x_symbol(slot)};
  }
  Key y_key(Rank r) const
  {
    const Rank slot = y_order_[static_cast<std::size_t>(r)];
    return {&y_value(r), y_sign(slot), y_symbol(slot)};
  }

  // Which rectangle (or -1 for the box) a rank belongs to.
  std::int32_t owner_of_x(Rank r) const { return owner(x_order_[static_cast<std::size_t>(r)]); }
  std::int32_t owner_of_y(Rank r) const { return owner(y_order_[static_cast<std::size_t>(r)]); }

  std::size_t bytes() const
  {
    return (x_value_.capacity() + y_value_.capacity()) * sizeof(FT) + (x_hint_.capacity() + y_hint_.capacity()) * sizeof(double) +
           (x_rank_.capacity() + y_rank_.capacity() + x_order_.capacity() + y_order_.capacity()) * sizeof(Rank);
  }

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
  static std::int32_t owner(Rank slot) { return slot < 2 ? -1 : (slot - 2) / 2; }
  // Slots alternate near (even) and far (odd). x: near -e, far +e; y: near (top) +e', far (bottom) -e'.
  static std::int8_t x_sign(Rank slot) { return slot % 2 == 0 ? -1 : +1; }
  static std::int8_t y_sign(Rank slot) { return slot % 2 == 0 ? +1 : -1; }
  static std::uint32_t x_symbol(Rank slot) { return slot < 2 ? 0u : static_cast<std::uint32_t>(2 + 2 * ((slot - 2) / 2)); }
  static std::uint32_t y_symbol(Rank slot) { return x_symbol(slot) + 1; }

  static void derive(const std::vector<Rank>& order_in, const std::vector<FT>& values_in, bool reflected, std::vector<Rank>& order,
                     std::vector<FT>& values, std::vector<Rank>& rank)
  {
    const std::size_t count = order_in.size();
    order.resize(count);
    rank.resize(count);
    values.clear();
    values.reserve(count);
    for (std::size_t r = 0; r < count; ++r) {
      const std::size_t from = reflected ? count - 1 - r : r;
      order[r] = reflected ? (order_in[from] ^ 1) : order_in[from];  // slots 2i and 2i+1: near and far
      values.push_back(values_in[from]);
      rank[static_cast<std::size_t>(order[r])] = static_cast<Rank>(r);
    }
  }

  // Sorts the keys (value copies with their slots, contiguous: no indirection while sorting) and returns
  // the rank per slot; fills the slot and the value per rank.
  template <class Compare_value>
  static std::vector<Rank> rank_keys(const std::vector<Key>& keys, Compare_value compare_value, std::vector<Rank>& order,
                                     std::vector<FT>& values, bool y_axis)
  {
    struct Item {
      FT value;
      Rank slot;
    };
    std::vector<Item> items;
    items.reserve(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) items.push_back({*keys[i].value, static_cast<Rank>(i)});
    std::sort(items.begin(), items.end(), [&](const Item& a, const Item& b) {
      const Key ka{&a.value, y_axis ? y_sign(a.slot) : x_sign(a.slot), y_axis ? y_symbol(a.slot) : x_symbol(a.slot)};
      const Key kb{&b.value, y_axis ? y_sign(b.slot) : x_sign(b.slot), y_axis ? y_symbol(b.slot) : x_symbol(b.slot)};
      return compare_keys(ka, kb, compare_value) == CGAL::SMALLER;
    });
    std::vector<Rank> rank(keys.size());
    order.resize(keys.size());
    values.clear();
    values.reserve(keys.size());
    for (std::size_t r = 0; r < items.size(); ++r) {
      rank[static_cast<std::size_t>(items[r].slot)] = static_cast<Rank>(r);
      order[r] = items[r].slot;
      values.push_back(std::move(items[r].value));
    }
    return rank;
  }

  Quadrant_2 quadrant_;
  std::vector<FT> x_value_, y_value_;     // coordinate of each rank
  std::vector<double> x_hint_, y_hint_;   // exact kernels: hint_of(value) per rank (empty for double)

  void make_hints()
  {
    if constexpr (!std::is_floating_point<FT>::value) {
      x_hint_.resize(x_value_.size());
      y_hint_.resize(y_value_.size());
      for (std::size_t r = 0; r < x_value_.size(); ++r) x_hint_[r] = hint_of(x_value_[r]);
      for (std::size_t r = 0; r < y_value_.size(); ++r) y_hint_[r] = hint_of(y_value_[r]);
    }
  }
  std::vector<Rank> x_rank_, y_rank_;     // rank of each slot
  std::vector<Rank> x_order_, y_order_;   // slot of each rank
};

}  // namespace staircast

#endif
