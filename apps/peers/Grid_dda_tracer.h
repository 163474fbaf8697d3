// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The practitioner's baseline: a uniform grid over the scene box, each cell listing the rectangles that
// meet it, walked cell by cell along the ray with the 2D DDA of Amanatides & Woo (1987). Double arithmetic
// throughout; no exactness claimed (the report counts its wrong answers against the exact oracle).
//
// About `cells_per_rectangle * n` cells, shaped like the box. A ray stops in the first cell whose exit
// parameter is not before the best hit found so far: a rectangle found in a cell may start in a later one,
// so the walk goes on until the cell boundary passes the candidate. The walk takes at most nx + ny steps,
// so it ends even when rounding or NaN upsets the parameters.
#ifndef STAIRCAST_APPS_PEERS_GRID_DDA_TRACER_H
#define STAIRCAST_APPS_PEERS_GRID_DDA_TRACER_H

#include "Peer_hit.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace staircast_peers {

class Grid_dda_tracer {
 public:
  explicit Grid_dda_tracer(const staircast::Scene_2<double>& scene, double cells_per_rectangle = 1.0)
      : rects_(scene.rectangles()), box_(scene.box())
  {
    const double w = box_.xmax - box_.xmin, h = box_.ymax - box_.ymin;
    const double cells = std::max(1.0, cells_per_rectangle * static_cast<double>(rects_.size()));
    const double aspect = (w > 0 && h > 0) ? w / h : 1.0;
    nx_ = clamp_count(std::ceil(std::sqrt(cells * aspect)));
    ny_ = clamp_count(std::ceil(cells / nx_));
    cell_w_ = w > 0 ? w / nx_ : 1.0;
    cell_h_ = h > 0 ? h / ny_ : 1.0;
    // Counting pass, then the lists in one array (CSR): no allocation per cell.
    std::vector<std::uint32_t> count(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    for_each_cell_of_rectangles([&](std::size_t cell, std::uint32_t) { ++count[cell + 1]; });
    for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
    begin_ = count;
    items_.resize(count.back());
    for_each_cell_of_rectangles([&](std::size_t cell, std::uint32_t i) { items_[count[cell]++] = i; });
  }

  static const char* name() { return "grid-dda"; }
  std::size_t bytes() const
  {
    return rects_.capacity() * sizeof(rects_[0]) + begin_.capacity() * sizeof(std::uint32_t) + items_.capacity() * sizeof(std::uint32_t);
  }

  Peer_hit first_hit(const staircast::Query_ray_2<double>& ray) const
  {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const double inv_dx = 1.0 / ray.dx, inv_dy = 1.0 / ray.dy;
    const Slab_interval in_box = slab_interval(box_, ray, inv_dx, inv_dy);
    if (in_box.empty() || in_box.leave < 0) return {};
    const double t0 = std::max(0.0, in_box.enter);
    int ix = column_of(ray.ox + t0 * ray.dx), iy = row_of(ray.oy + t0 * ray.dy);
    const int step_x = ray.dx > 0 ? 1 : (ray.dx < 0 ? -1 : 0), step_y = ray.dy > 0 ? 1 : (ray.dy < 0 ? -1 : 0);
    const auto next_x = [&](int i) { return step_x == 0 ? inf : (box_.xmin + (i + (step_x > 0)) * cell_w_ - ray.ox) * inv_dx; };
    const auto next_y = [&](int j) { return step_y == 0 ? inf : (box_.ymin + (j + (step_y > 0)) * cell_h_ - ray.oy) * inv_dy; };
    double t_max_x = next_x(ix), t_max_y = next_y(iy);
    const double delta_x = step_x == 0 ? inf : cell_w_ * std::abs(inv_dx), delta_y = step_y == 0 ? inf : cell_h_ * std::abs(inv_dy);
    Peer_hit best;
    for (int steps = 0; steps <= nx_ + ny_; ++steps) {
      const std::size_t cell = static_cast<std::size_t>(iy) * nx_ + ix;
      for (std::uint32_t k = begin_[cell]; k < begin_[cell + 1]; ++k) {
        const std::uint32_t i = items_[k];
        const double t = slab_entry(rects_[i], ray, inv_dx, inv_dy);
        if (t < best.t || (best.is_hit() && t == best.t && i < best.rect)) best = {i, t};  // ties: the lower index
      }
      const double cell_exit = std::min(t_max_x, t_max_y);
      if (best.t <= cell_exit || !(cell_exit < inf)) break;
      if (t_max_x < t_max_y) {
        ix += step_x;
        t_max_x += delta_x;
        if (ix < 0 || ix >= nx_) break;
      } else {
        iy += step_y;
        t_max_y += delta_y;
        if (iy < 0 || iy >= ny_) break;
      }
    }
    return best;
  }

 private:
  static int clamp_count(double c) { return static_cast<int>(std::min(65536.0, std::max(1.0, c))); }
  int column_of(double x) const { return clamp_index((x - box_.xmin) / cell_w_, nx_); }
  int row_of(double y) const { return clamp_index((y - box_.ymin) / cell_h_, ny_); }
  static int clamp_index(double v, int count)
  {
    if (!(v > 0)) return 0;  // also NaN
    return v >= count ? count - 1 : static_cast<int>(v);
  }

  template <class F>
  void for_each_cell_of_rectangles(F f) const
  {
    for (std::size_t i = 0; i < rects_.size(); ++i) {
      const auto& r = rects_[i];
      // A rectangle on a cell boundary is listed in both cells: the walk may meet it from either.
      const int x0 = column_of(r.xmin), x1 = column_of(r.xmax), y0 = row_of(r.ymin), y1 = row_of(r.ymax);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) f(static_cast<std::size_t>(y) * nx_ + x, static_cast<std::uint32_t>(i));
    }
  }

  std::vector<staircast::Rectangle_2<double>> rects_;
  staircast::Rectangle_2<double> box_;
  int nx_ = 1, ny_ = 1;
  double cell_w_ = 1, cell_h_ = 1;
  std::vector<std::uint32_t> begin_, items_;
};

}  // namespace staircast_peers

#endif
