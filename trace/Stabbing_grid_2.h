// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Stabbing_grid_2: "the least index of a rectangle containing the point" (the contract's t = 0 answer, which
// the partition cannot see: ALGORITHM.md section 10). A grid whose column and row boundaries are input
// coordinates (quantiles of the rectangles' sides), so that locating a point and listing a rectangle's cells
// are exact comparisons, never a rounded division. O(log n) to find the cell, then the cell's list.
#ifndef STAIRCAST_TRACE_STABBING_GRID_2_H
#define STAIRCAST_TRACE_STABBING_GRID_2_H

#include <staircast/partition/internal/Large_array.h>
#include <staircast/partition/internal/Radix_sort.h>
#include <staircast/trace/Scene_2.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace staircast {

template <class FT>
class Stabbing_grid_2 {
 public:
  static constexpr std::size_t none = static_cast<std::size_t>(-1);

  // O(n log n + cells + listed entries). About n cells for a scene of n rectangles.
  explicit Stabbing_grid_2(const Scene_2<FT>& scene)
  {
    const auto& rects = scene.rectangles();
    const std::size_t side = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(static_cast<double>(rects.size()))));
    columns_ = boundaries(rects, side, false);
    rows_ = boundaries(rects, side, true);
    const std::size_t nx = columns_.size() + 1, ny = rows_.size() + 1;
    // Each rectangle's cell range, located once; then count per cell, and fill in index order.
    struct Span {
      std::uint32_t c0, c1, r0, r1;
    };
    internal::Large_vector<Span> span(rects.size());
    internal::Large_vector<std::uint32_t> count(nx * ny + 1, 0);
    for (std::size_t i = 0; i < rects.size(); ++i) {
      const Span sp{static_cast<std::uint32_t>(column(rects[i].xmin)), static_cast<std::uint32_t>(column(rects[i].xmax)),
                    static_cast<std::uint32_t>(row(rects[i].ymin)), static_cast<std::uint32_t>(row(rects[i].ymax))};
      span[i] = sp;
      for (std::size_t r = sp.r0; r <= sp.r1; ++r)
        for (std::size_t c = sp.c0; c <= sp.c1; ++c) ++count[r * nx + c];
    }
    offset_.assign(nx * ny + 1, 0);
    for (std::size_t c = 0; c < nx * ny; ++c) offset_[c + 1] = offset_[c] + count[c];
    entries_.resize(offset_.back());
    std::copy(offset_.begin(), offset_.end() - 1, count.begin());  // the next free entry of each cell
    for (std::size_t i = 0; i < rects.size(); ++i) {
      const Span sp = span[i];
      for (std::size_t r = sp.r0; r <= sp.r1; ++r)
        for (std::size_t c = sp.c0; c <= sp.c1; ++c) entries_[count[r * nx + c]++] = static_cast<std::uint32_t>(i);
    }
  }

  // The least i with (x, y) in rectangle i (closed), or none. `scene` is the one the grid was built on.
  std::size_t least_containing(const Scene_2<FT>& scene, const FT& x, const FT& y) const
  {
    const std::size_t cell = row(y) * (columns_.size() + 1) + column(x);
    for (std::uint32_t k = offset_[cell]; k < offset_[cell + 1]; ++k)
      if (scene.rectangle(entries_[k]).contains(x, y)) return entries_[k];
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

  // `count` quantiles of the distinct side coordinates of one axis.
  static std::vector<FT> boundaries(const std::vector<Rectangle_2<FT>>& rects, std::size_t count, bool y_axis)
  {
    internal::Large_vector<FT> v;
    v.reserve(2 * rects.size());
    for (const auto& r : rects) {
      v.push_back(y_axis ? r.ymin : r.xmin);
      v.push_back(y_axis ? r.ymax : r.xmax);
    }
    sort_values(v);
    v.erase(std::unique(v.begin(), v.end()), v.end());
    if (v.size() <= count) return std::vector<FT>(v.begin(), v.end());
    std::vector<FT> b;
    b.reserve(count);
    for (std::size_t k = 1; k <= count; ++k) b.push_back(v[k * v.size() / (count + 1)]);
    b.erase(std::unique(b.begin(), b.end()), b.end());
    return b;
  }
  // Doubles by a radix sort of their order bits (a third of std::sort's time at 10^6), other numbers by
  // comparison. Only the values matter here: which of -0 and +0 comes first does not.
  static void sort_values(internal::Large_vector<FT>& v)
  {
    if constexpr (std::is_floating_point<FT>::value) {
      internal::Large_vector<std::uint64_t> bits(v.size()), scratch;
      for (std::size_t i = 0; i < v.size(); ++i) bits[i] = internal::double_order_bits(v[i]);
      internal::stable_radix_sort(bits, scratch, [](std::uint64_t u) { return u; });
      for (std::size_t i = 0; i < v.size(); ++i) v[i] = internal::double_from_order_bits(bits[i]);
    } else {
      std::sort(v.begin(), v.end());
    }
  }

  std::vector<FT> columns_, rows_;
  internal::Large_vector<std::uint32_t> offset_, entries_;
};

}  // namespace staircast

#endif
