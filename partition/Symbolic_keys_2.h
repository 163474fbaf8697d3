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
#include <staircast/partition/internal/Large_array.h>
#include <staircast/partition/internal/Radix_sort.h>
#include <staircast/trace/Scene_2.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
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
    x_rank_ = rank_keys(scene, false, x_order_, x_value_);
    y_rank_ = rank_keys(scene, true, y_order_, y_value_);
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

  // Whether x rank r is the near x side of a rectangle (not of the box, not a far side).
  bool is_rectangle_near_x(Rank r) const
  {
    const Rank slot = x_order_[static_cast<std::size_t>(r)];
    return slot >= 2 && slot % 2 == 0;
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

  static void derive(const internal::Large_vector<Rank>& order_in, const internal::Large_vector<FT>& values_in, bool reflected, internal::Large_vector<Rank>& order,
                     internal::Large_vector<FT>& values, internal::Large_vector<Rank>& rank)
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

  // The original coordinate of a slot. Slot 0, 1: box near, far; slot 2+2i, 3+2i: rectangle i near, far.
  // Enlargement: near x (canonical left) -e, far x +e, near y (canonical top) +e', far y (bottom) -e'.
  static const FT& slot_value(const Scene_2<FT>& scene, Quadrant_2 q, bool y_axis, std::size_t slot)
  {
    using Sides = Canonical_sides<FT>;
    const Rect& r = slot < 2 ? scene.box() : scene.rectangle((slot - 2) / 2);
    const bool near = slot % 2 == 0;
    if (y_axis) return near ? Sides::near_y(r, q) : Sides::far_y(r, q);
    return near ? Sides::near_x(r, q) : Sides::far_x(r, q);
  }

  // Sorts the keys of one axis and returns the rank per slot; fills the slot and the value per rank.
  internal::Large_vector<Rank> rank_keys(const Scene_2<FT>& scene, bool y_axis, internal::Large_vector<Rank>& order, internal::Large_vector<FT>& values) const
  {
    const Quadrant_2 q = quadrant_;
    const std::size_t count = 2 * scene.size() + 2;
    order.resize(count);
    values.clear();
    if (!sort_as_doubles(scene, y_axis, order, values)) {
      const bool reversed = y_axis ? q.flip_y() : q.flip_x();
      for (std::size_t slot = 0; slot < count; ++slot) order[slot] = static_cast<Rank>(slot);
      std::sort(order.begin(), order.end(), [&](Rank a, Rank b) {
        const Key ka = key_of_slot(&slot_value(scene, q, y_axis, static_cast<std::size_t>(a)), y_axis, a);
        const Key kb = key_of_slot(&slot_value(scene, q, y_axis, static_cast<std::size_t>(b)), y_axis, b);
        return compare_keys(ka, kb, [reversed](const FT& u, const FT& v) { return reversed ? CGAL::compare(v, u) : CGAL::compare(u, v); }) ==
               CGAL::SMALLER;
      });
    }
    internal::Large_vector<Rank> rank(count);
    for (std::size_t r = 0; r < count; ++r) rank[static_cast<std::size_t>(order[r])] = static_cast<Rank>(r);
    if (values.empty()) {
      values.reserve(count);
      for (std::size_t r = 0; r < count; ++r) values.push_back(slot_value(scene, q, y_axis, static_cast<std::size_t>(order[r])));
    }
    return rank;
  }

  static Key key_of_slot(const FT* value, bool y_axis, Rank slot)
  {
    return Key{value, y_axis ? y_sign(slot) : x_sign(slot), y_axis ? y_symbol(slot) : x_symbol(slot)};
  }

  static std::uint64_t order_bits(double v, bool reversed)
  {
    const std::uint64_t u = internal::double_order_bits(v);
    return reversed ? ~u : u;
  }
  static double from_order_bits(std::uint64_t u, bool reversed) { return internal::double_from_order_bits(reversed ? ~u : u); }

  // When every value is exactly a double (always for double input; checked, a property of the numbers), the
  // keys are radix-sorted by the order bits of their values, which is exact since comparing doubles is.
  // The sort is stable, and the records enter it in the order compare_keys gives keys of equal value: keys
  // of sign -1 by increasing symbol, then keys of sign +1 by decreasing symbol (the symbol grows with the
  // slot, and each symbol has one key of each sign). Returns false (order untouched) when some value is not
  // a double. When FT is double, also fills the values per rank, decoded from the sorted bits (sequential
  // memory, where reading them from the scene by slot would be a cache miss each).
  bool sort_as_doubles(const Scene_2<FT>& scene, bool y_axis, internal::Large_vector<Rank>& order,
                       internal::Large_vector<FT>& values) const
  {
    struct Item {
      std::uint64_t bits;
      Rank slot;
    };
    const bool reversed = y_axis ? quadrant_.flip_y() : quadrant_.flip_x();
    const std::size_t count = order.size();
    internal::Large_vector<Item> items;
    items.reserve(count);
    const auto add = [&](std::size_t slot) {
      const double h = hint_of(slot_value(scene, quadrant_, y_axis, slot));
      items.push_back(Item{order_bits(h, reversed), static_cast<Rank>(slot)});
      return h == h;
    };
    // x: near (even) slots have sign -1, far (odd) +1; y: the reverse. count = 2n + 2 is even.
    const std::size_t first_negative = y_axis ? 1 : 0, last_positive = y_axis ? count - 2 : count - 1;
    for (std::size_t slot = first_negative; slot < count; slot += 2)
      if (!add(slot)) return false;
    for (std::size_t slot = last_positive;; slot -= 2) {
      if (!add(slot)) return false;
      if (slot < 2) break;
    }
    internal::Large_vector<Item> scratch;
    internal::stable_radix_sort(items, scratch, [](const Item& item) { return item.bits; });
    for (std::size_t r = 0; r < count; ++r) order[r] = items[r].slot;
    if constexpr (std::is_floating_point<FT>::value) {
      values.resize(count);
      for (std::size_t r = 0; r < count; ++r) {
        const double v = from_order_bits(items[r].bits, reversed);
        // a zero keeps its sign as given (the bits of -0 and +0 are one)
        values[r] = v != 0 ? v : slot_value(scene, quadrant_, y_axis, static_cast<std::size_t>(items[r].slot));
      }
    }
    return true;
  }

  Quadrant_2 quadrant_;
  internal::Large_vector<FT> x_value_, y_value_;     // coordinate of each rank
  internal::Large_vector<double> x_hint_, y_hint_;   // exact kernels: hint_of(value) per rank (empty for double)

  void make_hints()
  {
    if constexpr (!std::is_floating_point<FT>::value) {
      x_hint_.resize(x_value_.size());
      y_hint_.resize(y_value_.size());
      for (std::size_t r = 0; r < x_value_.size(); ++r) x_hint_[r] = hint_of(x_value_[r]);
      for (std::size_t r = 0; r < y_value_.size(); ++r) y_hint_[r] = hint_of(y_value_[r]);
    }
  }
  internal::Large_vector<Rank> x_rank_, y_rank_;     // rank of each slot
  internal::Large_vector<Rank> x_order_, y_order_;   // slot of each rank
};

}  // namespace staircast

#endif
