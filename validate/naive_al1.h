// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The paper's AL1 (docs/algorithm.md section 4) as written, O(n^2), on the same symbolic keys: the tests'
// independent check of the sweep, and the report's timing of the paper's AL1. Step 2 (crossings), step 3 (end of each extension), step 4
// (drops in x order with flags), step 5 (open lines end at Qbar); then the lists are sorted.
#ifndef STAIRCAST_VALIDATE_NAIVE_AL1_H
#define STAIRCAST_VALIDATE_NAIVE_AL1_H

#include <staircast/partition/Symbolic_keys_2.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace staircast {

struct Al1_lists {
  using Point = std::pair<int, int>;  // (x rank, y rank)
  std::vector<std::vector<Point>> horizontal;  // Lh(i): x ascending, starting with P_i
  std::vector<std::vector<Point>> vertical;    // Lv(i): y descending, starting with P_i
  std::vector<Point> bottom, right;            // landings on O1O2 (x ascending), ends on O2O3 (y ascending)
  std::size_t n1 = 0, n2 = 0;
};

template <class FT>
Al1_lists naive_al1(const Symbolic_keys_2<FT>& k, std::size_t n)
{
  Al1_lists out;
  out.horizontal.resize(n);
  out.vertical.resize(n);
  const auto px = [&](std::size_t i) { return k.near_x(i); };
  const auto hx = [&](std::size_t i) { return k.far_x(i); };
  const auto py = [&](std::size_t i) { return k.near_y(i); };
  const auto vy = [&](std::size_t i) { return k.far_y(i); };
  for (std::size_t i = 0; i < n; ++i) {
    out.horizontal[i].push_back({px(i), py(i)});
    out.vertical[i].push_back({px(i), py(i)});
  }
  // Step 2: the top side of i crosses the left side of j.
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j && px(i) < px(j) && px(j) < hx(i) && vy(j) < py(i) && py(i) < py(j)) {
        out.horizontal[i].push_back({px(j), py(i)});
        out.vertical[j].push_back({px(j), py(i)});
        ++out.n1;
      }
  // Step 3: Qbar_i, the first left side beyond H_i that the extension of h_i meets.
  std::vector<int> qbar_x(n), r(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    qbar_x[i] = k.box_far_x();
    for (std::size_t j = 0; j < n; ++j)
      if (px(j) > hx(i) && vy(j) < py(i) && py(i) < py(j) && px(j) < qbar_x[i]) {
        qbar_x[i] = px(j);
        r[i] = static_cast<int>(j);
      }
  }
  // Step 4: drops in Lx order onto the highest open line below V_a that spans x = P_a.x.
  std::vector<std::size_t> lx(n);
  for (std::size_t i = 0; i < n; ++i) lx[i] = i;
  std::sort(lx.begin(), lx.end(), [&](std::size_t a, std::size_t b) { return px(a) < px(b); });
  std::vector<bool> closed(n, false);
  for (std::size_t a : lx) {
    int best = -1;
    for (std::size_t i = 0; i < n; ++i)
      if (!closed[i] && py(i) < vy(a) && px(i) < px(a) && px(a) < qbar_x[i] && (best < 0 || py(i) > py(best)))
        best = static_cast<int>(i);
    if (best < 0) {
      out.bottom.push_back({px(a), k.box_far_y()});
      out.vertical[a].push_back({px(a), k.box_far_y()});
      continue;
    }
    const std::size_t b = static_cast<std::size_t>(best);
    out.vertical[a].push_back({px(a), py(b)});
    out.horizontal[b].push_back({px(a), py(b)});
    if (px(a) > hx(b)) {
      closed[b] = true;
      ++out.n2;
    }
  }
  // Step 5: open lines end at Qbar.
  for (std::size_t i = 0; i < n; ++i) {
    if (closed[i]) continue;
    out.horizontal[i].push_back({qbar_x[i], py(i)});
    if (r[i] >= 0) out.vertical[static_cast<std::size_t>(r[i])].push_back({qbar_x[i], py(i)});
    else out.right.push_back({qbar_x[i], py(i)});
  }
  for (auto& l : out.horizontal) std::sort(l.begin(), l.end());
  for (auto& l : out.vertical)
    std::sort(l.begin(), l.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::sort(out.bottom.begin(), out.bottom.end());
  std::sort(out.right.begin(), out.right.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  return out;
}

}  // namespace staircast

#endif
