// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Symbolic_keys_2: the index-ordered symbolic enlargement of docs/algorithm.md section 10, realised as ranks
// (docs/partition.md, section 1). For one quadrant, every canonical coordinate of the box and of every
// rectangle becomes a key (value, sign, rank); the 2n+2 x keys and the 2n+2 y keys are sorted once with exact
// comparisons of input coordinates, and each coordinate is replaced by its position in that order.
// O(n log n) comparisons; no arithmetic.
#ifndef STAIRCAST_PARTITION_SYMBOLIC_KEYS_2_H
#define STAIRCAST_PARTITION_SYMBOLIC_KEYS_2_H

#include <staircast/kernel/Quadrant_2.h>
#include <staircast/kernel/internal/Both_axes.h>
#include <staircast/kernel/internal/Large_array.h>
#include <staircast/kernel/internal/Radix_sort.h>
#include <staircast/kernel/Scene_2.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <tuple>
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
  // With `parallel`, the y axis is sorted on a thread of its own while this one sorts the x axis.
  Symbolic_keys_2(const Scene_2<FT>& scene, Quadrant_2 quadrant, bool parallel = false)
      : quadrant_(quadrant), last_(static_cast<Rank>(2 * scene.size() + 1))
  {
    std::tie(x_, y_) = internal::both_axes(
        parallel, [&] { return sorted_axis(scene, false); }, [&] { return sorted_axis(scene, true); });
  }

  // The keys of another quadrant of the same scene, derived from `reference` in O(1): a reflection reverses
  // the order of one axis and swaps the near and far key of every rectangle (and of the box), since the
  // enlarged reflected rectangle is the reflected enlarged one. So the sorted tables are shared (read
  // through the reflection), not copied.
  Symbolic_keys_2(const Symbolic_keys_2& reference, Quadrant_2 quadrant)
      : quadrant_(quadrant), last_(reference.last_), x_(reference.x_), y_(reference.y_),
        x_reversed_(reference.x_reversed_ != (reference.quadrant_.flip_x() != quadrant.flip_x())),
        y_reversed_(reference.y_reversed_ != (reference.quadrant_.flip_y() != quadrant.flip_y()))
  {
  }

  Quadrant_2 quadrant() const { return quadrant_; }
  std::size_t rank_count() const { return static_cast<std::size_t>(last_) + 1; }  // same for x and y: 2n + 2

  // Ranks of the canonical sides of rectangle i and of the box.
  Rank near_x(std::size_t i) const { return x_rank(2 + 2 * i); }
  Rank far_x(std::size_t i) const { return x_rank(3 + 2 * i); }
  Rank near_y(std::size_t i) const { return y_rank(2 + 2 * i); }
  Rank far_y(std::size_t i) const { return y_rank(3 + 2 * i); }
  Rank box_near_x() const { return x_rank(0); }
  Rank box_far_x() const { return x_rank(1); }
  Rank box_near_y() const { return y_rank(0); }
  Rank box_far_y() const { return y_rank(1); }

  // The key of a rank: its original coordinate, infinitesimal sign and index. y ranks grow upwards in the
  // canonical frame (rank order = canonical y order).
  const FT& x_value(Rank r) const { return x_->value[at(x_reversed_, r)]; }
  const FT& y_value(Rank r) const { return y_->value[at(y_reversed_, r)]; }
  // The value as a double when it is exactly one, else NaN (hint_of): lets the side test of an exact kernel
  // take the double filter without touching the number itself.
  double x_hint(Rank r) const
  {
    if constexpr (std::is_floating_point<FT>::value) return x_value(r);
    else return x_->hint[at(x_reversed_, r)];
  }
  double y_hint(Rank r) const
  {
    if constexpr (std::is_floating_point<FT>::value) return y_value(r);
    else return y_->hint[at(y_reversed_, r)];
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
    const Rank slot = x_slot(r);
    return {&x_value(r), x_sign(slot), x_symbol(slot)};
  }
  Key y_key(Rank r) const
  {
    const Rank slot = y_slot(r);
    return {&y_value(r), y_sign(slot), y_symbol(slot)};
  }

  // Whether x rank r is the near x side of a rectangle (not of the box, not a far side).
  bool is_rectangle_near_x(Rank r) const
  {
    const Rank slot = x_slot(r);
    return slot >= 2 && slot % 2 == 0;
  }
  // Which rectangle (or -1 for the box) a rank belongs to.
  std::int32_t owner_of_x(Rank r) const { return owner(x_slot(r)); }
  std::int32_t owner_of_y(Rank r) const { return owner(y_slot(r)); }

  // This key set's share of the sorted tables: their bytes divided among the key sets that share them (the
  // quadrants of one scene), so that summing over quadrants counts the tables once.
  std::size_t bytes() const { return share(x_) + share(y_); }

  // The total order of keys (docs/algorithm.md section 10): by value; on equal values the infinitesimal of smaller index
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

  // One axis's keys, sorted once for the reference quadrant and shared by its reflections.
  struct Axis_table {
    internal::Large_vector<FT> value;     // coordinate per rank
    internal::Large_vector<double> hint;  // exact kernels: hint_of(value) per rank (empty for double)
    internal::Large_vector<Rank> rank;    // rank per slot
    internal::Large_vector<Rank> order;   // slot per rank
    std::size_t bytes() const
    {
      return value.capacity() * sizeof(FT) + hint.capacity() * sizeof(double) + (rank.capacity() + order.capacity()) * sizeof(Rank);
    }
  };
  static std::size_t share(const std::shared_ptr<const Axis_table>& t) { return t->bytes() / static_cast<std::size_t>(t.use_count()); }
  // Rank r seen through the reflection: the reference rank last - r; a slot's rank: that of its mirror
  // slot (near and far swapped), reflected; the slot at a rank likewise.
  std::size_t at(bool reversed, Rank r) const { return static_cast<std::size_t>(reversed ? last_ - r : r); }
  Rank x_rank(std::size_t slot) const { return x_reversed_ ? last_ - x_->rank[slot ^ 1] : x_->rank[slot]; }
  Rank y_rank(std::size_t slot) const { return y_reversed_ ? last_ - y_->rank[slot ^ 1] : y_->rank[slot]; }
  Rank x_slot(Rank r) const { return x_reversed_ ? x_->order[at(true, r)] ^ 1 : x_->order[static_cast<std::size_t>(r)]; }
  Rank y_slot(Rank r) const { return y_reversed_ ? y_->order[at(true, r)] ^ 1 : y_->order[static_cast<std::size_t>(r)]; }

  std::shared_ptr<const Axis_table> sorted_axis(const Scene_2<FT>& scene, bool y_axis) const
  {
    auto t = std::make_shared<Axis_table>();
    t->rank = rank_keys(scene, y_axis, t->order, t->value);
    if constexpr (!std::is_floating_point<FT>::value) {
      t->hint.resize(t->value.size());
      for (std::size_t r = 0; r < t->value.size(); ++r) t->hint[r] = hint_of(t->value[r]);
    }
    return t;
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
  Rank last_;  // the largest rank, 2n + 1
  std::shared_ptr<const Axis_table> x_, y_;
  bool x_reversed_ = false, y_reversed_ = false;  // read through a reflection of the reference order
};

}  // namespace staircast

#endif
