// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Stabbing_grid_2: "the least index of a rectangle containing the point" (the contract's t = 0 answer, which
// the partition cannot see: ALGORITHM.md section 10). A grid whose column and row boundaries are input
// coordinates (quantiles of the rectangles' sides), so that locating a point and listing a rectangle's cells
// are exact comparisons, never a rounded division. O(log n) to find the cell, then the cell's list.
#ifndef STAIRCAST_TRACE_STABBING_GRID_2_H
#define STAIRCAST_TRACE_STABBING_GRID_2_H

#include <staircast/trace/Scene_2.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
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
    columns_ = boundaries(rects, side, [](const auto& r) -> const FT& { return r.xmin; }, [](const auto& r) -> const FT& { return r.xmax; });
    rows_ = boundaries(rects, side, [](const auto& r) -> const FT& { return r.ymin; }, [](const auto& r) -> const FT& { return r.ymax; });
    const std::size_t nx = columns_.size() + 1, ny = rows_.size() + 1;
    std::vector<std::uint32_t> count(nx * ny + 1, 0);
    // Two passes over the rectangles: count per cell, then fill; lists come out in index order.
    for (int pass = 0; pass < 2; ++pass) {
      if (pass == 1) {
        offset_.assign(nx * ny + 1, 0);
        for (std::size_t c = 0; c < nx * ny; ++c) offset_[c + 1] = offset_[c] + count[c];
        entries_.resize(offset_.back());
        std::fill(count.begin(), count.end(), 0);
      }
      for (std::size_t i = 0; i < rects.size(); ++i) {
        const std::size_t c0 = column(rects[i].xmin), c1 = column(rects[i].xmax);
        const std::size_t r0 = row(rects[i].ymin), r1 = row(rects[i].ymax);
        for (std::size_t r = r0; r <= r1; ++r)
          for (std::size_t c = c0; c <= c1; ++c) {
            const std::size_t cell = r * nx + c;
            if (pass == 1) entries_[offset_[cell] + count[cell]] = static_cast<std::uint32_t>(i);
            ++count[cell];
          }
      }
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

  template <class Lo, class Hi>
  static std::vector<FT> boundaries(const std::vector<Rectangle_2<FT>>& rects, std::size_t count, Lo lo, Hi hi)
  {
    std::vector<FT> v;
    v.reserve(2 * rects.size());
    for (const auto& r : rects) {
      v.push_back(lo(r));
      v.push_back(hi(r));
    }
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    if (v.size() <= count) return v;
    std::vector<FT> b;
    b.reserve(count);
    for (std::size_t k = 1; k <= count; ++k) b.push_back(v[k * v.size() / (count + 1)]);
    b.erase(std::unique(b.begin(), b.end()), b.end());
    return b;
  }

  std::vector<FT> columns_, rows_;
  std::vector<std::uint32_t> offset_, entries_;
};

}  // namespace staircast

#endif
