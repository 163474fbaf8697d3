// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// What the interface in CGAL's types costs: ns per query of Ray_shooting_2::first_intersection(K::Ray_2)
// against Staircase_tracer_2::first_hit on the same rays, given two ways: as Query_ray_2 made once before
// timing ("prebuilt"), and made in the loop from the K::Ray_2's points with the K::Point_2 of the hit made
// from its numbers ("from points": what a tool holding K::Ray_2 pays to call the tracer itself). On the
// paper's scenes, rays in all quadrants; the three are timed in alternation, repetition after repetition,
// in one process; medians and the medians of the per-pass ratios. Then segments: do_intersect(K::Segment_2)
// (the method's any_hit up to the target) against first_intersection(K::Segment_2) on the default method,
// 20,000 segments of length L from random points in random directions, timed the same way; then every
// rectangle such segments meet on the dense scenes (number_of_intersected_primitives) on the default method,
// the grid and TR1.
//
//   bench_facade [--max-n N] [--reps R] [--segment-length L]
#include <staircast/Ray_shooting_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/trace/Uniform_grid_tracer_2.h>
#include <staircast/validate/generators.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <vector>

using namespace staircast;

namespace {

std::size_t sink = 0;

template <class F>
double ns_per_query(std::size_t count, F f)
{
  const auto a = std::chrono::steady_clock::now();
  f();
  const auto b = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(b - a).count() / static_cast<double>(count);
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <class K>
void run(const char* name, const Scene_2<double>& scene, const std::vector<std::pair<double, double>>& points, int reps)
{
  using P = typename K::Point_2;
  std::vector<typename K::Iso_rectangle_2> boxes;
  for (const auto& r : scene.rectangles()) boxes.emplace_back(P(r.xmin, r.ymin), P(r.xmax, r.ymax));
  const Ray_shooting_2<K, std::size_t, Staircase_tracer_2<Ray_shooting_traits_2<K>>> shooter(boxes.begin(), boxes.end());
  shooter.build();
  std::vector<typename K::Ray_2> rays;
  std::vector<Query_ray_2<typename K::FT>> queries;
  for (std::size_t i = 0; i + 1 < points.size(); i += 2) {
    const P p(points[i].first, points[i].second), q(points[i + 1].first, points[i + 1].second);
    rays.emplace_back(p, q);
    queries.push_back(Query_ray_2<typename K::FT>::through(p.x(), p.y(), q.x(), q.y()));
  }
  const auto& tracer = shooter.tracer();
  const auto direct = [&] {
    for (const auto& q : queries) sink += tracer.first_hit(q).is_hit();
  };
  const auto from_points = [&] {
    for (const auto& r : rays) {
      const P p = r.source(), q = r.second_point();
      const auto h = tracer.first_hit(Query_ray_2<typename K::FT>::through(p.x(), p.y(), q.x(), q.y()));
      if (h.is_hit()) sink += P(h.x(), h.y()) == p;
    }
  };
  const auto facade = [&] {
    for (const auto& r : rays) sink += shooter.first_intersection(r).has_value();
  };
  direct();
  from_points();
  facade();
  std::vector<double> a, b, c, over_a, over_b;
  for (int r = 0; r < reps; ++r) {
    a.push_back(ns_per_query(queries.size(), direct));
    b.push_back(ns_per_query(rays.size(), from_points));
    c.push_back(ns_per_query(rays.size(), facade));
    over_a.push_back(c.back() / a.back());
    over_b.push_back(c.back() / b.back());
  }
  std::cout << std::left << std::setw(8) << name << std::right << std::setw(9) << scene.size() << std::fixed << std::setprecision(0)
            << std::setw(11) << median(a) << std::setw(13) << median(b) << std::setw(10) << median(c) << std::setprecision(3)
            << std::setw(16) << median(over_a) << std::setw(18) << median(over_b) << '\n';
}

template <class K>
std::vector<typename K::Iso_rectangle_2> kernel_boxes(const Scene_2<double>& scene)
{
  using P = typename K::Point_2;
  std::vector<typename K::Iso_rectangle_2> boxes;
  for (const auto& r : scene.rectangles()) boxes.emplace_back(P(r.xmin, r.ymin), P(r.xmax, r.ymax));
  return boxes;
}

// 20,000 segments of the given length from random points of the unit square in random directions.
template <class K>
std::vector<typename K::Segment_2> random_segments(double length)
{
  using P = typename K::Point_2;
  Random_source rng(9);
  std::vector<typename K::Segment_2> segments;
  for (int i = 0; i < 20000; ++i) {
    const double x = rng.uniform(), y = rng.uniform(), angle = 6.283185307179586 * rng.uniform();
    segments.emplace_back(P(x, y), P(x + length * std::cos(angle), y + length * std::sin(angle)));
  }
  return segments;
}

template <class K>
void run_segments(const char* name, const Scene_2<double>& scene, double length, int reps)
{
  const auto boxes = kernel_boxes<K>(scene);
  const Ray_shooting_2<K> shooter(boxes.begin(), boxes.end());
  const auto segments = random_segments<K>(length);
  std::size_t met_first = 0, met_any = 0;
  const auto first = [&] {
    met_first = 0;
    for (const auto& g : segments) met_first += shooter.first_intersection(g).has_value();
  };
  const auto any = [&] {
    met_any = 0;
    for (const auto& g : segments) met_any += shooter.do_intersect(g);
  };
  first();
  any();
  std::vector<double> a, b, ratio;
  for (int r = 0; r < reps; ++r) {
    a.push_back(ns_per_query(segments.size(), first));
    b.push_back(ns_per_query(segments.size(), any));
    ratio.push_back(b.back() / a.back());
  }
  std::cout << std::left << std::setw(8) << name << std::right << std::setw(9) << scene.size() << std::setw(8) << shooter.tracer().method()
            << std::fixed << std::setprecision(0) << std::setw(20) << median(a) << std::setw(14) << median(b) << std::setprecision(3)
            << std::setw(10) << median(ratio) << std::setw(8) << met_any << (met_any == met_first ? "" : "  (answers differ)") << '\n';
}

// number_of_intersected_primitives(K::Segment_2) on the default method, on the grid and on TR1, against
// first_intersection on the default method; mean k, the rectangles a segment meets.
template <class K>
void run_all(const char* name, const Scene_2<double>& scene, double length, int reps)
{
  using Traits = Ray_shooting_traits_2<K>;
  const auto boxes = kernel_boxes<K>(scene);
  const Ray_shooting_2<K> shooter(boxes.begin(), boxes.end());
  const Ray_shooting_2<K, std::size_t, Uniform_grid_tracer_2<Traits>> grid(boxes.begin(), boxes.end());
  const Ray_shooting_2<K, std::size_t, Staircase_tracer_2<Traits>> tr1(boxes.begin(), boxes.end());
  tr1.build();
  const auto segments = random_segments<K>(length);
  std::size_t met[3] = {0, 0, 0};
  const auto first = [&] {
    for (const auto& g : segments) sink += shooter.first_intersection(g).has_value();
  };
  const auto count = [&](const auto& s, std::size_t& total) {
    return [&] {
      total = 0;
      for (const auto& g : segments) total += s.number_of_intersected_primitives(g);
    };
  };
  const auto by_default = count(shooter, met[0]), by_grid = count(grid, met[1]), by_tr1 = count(tr1, met[2]);
  std::vector<double> base, ns[3], ratio[3];
  for (int r = 0; r < reps; ++r) {
    base.push_back(ns_per_query(segments.size(), first));
    ns[0].push_back(ns_per_query(segments.size(), by_default));
    ns[1].push_back(ns_per_query(segments.size(), by_grid));
    ns[2].push_back(ns_per_query(segments.size(), by_tr1));
    for (int k = 0; k < 3; ++k) ratio[k].push_back(ns[k].back() / base.back());
  }
  std::cout << std::left << std::setw(8) << name << std::right << std::setw(9) << scene.size() << std::setw(8) << shooter.tracer().method()
            << std::fixed << std::setprecision(0) << std::setw(8) << median(base);
  for (int k = 0; k < 3; ++k) std::cout << std::setw(10) << median(ns[k]) << std::setprecision(2) << std::setw(7) << median(ratio[k]) << std::setprecision(0);
  std::cout << std::setprecision(2) << std::setw(8) << double(met[0]) / double(segments.size())
            << (met[0] == met[1] && met[1] == met[2] ? "" : "  (answers differ)") << '\n';
}

}  // namespace

int main(int argc, char** argv)
{
  std::size_t max_n = 1000000;
  int reps = 11;
  double segment_length = 0.1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--max-n")) max_n = std::strtoull(argv[i + 1], nullptr, 10);
    if (!std::strcmp(argv[i], "--reps")) reps = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--segment-length")) segment_length = std::strtod(argv[i + 1], nullptr);
  }
  std::cout << "Ray_shooting_2::first_intersection(K::Ray_2) against Staircase_tracer_2::first_hit(Query_ray_2), the same\n"
            << "20000 rays (two random points of the box each, all quadrants); ns per query, median of " << reps
            << " alternating passes.\nprebuilt: queries made before timing; from points: made in the loop from the K::Ray_2, the\n"
            << "hit's K::Point_2 made too; ratios: medians of the per-pass ratios\n\n";
  std::cout << std::left << std::setw(8) << "kernel" << std::right << std::setw(9) << "n" << std::setw(11) << "prebuilt" << std::setw(13)
            << "from points" << std::setw(10) << "facade" << std::setw(16) << "facade/prebuilt" << std::setw(18) << "facade/from pts" << '\n';
  for (std::size_t n = 1000; n <= max_n; n *= 10) {
    const Scene_2<double> scene = generate_paper_scene(n, 1);
    Random_source rng(5);
    std::vector<std::pair<double, double>> points;
    for (int i = 0; i < 40000; ++i) points.emplace_back(rng.uniform(), rng.uniform());
    run<Kernel_epick>("epick", scene, points, reps);
    run<Kernel_epeck>("epeck", scene, points, reps);
  }
  std::cout << "\nSegments of length " << segment_length << " on the default method: do_intersect (any_hit up to the target) against\n"
            << "first_intersection(...).has_value(); ns per query, medians; met: segments that meet a rectangle\n\n";
  std::cout << std::left << std::setw(8) << "kernel" << std::right << std::setw(9) << "n" << std::setw(8) << "method" << std::setw(20)
            << "first_intersection" << std::setw(14) << "do_intersect" << std::setw(10) << "ratio" << std::setw(8) << "met" << '\n';
  for (std::size_t n = 1000; n <= max_n; n *= 10) {
    const Scene_2<double> scene = generate_paper_scene(n, 1);
    run_segments<Kernel_epick>("epick", scene, segment_length, reps);
    run_segments<Kernel_epeck>("epeck", scene, segment_length, reps);
  }
  std::cout << "\nAll rectangles segments of the same kind meet, on the dense scenes (sides 0.5 sqrt(n) times the paper's):\n"
            << "number_of_intersected_primitives on the default method, the grid and TR1, against first_intersection on the\n"
            << "default method (first); ns per query, medians, and the medians of the per-pass ratios to first; k: rectangles\n"
            << "met per segment\n\n";
  std::cout << std::left << std::setw(8) << "kernel" << std::right << std::setw(9) << "n" << std::setw(8) << "method" << std::setw(8) << "first"
            << std::setw(10) << "default" << std::setw(7) << "/first" << std::setw(10) << "grid" << std::setw(7) << "/first" << std::setw(10)
            << "tr1" << std::setw(7) << "/first" << std::setw(8) << "k" << '\n';
  for (std::size_t n = 1000; n <= std::min<std::size_t>(max_n, 100000); n *= 10) {
    const Scene_2<double> scene = generate_dense_scene(n, 1);
    run_all<Kernel_epick>("epick", scene, segment_length, reps);
    run_all<Kernel_epeck>("epeck", scene, segment_length, reps);
  }
  return sink == 42 ? 1 : 0;
}
