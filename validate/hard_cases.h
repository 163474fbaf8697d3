// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// hard_families(): the hard cases of `staircast generate hard` (docs/judge.md, "Hard cases"), each a scene
// and rays where a rounded decision is most likely to go wrong. The robustness suite's cases
// (validate/robustness.h) are the first five; the rest are built here.
#ifndef STAIRCAST_VALIDATE_HARD_CASES_H
#define STAIRCAST_VALIDATE_HARD_CASES_H

#include <staircast/validate/generators.h>
#include <staircast/validate/robustness.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace staircast {

struct Hard_family {
  std::string name;
  std::string what;  // what it tests, one sentence for the README of `generate hard`
  Scene_2<double> scene;
  std::vector<Query_ray_2<double>> rays;
};

namespace internal {

// The group of a robustness case whose scene matches `pick` (the first when none does).
template <class Pick>
const Robustness_group& robustness_group(const std::vector<Robustness_case>& cases, const std::string& name, Pick pick)
{
  const auto c = std::find_if(cases.begin(), cases.end(), [&](const Robustness_case& k) { return k.name == name; });
  for (const auto& g : c->groups)
    if (pick(g)) return g;
  return c->groups.front();
}

// Rays from every corner, side midpoint and point on a side's extension of each rectangle, in small integer
// directions (axis-parallel among them): origins on features, where a tracer decides between t = 0 and the
// far wall.
inline std::vector<Query_ray_2<double>> feature_origin_rays(const Scene_2<double>& scene, std::size_t count, std::uint64_t seed)
{
  Random_source rng(seed);
  std::vector<Query_ray_2<double>> rays;
  while (rays.size() < count) {
    const auto& r = scene.rectangle(static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(scene.size()) - 1)));
    const double xs[5] = {r.xmin, r.xmax, 0.5 * (r.xmin + r.xmax), r.xmin - 1, r.xmax + 1};
    const double ys[5] = {r.ymin, r.ymax, 0.5 * (r.ymin + r.ymax), r.ymin - 1, r.ymax + 1};
    // A corner (0-1, 0-1), a side point (one of them 2), or a point on a side's line beyond the corner (3-4).
    const int a = static_cast<int>(rng.integer(0, 4)), b = static_cast<int>(rng.integer(0, a >= 3 ? 1 : 2));
    const bool x_first = rng.chance(0.5);
    const double ox = x_first ? xs[a] : xs[b], oy = x_first ? ys[b] : ys[a];
    const double dx = double(rng.integer(-2, 2)), dy = double(rng.integer(-2, 2));
    if (dx == 0 && dy == 0) continue;
    rays.emplace_back(ox, oy, dx, dy);
  }
  return rays;
}

}  // namespace internal

// `real_layout`: a placed layout with abutting rows of cells (scenes/real/asap7_aes_placed.csv), or null to
// leave that family out.
inline std::vector<Hard_family> hard_families(std::uint64_t seed = 1, const Scene_2<double>* real_layout = nullptr)
{
  const std::vector<Robustness_case> cases = robustness_cases();
  std::vector<Hard_family> out;
  const auto from_case = [&](const std::string& family, const std::string& what, const std::string& case_name, auto pick) {
    const Robustness_group& g = internal::robustness_group(cases, case_name, pick);
    out.push_back({family, what, g.scene, g.rays});
  };
  const auto first = [](const Robustness_group&) { return true; };
  from_case("ulp_grid", "origins on a 256 x 256 grid of 1-ulp steps, every ray aimed at the corner two abutting rectangles share "
                        "(after Kettner et al.): which of the two, or neither, is met first",
            "ulp_grid", first);
  from_case("ulp_turn", "one origin, the direction turned ulp by ulp through a shared corner: the answers change once each way", "ulp_turn",
            first);
  from_case("side_lines", "rays exactly along the side lines of abutting cells at decimal coordinates, and 1 ulp off them, both ways, "
                          "and diagonals through their corners",
            "side_lines", first);
  const auto box_width = [](const Robustness_group& g) { return g.scene.box().xmax - g.scene.box().xmin; };
  from_case("subnormal_scale", "an integer grid scene scaled by 2^-1070: every coordinate subnormal, products underflow", "extreme_magnitudes",
            [&](const Robustness_group& g) { return box_width(g) < 1e-300; });
  from_case("overflow_scale", "the same scene scaled by 2^997: products of coordinates overflow a double", "extreme_magnitudes",
            [&](const Robustness_group& g) { return box_width(g) > 1e300; });
  from_case("large_offset", "an integer grid scene moved by 2^30: sides that differ by 1 in 2^30", "exact_transforms",
            [](const Robustness_group& g) { return g.scene.box().xmin == std::ldexp(1.0, 30); });
  from_case("mirrored", "an integer grid scene mirrored in x: left and right exchanged", "exact_transforms",
            [](const Robustness_group& g) { return g.scene.box().xmax <= 0 && g.scene.box().xmin < 0; });
  {
    Random_source rng(seed);
    std::vector<Rectangle_2<double>> rects;
    for (int i = 0; i < 60; ++i) {
      const double x = double(rng.integer(0, 16)), y = double(rng.integer(0, 16));
      const int kind = static_cast<int>(rng.integer(0, 2));  // a point, a vertical segment, a horizontal segment
      rects.push_back({x, y, kind == 2 ? std::min(16.0, x + double(rng.integer(1, 4))) : x, kind == 1 ? std::min(16.0, y + double(rng.integer(1, 4))) : y});
    }
    const Scene_2<double> s(rects, Rectangle_2<double>{0, 0, 16, 16});
    out.push_back({"zero_size", "points and segments (rectangles of zero width or height) met at their ends, along them and through them",
                   s, generate_grid_rays(16, 600, seed + 1)});
  }
  {
    const Scene_2<double> g = generate_grid_scene(50, 12, seed + 2);
    out.push_back({"feature_origins", "origins on corners, sides and side extensions of the rectangles, small integer directions", g,
                   internal::feature_origin_rays(g, 600, seed + 3)});
  }
  if (real_layout) {
    // A window of the placed layout: rows of abutting standard cells, rays aimed exactly at cell corners.
    const Rectangle_2<double>& b = real_layout->box();
    const double cx = 0.5 * (b.xmin + b.xmax), cy = 0.5 * (b.ymin + b.ymax), w = 0.06 * (b.xmax - b.xmin), h = 0.06 * (b.ymax - b.ymin);
    std::vector<Rectangle_2<double>> window;
    for (const auto& r : real_layout->rectangles())
      if (r.xmin >= cx - w && r.xmax <= cx + w && r.ymin >= cy - h && r.ymax <= cy + h) window.push_back(r);
    if (!window.empty()) {
      const Scene_2<double> s(window);
      out.push_back({"abutting_rows", "a window of the placed ASAP7 layout: rows of abutting cells, rays aimed exactly at their corners, "
                                      "axis-parallel and in integer directions",
                     s, generate_corner_rays(s, 24, seed + 4)});
    }
  }
  return out;
}

}  // namespace staircast

#endif
