// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Stabbing_grid_2: "the least index of a rectangle containing the point" (the contract's t = 0 answer, which
// the partition cannot see: docs/algorithm.md section 10). A grid whose column and row boundaries are input
// coordinates (quantiles of the rectangles' sides), so that locating a point and listing a rectangle's cells
// are exact comparisons, never a rounded division. O(log n) to find the cell, then the cell's list.
#ifndef STAIRCAST_TRACE_STABBING_GRID_2_H
#define STAIRCAST_TRACE_STABBING_GRID_2_H

#include <staircast/partition/Symbolic_keys_2.h>
#include <staircast/kernel/internal/Both_axes.h>
#include <staircast/kernel/internal/Large_array.h>
#include <staircast/kernel/internal/Radix_sort.h>
#include <staircast/kernel/Scene_2.h>
#include <staircast/trace/Ray_tracer_concept.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <vector>

namespace staircast {

template <class FT>
class Stabbing_grid_2 {
 public:
  static constexpr std::size_t none = static_cast<std::size_t>(-1);

  // O(n log n + cells + listed entries). About n cells for a scene of n rectangles.
  // With `parallel`, the rows are found on a thread of their own while this one finds the columns.
  explicit Stabbing_grid_2(const Scene_2<FT>& scene, bool parallel = false)
  {
    const auto& rects = scene.rectangles();
    const std::size_t side = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(static_cast<double>(rects.size()))));
    // The cells of every rectangle's sides (2i: min side, 2i + 1: max side), per axis.
    internal::Large_vector<std::uint32_t> column_of(2 * rects.size()), row_of(2 * rects.size());
    std::tie(columns_, rows_) = internal::both_axes(
        parallel, [&] { return axis(rects, side, false, column_of); }, [&] { return axis(rects, side, true, row_of); });
    const std::size_t nx = columns_.size() + 1, ny = rows_.size() + 1;
    // Count per cell, then fill in index order.
    internal::Large_vector<std::uint32_t> count(nx * ny + 1, 0);
    const auto for_each_cell = [&](std::size_t i, auto f) {
      for (std::size_t r = row_of[2 * i]; r <= row_of[2 * i + 1]; ++r)
        for (std::size_t c = column_of[2 * i]; c <= column_of[2 * i + 1]; ++c) f(r * nx + c);
    };
    for (std::size_t i = 0; i < rects.size(); ++i) for_each_cell(i, [&](std::size_t cell) { ++count[cell]; });
    offset_.assign(nx * ny + 1, 0);
    for (std::size_t c = 0; c < nx * ny; ++c) offset_[c + 1] = offset_[c] + count[c];
    entries_.resize(offset_.back());
    std::copy(offset_.begin(), offset_.end() - 1, count.begin());  // the next free entry of each cell
    for (std::size_t i = 0; i < rects.size(); ++i)
      for_each_cell(i, [&](std::size_t cell) { entries_[count[cell]++] = static_cast<std::uint32_t>(i); });
  }

  // The least i with (x, y) in rectangle i (closed) and skip(i) false, or none. `scene` is the one the grid
  // was built on.
  template <class Skip = internal::No_skip>
  std::size_t least_containing(const Scene_2<FT>& scene, const FT& x, const FT& y, const Skip& skip = Skip()) const
  {
    const std::size_t cell = row(y) * (columns_.size() + 1) + column(x);
    for (std::uint32_t k = offset_[cell]; k < offset_[cell + 1]; ++k)
      if (!skip(entries_[k]) && scene.rectangle(entries_[k]).contains(x, y)) return entries_[k];
    return none;
  }

  // Calls f(i) for every rectangle i containing (x, y) (closed), in index order.
  template <class F>
  void for_each_containing(const Scene_2<FT>& scene, const FT& x, const FT& y, F f) const
  {
    const std::size_t cell = row(y) * (columns_.size() + 1) + column(x);
    for (std::uint32_t k = offset_[cell]; k < offset_[cell + 1]; ++k)
      if (scene.rectangle(entries_[k]).contains(x, y)) f(static_cast<std::size_t>(entries_[k]));
  }
  std::size_t bytes() const
  {
    return (columns_.capacity() + rows_.capacity()) * sizeof(FT) + (offset_.capacity() + entries_.capacity()) * sizeof(std::uint32_t);
  }

 private:
  // Cell k of an axis is [b_{k-1}, b_k) with b_{-1} = -inf and b_{size} = +inf: the number of boundaries <= v.
  static std::size_t locate(const std::vector<FT>& b, const FT& v)
  {
    return static_cast<std::size_t>(std::upper_bound(b.begin(), b.end(), v) - b.begin());
  }
  std::size_t column(const FT& x) const { return locate(columns_, x); }
  std::size_t row(const FT& y) const { return locate(rows_, y); }

  // The boundaries of one axis, `count` quantiles of the distinct side coordinates, and the cell of every
  // side (the number of boundaries <= its coordinate): one sort of the 2n sides, then passes in that order,
  // so no side is located by a search.
  static std::vector<FT> axis(const std::vector<Rectangle_2<FT>>& rects, std::size_t count, bool y_axis,
                              internal::Large_vector<std::uint32_t>& cell)
  {
    const auto value = [&](std::uint32_t s) -> const FT& {
      const Rectangle_2<FT>& r = rects[s / 2];
      return y_axis ? (s % 2 != 0 ? r.ymax : r.ymin) : (s % 2 != 0 ? r.xmax : r.xmin);
    };
    internal::Large_vector<double> hint;  // the sorted values as doubles, when they all are doubles
    const internal::Large_vector<std::uint32_t> order = sorted_sides(rects.size(), value, hint);
    // Comparisons of sorted values j and j' (of a boundary and a value): by the doubles when there are.
    const auto same = [&](std::size_t j, std::size_t k) {
      return hint.empty() ? CGAL::compare(value(order[j]), value(order[k])) == CGAL::EQUAL : hint[j] == hint[k];
    };
    internal::Large_vector<std::uint32_t> distinct;  // the sorted index of the first side of each distinct value
    distinct.reserve(order.size());
    for (std::size_t j = 0; j < order.size(); ++j)
      if (j == 0 || !same(j - 1, j)) distinct.push_back(static_cast<std::uint32_t>(j));
    std::vector<std::uint32_t> chosen;  // the sorted indices of the boundaries
    if (distinct.size() <= count) {
      chosen.assign(distinct.begin(), distinct.end());
    } else {
      for (std::size_t k = 1; k <= count; ++k) {
        const std::uint32_t j = distinct[k * distinct.size() / (count + 1)];
        if (chosen.empty() || !same(chosen.back(), j)) chosen.push_back(j);
      }
    }
    std::vector<FT> b;
    b.reserve(chosen.size());
    for (std::uint32_t j : chosen) b.push_back(value(order[j]));
    std::size_t at = 0;  // boundaries <= the current value (a boundary is the first of its value in order)
    for (std::size_t j = 0; j < order.size(); ++j) {
      while (at < chosen.size() && chosen[at] <= j) ++at;
      cell[order[j]] = static_cast<std::uint32_t>(at);
    }
    return b;
  }
  // The 2n sides in increasing order of value: by a radix sort of the order bits of their doubles when every
  // value is exactly a double (always for double input; under epeck it makes no lazy comparison), else by
  // comparison. Ties in any order.
  template <class Value>
  static internal::Large_vector<std::uint32_t> sorted_sides(std::size_t n, Value value, internal::Large_vector<double>& hint)
  {
    internal::Large_vector<std::uint32_t> order(2 * n);
    struct Item {
      std::uint64_t bits;
      std::uint32_t side;
    };
    internal::Large_vector<Item> items(2 * n), scratch;
    bool doubles = true;
    for (std::uint32_t s = 0; s < 2 * n && doubles; ++s) {
      const double h = Symbolic_keys_2<FT>::hint_of(value(s));
      doubles = h == h;
      items[s] = Item{doubles ? internal::double_order_bits(h) : 0, s};
    }
    if (doubles) {
      internal::stable_radix_sort(items, scratch, [](const Item& item) { return item.bits; });
      hint.resize(items.size());
      for (std::size_t j = 0; j < items.size(); ++j) {
        order[j] = items[j].side;
        hint[j] = internal::double_from_order_bits(items[j].bits);
      }
    } else {
      for (std::uint32_t s = 0; s < 2 * n; ++s) order[s] = s;
      std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return CGAL::compare(value(a), value(b)) == CGAL::SMALLER; });
    }
    return order;
  }

  std::vector<FT> columns_, rows_;
  internal::Large_vector<std::uint32_t> offset_, entries_;
};

}  // namespace staircast

#endif
