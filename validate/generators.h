// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Scene and ray generators for tests, benchmarks and reports. Reproducible on every platform: a fixed
// 64-bit generator and our own mapping to [0, 1) (std::uniform_real_distribution is implementation-defined).
#ifndef STAIRCAST_VALIDATE_GENERATORS_H
#define STAIRCAST_VALIDATE_GENERATORS_H

#include <staircast/kernel/Query_ray_2.h>
#include <staircast/kernel/Scene_2.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace staircast {

class Random_source {
 public:
  explicit Random_source(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform in (0, 1): resample the zero.
  double open_uniform()
  {
    for (;;) {
      const double u = uniform();
      if (u > 0) return u;
    }
  }
  // Uniform integer in [lo, hi].
  std::int64_t integer(std::int64_t lo, std::int64_t hi)
  {
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
    return lo + static_cast<std::int64_t>(engine_() % span);
  }
  bool chance(double p) { return uniform() < p; }

 private:
  std::mt19937_64 engine_;
};

// The paper's generator (section 6 of the paper; docs/algorithm.md section 9): top-left corner uniform in (0, 1)^2,
// width and height uniform in (0, side_scale/n). The box is the unit square enlarged to contain every
// rectangle (the paper is silent about rectangles that stick out; docs/algorithm.md section 9).
inline Scene_2<double> generate_paper_scene(std::size_t n, std::uint64_t seed, double side_scale = 2.5)
{
  Random_source rng(seed);
  std::vector<Rectangle_2<double>> rects;
  rects.reserve(n);
  Rectangle_2<double> box{0.0, 0.0, 1.0, 1.0};
  for (std::size_t i = 0; i < n; ++i) {
    const double x0 = rng.open_uniform(), y1 = rng.open_uniform();
    const double w = rng.open_uniform() * side_scale / static_cast<double>(n);
    const double h = rng.open_uniform() * side_scale / static_cast<double>(n);
    const Rectangle_2<double> r{x0, y1 - h, x0 + w, y1};
    box.xmax = std::max(box.xmax, r.xmax);
    box.ymin = std::min(box.ymin, r.ymin);
    rects.push_back(r);
  }
  return Scene_2<double>(std::move(rects), box);
}

// Integer coordinates in [0, size]: many shared coordinates, abutting and overlapping rectangles,
// duplicates, zero-width, zero-height and point rectangles, rectangles on the box boundary. Box [0, size]^2.
inline Scene_2<double> generate_grid_scene(std::size_t n, std::int64_t size, std::uint64_t seed)
{
  Random_source rng(seed);
  std::vector<Rectangle_2<double>> rects;
  rects.reserve(n);
  const std::int64_t max_side = std::max<std::int64_t>(1, size / 4);
  for (std::size_t i = 0; i < n; ++i) {
    if (!rects.empty() && rng.chance(0.1)) {  // an exact duplicate
      rects.push_back(rects[static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(rects.size()) - 1))]);
      continue;
    }
    const std::int64_t w = rng.chance(0.15) ? 0 : rng.integer(1, max_side);
    const std::int64_t h = rng.chance(0.15) ? 0 : rng.integer(1, max_side);
    const std::int64_t x0 = rng.integer(0, size - std::min(w, size));
    const std::int64_t y0 = rng.integer(0, size - std::min(h, size));
    rects.push_back(Rectangle_2<double>{double(x0), double(y0), double(std::min(x0 + w, size)),
                                        double(std::min(y0 + h, size))});
  }
  return Scene_2<double>(std::move(rects), Rectangle_2<double>{0.0, 0.0, double(size), double(size)});
}

// Nested and overlapping rectangles with shared sides: each new rectangle is either free or cut from an
// earlier one (sharing some of its sides exactly). Integer coordinates in [0, size]; box [0, size]^2.
inline Scene_2<double> generate_nested_scene(std::size_t n, std::int64_t size, std::uint64_t seed)
{
  Random_source rng(seed);
  std::vector<Rectangle_2<double>> rects;
  rects.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (rects.empty() || rng.chance(0.3)) {
      std::int64_t x0 = rng.integer(0, size), x1 = rng.integer(0, size), y0 = rng.integer(0, size), y1 = rng.integer(0, size);
      if (x1 < x0) std::swap(x0, x1);
      if (y1 < y0) std::swap(y0, y1);
      rects.push_back({double(x0), double(y0), double(x1), double(y1)});
      continue;
    }
    const Rectangle_2<double> outer = rects[static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(rects.size()) - 1))];
    const auto inside = [&](double lo, double hi) { return lo + std::floor(rng.uniform() * (hi - lo + 1)); };
    double x0 = rng.chance(0.4) ? outer.xmin : inside(outer.xmin, outer.xmax);
    double x1 = rng.chance(0.4) ? outer.xmax : inside(x0, outer.xmax);
    double y0 = rng.chance(0.4) ? outer.ymin : inside(outer.ymin, outer.ymax);
    double y1 = rng.chance(0.4) ? outer.ymax : inside(y0, outer.ymax);
    x1 = std::min(std::max(x1, x0), outer.xmax);
    y1 = std::min(std::max(y1, y0), outer.ymax);
    // Sometimes shift it so that it overlaps the outer one instead of nesting in it.
    if (rng.chance(0.3)) {
      const double dx = double(rng.integer(-2, 2));
      if (x0 + dx >= 0 && x1 + dx <= double(size)) { x0 += dx; x1 += dx; }
    }
    rects.push_back({x0, y0, x1, y1});
  }
  return Scene_2<double>(std::move(rects), Rectangle_2<double>{0.0, 0.0, double(size), double(size)});
}

// The dense workload: the paper's generator with sides U(0, 0.5/sqrt(n)), so that about a sixteenth of the
// box is covered whatever n, and a ray hits after a distance of about 1/sqrt(n).
inline Scene_2<double> generate_dense_scene(std::size_t n, std::uint64_t seed)
{
  return generate_paper_scene(n, seed, 0.5 * std::sqrt(static_cast<double>(n)));
}

enum class Ray_quadrants { canonical, all };

// The paper's rays: origins at the centres of a grid x grid cell array over the box, directions with
// dx ~ U[0,1), dy ~ U[-1,0) (the canonical quadrant), or with random signs for Ray_quadrants::all.
inline std::vector<Query_ray_2<double>> generate_paper_rays(const Rectangle_2<double>& box, std::size_t grid,
                                                            std::uint64_t seed, Ray_quadrants quadrants)
{
  Random_source rng(seed);
  std::vector<Query_ray_2<double>> rays;
  rays.reserve(grid * grid);
  const double w = box.xmax - box.xmin, h = box.ymax - box.ymin;
  for (std::size_t j = 0; j < grid; ++j) {
    for (std::size_t i = 0; i < grid; ++i) {
      const double ox = box.xmin + (static_cast<double>(i) + 0.5) / static_cast<double>(grid) * w;
      const double oy = box.ymin + (static_cast<double>(j) + 0.5) / static_cast<double>(grid) * h;
      double dx, dy;
      do {
        dx = rng.uniform();
        dy = -rng.uniform();
      } while (dx == 0 && dy == 0);
      if (quadrants == Ray_quadrants::all) {
        if (rng.chance(0.5)) dx = -dx;
        if (rng.chance(0.5)) dy = -dy;
      }
      rays.emplace_back(ox, oy, dx, dy);
    }
  }
  return rays;
}

// Rays for degenerate grid scenes: integer origins (often on sides, corners, inside, outside the box) and
// small integer directions, so that rays pass exactly through corners, along sides and axis-parallel.
inline std::vector<Query_ray_2<double>> generate_grid_rays(std::int64_t size, std::size_t count, std::uint64_t seed)
{
  Random_source rng(seed);
  std::vector<Query_ray_2<double>> rays;
  rays.reserve(count);
  while (rays.size() < count) {
    const double ox = double(rng.integer(-1, size + 1)), oy = double(rng.integer(-1, size + 1));
    const double dx = double(rng.integer(-3, 3)), dy = double(rng.integer(-3, 3));
    if (dx == 0 && dy == 0) continue;
    rays.emplace_back(ox, oy, dx, dy);
  }
  return rays;
}

// Rays for scenes on an integer grid (the real layouts): origins at the integer points nearest a grid x grid
// array of cell centres over the box; in turn aimed exactly at a corner of a random rectangle, axis-parallel,
// and in a random integer direction. On integer scenes every corner-aimed ray passes exactly through its
// corner (the differences are exact in double up to 2^53).
inline std::vector<Query_ray_2<double>> generate_corner_rays(const Scene_2<double>& scene, std::size_t grid, std::uint64_t seed)
{
  Random_source rng(seed);
  std::vector<Query_ray_2<double>> rays;
  const auto& box = scene.box();
  const double w = box.xmax - box.xmin, h = box.ymax - box.ymin;
  for (std::size_t j = 0; j < grid; ++j)
    for (std::size_t i = 0; i < grid; ++i) {
      const double ox = std::round(box.xmin + (static_cast<double>(i) + 0.5) / static_cast<double>(grid) * w);
      const double oy = std::round(box.ymin + (static_cast<double>(j) + 0.5) / static_cast<double>(grid) * h);
      double dx = 0, dy = 0;
      switch ((i + j * grid) % 3) {
        case 0:
          if (scene.size() > 0) {
            const auto& r = scene.rectangle(static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(scene.size()) - 1)));
            dx = (rng.chance(0.5) ? r.xmin : r.xmax) - ox;
            dy = (rng.chance(0.5) ? r.ymin : r.ymax) - oy;
          }
          break;
        case 1: {
          const std::int64_t k = rng.integer(0, 3);
          dx = k == 0 ? 1 : k == 1 ? -1 : 0;
          dy = k == 2 ? 1 : k == 3 ? -1 : 0;
          break;
        }
        default:
          dx = double(rng.integer(-5, 5));
          dy = double(rng.integer(-5, 5));
      }
      if (dx == 0 && dy == 0) dx = 1;
      rays.emplace_back(ox, oy, dx, dy);
    }
  return rays;
}

}  // namespace staircast

#endif
