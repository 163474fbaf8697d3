// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// crossing_bound(scene, q): an upper bound on n1, the crossings of one rectangle's near horizontal side with
// another's near vertical side in quadrant q's frame (docs/algorithm.md section 4, step 1), counted before any
// structure is built: what the partition's size O(n + n1) depends on. One sweep over x with a Fenwick tree of
// the horizontal sides' heights, O(n log n) time, O(n) memory. Closed comparisons in doubles (touching sides
// and shared coordinates counted as crossings), so never below the partition's n1.
#ifndef STAIRCAST_PARTITION_CROSSING_COUNT_2_H
#define STAIRCAST_PARTITION_CROSSING_COUNT_2_H

#include <staircast/kernel/Quadrant_2.h>
#include <staircast/kernel/Scene_2.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace staircast {

template <class FT>
std::size_t crossing_bound(const Scene_2<FT>& scene, Quadrant_2 q)
{
  using Sides = Canonical_sides<FT>;
  const auto& rects = scene.rectangles();
  const std::size_t n = rects.size();
  // The horizontal side y = near_y over [min, max] of x; the vertical side x = near_x over [min, max] of y.
  std::vector<double> heights(n);
  struct Event {
    double x;
    int kind;  // 0: a horizontal side starts, 1: a vertical side is met, 2: a horizontal side ends
    std::uint32_t i;
  };
  std::vector<Event> events;
  events.reserve(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& r = rects[i];
    heights[i] = CGAL::to_double(Sides::near_y(r, q));
    events.push_back({CGAL::to_double(r.xmin), 0, static_cast<std::uint32_t>(i)});
    events.push_back({CGAL::to_double(Sides::near_x(r, q)), 1, static_cast<std::uint32_t>(i)});
    events.push_back({CGAL::to_double(r.xmax), 2, static_cast<std::uint32_t>(i)});
  }
  // Ends after queries after starts at equal x: closed intervals.
  std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.x < b.x || (a.x == b.x && a.kind < b.kind); });
  std::vector<double> sorted_heights = heights;
  std::sort(sorted_heights.begin(), sorted_heights.end());
  const auto rank = [&](double y) { return static_cast<std::size_t>(std::lower_bound(sorted_heights.begin(), sorted_heights.end(), y) - sorted_heights.begin()); };
  const auto rank_after = [&](double y) { return static_cast<std::size_t>(std::upper_bound(sorted_heights.begin(), sorted_heights.end(), y) - sorted_heights.begin()); };
  std::vector<std::int64_t> tree(n + 1, 0);  // Fenwick tree over the ranks of the open horizontal sides
  const auto add = [&](std::size_t pos, std::int64_t v) {
    for (++pos; pos <= n; pos += pos & (~pos + 1)) tree[pos] += v;
  };
  const auto prefix = [&](std::size_t count) {  // open sides among the first `count` ranks
    std::int64_t s = 0;
    for (; count > 0; count -= count & (~count + 1)) s += tree[count];
    return s;
  };
  std::size_t crossings = 0;
  for (const Event& e : events) {
    const auto& r = rects[e.i];
    if (e.kind == 0) add(rank(heights[e.i]), 1);
    else if (e.kind == 2) add(rank(heights[e.i]), -1);
    else {
      const double y0 = CGAL::to_double(r.ymin), y1 = CGAL::to_double(r.ymax);
      std::int64_t met = prefix(rank_after(y1)) - prefix(rank(y0));
      const double own = heights[e.i];
      if (own >= y0 && own <= y1) --met;  // its own horizontal side, open at its own near x
      crossings += static_cast<std::size_t>(std::max<std::int64_t>(0, met));
    }
  }
  return crossings;
}

}  // namespace staircast

#endif
