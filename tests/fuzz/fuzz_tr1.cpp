// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Differential fuzz target (libFuzzer): bytes -> small scenes and rays built from tables of numbers full of
// ties (0, 1, 0.1, 0.3, 1/3 rounded, subnormals, huge values, their negatives), checked against TR2 under the
// exact kernel (Simple_cartesian<Exact_rational>), in both modes:
//   - the answer (kind, rectangle, feature) of TR1 under epick (default options; every memory scheme forced
//     on; the paper's Mf-piece narrowing), epeck and exact, of TR2 and TR3 under epick, of TR1's
//     trace_batch with interleaved walks, and of the exact grid under epick (about 1 and 16 cells per
//     rectangle; with local partitions in every cell of two rectangles or more), epeck and exact, and of the
//     bounding-box hierarchy under epick and epeck;
//   - t and the hit point: equal to the oracle's under epeck and exact, within a few ulps under epick;
//   - any_hit (TR1, the grid, the hierarchy) at the oracle's t and below it, under epick and epeck;
//   - every hit in order along the ray (internal::hits_in_order: the hierarchy's and the grids' own, TR1's
//     one query collecting what it passes over), on the whole ray and up to t = 1, against the exact TR2
//     asked of each rectangle alone;
//   - under the rounded double kernel, only sanity: no NaN, t >= 0, the point in the box;
//   - the rectangles containing the rays' origins and their first hits' points where those are doubles
//     (for_each_containing of every method and kernel, the double kernel's too: comparisons only).
// The input format: byte 0 gives the number of rectangles, then four numbers per rectangle and six for the
// ray (table indices). Bytes after that extend the case without changing it: a second scene with more
// rectangles and rays from a table with negatives, and an explicit box.
//   clang++-14 -fsanitize=fuzzer,address,undefined ... ; ./fuzz_tr1 -max_total_time=60 tests/fuzz/corpus
#include "fuzz_hooks.h"

#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/kernel/number_conversions.h>
#include <staircast/trace/Brute_force_tracer_2.h>
#include <staircast/trace/Sorted_list_tracer_2.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/trace/Bvh_tracer_2.h>
#include <staircast/trace/Uniform_grid_tracer_2.h>
#include <staircast/trace/internal/Hits_in_order.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <vector>

using namespace staircast;


namespace {

using Q = CGAL::Exact_rational;
using Exact = Ray_shooting_traits_2<Kernel_exact>;

void print_input(const Scene_2<double>& scene, const std::vector<Query_ray_2<double>>& rays)
{
  const auto& b = scene.box();
  std::fprintf(stderr, "  box %a %a %a %a\n", b.xmin, b.ymin, b.xmax, b.ymax);
  for (const auto& r : scene.rectangles()) std::fprintf(stderr, "  rect %a %a %a %a\n", r.xmin, r.ymin, r.xmax, r.ymax);
  for (const auto& r : rays) std::fprintf(stderr, "  ray %a %a %a %a\n", r.ox, r.oy, r.dx, r.dy);
}

const double table[32] = {0, 1, 2, 3, 0.1, 0.3, 0.7, 1.0 / 3, 2.0 / 3, -1, -0.1, 0.5, 0.25, 4, 5, 7,
                          1e-300, 3e-300, 0x1p-1074, 0x1p-1070, 1e300, 3e300, 0.2, 0.6, 0.9, 1.5, 2.5, 6, 1e-8, 1 + 1e-15, -2, 8};
// The extension's numbers: the table above and the negatives of its extremes, more values one ulp apart.
const double wide_table[48] = {0, 1, 2, 3, 0.1, 0.3, 0.7, 1.0 / 3, 2.0 / 3, -1, -0.1, 0.5, 0.25, 4, 5, 7,
                               1e-300, 3e-300, 0x1p-1074, 0x1p-1070, 1e300, 3e300, 0.2, 0.6, 0.9, 1.5, 2.5, 6, 1e-8, 1 + 1e-15, -2, 8,
                               -1e-300, -3e-300, -0x1p-1074, -0x1p-1070, -1e300, -3e300, -1e-8, -0.3, -1.0 / 3, -7,
                               1 - 0x1p-53, 1 + 0x1p-52, 0x1.fffffffffffffp1023, -0x1.fffffffffffffp1023, 0x1p-1022, -0x1p-1022};

struct Reader {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  bool more() const { return at < size; }
  std::uint8_t byte() { return at < size ? data[at++] : 0; }
  double number() { return table[byte() % 32]; }
  double wide_number() { return wide_table[byte() % 48]; }
};

template <class FT>
Query_ray_2<FT> convert(const Query_ray_2<double>& r)
{
  return Query_ray_2<FT>(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy));
}

// A rectangle from four numbers read in order (sorted per axis).
template <class Number>
Rectangle_2<double> read_rectangle(Number number)
{
  double x0 = number();
  double x1 = number();
  double y0 = number();
  double y1 = number();
  if (x1 < x0) std::swap(x0, x1);
  if (y1 < y0) std::swap(y0, y1);
  return {x0, y0, x1, y1};
}

// A ray from six numbers read in order: the origin, then the direction as two differences.
template <class Number>
Query_ray_2<double> read_ray(Number number)
{
  const double ox = number();
  const double oy = number();
  const double ax = number();
  const double bx = number();
  const double ay = number();
  const double by = number();
  return Query_ray_2<double>(ox, oy, ax - bx, ay - by);
}

template <class Hit>
bool same_answer(const Hit& h, const Ray_hit_2<Q>& want)
{
  return h.kind() == want.kind() && h.feature() == want.feature() && (!h.is_hit() || h.rectangle() == want.rectangle());
}

// |computed - exact| within `ulps` units of the larger of |exact| and `scale`, plus `absolute` (what an
// underflow of t, whose absolute error is then half the smallest subnormal, carries into the point), or
// both beyond the double range.
bool close(double computed, const Q& exact, const Q& scale, int ulps, const Q& absolute)
{
  if (!std::isfinite(computed)) return std::isinf(computed) && CGAL::abs(exact) > Q(std::numeric_limits<double>::max());
  const Q error = CGAL::abs(Q(computed) - exact);
  const Q magnitude = CGAL::max(CGAL::abs(exact), scale);
  return error <= Q(ulps) * Q(std::ldexp(1.0, -52)) * magnitude + absolute;
}

struct Checker {
  const Scene_2<double>& scene;
  const std::vector<Query_ray_2<double>>& rays;
  bool failed = false;

  void fail(const char* what, int mode, std::size_t ray)
  {
    std::fprintf(stderr, "fuzz_tr1: %s (mode %d, ray %zu)\n", what, mode, ray);
    print_input(scene, rays);
    failed = true;
  }

  void run()
  {
    if (staircast_fuzz_verbose) print_input(scene, rays);
    const Brute_force_tracer_2<Exact> oracle(convert_scene<Q>(scene));
    // Every memory scheme of TR1 forced on (they are otherwise for structures beyond the caches), and the
    // line walked in pieces from every anchor row (column) it crosses.
    internal::Tr1_tuning ahead;
    ahead.ask_ahead_from_bytes = 0;
    ahead.look_ahead_from_bytes = 0;
    ahead.pieces_from_bytes = 0;
    ahead.piece_lines = 1;
    ahead.interleave_from = 0;
    Tracer_options paper_steps;
    paper_steps.narrowing = Narrowing::mf_pieces;
    using Epick = Ray_shooting_traits_2<Kernel_epick>;
    using Epeck = Ray_shooting_traits_2<Kernel_epeck>;
    const Staircase_tracer_2<Epick> epick(scene);
    const Staircase_tracer_2<Epick> epick_ahead(scene, Epick(), Tracer_options(), ahead);
    const Staircase_tracer_2<Epick> epick_pieces(scene, paper_steps);
    const Brute_force_tracer_2<Epick> epick_tr2(scene);
    const Sorted_list_tracer_2<Epick> epick_tr3(scene);
    const Staircase_tracer_2<Epeck> epeck(convert_scene<Kernel_epeck::FT>(scene));
    const Staircase_tracer_2<Exact> exact(convert_scene<Q>(scene));
    const Staircase_tracer_2<Ray_shooting_traits_2<Kernel_double>> plain(scene);
    const Uniform_grid_tracer_2<Epick> grid(scene), fine_grid(scene, Epick(), 16.0);
    const Uniform_grid_tracer_2<Epick> hybrid(scene, Epick(), 4.0, 2);  // TR1 in every cell listing two or more
    const Uniform_grid_tracer_2<Epeck> grid_epeck(convert_scene<Kernel_epeck::FT>(scene));
    const Uniform_grid_tracer_2<Exact> grid_exact(convert_scene<Q>(scene), Exact(), 16.0);
    const Uniform_grid_tracer_2<Ray_shooting_traits_2<Kernel_double>> grid_plain(scene, Ray_shooting_traits_2<Kernel_double>(), 16.0);
    const Bvh_tracer_2<Epick> bvh(scene);
    const Bvh_tracer_2<Epeck> bvh_epeck(convert_scene<Kernel_epeck::FT>(scene));
    const Bvh_tracer_2<Ray_shooting_traits_2<Kernel_double>> bvh_plain(scene);
    for (Origin_mode mode : {Origin_mode::closed, Origin_mode::exclude_origin}) {
      const int m = static_cast<int>(mode);
      const std::vector<Ray_hit_2<double>> batch = epick_ahead.trace_batch(rays, mode, 1);
      const std::vector<Ray_hit_2<double>> bvh_batch = bvh.trace_batch(rays, mode, 1);  // the traversals in lanes
      for (std::size_t i = 0; i < rays.size(); ++i) {
        const Query_ray_2<double>& ray = rays[i];
        const Ray_hit_2<Q> want = oracle.first_hit(convert<Q>(ray), mode);
        const Ray_hit_2<double> a = epick.first_hit(ray, mode);
        if (!same_answer(a, want)) fail("TR1 epick differs from the exact TR2", m, i);
        if (!same_answer(epick_ahead.first_hit(ray, mode), want)) fail("TR1 epick (memory schemes forced) differs", m, i);
        if (!same_answer(batch[i], want)) fail("TR1 epick trace_batch differs", m, i);
        if (!same_answer(epick_pieces.first_hit(ray, mode), want)) fail("TR1 epick by Mf pieces differs", m, i);
        if (!same_answer(epick_tr2.first_hit(ray, mode), want)) fail("TR2 epick differs", m, i);
        if (!same_answer(epick_tr3.first_hit(ray, mode), want)) fail("TR3 epick differs", m, i);
        const auto b = epeck.first_hit(convert<Kernel_epeck::FT>(ray), mode);
        if (!same_answer(b, want)) fail("TR1 epeck differs", m, i);
        const auto c = exact.first_hit(convert<Q>(ray), mode);
        if (!same_answer(c, want)) fail("TR1 exact differs", m, i);
        if (!same_answer(grid.first_hit(ray, mode), want)) fail("grid epick differs", m, i);
        if (!same_answer(fine_grid.first_hit(ray, mode), want)) fail("fine grid epick differs", m, i);
        if (!same_answer(hybrid.first_hit(ray, mode), want)) fail("hybrid grid epick differs", m, i);
        if (!same_answer(bvh.first_hit(ray, mode), want)) fail("bvh epick differs", m, i);
        if (!same_answer(bvh_batch[i], want)) fail("bvh epick trace_batch differs", m, i);
        if (!same_answer(bvh_epeck.first_hit(convert<Kernel_epeck::FT>(ray), mode), want)) fail("bvh epeck differs", m, i);
        const auto g = grid_epeck.first_hit(convert<Kernel_epeck::FT>(ray), mode);
        if (!same_answer(g, want)) fail("grid epeck differs", m, i);
        const auto ge = grid_exact.first_hit(convert<Q>(ray), mode);
        if (!same_answer(ge, want)) fail("fine grid exact differs", m, i);
        if (!want.is_miss() && (ge.t() != want.t() || ge.x() != want.x() || ge.y() != want.y())) fail("grid exact: t or the point differs", m, i);
        if (!want.is_miss()) {
          // Exact constructions: the oracle's t and point exactly; epick: rounded once or twice.
          if (c.t() != want.t() || c.x() != want.x() || c.y() != want.y()) fail("TR1 exact: t or the point differs", m, i);
          if (Q(CGAL::exact(b.t())) != want.t() || Q(CGAL::exact(b.x())) != want.x() || Q(CGAL::exact(b.y())) != want.y())
            fail("TR1 epeck: t or the point differs", m, i);
          const Q scale_x = CGAL::abs(Q(ray.ox)) + CGAL::abs(want.t() * Q(ray.dx));
          const Q scale_y = CGAL::abs(Q(ray.oy)) + CGAL::abs(want.t() * Q(ray.dy));
          const Q tiny(std::numeric_limits<double>::denorm_min());
          const Q t_error = Q(4) * tiny;  // t's absolute error below the normal range
          if (same_answer(a, want) &&
              (!close(a.t(), want.t(), Q(0), 4, t_error) || !close(a.x(), want.x(), scale_x, 8, t_error * (CGAL::abs(Q(ray.dx)) + 1)) ||
               !close(a.y(), want.y(), scale_y, 8, t_error * (CGAL::abs(Q(ray.dy)) + 1))))
            fail("TR1 epick: t or the point is not within a few ulps", m, i);
          // any_hit up to the first hit's t is true, below it false (when t > 0 and below is a double).
          if (want.is_hit()) {
            const double t_up = std::nextafter(nearest_double(want.t()), std::numeric_limits<double>::infinity());
            if (std::isfinite(t_up) && !epick.any_hit(ray, t_up, mode)) fail("any_hit misses the first hit", m, i);
            if (std::isfinite(t_up) && !fine_grid.any_hit(ray, t_up, mode)) fail("grid any_hit misses the first hit", m, i);
            if (std::isfinite(t_up) && !bvh.any_hit(ray, t_up, mode)) fail("bvh any_hit misses the first hit", m, i);
            const double t_down = std::nextafter(nearest_double(want.t()), 0.0);
            if (want.t() > Q(0) && Q(t_down) < want.t() && t_down >= 0 && epick.any_hit(ray, t_down, mode))
              fail("any_hit finds a hit before the first", m, i);
            if (want.t() > Q(0) && Q(t_down) < want.t() && t_down >= 0 && fine_grid.any_hit(ray, t_down, mode))
              fail("grid any_hit finds a hit before the first", m, i);
            if (want.t() > Q(0) && Q(t_down) < want.t() && t_down >= 0 && bvh.any_hit(ray, t_down, mode))
              fail("bvh any_hit finds a hit before the first", m, i);
            // Under epeck with bounds of any number: the first hit's t exactly, and a hair below it.
            const Query_ray_2<Kernel_epeck::FT> lazy_ray = convert<Kernel_epeck::FT>(ray);
            const Kernel_epeck::FT at(want.t());
            if (!epeck.any_hit(lazy_ray, at, mode) || !grid_epeck.any_hit(lazy_ray, at, mode) || !bvh_epeck.any_hit(lazy_ray, at, mode))
              fail("epeck any_hit misses the first hit at its exact t", m, i);
            if (want.t() > Q(0)) {
              const Kernel_epeck::FT below(Q(want.t() - want.t() / Q(1099511627776.0)));  // t (1 - 2^-40)
              if (epeck.any_hit(lazy_ray, below, mode) || grid_epeck.any_hit(lazy_ray, below, mode) || bvh_epeck.any_hit(lazy_ray, below, mode))
                fail("epeck any_hit finds a hit before the first", m, i);
            }
          }
        }
        // Every hit in order along the ray, on the whole ray and up to t = 1: the hierarchy's and the grids'
        // single traversals (with local partitions too) and TR1's collecting query equal the exact TR2 asked
        // of each rectangle alone.
        for (const bool up_to_one : {false, true}) {
          const Q one_q(1);
          const double one = 1;
          const Kernel_epeck::FT one_lazy(1);
          // The oracle: the exact TR2 asked of each rectangle alone (all others skipped), by exact t, ties by index.
          std::vector<Ray_hit_2<Q>> want_all;
          for (std::size_t k = 0; k < scene.size(); ++k) {
            Ray_hit_2<Q> h = oracle.first_hit(convert<Q>(ray), mode, [k](std::size_t j) { return j != k; });
            if (h.is_hit() && (!up_to_one || h.t() <= one_q)) want_all.push_back(std::move(h));
          }
          std::stable_sort(want_all.begin(), want_all.end(), [](const auto& a, const auto& b) { return a.t() < b.t(); });
          const auto same_list = [&](const auto& got) {
            if (got.size() != want_all.size()) return false;
            for (std::size_t k = 0; k < got.size(); ++k)
              if (!same_answer(got[k], want_all[k])) return false;
            return true;
          };
          const double* t_max = up_to_one ? &one : nullptr;
          if (!same_list(internal::hits_in_order(bvh, ray, t_max, mode, internal::No_skip()))) fail("bvh epick: the hits in order differ", m, i);
          if (!same_list(internal::hits_in_order(bvh_epeck, convert<Kernel_epeck::FT>(ray), up_to_one ? &one_lazy : nullptr, mode, internal::No_skip())))
            fail("bvh epeck: the hits in order differ", m, i);
          if (!same_list(internal::hits_in_order(epick, ray, t_max, mode, internal::No_skip()))) fail("TR1 epick: the hits in order differ", m, i);
          if (!same_list(internal::hits_in_order(grid, ray, t_max, mode, internal::No_skip()))) fail("grid epick: the hits in order differ", m, i);
          if (!same_list(internal::hits_in_order(fine_grid, ray, t_max, mode, internal::No_skip()))) fail("fine grid epick: the hits in order differ", m, i);
          if (!same_list(internal::hits_in_order(hybrid, ray, t_max, mode, internal::No_skip()))) fail("hybrid grid epick: the hits in order differ", m, i);
          if (!same_list(internal::hits_in_order(grid_exact, convert<Q>(ray), up_to_one ? &one_q : nullptr, mode, internal::No_skip())))
            fail("fine grid exact: the hits in order differ", m, i);
          for (const auto& d : internal::hits_in_order(grid_plain, ray, t_max, mode, internal::No_skip()))
            if (std::isnan(d.t()) || d.t() < 0) fail("double kernel grid: a hit in order with NaN or negative t", m, i);
          for (const auto& d : internal::hits_in_order(bvh_plain, ray, t_max, mode, internal::No_skip()))
            if (std::isnan(d.t()) || d.t() < 0) fail("double kernel bvh: a hit in order with NaN or negative t", m, i);
        }
        // The double kernel may answer wrongly (a rounded side test can even pick a line almost parallel to
        // the ray, and t then overflows); but nothing may be NaN and its point must lie in the box.
        for (const auto& d : {plain.first_hit(ray, mode), grid_plain.first_hit(ray, mode), bvh_plain.first_hit(ray, mode)})
          if (!d.is_miss() && (std::isnan(d.t()) || d.t() < 0 || !std::isfinite(d.x()) || !std::isfinite(d.y()) ||
                               !scene.box().contains(d.x(), d.y())))
            fail("double kernel (TR1, the grid or the bvh): NaN, negative t or a point outside the box", m, i);
      }
    }
    // The rectangles containing a point (for_each_containing, by position): the rays' origins and their exact
    // first-hit points where those are doubles (on a side or a corner), against a scan of comparisons.
    for (std::size_t i = 0; i < rays.size(); ++i) {
      std::vector<std::pair<double, double>> points = {{rays[i].ox, rays[i].oy}};
      const Ray_hit_2<Q> want = oracle.first_hit(convert<Q>(rays[i]));
      if (want.is_hit() && Q(nearest_double(want.x())) == want.x() && Q(nearest_double(want.y())) == want.y())
        points.emplace_back(nearest_double(want.x()), nearest_double(want.y()));
      for (const auto& [x, y] : points) {
        std::vector<std::size_t> expected;
        for (std::size_t k = 0; k < scene.size(); ++k) {
          const Rectangle_2<double>& r = scene.rectangles()[k];
          if (r.xmin <= x && x <= r.xmax && r.ymin <= y && y <= r.ymax) expected.push_back(k);
        }
        const auto holding = [&](const auto& tracer, const auto& px, const auto& py) {
          std::vector<std::size_t> got;
          tracer.for_each_containing(px, py, [&](std::size_t k) { got.push_back(k); });
          std::sort(got.begin(), got.end());
          return got == expected;
        };
        const Kernel_epeck::FT lx(x), ly(y);
        if (!holding(epick, x, y) || !holding(epick_tr3, x, y) || !holding(grid, x, y) || !holding(fine_grid, x, y) || !holding(hybrid, x, y) ||
            !holding(bvh, x, y) || !holding(bvh_epeck, lx, ly) || !holding(grid_epeck, lx, ly) || !holding(grid_exact, Q(x), Q(y)) ||
            !holding(plain, x, y) || !holding(grid_plain, x, y) || !holding(bvh_plain, x, y))
          fail("for_each_containing: the rectangles holding a point differ", -1, i);
      }
    }
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  Reader in{data, size};
  const std::size_t n = 1 + in.byte() % 8;
  std::vector<Rectangle_2<double>> rects;
  for (std::size_t i = 0; i < n; ++i) rects.push_back(read_rectangle([&] { return in.number(); }));
  const Query_ray_2<double> ray = read_ray([&] { return in.number(); });
  bool failed = false;
  if (!ray.has_zero_direction()) {
    const Scene_2<double> scene(rects);
    const std::vector<Query_ray_2<double>> rays = {ray};
    Checker check{scene, rays};
    check.run();
    failed = check.failed;
  }
  // The extension: more rectangles and rays from the wide table, and an explicit box around them.
  if (in.more()) {
    const std::uint8_t flags = in.byte();
    for (std::size_t i = 0; i < flags % 4u; ++i) rects.push_back(read_rectangle([&] { return in.wide_number(); }));
    std::vector<Query_ray_2<double>> rays;
    if (!ray.has_zero_direction()) rays.push_back(ray);
    for (std::size_t i = 0; i < 1 + (flags / 4u) % 4u; ++i) {
      const Query_ray_2<double> r = read_ray([&] { return in.wide_number(); });
      if (!r.has_zero_direction() && std::isfinite(r.dx) && std::isfinite(r.dy)) rays.push_back(r);
    }
    std::optional<Rectangle_2<double>> box;
    if (flags & 16u) {
      Rectangle_2<double> b = rects.front();
      for (const auto& r : rects) b = {std::min(b.xmin, r.xmin), std::min(b.ymin, r.ymin), std::max(b.xmax, r.xmax), std::max(b.ymax, r.ymax)};
      const Rectangle_2<double> extra = read_rectangle([&] { return in.wide_number(); });
      box = Rectangle_2<double>{std::min(b.xmin, extra.xmin), std::min(b.ymin, extra.ymin), std::max(b.xmax, extra.xmax),
                                std::max(b.ymax, extra.ymax)};
    }
    if (!rays.empty()) {
      const Scene_2<double> scene(rects, box);
      Checker check{scene, rays};
      check.run();
      failed = failed || check.failed;
    }
  }
  if (failed) staircast_fuzz_failure();
  return 0;
}
