// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The probe of Auto_tracer_2's rule (docs/manual.md, "Choosing a method", step 3): two built tracers timed
// against each other on the same batches of rays spread over the scene box. It chooses between structures
// whose answers are the same; only which one is faster depends on the timing.
#ifndef STAIRCAST_TRACE_INTERNAL_METHOD_PROBE_H
#define STAIRCAST_TRACE_INTERNAL_METHOD_PROBE_H

#include <staircast/kernel/Query_ray_2.h>
#include <staircast/kernel/Ray_hit_2.h>
#include <staircast/kernel/Scene_2.h>
#include <staircast/kernel/internal/Stopwatch.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace staircast {
namespace internal {

// Set `set` of side * side rays in the paper's model: origins on a side x side lattice over the box, row by
// row (the lattice shifted within its cells from set to set by the additive recurrence of the plastic
// number, which spreads the shifts evenly), directions spread evenly around the circle (the golden-ratio
// recurrence). Deterministic.
template <class FT>
std::vector<Query_ray_2<FT>> probe_rays(const Rectangle_2<FT>& box, std::size_t set, std::size_t side)
{
  const auto fraction = [](double v) { return v - std::floor(v); };
  const double x0 = CGAL::to_double(box.xmin), y0 = CGAL::to_double(box.ymin);
  const double w = CGAL::to_double(box.xmax) - x0, h = CGAL::to_double(box.ymax) - y0;
  const double s = static_cast<double>(set + 1);
  const double shift_x = fraction(s * 0.7548776662466927), shift_y = fraction(s * 0.5698402909980532);  // 1 / p, 1 / p^2
  const double golden = 0.6180339887498949, two_pi = 6.283185307179586;
  std::vector<Query_ray_2<FT>> rays;
  rays.reserve(side * side);
  for (std::size_t j = 0; j < side; ++j)
    for (std::size_t i = 0; i < side; ++i) {
      const double k = static_cast<double>((set * side + j) * side + i + 1);
      const double angle = two_pi * fraction(k * golden);
      rays.emplace_back(FT(x0 + (static_cast<double>(i) + shift_x) / static_cast<double>(side) * w),
                        FT(y0 + (static_cast<double>(j) + shift_y) / static_cast<double>(side) * h), FT(std::cos(angle)), FT(std::sin(angle)));
    }
  return rays;
}

// Nanoseconds per ray of two tracers' batches (trace_batch on one thread, into one vector of answers that
// both reuse) on the same rays: `rounds` sets of side * side rays after one set of warm-up, the two taking
// turns to go first; the median of each.
template <class First, class Second>
std::pair<double, double> probe_batches(const First& first, const Second& second, std::size_t rounds = 3, std::size_t side = 32)
{
  using FT = typename First::FT;
  std::vector<typename First::Hit> hits;
  const auto time_batch = [&hits](const auto& tracer, const std::vector<Query_ray_2<FT>>& rays) {
    double seconds = 0;
    time_into(seconds, [&] { tracer.trace_batch(rays, hits, Origin_mode::closed, 1); });
    return seconds * 1e9 / static_cast<double>(std::max<std::size_t>(1, rays.size()));
  };
  const auto warm_up = probe_rays(first.scene().box(), 0, side);
  time_batch(first, warm_up);
  time_batch(second, warm_up);
  std::vector<double> a, b;
  for (std::size_t r = 0; r < rounds; ++r) {
    const auto rays = probe_rays(first.scene().box(), r + 1, side);
    if (r % 2 == 0) {
      a.push_back(time_batch(first, rays));
      b.push_back(time_batch(second, rays));
    } else {
      b.push_back(time_batch(second, rays));
      a.push_back(time_batch(first, rays));
    }
  }
  const auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  return {median(a), median(b)};
}

}  // namespace internal
}  // namespace staircast

#endif
