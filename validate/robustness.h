// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The robustness suite (docs/robustness.md): named cases of rays that sit on the knife's edge of a decision,
// each evaluated under a kernel and compared with the exact oracle (TR2 under Simple_cartesian<Exact_rational>).
//   ulp_grid           origins on a 256 x 256 grid of 1-ulp steps, aimed at the shared corner of two abutting
//                      rectangles (after Kettner et al., "Classroom examples of robustness problems")
//   ulp_turn           a direction turned by single ulps through a corner: the answers must be monotone
//   side_lines         rays exactly along side lines and 1 ulp off them
//   exact_transforms   scaling by 2^k (k in [-60, 60]), translation by powers of two, mirroring, swapping x
//                      and y: the answers must not change, t must scale exactly
//   extreme_magnitudes scenes at 1e-300, 1e300 and subnormal scale: correct answers, finite numbers
#ifndef STAIRCAST_VALIDATE_ROBUSTNESS_H
#define STAIRCAST_VALIDATE_ROBUSTNESS_H

#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/kernel/number_conversions.h>
#include <staircast/trace/Brute_force_tracer_2.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/validate/generators.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace staircast {

// The kernel-independent part of an answer.
struct Robust_answer {
  Hit_kind kind = Hit_kind::miss;
  Hit_feature feature = Hit_feature::miss;
  std::size_t rect = Ray_hit_2<double>::no_rectangle;
  bool operator==(const Robust_answer& o) const { return kind == o.kind && feature == o.feature && rect == o.rect; }
  bool operator!=(const Robust_answer& o) const { return !(*this == o); }
  // A small code for maps: 0 miss, 1 exit, then 2 + 8*rect + feature.
  int code() const { return kind == Hit_kind::miss ? 0 : kind == Hit_kind::exit ? 1 : 2 + 8 * static_cast<int>(rect) + static_cast<int>(feature); }
};

template <class FT>
Robust_answer robust_answer(const Ray_hit_2<FT>& h)
{
  return {h.kind(), h.feature(), h.is_hit() ? h.rectangle() : Ray_hit_2<FT>::no_rectangle};
}

// One group of rays on one scene; `expected_t_scale` relates to the reference group in exact_transforms.
struct Robustness_group {
  Scene_2<double> scene;
  std::vector<Query_ray_2<double>> rays;
  // How the group's answers map to the reference answers (identity unless a transform renames sides).
  std::function<Robust_answer(Robust_answer)> to_reference = [](Robust_answer a) { return a; };
  double t_scale = 1;  // t of this group = t_scale * t of the reference (exact_transforms)
};

struct Robustness_case {
  std::string name;
  std::vector<Robustness_group> groups;  // exact_transforms: group 0 is the reference
  int map_width = 0, map_height = 0;     // > 0: the answers of group 0 form a map (ulp_grid)
  bool monotone_sequence = false;        // ulp_turn: the answers of group 0 must change monotonically
  bool compare_with_reference = false;   // exact_transforms: every group against group 0's oracle answers
};

namespace internal {

inline double ulps(double x, int k)
{
  for (; k > 0; --k) x = std::nextafter(x, 1e308);
  for (; k < 0; ++k) x = std::nextafter(x, -1e308);
  return x;
}

// Two abutting rectangles with a shared corner at non-dyadic coordinates: products round.
inline Scene_2<double> shared_corner_scene()
{
  return Scene_2<double>({{0.1, 0.2, 0.3, 0.7}, {0.3, 0.2, 0.5, 0.7}}, Rectangle_2<double>{0.0, 0.0, 1.0, 1.0});
}

}  // namespace internal

inline std::vector<Robustness_case> robustness_cases()
{
  std::vector<Robustness_case> cases;
  {
    Robustness_case c{"ulp_grid", {}, 256, 256, false, false};
    Robustness_group g{internal::shared_corner_scene(), {}};
    const double px = 0.17, py = 0.93, dx = 0.3 - px, dy = 0.7 - py;  // aimed at the corner (0.3, 0.7)
    for (int j = 0; j < 256; ++j)
      for (int i = 0; i < 256; ++i) g.rays.emplace_back(internal::ulps(px, i - 128), internal::ulps(py, 128 - j), dx, dy);
    c.groups.push_back(std::move(g));
    cases.push_back(std::move(c));
  }
  {
    Robustness_case c{"ulp_turn", {}, 0, 0, true, false};
    Robustness_group g{internal::shared_corner_scene(), {}};
    const double px = 0.17, py = 0.93, dx = 0.3 - px, dy = 0.7 - py;
    for (int k = -2000; k <= 2000; ++k) g.rays.emplace_back(px, py, dx, internal::ulps(dy, k));
    c.groups.push_back(std::move(g));
    cases.push_back(std::move(c));
  }
  {
    Robustness_case c{"side_lines", {}, 0, 0, false, false};
    // Rows of abutting cells at decimal coordinates (0.1 steps): rays along every row and column line, and
    // one ulp above, below, left and right of it, in both directions, plus diagonals through the corners.
    std::vector<Rectangle_2<double>> cells;
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 5; ++k) cells.push_back({0.1 * (k + 1), 0.1 * (r + 1), 0.1 * (k + 2), 0.1 * (r + 2)});
    Robustness_group g{Scene_2<double>(cells, Rectangle_2<double>{0.0, 0.0, 1.0, 1.0}), {}};
    for (const auto& cell : cells)
      for (int off = -1; off <= 1; ++off) {
        const double y = internal::ulps(cell.ymax, off), x = internal::ulps(cell.xmin, off);
        g.rays.emplace_back(0.0, y, 1.0, 0.0);
        g.rays.emplace_back(1.0, y, -1.0, 0.0);
        g.rays.emplace_back(x, 1.0, 0.0, -1.0);
        g.rays.emplace_back(x, 0.0, 0.0, 1.0);
        g.rays.emplace_back(internal::ulps(cell.xmin - 0.05, off), cell.ymax + 0.05, 0.05, -0.05);  // through (xmin, ymax)
        g.rays.emplace_back(cell.xmax + 0.07, internal::ulps(cell.ymin - 0.07, off), -0.07, 0.07);   // through (xmax, ymin)
      }
    c.groups.push_back(std::move(g));
    cases.push_back(std::move(c));
  }
  {
    Robustness_case c{"exact_transforms", {}, 0, 0, false, true};
    // An integer grid scene and rays through its corners; every transform below is exact in doubles.
    const Scene_2<double> base = generate_grid_scene(40, 16, 77);
    const auto rays = generate_grid_rays(16, 300, 78);
    c.groups.push_back(Robustness_group{base, rays});
    const auto transformed = [&](auto point, auto dir, double t_scale, std::function<Robust_answer(Robust_answer)> rename) {
      std::vector<Rectangle_2<double>> rects;
      const auto map_rect = [&](const Rectangle_2<double>& r) {
        const auto a = point(r.xmin, r.ymin), b = point(r.xmax, r.ymax);
        return Rectangle_2<double>{std::min(a.first, b.first), std::min(a.second, b.second), std::max(a.first, b.first),
                                   std::max(a.second, b.second)};
      };
      for (const auto& r : base.rectangles()) rects.push_back(map_rect(r));
      Robustness_group g{Scene_2<double>(rects, map_rect(base.box())), {}, rename, t_scale};
      for (const auto& r : rays) {
        const auto o = point(r.ox, r.oy);
        const auto d = dir(r.dx, r.dy);
        g.rays.emplace_back(o.first, o.second, d.first, d.second);
      }
      c.groups.push_back(std::move(g));
    };
    const auto same = [](Robust_answer a) { return a; };
    for (int k = -60; k <= 60; ++k) {
      const double s = std::ldexp(1.0, k);
      transformed([s](double x, double y) { return std::make_pair(x * s, y * s); },
                  [](double x, double y) { return std::make_pair(x, y); }, s, same);
    }
    for (int j = -8; j <= 30; j += 2) {
      const double shift = std::ldexp(1.0, j);
      transformed([shift](double x, double y) { return std::make_pair(x + shift, y - shift); },
                  [](double x, double y) { return std::make_pair(x, y); }, 1, same);
    }
    const auto mirror_names = [](Robust_answer a) {  // x -> -x renames left and right
      if (a.feature == Hit_feature::left) a.feature = Hit_feature::right;
      else if (a.feature == Hit_feature::right) a.feature = Hit_feature::left;
      return a;
    };
    transformed([](double x, double y) { return std::make_pair(-x, y); }, [](double x, double y) { return std::make_pair(-x, y); }, 1,
                mirror_names);
    const auto swap_names = [](Robust_answer a) {  // (x, y) -> (y, x): left <-> bottom, right <-> top
      const Hit_feature f = a.feature;
      if (f == Hit_feature::left) a.feature = Hit_feature::bottom;
      else if (f == Hit_feature::bottom) a.feature = Hit_feature::left;
      else if (f == Hit_feature::right) a.feature = Hit_feature::top;
      else if (f == Hit_feature::top) a.feature = Hit_feature::right;
      return a;
    };
    transformed([](double x, double y) { return std::make_pair(y, x); }, [](double x, double y) { return std::make_pair(y, x); }, 1,
                swap_names);
    cases.push_back(std::move(c));
  }
  {
    Robustness_case c{"extreme_magnitudes", {}, 0, 0, false, false};
    for (int e : {-1070, -997, 997, 1000}) {  // subnormal coordinates, about 1e-300, about 1e300, 2^1000
      const double s = std::ldexp(1.0, e);
      const Scene_2<double> base = generate_grid_scene(30, 12, 91);
      std::vector<Rectangle_2<double>> rects;
      for (const auto& r : base.rectangles()) rects.push_back({r.xmin * s, r.ymin * s, r.xmax * s, r.ymax * s});
      Robustness_group g{Scene_2<double>(rects, Rectangle_2<double>{0, 0, 12 * s, 12 * s}), {}};
      for (const auto& r : generate_grid_rays(12, 200, 92)) g.rays.emplace_back(r.ox * s, r.oy * s, r.dx, r.dy);
      // Rays with decimal directions, so that products round and underflow.
      Random_source rng(93);
      for (int k = 0; k < 200; ++k)
        g.rays.emplace_back(rng.uniform() * 12 * s, rng.uniform() * 12 * s, rng.uniform() - 0.5, rng.uniform() - 0.5);
      c.groups.push_back(std::move(g));
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

// What one kernel did on one case.
struct Robustness_outcome {
  std::size_t rays = 0;
  std::size_t wrong = 0;          // answers that differ from the exact oracle (or, transformed, from the reference)
  std::size_t non_finite = 0;     // NaN or infinite t or point
  std::size_t outside_box = 0;    // a point outside the scene box
  std::size_t t_not_scaled = 0;   // exact_transforms: t != t_scale * reference t (exact-construction kernels)
  std::size_t non_monotone = 0;   // ulp_turn: returns to an answer left earlier
  std::vector<int> map;           // ulp_grid: answer codes of group 0
};

// The exact oracle's answers (TR2 under the exact kernel), and its exact t, per group.
struct Robustness_oracle {
  std::vector<std::vector<Robust_answer>> answers;
  std::vector<std::vector<CGAL::Exact_rational>> t;
};

inline Robustness_oracle robustness_oracle(const Robustness_case& c)
{
  using Traits = Ray_shooting_traits_2<Kernel_exact>;
  using FT = Kernel_exact::FT;
  Robustness_oracle o;
  for (const auto& g : c.groups) {
    const Brute_force_tracer_2<Traits> tr2(convert_scene<FT>(g.scene));
    o.answers.emplace_back();
    o.t.emplace_back();
    for (const auto& r : g.rays) {
      const auto h = tr2.first_hit(Query_ray_2<FT>(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy)));
      o.answers.back().push_back(robust_answer(h));
      o.t.back().push_back(h.is_miss() ? FT(0) : h.t());
    }
  }
  return o;
}

// TR1 under kernel K on every ray of the case.
template <class K>
Robustness_outcome run_robustness_case(const Robustness_case& c, const Robustness_oracle& oracle)
{
  using Traits = Ray_shooting_traits_2<K>;
  using FT = typename K::FT;
  Robustness_outcome out;
  std::vector<Robust_answer> reference;
  std::vector<FT> reference_t;
  for (std::size_t gi = 0; gi < c.groups.size(); ++gi) {
    const Robustness_group& g = c.groups[gi];
    const Scene_2<FT> scene = convert_scene<FT>(g.scene);
    const Staircase_tracer_2<Traits> tr1(scene);
    std::vector<Robust_answer> run_answers;
    for (std::size_t i = 0; i < g.rays.size(); ++i) {
      const auto& r = g.rays[i];
      const auto h = tr1.first_hit(Query_ray_2<FT>(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy)));
      const Robust_answer a = robust_answer(h);
      run_answers.push_back(a);
      ++out.rays;
      const Robust_answer expected = c.compare_with_reference ? oracle.answers[0][i] : oracle.answers[gi][i];
      if (g.to_reference(a) != expected) ++out.wrong;
      if (!h.is_miss()) {
        const double t = nearest_double(h.t()), x = nearest_double(h.x()), y = nearest_double(h.y());
        if (!std::isfinite(t) || !std::isfinite(x) || !std::isfinite(y)) ++out.non_finite;
        else if (!g.scene.box().contains(x, y)) ++out.outside_box;
        if (c.compare_with_reference && Traits::has_exact_constructions &&
            CGAL::Exact_rational(internal::exact_value(h.t())) != oracle.t[0][i] * CGAL::Exact_rational(g.t_scale))
          ++out.t_not_scaled;
      }
    }
    if (gi == 0 && c.map_width > 0)
      for (const auto& a : run_answers) out.map.push_back(a.code());
    if (gi == 0 && c.monotone_sequence) {
      // The answers, with runs merged, must not repeat an answer that was left before.
      std::vector<Robust_answer> runs;
      for (const auto& a : run_answers)
        if (runs.empty() || runs.back() != a) runs.push_back(a);
      for (std::size_t i = 0; i < runs.size(); ++i)
        for (std::size_t j = 0; j + 1 < i; ++j)
          if (runs[j] == runs[i]) {
            ++out.non_monotone;
            break;
          }
    }
  }
  return out;
}

// The whole suite under kernel K: any CGAL kernel that Ray_shooting_traits_2<K> can be made of, a user's own
// kernel or number type included (docs/robustness.md). Every case against the exact oracle; under a kernel
// with exact predicates every count but `rays` must be 0 (ulp_turn's non_monotone included), which
// robustness_suite_passed says.
template <class K>
std::vector<std::pair<std::string, Robustness_outcome>> run_robustness_suite()
{
  std::vector<std::pair<std::string, Robustness_outcome>> out;
  for (const Robustness_case& c : robustness_cases()) out.emplace_back(c.name, run_robustness_case<K>(c, robustness_oracle(c)));
  return out;
}
inline bool robustness_suite_passed(const std::vector<std::pair<std::string, Robustness_outcome>>& outcomes)
{
  for (const auto& [name, r] : outcomes)
    if (r.rays == 0 || r.wrong || r.non_finite || r.outside_box || r.t_not_scaled || r.non_monotone) return false;
  return true;
}

}  // namespace staircast

#endif
