// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// `staircast report`: the paper's experiments, the formulas, what accuracy costs, and the peers, as
// Markdown with SVG figures (gnuplot) and the raw CSV beside them. Sections and workloads: docs/report.md.
#include "../commands.h"
#include "../robustness_instances.h"
#include "document.h"
#include "claims.h"
#include "judge.h"
#include "measure.h"
#include "picture.h"
#include "timing.h"
#include "../kernel_dispatch.h"
#include "../progress.h"

#include <staircast/io/optical_scene_io.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/simulate/Optical_scene_2.h>
#include <staircast/io/scene_io.h>
#include <staircast/validate/generators.h>
#include <staircast/validate/hard_cases.h>
#include <staircast/validate/naive_al1.h>
#include <staircast/validate/robustness.h>

#include <CGAL/version.h>
#include <boost/version.hpp>

#include <malloc.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <numeric>
#include <thread>


namespace staircast_app {

extern template Method_result measure_method<staircast::Kernel_double>(const std::string&, const staircast::Scene_2<double>&,
                                                                        const std::vector<staircast::Query_ray_2<double>>&, const Measure_options&);
extern template Method_result measure_method<staircast::Kernel_epick>(const std::string&, const staircast::Scene_2<double>&,
                                                                       const std::vector<staircast::Query_ray_2<double>>&, const Measure_options&);
extern template Method_result measure_method<staircast::Kernel_epeck>(const std::string&, const staircast::Scene_2<double>&,
                                                                       const std::vector<staircast::Query_ray_2<double>>&, const Measure_options&);
extern template Method_result measure_method<staircast::Kernel_exact>(const std::string&, const staircast::Scene_2<double>&,
                                                                       const std::vector<staircast::Query_ray_2<double>>&, const Measure_options&);

extern template std::pair<double, double> absorber_overhead<staircast::Kernel_epick>(const staircast::Scene_2<double>&,
                                                                                     const std::vector<staircast::Query_ray_2<double>>&, int);
extern template std::pair<double, double> batch_throughput<staircast::Kernel_epick>(const staircast::Scene_2<double>&,
                                                                                    const std::vector<staircast::Query_ray_2<double>>&, int);
extern template std::vector<std::pair<double, double>> interleaved_tr1<staircast::Kernel_epick>(const std::vector<Tr1_workload>&, int);

namespace {

using staircast::Query_ray_2;
using staircast::Scene_2;
using Rays = std::vector<Query_ray_2<double>>;


Method_result measure(const std::string& kernel, const std::string& method, const Scene_2<double>& scene, const Rays& rays,
                      const Measure_options& o)
{
  return dispatch_kernel(kernel, [&](auto k) { return measure_method<decltype(k)>(method, scene, rays, o); });
}

// How much each section measures. `quick` is CI's smoke run, the default a few minutes, `full` the run
// committed under docs/report/.
struct Level {
  std::string name;
  std::vector<std::size_t> fig5_n;
  int fig5_scenes;
  std::vector<std::size_t> fig6_n;
  int fig6_scenes;
  int arrangement_seeds;
  bool arrangement_on_asap7;
  std::vector<std::size_t> chain_n;
  int chain_seeds;
  std::vector<std::size_t> peer_n;
  int reps;
};

Level level_of(const std::string& name)
{
  if (name == "quick")
    return {name, {10, 30, 100, 300, 1000}, 2, {100, 1000, 10000}, 1, 3, false, {10, 100, 1000}, 3, {100, 1000, 10000}, 3};
  if (name == "full")
    return {name, {10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000}, 50,
            {100, 300, 1000, 3000, 10000, 30000, 100000, 300000, 1000000}, 3, 50, true,
            {10, 30, 100, 300, 1000, 3000, 10000}, 20, {100, 1000, 10000, 100000, 1000000}, 5};
  return {name, {10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000}, 5, {100, 300, 1000, 3000, 10000, 30000, 100000}, 2, 10, true,
          {10, 30, 100, 300, 1000, 3000, 10000}, 10, {100, 1000, 10000, 100000}, 5};
}

double median(std::vector<double> v)
{
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}
double mean(const std::vector<double>& v) { return v.empty() ? std::nan("") : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

// Progress on stderr, only when it is a terminal (every step shown: the report's steps are long).
struct Progress {
  void operator()(const std::string& what) { line.show(what, true); }
  Progress_line line;
};

struct Context {
  std::string dir;
  Level level;
  Progress progress;
  std::ostringstream md;
  std::vector<std::pair<std::string, Scene_2<double>>> real_scenes;
};

std::string decade_growth(double a, double b, double decades) { return num(std::pow(b / a, 1.0 / decades), 1); }

// The exponent b of the least-squares fit y = a n^b over the points (n, y) (a line through log n, log y):
// one number for "grows like n^b" that no single pair of ends decides.
double fitted_exponent(const std::vector<std::pair<double, double>>& points)
{
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& [n, y] : points) {
    const double lx = std::log(n), ly = std::log(y);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  const double k = static_cast<double>(points.size()), d = k * sxx - sx * sx;
  return d > 0 ? (k * sxy - sx * sy) / d : 0;
}

// ------------------------------------------------------------------------------------------------------
// Sections 1-3: the paper's experiments (Figs. 5, 6, 7).

struct Sweep_point {
  std::size_t n;
  std::vector<double> tr1_ms, tr2_ms, tr3_ms;  // total tracing time of the 45 x 45 rays, per scene (epick)
  std::vector<double> tr1_double_ms, tr2_double_ms, tr3_double_ms;  // the same under plain doubles (the paper's arithmetic)
  std::vector<double> rng_ms;                  // generating the 2025 rays (the paper's TR1 time includes it)
  std::vector<double> tr3_examined;            // rectangles TR3 examines per ray
  std::vector<double> paper_tr2_tests;         // intersections the paper's TR2 computes per ray (its filter's passes)
  std::vector<double> tr1_ns, locate_ns, regions, location_regions, range, chain_length, hit_fraction;
  std::vector<double> tr1_mf_ns;               // TR1 with the paper's narrowing (steps 5-6), ns per ray
  std::vector<double> keys_ms, partition_ms, location_ms, stabbing_ms, megabytes, m_p, m_e, page_faults;
  std::size_t disagreements = 0, rays_checked = 0;
};

// The intersections the paper's TR2 computes for a ray of the canonical quadrant (x+, y-): every rectangle
// whose left side passes its filter (x1 < P.x < x2, P.y > y2, V.y < y1, with (x2, y2) where the ray leaves
// the box), and likewise for top sides. Counted in doubles: a count, not an answer.
double paper_tr2_tests(const Scene_2<double>& scene, const Query_ray_2<double>& r)
{
  const auto& box = scene.box();
  double t = std::numeric_limits<double>::infinity();
  if (r.dx > 0) t = std::min(t, (box.xmax - r.ox) / r.dx);
  if (r.dy < 0) t = std::min(t, (box.ymin - r.oy) / r.dy);
  const double x1 = r.ox, y1 = r.oy, x2 = r.ox + t * r.dx, y2 = r.oy + t * r.dy;
  std::size_t tests = 0;
  for (const auto& q : scene.rectangles()) {
    tests += x1 < q.xmin && q.xmin < x2 && q.ymax > y2 && q.ymin < y1;  // left side P V
    tests += y2 < q.ymax && q.ymax < y1 && q.xmin < x2 && q.xmax > x1;  // top side P H
  }
  return double(tests);
}

// The fitted exponent (fitted_exponent) of the medians of one measurement of a sweep against n.
double fig6_exponent(const std::vector<Sweep_point>& sweep, std::vector<double> Sweep_point::*values)
{
  std::vector<std::pair<double, double>> points;
  for (const auto& p : sweep) points.emplace_back(double(p.n), median(p.*values));
  return fitted_exponent(points);
}

// retimed: TR1's times will be replaced by interleave_tr1_times, so its passes here are not repeated (the
// one pass that records the answers and counts the regions is all that is kept).
Sweep_point sweep_point(Context& c, std::size_t n, int scenes, bool baselines, bool retimed = false)
{
  Sweep_point p;
  p.n = n;
  Measure_options o;
  o.reps = retimed ? 0 : c.level.reps;
  o.tr1_details = true;
  for (int s = 0; s < scenes; ++s) {
    c.progress("paper workload n = " + std::to_string(n) + ", scene " + std::to_string(s + 1) + "/" + std::to_string(scenes));
    const auto seed = static_cast<std::uint64_t>(1000 * n + s);
    const Scene_2<double> scene = staircast::generate_paper_scene(n, seed);
    const Rays rays = staircast::generate_paper_rays(scene.box(), 45, seed + 7, staircast::Ray_quadrants::canonical);
    p.rng_ms.push_back(time_once([&] { staircast::generate_paper_rays(scene.box(), 45, seed + 7, staircast::Ray_quadrants::canonical); }) * 1e3);
    const Method_result tr1 = measure("epick", "tr1", scene, rays, o);
    const double to_ms = double(rays.size()) / 1e6;
    p.tr1_ms.push_back(tr1.ns_per_ray * to_ms);
    p.tr1_ns.push_back(tr1.ns_per_ray);
    p.locate_ns.push_back(tr1.locate_ns_per_ray);
    p.regions.push_back(tr1.regions_per_ray);
    p.location_regions.push_back(tr1.location_regions_per_ray);
    p.range.push_back(tr1.candidate_range);
    p.chain_length.push_back(tr1.chain_length);
    p.m_p.push_back(double(tr1.m_p));
    p.m_e.push_back(double(tr1.m_e));
    p.page_faults.push_back(double(tr1.page_faults));
    p.hit_fraction.push_back(double(std::count_if(tr1.answers.begin(), tr1.answers.end(),
                                                  [](const Answer& a) { return a.kind == staircast::Hit_kind::hit; })) /
                             double(rays.size()));
    p.keys_ms.push_back(tr1.keys_seconds * 1e3);
    p.partition_ms.push_back((tr1.keys_seconds + tr1.partition_seconds) * 1e3);
    p.location_ms.push_back(tr1.location_seconds * 1e3);
    p.stabbing_ms.push_back(tr1.stabbing_seconds * 1e3);
    p.megabytes.push_back(double(tr1.bytes) / 1048576.0);
    if (!baselines && s == 0) {  // the paper's narrowing, timed on one scene of each n
      Measure_options paper_steps = o;
      paper_steps.reps = std::max(1, c.level.reps);
      paper_steps.tr1_details = false;
      paper_steps.paper_narrowing = true;
      p.tr1_mf_ns.push_back(measure("epick", "tr1", scene, rays, paper_steps).ns_per_ray);
    }
    if (baselines) {
      const Method_result tr2 = measure("epick", "tr2", scene, rays, o);
      const Method_result tr3 = measure("epick", "tr3", scene, rays, o);
      p.tr2_ms.push_back(tr2.ns_per_ray * to_ms);
      p.tr3_ms.push_back(tr3.ns_per_ray * to_ms);
      p.tr3_examined.push_back(tr3.examined_per_ray);
      double tests = 0;
      for (const auto& r : rays) tests += paper_tr2_tests(scene, r);
      p.paper_tr2_tests.push_back(tests / double(rays.size()));
      Measure_options plain = o;
      plain.tr1_details = false;
      p.tr1_double_ms.push_back(measure("double", "tr1", scene, rays, plain).ns_per_ray * to_ms);
      p.tr2_double_ms.push_back(measure("double", "tr2", scene, rays, plain).ns_per_ray * to_ms);
      p.tr3_double_ms.push_back(measure("double", "tr3", scene, rays, plain).ns_per_ray * to_ms);
      for (std::size_t i = 0; i < rays.size(); ++i) {
        p.disagreements += !(tr1.answers[i] == tr2.answers[i]) + !(tr3.answers[i] == tr2.answers[i]);
        p.rays_checked += 2;
      }
    }
  }
  return p;
}

// Re-times TR1 and its point location on the sweep's scenes with the passes of all n interleaved
// (interleaved_tr1), replacing the separate measurements of sweep_point: the growth from one n to the next
// is then free of the machine's drift between them. The same scenes and rays (same seeds), one scene of
// each n at a time: with every scene resident at once the largest n would be measured in several times
// its own memory (every miss pays more address translation in more memory).
void interleave_tr1_times(Context& c, std::vector<Sweep_point>& sweep, int scenes)
{
  for (Sweep_point& p : sweep) {
    p.tr1_ns.assign(static_cast<std::size_t>(scenes), 0);
    p.locate_ns.assign(static_cast<std::size_t>(scenes), 0);
  }
  for (int s = 0; s < scenes; ++s) {
    std::vector<Scene_2<double>> scene_of;
    std::vector<Rays> rays_of;
    scene_of.reserve(sweep.size());
    rays_of.reserve(sweep.size());
    std::vector<Tr1_workload> workloads;
    for (const Sweep_point& p : sweep) {
      const auto seed = static_cast<std::uint64_t>(1000 * p.n + s);
      scene_of.push_back(staircast::generate_paper_scene(p.n, seed));
      rays_of.push_back(staircast::generate_paper_rays(scene_of.back().box(), 45, seed + 7, staircast::Ray_quadrants::canonical));
      workloads.push_back(Tr1_workload{&scene_of.back(), &rays_of.back()});
    }
    c.progress("paper workload, scene " + std::to_string(s + 1) + "/" + std::to_string(scenes) + " of every n, passes interleaved");
    const auto times = interleaved_tr1<staircast::Kernel_epick>(workloads, std::max(3, c.level.reps));
    for (std::size_t i = 0; i < sweep.size(); ++i) {
      sweep[i].tr1_ns[static_cast<std::size_t>(s)] = times[i].first;
      sweep[i].locate_ns[static_cast<std::size_t>(s)] = times[i].second;
    }
  }
}

// The n where TR1's time (tr1 + extra) first falls below the baseline's (baseline + extra), interpolated in
// log-log between the measured points: the smallest n measured when TR1 is faster there already, infinity
// when it never is.
double crossover_n(const std::vector<Sweep_point>& pts, std::vector<double> Sweep_point::*tr1, std::vector<double> Sweep_point::*baseline,
                   std::vector<double> Sweep_point::*extra = nullptr)
{
  const auto ratio = [&](const Sweep_point& p) {
    const double e = extra ? median(p.*extra) : 0.0;
    return (median(p.*tr1) + e) / (median(p.*baseline) + e);
  };
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double r = ratio(pts[i]);
    if (r >= 1) continue;
    if (i == 0) return double(pts[0].n);
    const double r0 = ratio(pts[i - 1]);
    const double f = std::log(r0) / (std::log(r0) - std::log(r));
    return std::exp(std::log(double(pts[i - 1].n)) + f * (std::log(double(pts[i].n)) - std::log(double(pts[i - 1].n))));
  }
  return std::numeric_limits<double>::infinity();
}

// The same in words, for the sections' text.
std::string crossover(const std::vector<Sweep_point>& pts, std::vector<double> Sweep_point::*baseline)
{
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double r = median(pts[i].tr1_ms) / median(pts[i].*baseline);
    if (r >= 1) continue;
    if (i == 0) return "below n = " + std::to_string(pts[0].n) + " (TR1 is " + num(1 / r, 1) + "x faster at the smallest n measured)";
    const double r0 = median(pts[i - 1].tr1_ms) / median(pts[i - 1].*baseline);
    const double f = std::log(r0) / (std::log(r0) - std::log(r));
    const double n = std::exp(std::log(double(pts[i - 1].n)) + f * (std::log(double(pts[i].n)) - std::log(double(pts[i - 1].n))));
    return "n = " + num(n, 0) + " (between " + std::to_string(pts[i - 1].n) + " and " + std::to_string(pts[i].n) + ")";
  }
  return "not reached up to n = " + std::to_string(pts.back().n);
}

struct Paper_results {
  std::vector<Sweep_point> fig5, fig6;
  std::size_t fig7_text_at = 0;  // where section 3's explanation of its step goes (measured last)
};

Paper_results section_paper(Context& c)
{
  Paper_results r;
  for (std::size_t n : c.level.fig5_n) r.fig5.push_back(sweep_point(c, n, c.level.fig5_scenes, true));
  for (std::size_t n : c.level.fig6_n) r.fig6.push_back(sweep_point(c, n, c.level.fig6_scenes, false, true));
  interleave_tr1_times(c, r.fig6, c.level.fig6_scenes);

  // ---- Fig. 5 ----
  {
    Csv_file csv(c.dir + "/fig5.csv", {"n", "tr1_ms", "tr2_ms", "tr3_ms", "scenes", "tr1_double_ms", "tr2_double_ms", "tr3_double_ms",
                                       "rng_ms", "tr1_regions", "tr3_examined", "paper_tr2_tests"});
    Markdown_table t({"n", "TR1 ms", "TR2 ms", "TR3 ms", "TR2/TR1", "TR3/TR1", "double: TR1", "TR2", "TR3", "rays' generation ms",
                      "TR3 examined/ray", "scenes"});
    std::size_t disagree = 0, checked = 0;
    for (const auto& p : r.fig5) {
      const double a = median(p.tr1_ms), b = median(p.tr2_ms), d = median(p.tr3_ms);
      csv.row(p.n, a, b, d, p.tr1_ms.size(), median(p.tr1_double_ms), median(p.tr2_double_ms), median(p.tr3_double_ms), median(p.rng_ms),
              median(p.regions), median(p.tr3_examined), median(p.paper_tr2_tests));
      t.row({std::to_string(p.n), sig(a), sig(b), sig(d), num(b / a, 1), num(d / a, 1), sig(median(p.tr1_double_ms)), sig(median(p.tr2_double_ms)),
             sig(median(p.tr3_double_ms)), sig(median(p.rng_ms)), num(median(p.tr3_examined), 1), std::to_string(p.tr1_ms.size())});
      disagree += p.disagreements;
      checked += p.rays_checked;
    }
    run_gnuplot(c.dir, "fig5.gp",
                "set output 'fig5.svg'\nset title 'Fig. 5: total time of the 45 x 45 rays (epick, one thread)'\n"
                "set logscale xy\nset xlabel 'n (rectangles)'\nset ylabel 'ms for 2025 rays (median over scenes)'\n"
                "plot 'fig5.csv' using 1:2 with linespoints lw 2 title 'TR1 (staircase partition)', "
                "'' using 1:3 with linespoints lw 2 title 'TR2 (brute force)', "
                "'' using 1:4 with linespoints lw 2 title 'TR3 (sorted lists)'\n");
    c.md << "## 1. The paper's Fig. 5: TR1, TR2, TR3 versus n\n\n"
         << "The paper's workload (corners uniform in (0,1)^2, sides U(0, 2.5/n); 45 x 45 evenly spaced origins, taken at "
            "the cells' centres, directions dx ~ U[0,1), dy ~ U[-1,0)), " << c.level.fig5_scenes
         << " scenes per n (the paper: 50), kernel `epick` (exact answers), and under `double` (the paper's plain "
            "floating point) beside it. Time to trace all 2025 rays, structures built beforehand, median over the scenes "
            "of the median of timed passes; the rays' generation timed apart (the paper's TR1 time includes it).\n\n"
         << t.str() << "\n![Fig. 5](fig5.svg)\n\n"
         << "- Under `epick` TR1 overtakes TR2 at " << crossover(r.fig5, &Sweep_point::tr2_ms) << " and TR3 at "
         << crossover(r.fig5, &Sweep_point::tr3_ms) << "; the paper, having compared all three: TR1 is better from about "
            "n = 80 (judged under `double` in section 4, `crossover_tr1_tr2` and `crossover_tr1_tr3`).\n"
         << "- Answers: TR1 and TR3 against TR2, " << disagree << " disagreements in " << checked << " comparisons.\n\n";
  }

  // ---- Fig. 6 ----
  {
    Csv_file csv(c.dir + "/fig6.csv", {"n", "sqrt_n", "tr1_ns", "locate_ns", "traversal_ns", "regions", "regions_per_sqrt_n", "location_regions",
                                       "range", "chain_length", "tr1_paper_steps_ns", "hit_fraction"});
    Markdown_table t({"n", "sqrt(n)", "TR1 ns/ray", "growth/decade", "location ns", "traversal ns", "regions/ray", "growth/decade",
                      "regions/sqrt(n)", "location regions", "range t-s+1", "chain edges", "TR1 ns, steps 5-6", "hit %"});
    for (std::size_t i = 0; i < r.fig6.size(); ++i) {
      const auto& p = r.fig6[i];
      const double sq = std::sqrt(double(p.n)), total = median(p.tr1_ns), loc = median(p.locate_ns), reg = median(p.regions);
      std::string time_growth = "-", region_growth = "-";
      if (i > 0) {
        const auto& q = r.fig6[i - 1];
        const double decades = std::log10(double(p.n) / double(q.n));
        time_growth = decade_growth(median(q.tr1_ns), total, decades);
        region_growth = decade_growth(median(q.regions), reg, decades);
      }
      csv.row(p.n, sq, total, loc, total - loc, reg, reg / sq, median(p.location_regions), median(p.range), median(p.chain_length),
              median(p.tr1_mf_ns), median(p.hit_fraction));
      t.row({std::to_string(p.n), num(sq, 1), sig(total), time_growth, sig(loc), sig(total - loc), num(reg, 1), region_growth, num(reg / sq, 3),
             num(median(p.location_regions), 2), num(median(p.range), 2), num(median(p.chain_length), 1), sig(median(p.tr1_mf_ns)),
             num(100 * median(p.hit_fraction), 1)});
    }
    run_gnuplot(c.dir, "fig6.gp",
                "set output 'fig6.svg'\nset title 'Fig. 6: TR1 time per ray versus sqrt(n) (epick)'\n"
                "set xlabel 'sqrt(n)'\nset ylabel 'ns per ray'\nset y2label 'regions crossed per ray'\nset y2tics\nset ytics nomirror\n"
                "plot 'fig6.csv' using 2:3 with linespoints lw 2 title 'TR1 total', "
                "'' using 2:5 with linespoints lw 2 title 'traversal', "
                "'' using 2:4 with linespoints lw 2 title 'point location', "
                "'' using 2:6 axes x1y2 with linespoints dt 2 title 'regions/ray (right axis)'\n");
    const auto& a = r.fig6.front();
    const auto& b = r.fig6.back();
    c.md << "## 2. Fig. 6: TR1 time versus sqrt(n), point location and traversal\n\n"
         << "Same workload, " << c.level.fig6_scenes << " scenes per n; times: one scene of every n built at a time and "
            "their timed passes interleaved (a round traces each once; median of " << std::max(3, c.level.reps) << " rounds), so that "
            "the machine's drift does not enter the growth from one n to the next. Point location: the anchor grid (docs/tr1.md; "
            "the paper used Asano's bucketing); its time measured alone, the traversal is the rest. Regions: crossed from the "
            "origin's region to the answer; range: candidates searched per region (the crossed edge's span), chain edges: the "
            "region's whole lower chain. Steps 5-6: TR1 with the paper's narrowing (a binary search of the crossed edge's Mf "
            "pieces, then [Ms, Mt]), one scene per n, not interleaved. The paper's Fig. 6 also shows the rays' generation "
            "(section 1 times it).\n\n"
         << t.str() << "\n![Fig. 6](fig6.svg)\n\n"
         << "- Regions per ray / sqrt(n): " << num(median(a.regions) / std::sqrt(double(a.n)), 3) << " at n = " << a.n << ", "
         << num(median(b.regions) / std::sqrt(double(b.n)), 3) << " at n = " << b.n << ".\n"
         << "- TR1 ns per ray / sqrt(n): " << num(median(a.tr1_ns) / std::sqrt(double(a.n)), 1) << " at n = " << a.n << ", "
         << num(median(b.tr1_ns) / std::sqrt(double(b.n)), 1) << " at n = " << b.n
         << ": the time per region crossed grows once the structure leaves the caches (see section 6).\n"
         << "- Least-squares fit over all n (growth/decade 3.16 is sqrt(n)): TR1 ns per ray ~ n^" << num(fig6_exponent(r.fig6, &Sweep_point::tr1_ns), 3)
         << ", regions per ray ~ n^" << num(fig6_exponent(r.fig6, &Sweep_point::regions), 3) << ".\n\n";
  }

  // ---- Fig. 7 ----
  {
    Csv_file csv(c.dir + "/fig7.csv", {"n", "partition_ms", "location_ms", "stabbing_ms", "nlogn_ref_ms"});
    Markdown_table t({"n", "keys ms", "partition ms (incl. keys)", "point location ms", "stabbing grid ms", "total ms",
                      "growth/decade", "n log n growth/decade", "page faults"});
    const auto& first = r.fig6.front();
    const double ref0 = median(first.partition_ms) / (double(first.n) * std::log(double(first.n)));
    for (std::size_t i = 0; i < r.fig6.size(); ++i) {
      const auto& p = r.fig6[i];
      const double part = median(p.partition_ms), loc = median(p.location_ms), stab = median(p.stabbing_ms);
      const double nlogn = double(p.n) * std::log(double(p.n));
      csv.row(p.n, part, loc, stab, ref0 * nlogn);
      std::string growth = "-", nlogn_growth = "-";
      if (i > 0) {
        const auto& q = r.fig6[i - 1];
        const double decades = std::log10(double(p.n) / double(q.n));
        growth = decade_growth(median(q.partition_ms) + median(q.location_ms), part + loc, decades);
        nlogn_growth = decade_growth(double(q.n) * std::log(double(q.n)), nlogn, decades);
      }
      t.row({std::to_string(p.n), sig(median(p.keys_ms)), sig(part), sig(loc), sig(stab), sig(part + loc + stab), growth, nlogn_growth,
             num(median(p.page_faults), 0)});
    }
    run_gnuplot(c.dir, "fig7.gp",
                "set output 'fig7.svg'\nset title 'Fig. 7: preprocessing time of one quadrant (epick)'\nset logscale xy\n"
                "set xlabel 'n (rectangles)'\nset ylabel 'ms'\n"
                "plot 'fig7.csv' using 1:2 with linespoints lw 2 title 'partition (keys, AL1, AL2, Mf)', "
                "'' using 1:3 with linespoints lw 2 title 'point location (anchor grid)', "
                "'' using 1:4 with linespoints lw 2 title 'stabbing grid (t = 0 answers)', "
                "'' using 1:5 with lines dt 2 lc rgb 'gray' title 'n log n through the first point'\n");
    c.md << "## 3. Fig. 7: preprocessing time versus n\n\n"
         << "The structure of the rays' quadrant (x+y-), built once per scene: keys (one sort per axis), AL1 sweep, AL2, "
            "Mf/Ms/Mt; then the anchor grid of point location; the stabbing grid answers origins on or in rectangles. "
            "Growth per decade of partition + location against that of n log n.\n\n"
         << t.str() << "\n![Fig. 7](fig7.svg)\n\n";
    r.fig7_text_at = c.md.str().size();
  }
  return r;
}

// ------------------------------------------------------------------------------------------------------
// Section 4: the formulas, the chain and region counts, the paper's claims.

// The longest strictly decreasing subsequence of the canonical top-left corners taken by x (patience sorting).
std::size_t longest_decreasing_corners(const Scene_2<double>& s)
{
  std::vector<std::pair<double, double>> p;
  for (const auto& r : s.rectangles()) p.emplace_back(r.xmin, -r.ymax);
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.first < b.first || (a.first == b.first && a.second > b.second); });
  std::vector<double> tails;  // of increasing subsequences of -y
  for (const auto& q : p) {
    const auto it = std::lower_bound(tails.begin(), tails.end(), q.second);
    if (it == tails.end()) tails.push_back(q.second);
    else *it = q.second;
  }
  return tails.size();
}

// What section 4 measured for the claims.
struct Formula_results {
  std::size_t partitions = 0, inconsistent = 0;
  struct Chains {
    std::size_t n;
    double chains_points, sqrt_2n, bdj, regions_paper;  // chains at c = 0 (the appendix's points), m_b at c = 2.5
  };
  std::vector<Chains> chains;
};

Formula_results section_formulas(Context& c)
{
  Formula_results out;
  c.md << "## 4. Formula verification\n\n"
       << "Every scene's partition in all four quadrants: the counts by the paper's formulas m_p = 3n + n1 - n2 + 4, "
          "m_e = 4n + 2n1 - 2n2 + 4, m_b = n + n1 - n2 + 1, by the partition itself, and by CGAL's `Arrangement_2` "
          "built from the partition's edges (rank coordinates: the symbolic perturbation made explicit, "
          "docs/partition.md section 4); every region is one arrangement face, every edge has the regions on its "
          "two sides that B_e and the chains say.\n\n";
  struct Family {
    std::string name;
    std::function<Scene_2<double>(std::uint64_t)> make;
    int seeds;
  };
  const int k = c.level.arrangement_seeds;
  std::vector<Family> families = {
      {"paper n = 100", [](std::uint64_t s) { return staircast::generate_paper_scene(100, s); }, k},
      {"paper n = 1000", [](std::uint64_t s) { return staircast::generate_paper_scene(1000, s); }, std::max(1, k / 5)},
      {"grid n = 200, G = 16 (ties, duplicates, zero-size)", [](std::uint64_t s) { return staircast::generate_grid_scene(200, 16, s); }, k},
      {"nested/overlapping n = 100, G = 32", [](std::uint64_t s) { return staircast::generate_nested_scene(100, 32, s); }, k},
      {"dense n = 1000", [](std::uint64_t s) { return staircast::generate_dense_scene(1000, s); }, std::max(1, k / 5)}};
  Markdown_table fam({"scenes", "count", "quadrant partitions", "counts agree", "faces agree", "sides agree", "consistent"});
  std::size_t inconsistent = 0, partitions = 0;
  for (const auto& f : families) {
    std::size_t counts = 0, faces = 0, sides = 0, total = 0, ok = 0;
    for (int s = 0; s < f.seeds; ++s) {
      c.progress("arrangement check: " + f.name + " " + std::to_string(s + 1) + "/" + std::to_string(f.seeds));
      for (const Quadrant_result& q : verify_partition(f.make(static_cast<std::uint64_t>(s)))) {
        ++total;
        counts += q.report.counts_match;
        faces += q.report.faces_match;
        sides += q.report.sides_match;
        ok += q.consistent();
      }
    }
    inconsistent += total - ok;
    partitions += total;
    fam.row({f.name, std::to_string(f.seeds), std::to_string(total), std::to_string(counts), std::to_string(faces),
             std::to_string(sides), ok == total ? "yes" : "**NO**"});
  }
  Markdown_table real({"real scene", "n", "n1", "n2", "chains", "m_p formula/partition/arrangement", "m_e", "m_b", "consistent (4 quadrants)"});
  for (const auto& [name, scene] : c.real_scenes) {
    if (!c.level.arrangement_on_asap7 && scene.size() > 5000) {
      real.row({name, std::to_string(scene.size()), "-", "-", "-", "skipped in --quick", "-", "-", "-"});
      continue;
    }
    c.progress("arrangement check: " + name);
    const auto qs = verify_partition(scene);
    bool ok = true;
    for (const auto& q : qs) ok = ok && q.consistent();
    inconsistent += ok ? 0 : 1;
    partitions += qs.size();
    const auto& k0 = qs.front().counters;
    const auto& a0 = qs.front().report;
    const auto tri = [](std::size_t a, std::size_t b, std::size_t d) { return std::to_string(a) + "/" + std::to_string(b) + "/" + std::to_string(d); };
    real.row({name, std::to_string(k0.n), std::to_string(k0.n1), std::to_string(k0.n2), std::to_string(k0.chains),
              tri(k0.formula_m_p(), k0.m_p, a0.arr_vertices), tri(k0.formula_m_e(), k0.m_e, a0.arr_edges),
              tri(k0.formula_m_b(), k0.m_b, a0.arr_faces), ok ? "yes" : "**NO**"});
  }
  c.md << fam.str() << '\n' << real.str() << "\n(counts of the real scenes for the canonical quadrant x+y-)\n\n";
  out.partitions = partitions;
  out.inconsistent = inconsistent;

  // ---- chains and regions versus n and the side scale ----
  const std::vector<double> scales = {0, 0.5, 2.5, 10};
  Csv_file csv(c.dir + "/chains.csv", {"n", "sqrt2n", "two_sqrt_n", "bdj", "chains_c0", "chains_c05", "chains_c25", "chains_c10", "lds", "m_b_c25"});
  Markdown_table t({"n", "sqrt(2n)", "2 sqrt(n)", "BDJ", "chains c=0", "c=0.5", "c=2.5", "c=10", "LDS(P) c=2.5", "m_b c=2.5",
                    "m_b/sqrt(n)"});
  for (std::size_t n : c.level.chain_n) {
    std::vector<double> chains[4], lds, mb;
    for (int s = 0; s < c.level.chain_seeds; ++s) {
      c.progress("chain counts n = " + std::to_string(n));
      for (std::size_t si = 0; si < scales.size(); ++si) {
        const Scene_2<double> scene = staircast::generate_paper_scene(n, static_cast<std::uint64_t>(77 * s + 1), scales[si]);
        const staircast::Staircase_partition_2<double> part(scene, staircast::Quadrant_2::all()[0]);
        chains[si].push_back(double(part.counters().chains));
        if (scales[si] == 2.5) {
          lds.push_back(double(longest_decreasing_corners(scene)));
          mb.push_back(double(part.counters().m_b));
        }
      }
    }
    const double dn = double(n), bdj = 2 * std::sqrt(dn) - 1.7711 * std::pow(dn, 1.0 / 6.0);
    csv.row(n, std::sqrt(2 * dn), 2 * std::sqrt(dn), bdj, mean(chains[0]), mean(chains[1]), mean(chains[2]), mean(chains[3]), mean(lds), mean(mb));
    t.row({std::to_string(n), num(std::sqrt(2 * dn), 1), num(2 * std::sqrt(dn), 1), num(bdj, 1), num(mean(chains[0]), 1),
           num(mean(chains[1]), 1), num(mean(chains[2]), 1), num(mean(chains[3]), 1), num(mean(lds), 1), num(mean(mb), 1),
           num(mean(mb) / std::sqrt(dn), 2)});
    out.chains.push_back({n, mean(chains[0]), std::sqrt(2 * dn), bdj, mean(mb)});
  }
  run_gnuplot(c.dir, "chains.gp",
              "set output 'chains.svg'\nset title 'Chains reaching the bottom side, by side-length scale c (sides U(0, c/n))'\n"
              "set logscale xy\nset xlabel 'n'\nset ylabel 'count (mean over scenes)'\n"
              "plot 'chains.csv' using 1:5 with linespoints title 'chains, c = 0 (points)', "
              "'' using 1:6 with linespoints title 'c = 0.5', '' using 1:7 with linespoints lw 2 title 'c = 2.5 (paper)', "
              "'' using 1:8 with linespoints title 'c = 10', '' using 1:2 with lines dt 2 title 'sqrt(2n) (paper)', "
              "'' using 1:4 with lines dt 3 lw 2 title 'BDJ 2 sqrt(n) - 1.7711 n^{1/6}', "
              "'' using 1:10 with linespoints dt 4 title 'regions m_b, c = 2.5'\n");
  c.md << "### Chains and regions versus the paper's sqrt(2n)\n\n"
       << c.level.chain_seeds << " scenes per n and scale, canonical quadrant. Chains: the staircases that reach the bottom side. "
          "LDS(P): the longest decreasing subsequence of the top-left corners, computed directly (patience sorting), "
          "the exact chain count of the paper's point model (c = 0, docs/algorithm.md section 9). BDJ: Baik-Deift-Johansson's "
          "mean 2 sqrt(n) - 1.7711 n^(1/6).\n\n"
       << t.str() << "\n![chains](chains.svg)\n\n";
  return out;
}

// ------------------------------------------------------------------------------------------------------
// Section 5: what accuracy costs.

struct Workload {
  std::string name;
  Scene_2<double> scene;
  Rays rays;
};

void section_accuracy(Context& c)
{
  std::vector<Workload> workloads;
  {
    auto s = staircast::generate_paper_scene(1000, 1);
    auto rays = staircast::generate_paper_rays(s.box(), 45, 2, staircast::Ray_quadrants::all);
    workloads.push_back({"paper n = 1000", std::move(s), std::move(rays)});
  }
  workloads.push_back({"grid n = 1000, G = 64", staircast::generate_grid_scene(1000, 64, 1), staircast::generate_grid_rays(64, 2025, 2)});
  for (const auto& [name, scene] : c.real_scenes)
    if (c.level.name != "quick" || scene.size() <= 5000) workloads.push_back({name, scene, staircast::generate_corner_rays(scene, 45, 3)});

  Measure_options o;
  o.reps = c.level.reps;
  o.pass_budget_seconds = 0.3;
  // results[kernel][method][workload]
  std::map<std::string, std::map<std::string, std::vector<Method_result>>> results;
  std::vector<Method_result> oracles;
  for (const auto& w : workloads) {
    c.progress("accuracy: oracle on " + w.name);
    Measure_options once;
    once.reps = 0;
    oracles.push_back(measure("exact", "tr2", w.scene, w.rays, once));
    for (const char* k : kernel_names)
      for (const char* m : {"tr1", "tr2", "tr3"}) {
        c.progress(std::string("accuracy: ") + k + " " + m + " on " + w.name);
        Measure_options mo = o;
        // The exact kernel's Theta(n) methods on a prefix of the rays: rationals cost about 0.2 us per rectangle.
        if (std::string(k) == "exact" && std::string(m) != "tr1")
          mo.max_rays = std::max<std::size_t>(100, static_cast<std::size_t>(2e7 / double(std::max<std::size_t>(1, w.scene.size()))));
        results[k][m].push_back(measure(k, m, w.scene, w.rays, mo));
      }
  }
  // The robustness cases, TR1 under each kernel.
  std::map<std::string, std::pair<std::size_t, std::size_t>> robust;  // kernel -> wrong, rays
  std::size_t robust_other = 0;
  for (const auto& rc : staircast::robustness_cases()) {
    c.progress("accuracy: robustness case " + rc.name);
    const auto oracle = staircast::robustness_oracle(rc);
    const staircast::Robustness_outcome out[4] = {
        staircast::run_robustness_case<staircast::Kernel_double>(rc, oracle), staircast::run_robustness_case<staircast::Kernel_epick>(rc, oracle),
        staircast::run_robustness_case<staircast::Kernel_epeck>(rc, oracle), staircast::run_robustness_case<staircast::Kernel_exact>(rc, oracle)};
    for (int k = 0; k < 4; ++k) {
      robust[kernel_names[k]].first += out[k].wrong;
      robust[kernel_names[k]].second += out[k].rays;
      if (k > 0) robust_other += out[k].non_finite + out[k].outside_box + out[k].t_not_scaled + out[k].non_monotone;
    }
  }

  std::vector<std::string> header = {"kernel", "method", "build ms (paper)", "ns/ray (paper)"};
  for (const auto& w : workloads) header.push_back("wrong: " + w.name);
  header.push_back("wrong: robustness cases (TR1)");
  Markdown_table t(header);
  Csv_file csv(c.dir + "/accuracy.csv", {"label", "kernel", "method", "ns_per_ray", "wrong", "rays", "x"});
  int x = 0;
  for (const char* k : kernel_names)
    for (const char* m : {"tr1", "tr2", "tr3"}) {
      const auto& rs = results[k][m];
      std::vector<std::string> row = {k, m, sig(rs[0].build_seconds * 1e3), sig(rs[0].ns_per_ray)};
      std::size_t wrong = 0, rays = 0;
      for (std::size_t i = 0; i < rs.size(); ++i) {
        std::vector<Answer> oracle(oracles[i].answers.begin(), oracles[i].answers.begin() + std::min(oracles[i].answers.size(), rs[i].answers.size()));
        const Judgement j = judge_strict(rs[i].answers, oracle, oracles[i].t);
        wrong += j.wrong;
        rays += j.rays;
        row.push_back(std::to_string(j.wrong) + "/" + std::to_string(j.rays));
      }
      const bool tr1 = std::string(m) == "tr1";
      row.push_back(tr1 ? std::to_string(robust[k].first) + "/" + std::to_string(robust[k].second) : "-");
      if (tr1) {
        wrong += robust[k].first;
        rays += robust[k].second;
      }
      t.row(row);
      csv.row(std::string(k) + "-" + m, k, m, rs[0].ns_per_ray, wrong, rays, x++);
    }
  run_gnuplot(c.dir, "accuracy.gp",
              "set output 'accuracy.svg'\nset title 'What accuracy costs: time per ray and wrong answers, by kernel and method'\n"
              "set logscale x\nset xlabel 'ns per ray on the paper workload (n = 1000, log scale)'\nset ylabel 'wrong answers (all workloads)'\n"
              "set offsets 0, 0, 2, 0\nset key off\n"
              "plot 'accuracy.csv' using 4:5 with points pt 7 ps 1.5, '' using 4:5:1 with labels offset 0,1 font ',10'\n");
  c.md << "## 5. What accuracy costs\n\n"
       << "Every kernel and method on the same rays; the oracle is TR2 under the exact kernel "
          "(`Simple_cartesian<Exact_rational>`), compared strictly (rectangle, feature, kind). Workloads: the paper's scene "
          "with rays in all quadrants; an integer grid scene full of ties with integer rays through corners and along "
          "sides; the real layouts with rays aimed exactly at corners, axis-parallel rays and integer directions "
          "(`generate_corner_rays`); the robustness cases of docs/robustness.md (TR1 only). The exact kernel's TR2 and TR3 "
          "trace a prefix of the rays on large scenes (shown in the counts).\n\n"
       << t.str() << "\n![accuracy](accuracy.svg)\n\n"
       << "Exact-predicate kernels: " << (robust_other == 0 ? "no" : "SOME") << " non-finite values, points outside the box, "
          "unscaled t or non-monotone sequences in the robustness cases.\n\n";
}

// ------------------------------------------------------------------------------------------------------
// Section 6: peers.

struct Peer_row {
  std::string workload;
  std::size_t n;
  std::vector<Method_result> methods;
  std::vector<Judgement> judgements;
};

const std::vector<std::string>& peer_methods()
{
  static const std::vector<std::string> m = {"tr1-epick",   "tr1-double", "grid-epick",  "bvh-epick", "hybrid-epick", "auto-epick",
                                             "auto-double", "grid-dda",   "boost-rtree", "embree3",   "embree3-quads"};
  return m;
}
// staircast's own columns are METHOD-KERNEL; the rest are peers.
bool own_method(const std::string& m)
{
  return m.rfind("tr1-", 0) == 0 || m.rfind("grid-epick", 0) == 0 || m.rfind("bvh-", 0) == 0 || m.rfind("hybrid-", 0) == 0 ||
         m.rfind("auto-", 0) == 0;
}
const std::vector<std::string>& float_peers()
{
  static const std::vector<std::string> p = {"grid-dda", "boost-rtree", "embree3", "embree3-quads"};
  return p;
}

// A workload's rays: the set judged (seed 0) and fresh sets of the same kind for the timed passes.
using Ray_sets = std::function<Rays(std::uint64_t)>;

// Rays of another fresh set each method traces, untimed, just before each timed pass.
constexpr std::size_t warm_up_rays = 256;

// Every method built first, the judged rays traced once by each (the warm-up; their answers judged against
// the oracle), then `reps` rounds: each round a fresh ray set, traced by every method in turn, so that a
// method that learns its rays gains nothing from repetition and the machine's drift spreads over all of them.
Peer_row peer_row(Context& c, const std::string& workload, const Scene_2<double>& scene, const Ray_sets& ray_sets)
{
  Peer_row row{workload, scene.size(), {}, {}};
  const Rays rays = ray_sets(0);
  c.progress("peers: oracle on " + workload + " n = " + std::to_string(scene.size()));
  Measure_options once;
  once.reps = 0;
  const Method_result oracle = measure("epick", "tr2", scene, rays, once);
  std::vector<std::unique_ptr<Prepared_method>> prepared;
  for (const auto& m : peer_methods()) {
    c.progress("peers: building " + m + " on " + workload + " n = " + std::to_string(scene.size()));
    if (m == "hybrid-epick" && workload == "W4 grid G = 256") {
      // Not built: the local partitions of cells full of crossing rectangles need 3.2 GB at n/16 cells (11 GB
      // at n cells), built in about a minute; the rows before show the trend (section 6's text).
      prepared.push_back(nullptr);
      continue;
    }
    if (own_method(m)) {
      const std::size_t dash = m.find('-');
      const std::string kernel = m.substr(dash + 1), method = m.substr(0, dash);
      prepared.push_back(dispatch_kernel(kernel, [&](auto k) { return prepare_method<decltype(k)>(method, scene); }));
    } else if (peer_available(m)) {
      prepared.push_back(prepare_peer(m, scene));
    } else {
      prepared.push_back(nullptr);
    }
    if (prepared.back()) prepared.back()->trace(rays, true);
  }
  std::vector<std::vector<double>> ns(prepared.size());
  for (int round = 1; round <= c.level.reps; ++round) {
    c.progress("peers: round " + std::to_string(round) + " on " + workload + " n = " + std::to_string(scene.size()));
    const Rays fresh = ray_sets(static_cast<std::uint64_t>(round));
    Rays warm = ray_sets(static_cast<std::uint64_t>(1000 + round));
    warm.resize(std::min<std::size_t>(warm.size(), warm_up_rays));
    for (std::size_t k = 0; k < prepared.size(); ++k)
      if (prepared[k]) {
        prepared[k]->trace(warm, false);  // untimed: the structure as warm as its own rays leave it
        ns[k].push_back(prepared[k]->trace(fresh, false));
      }
  }
  for (std::size_t k = 0; k < prepared.size(); ++k) {
    if (!prepared[k]) {
      row.methods.push_back(Method_result{});
      row.methods.back().method = peer_methods()[k];
      row.judgements.push_back(Judgement{});
      continue;
    }
    Method_result m = std::move(prepared[k]->result);
    prepared[k].reset();
    m.passes = static_cast<int>(ns[k].size());
    m.ns_per_ray = ns[k].empty() ? std::nan("") : median_of(ns[k]);
    row.methods.push_back(std::move(m));
    row.judgements.push_back(judge_first_rectangle(scene, rays, row.methods.back().answers, oracle.answers));
  }
  return row;
}

std::string peer_cell(const Method_result& m, const Judgement& j)
{
  if (m.rays == 0) return "not built";
  std::string s = sig(m.ns_per_ray) + " ns, " + sig(m.build_seconds * 1e3) + " ms, " + sig(double(m.bytes) / 1048576.0) + " MB, " +
                  std::to_string(j.wrong) + " wrong";
  if (m.method == "auto" || m.method == "hybrid") s += " (" + m.chosen + ")";
  if (j.wrong_origin_in_rectangle) s += " (" + std::to_string(j.wrong_origin_in_rectangle) + " at t = 0)";
  return s;
}

// W1 at its largest n: TR1 under epick against the fastest peer (section 6), for the claims.
struct Peer_summary {
  std::size_t n = 0;
  double tr1_ns = std::nan(""), best_peer_ns = std::nan("");
  std::string best_peer;
  // Section 5's proposal on the row of heaviest overlap where it is built (the last such W4 row): the hybrid
  // against its two parts.
  std::string overlap_row, hybrid_locals;
  double hybrid_ns = std::nan(""), grid_ns = std::nan(""), overlap_tr1_ns = std::nan("");
  std::size_t hybrid_bytes = 0, grid_bytes = 0, overlap_tr1_bytes = 0;
};

Peer_summary section_peers(Context& c, const Paper_results& paper)
{
  std::vector<Peer_row> rows;
  for (std::size_t n : c.level.peer_n) {
    const auto s = staircast::generate_paper_scene(n, 11);
    rows.push_back(peer_row(c, "W1 paper", s, [&](std::uint64_t k) { return staircast::generate_paper_rays(s.box(), 45, 12 + 1000 * k, staircast::Ray_quadrants::all); }));
  }
  for (std::size_t n : c.level.peer_n) {
    const auto s = staircast::generate_dense_scene(n, 13);
    rows.push_back(peer_row(c, "W2 dense", s, [&](std::uint64_t k) { return staircast::generate_paper_rays(s.box(), 45, 14 + 1000 * k, staircast::Ray_quadrants::all); }));
  }
  for (const auto& [name, scene] : c.real_scenes)
    rows.push_back(peer_row(c, "W3 " + name, scene, [&](std::uint64_t k) { return staircast::generate_corner_rays(scene, 45, 15 + 1000 * k); }));
  for (std::int64_t g : {64, 256}) {
    const std::size_t n = g == 64 ? 1000 : 10000;
    const auto s = staircast::generate_grid_scene(n, g, 16);
    rows.push_back(peer_row(c, "W4 grid G = " + std::to_string(g), s, [&](std::uint64_t k) { return staircast::generate_grid_rays(g, 2025, 17 + 1000 * k); }));
  }
  {
    // The mesh: long thin bars crossing (n1 = (n/2)^2), where TR1 grows with the crossings and the grid does not.
    const std::size_t bars = c.level.name == "quick" ? 300 : 1000;
    std::vector<staircast::Rectangle_2<double>> mesh;
    for (std::size_t i = 0; i < bars; ++i) {
      mesh.push_back({0, double(i), double(bars), i + 0.25});
      mesh.push_back({double(i), 0, i + 0.25, double(bars)});
    }
    const Scene_2<double> s(mesh);
    rows.push_back(peer_row(c, "mesh of thin bars", s, [&](std::uint64_t k) { return staircast::generate_paper_rays(s.box(), 45, 18 + 1000 * k, staircast::Ray_quadrants::all); }));
  }

  std::vector<std::string> header = {"workload", "n", "n1"};
  for (const auto& m : peer_methods()) header.push_back(m);
  Markdown_table t(header);
  Csv_file csv(c.dir + "/peers.csv", {"workload", "n", "method", "ns_per_ray", "build_ms", "bytes", "wrong", "rays", "chosen"});
  for (const auto& r : rows) {
    std::vector<std::string> cells = {r.workload, std::to_string(r.n), std::to_string(r.methods[0].crossings)};
    for (std::size_t i = 0; i < r.methods.size(); ++i) {
      cells.push_back(peer_cell(r.methods[i], r.judgements[i]));
      if (r.methods[i].rays)
        csv.row(r.workload, r.n, peer_methods()[i], r.methods[i].ns_per_ray, r.methods[i].build_seconds * 1e3, r.methods[i].bytes,
                r.judgements[i].wrong, r.judgements[i].rays, r.methods[i].chosen);
    }
    t.row(cells);
  }
  // One CSV per (workload, method) series for the plots.
  for (const std::string w : {"W1 paper", "W2 dense"}) {
    const std::string tag = w.substr(0, 2);
    std::vector<std::string> columns = {"n"};
    for (const auto& m : peer_methods()) {
      std::string col = m;
      std::replace(col.begin(), col.end(), '-', '_');
      columns.push_back(col);
    }
    Csv_file s(c.dir + "/peers_" + tag + ".csv", columns);
    for (const auto& r : rows)
      if (r.workload == w) {
        std::vector<std::string> v = {std::to_string(r.n)};
        for (const auto& m : r.methods) v.push_back(m.rays ? std::to_string(m.ns_per_ray) : "nan");
        s.row_of(v);
      }
    const std::vector<std::string> titles = {"TR1 epick (exact)", "TR1 double", "exact grid, epick", "hybrid, epick", "auto, epick (exact)", "auto, double",
                                             "grid + DDA (double)", "Boost rtree path query", "Embree 3, boxes (float)", "Embree 3, quads (float)"};
    std::string plot = "plot ";
    for (std::size_t k = 0; k < titles.size(); ++k)
      plot += std::string(k ? ", '' " : "'peers_" + tag + ".csv' ") + "using 1:" + std::to_string(k + 2) + " with linespoints" +
              (k == 4 ? " lw 3" : "") + " title '" + titles[k] + "'";
    run_gnuplot(c.dir, "peers_" + tag + ".gp",
                "set output 'peers_" + tag + ".svg'\nset title '" + w + ": ns per ray, one thread'\nset logscale xy\nset xlabel 'n'\n"
                "set ylabel 'ns per ray'\nset datafile missing 'nan'\n" + plot + "\n");
  }

  // Targets.
  std::ostringstream targets;
  const auto find = [&](const Peer_row& r, const std::string& m) -> const Method_result& {
    return r.methods[static_cast<std::size_t>(std::find(peer_methods().begin(), peer_methods().end(), m) - peer_methods().begin())];
  };
  // The exact default against the fastest float peer measured on the same row (W1-W3; the speed target holds
  // on the generated scenes from n = 10^3 on and on every real layout, whatever its size, docs/report.md),
  // against TR1 (W4 and the mesh).
  constexpr std::size_t speed_target_from_n = 1000;
  for (const auto& r : rows) {
    const Method_result& a = find(r, "auto-epick");
    const Judgement& aj = r.judgements[static_cast<std::size_t>(std::find(peer_methods().begin(), peer_methods().end(), "auto-epick") - peer_methods().begin())];
    const double per_rect = double(a.bytes) / double(std::max<std::size_t>(1, r.n));
    targets << "- " << r.workload << " n = " << r.n << ": auto-epick (" << a.chosen << ") " << sig(a.ns_per_ray) << " ns, " << aj.wrong << " wrong, "
            << sig(per_rect) << " B per rectangle";
    if (r.workload.rfind("W4", 0) == 0 || r.workload.rfind("mesh", 0) == 0) {
      const double tr1 = find(r, "tr1-epick").ns_per_ray;
      targets << "; / TR1 " << num(a.ns_per_ray / tr1, 2) << " (target <= 1.1: " << (a.ns_per_ray <= 1.1 * tr1 ? "met" : "**missed**") << ")\n";
      continue;
    }
    std::string best;
    double best_ns = std::nan("");
    for (const auto& p : float_peers()) {
      const Method_result& m = find(r, p);
      if (m.rays && !(m.ns_per_ray >= best_ns)) {
        best_ns = m.ns_per_ray;
        best = p;
      }
    }
    if (!best.empty()) {
      targets << "; / fastest float peer (" << best << ") " << num(a.ns_per_ray / best_ns, 2);
      if (r.n >= speed_target_from_n || r.workload.rfind("W3", 0) == 0) targets << " (target <= 1.25: " << (a.ns_per_ray <= 1.25 * best_ns ? "met" : "**missed**") << ")";
      else targets << " (no speed target below n = " << speed_target_from_n << ")";
    }
    targets << "; memory target <= 100 B: " << (per_rect <= 100 ? "met" : "**missed**") << " (the scene's own " << sizeof(staircast::Rectangle_2<double>)
            << " B per rectangle included)\n";
  }

  // Multi-threaded batch throughput (the only measurement that leaves the pinned core).
  std::ostringstream batch;
  Markdown_table bt({"W1 n", "1 thread ns/ray", "2 threads ns/ray", "speed-up", "target 1.8x"});
  for (std::size_t mt_n : c.level.peer_n) {
    if (mt_n < 10000 || mt_n > 100000) continue;
    c.progress("peers: batch throughput on 1 and 2 threads, n = " + std::to_string(mt_n));
    const auto s = staircast::generate_paper_scene(mt_n, 11);
    staircast::Random_source rng(5);
    Rays rays;
    for (int i = 0; i < 40000; ++i) {
      double dx = rng.uniform() * 2 - 1, dy = rng.uniform() * 2 - 1;
      if (dx == 0 && dy == 0) dx = 1;
      rays.emplace_back(rng.uniform(), rng.uniform(), dx, dy);
    }
    cpu_set_t pinned, all;
    sched_getaffinity(0, sizeof(pinned), &pinned);
    CPU_ZERO(&all);
    for (unsigned i = 0; i < std::max(1u, std::thread::hardware_concurrency()); ++i) CPU_SET(i, &all);
    sched_setaffinity(0, sizeof(all), &all);
    const auto [one, two] = batch_throughput<staircast::Kernel_epick>(s, rays, c.level.reps);
    sched_setaffinity(0, sizeof(pinned), &pinned);
    bt.row({std::to_string(mt_n), sig(one), sig(two), num(one / two, 2), one / two >= 1.8 ? "met" : "**missed**"});
  }

  // Where TR1's time goes, from the paper sweep of section 2.
  Markdown_table where({"n", "regions/ray", "traversal ns per region", "location ns", "structure MB (1 quadrant)"});
  for (const auto& p : paper.fig6)
    where.row({std::to_string(p.n), num(median(p.regions), 1), sig((median(p.tr1_ns) - median(p.locate_ns)) / median(p.regions)),
               sig(median(p.locate_ns)), sig(median(p.megabytes))});

  c.md << "## 6. Peers, side by side on the same rays\n\n"
       << "One thread, pinned to one core. Every method is built first; each traces the workload's judged rays once (the "
          "warm-up, whose answers are judged); then " << c.level.reps << " rounds, each a fresh ray set of the same kind (a new "
          "seed) traced by every method in turn, so that a method that learns its rays (caches, branch predictors) gains "
          "nothing from repetition and the machine's drift spreads over all methods alike. Just before its timed pass each "
          "method traces, untimed, " << warm_up_rays << " rays of yet another fresh set, so that it is timed with its "
          "structure as warm as its own work leaves it, whichever method ran before it. Each cell: ns per ray (the median "
          "of the rounds), build time, memory (heap growth across the build; Embree: its memory monitor when larger), and "
          "wrong answers against the exact oracle (TR2 under `epick`: exact predicates, the test suite checks it equal to TR2 "
          "under exact rationals). A peer names only a rectangle: it is right when the ray reaches that rectangle exactly at "
          "the oracle's first-hit parameter (ties allowed), decided in rational arithmetic; \"at t = 0\" counts wrong answers "
          "where the origin is on or in a rectangle (the contract answers t = 0; peers that model sides as walls report the "
          "far wall). staircast's methods trace each set as one batch (`trace_batch` on one thread); the peers one ray at a "
          "time.\n\n"
       << "- **grid-epick**: staircast's exact uniform grid (docs/grid.md) under epick: about n cells, rectangles listed in "
          "every closed cell they meet, the walk decided by the side of each cell's far corner, the candidates by TR2's exact "
          "tests, the stop by an exact comparison of the best entry with the cell's exit line.\n"
       << "- **bvh-epick**: staircast's exact bounding-box hierarchy (docs/bvh.md) under epick: a four-wide tree over the "
          "Morton order of the rectangles' centres, node boxes rounded outwards to floats and culled by a conservative "
          "single-precision filter, every rectangle whose box passes decided by TR2's exact tests; a batch traces eight "
          "rays at once, a node of each in turn (docs/bvh.md, \"Batches\").\n"
       << "- **hybrid-epick**: the paper's section 5 proposal, the staircase partition inside the cells of a conventional "
          "subdivision: the exact grid with about one cell per 16 rectangles, whose cells listing 32 or more carry TR1 on "
          "their rectangles clipped to the cell (docs/grid.md, \"Local partitions\"); the cell names how many. Not built on W4 "
          "G = 256: there the cells are full of crossing rectangles and their partitions would take 3.2 GB (11 GB with n "
          "cells) against the lists' 6 MB, measured once by hand with this configuration.\n"
       << "- **auto-epick**, **auto-double**: `Auto_tracer_2`, the default of `trace`, `simulate` and `Ray_shooting_2`: the "
          "hierarchy when a ray is expected to cross many grid cells before its first hit, else the smaller of the grid and TR1 "
          "by their sizes estimated before building; where that is the grid on a small scene in the band where the two cross, "
          "the grid and the hierarchy timed against each other on probe batches and the faster kept (docs/manual.md, "
          "\"Choosing a method\"); the method it chose is named in the cell, and its build time includes the probe.\n"
       << "- **grid-dda**: uniform grid of about n cells over the box, rectangles listed in every cell they meet, "
          "Amanatides-Woo walk, double slab tests, stops when the cell boundary passes the best hit.\n"
       << "- **boost-rtree**: Boost.Geometry R*-tree (at most 8 per node, bulk-loaded: of 4 to 16, 4-8 was the fastest) of the rectangles; the query is "
          "`bgi::path(segment, 1)` (experimental in Boost 1.74, enabled with BOOST_GEOMETRY_INDEX_DETAIL_EXPERIMENTAL) on "
          "the segment from the origin to the box exit.\n"
       << "- **embree3**: Intel Embree 3.13 (Debian) in its best configuration found: one user-geometry box per rectangle "
          "(bounds the rectangle, intersection a float slab test answering t = 0 for an origin inside, as the contract does), "
          "rays in z = 0, single precision, one build thread. Faster than quads, built faster, and without the walls' t = 0 "
          "blindness. Ray packets (rtcIntersect4/8/16) are not used: the other methods trace one ray at a time too.\n"
       << "- **embree3-quads**: the same library with each rectangle as four quads standing on its sides (Embree's own "
          "watertight quad test): an origin inside a rectangle sees its far wall.\n"
       << "- CGAL's AABB_tree (optional in the issue) is not measured.\n\n"
       << "Workloads: W1 the paper's scene, rays from the 45 x 45 origins in all quadrants; W2 dense (sides U(0, 0.5/sqrt(n))); "
          "W3 the real layouts with corner-aimed, axis-parallel and integer rays; W4 integer grid scenes with integer rays.\n\n"
       << t.str() << "\n![W1](peers_W1.svg)\n\n![W2](peers_W2.svg)\n\n"
       << "### Targets (auto under epick: exact at float speed)\n\n"
       << "Rule: `auto-epick` is within 1.25x of the fastest float peer of the row on W1 and W2 from n = 1000, on every W3 layout, and within 1.1x of TR1 on W4 "
          "and the mesh, with 0 wrong answers and at most 100 bytes per rectangle on W1-W3 (heap growth across the build, "
          "the tracer's copy of the scene included).\n\n" << targets.str() << "\n"
       << "### Where the time goes\n\n"
       << "On W1 a ray travels a distance independent of n (section 4), so TR1 crosses 0.38 sqrt(n) regions and the grid "
          "walk crosses about as many cells: both are Theta(sqrt n) per ray. A bounding-box hierarchy (Embree's, or "
          "staircast's bvh) is Theta(sqrt n) too on such a ray, since a line crosses about sqrt(m) of the m boxes of one "
          "level, but with a smaller constant: near the leaves its boxes hug their rectangles, so that most of them are "
          "skipped by the test in their parent, four at a time. The comparison is then one of constants. A node of the "
          "bvh is a few single-precision vector operations, and one ray's walk is a chain of them, each waiting for the "
          "one before (the node's load, the test, the choice of the child); its batch interleaves eight rays' walks, so "
          "that their chains overlap and a node's memory has eight steps to arrive. A grid cell step touches one cell list "
          "and a rectangle or two, its exit side decided by an exact side test. TR1's cost per region crossed (paper "
          "workload, epick, from section 2):\n\n"
       << where.str() << '\n'
       << "A region step is a binary search of a few candidate edges (exact side tests) and the wall test; the candidates "
          "come from the crossed edge's own record (its span: the ranges of its Mf pieces together), so a step reads the "
          "records of one region, and once the structure outgrows the caches each step waits for memory about once "
          "(less where the structure is large: each probe asks for the next region's first probe, and far beyond the "
          "caches the ray's line is walked in pieces from the anchor rows it crosses, up to eight interleaved, so that "
          "their waits overlap; docs/tr1.md). docs/benchmarks.md has the profiles and the memory latency.\n\n"
       << "### Batch throughput (TR1, epick, 40000 random rays, all cores)\n\n" << bt.str() << '\n';
  Peer_summary summary;
  for (const auto& r : rows) {
    if (r.workload.rfind("W4", 0) != 0 || find(r, "hybrid-epick").rays == 0) continue;
    const Method_result &h = find(r, "hybrid-epick"), &g = find(r, "grid-epick"), &t1 = find(r, "tr1-epick");
    summary.overlap_row = r.workload + " n = " + std::to_string(r.n);
    summary.hybrid_locals = h.chosen;
    summary.hybrid_ns = h.ns_per_ray;
    summary.grid_ns = g.ns_per_ray;
    summary.overlap_tr1_ns = t1.ns_per_ray;
    summary.hybrid_bytes = h.bytes;
    summary.grid_bytes = g.bytes;
    summary.overlap_tr1_bytes = t1.bytes;
  }
  for (const auto& r : rows) {
    if (r.workload != "W1 paper" || r.n < summary.n) continue;
    summary.n = r.n;
    summary.tr1_ns = find(r, "tr1-epick").ns_per_ray;
    summary.best_peer_ns = std::nan("");
    summary.best_peer.clear();
    for (const std::string peer : {"grid-dda", "boost-rtree", "embree3"}) {
      const Method_result& m = find(r, peer);
      if (m.rays && !(m.ns_per_ray >= summary.best_peer_ns)) {
        summary.best_peer_ns = m.ns_per_ray;
        summary.best_peer = peer;
      }
    }
  }
  return summary;
}

// The float methods' failure map: every family of `generate hard` (validate/hard_cases.h), each method's wrong
// answers by the judge of `staircast judge` (ties allowed), staircast's own rounded kernel beside the peers.
void section_failure_map(Context& c)
{
  const Scene_2<double>* placed = nullptr;
  for (const auto& [name, scene] : c.real_scenes)
    if (name == "asap7_aes_placed") placed = &scene;
  const std::vector<staircast::Hard_family> families = staircast::hard_families(1, placed);
  const std::vector<std::string> methods = {"tr1-epick", "tr1-double", "grid-double", "grid-dda", "boost-rtree", "embree3", "embree3-quads"};
  std::vector<std::string> header = {"family", "rays"};
  for (const auto& m : methods) header.push_back(m);
  Markdown_table t(header);
  Csv_file csv(c.dir + "/failure_map.csv", {"family", "rays", "method", "wrong", "wrong_origin_on_rectangle"});
  for (const auto& f : families) {
    c.progress("failure map: " + f.name);
    const Scene_2<double> scene(f.scene.rectangles());  // as generate hard writes it
    Measure_options once;
    once.reps = 0;
    const Method_result oracle = measure("epick", "tr2", scene, f.rays, once);
    std::vector<std::string> cells = {"`" + f.name + "`", std::to_string(f.rays.size())};
    for (const auto& m : methods) {
      std::unique_ptr<Prepared_method> p;
      if (own_method(m) || m == "grid-double") {
        const std::size_t dash = m.find('-');
        const std::string kernel = m.substr(dash + 1), method = m.substr(0, dash);
        p = dispatch_kernel(kernel, [&](auto k) { return prepare_method<decltype(k)>(method, scene); });
      } else if (peer_available(m)) {
        p = prepare_peer(m, scene);
      }
      if (!p) {
        cells.push_back("not built");
        continue;
      }
      p->trace(f.rays, true);
      const Judgement j = judge_first_rectangle(scene, f.rays, p->result.answers, oracle.answers);
      cells.push_back(std::to_string(j.wrong) + (j.wrong_origin_in_rectangle ? " (" + std::to_string(j.wrong_origin_in_rectangle) + " at t = 0)" : ""));
      csv.row(f.name, f.rays.size(), m, j.wrong, j.wrong_origin_in_rectangle);
    }
    t.row(cells);
  }
  c.md << "### The float methods' failure map\n\n"
       << "Every family of `staircast generate hard` (docs/judge.md: the files another tracer can run), each method's wrong "
          "answers as `staircast judge` counts them (a tied rectangle is right; \"at t = 0\": the origin on or in a "
          "rectangle). `tr1-epick` is the exact reference; `tr1-double` and `grid-double` are staircast's own methods under "
          "the rounded double kernel, next to the float peers. Data: failure_map.csv.\n\n"
       << t.str() << '\n';
}

// ------------------------------------------------------------------------------------------------------
// The paper's claims (end of section 4): each judged on the paper's own quantity, by a printed rule.

// The claims' subsection of section 4: verdicts, the project's own choices, the table.
std::string claims_section(const std::vector<Claim>& claims)
{
  std::ostringstream s;
  s << "### The paper's claims\n\n"
    << "Each statement of the paper, in English, judged on the paper's own quantity by the rule printed beside it, from "
       "the numbers of this report (claims.csv has the deciding value and the rule's bounds of every row): `confirmed` "
       "when the value lies in the rule's first interval, `differs` when only in its second (the statement's kind "
       "holds, its number does not), `refuted` outside both, `not tested` when nothing was measured. Where work and "
       "time could disagree (beyond the caches a region step waits for memory), the work has a row of its own.\n\n"
    << "The project's choices, not the paper's: n2 read as the drops that end in free space; point location by an "
       "anchor grid (the paper used Asano's bucketing); the narrowing timed by default is the crossed edge's span "
       "(the paper's steps 5-6, Mf pieces then [Ms, Mt], are timed beside it in `narrowing_below_log`); the 45 x 45 "
       "evenly spaced origins taken at the cells' centres of the box; widths and heights drawn independently; exact "
       "predicates (`epick`) in sections 1-2, where the paper used plain floating point, so Fig. 5's claims are "
       "judged under `double` with the rays' generation in every time, as the paper measured.\n\n"
    << claims_table(claims) << '\n';
  return s.str();
}

// What the claims measure beyond sections 1-6: the paper's AL1 as written against the sweep, and the cost of
// one structure per direction quadrant.
struct Claim_measurements {
  std::vector<std::pair<double, double>> naive_al1_ms, sweep_ms;  // (n, ms)
  std::size_t quadrants_n = 0;
  double one_quadrant_mb = 0, four_quadrants_mb = 0, one_quadrant_ms = 0, four_quadrants_ms = 0;
};

Claim_measurements measure_for_claims(Context& c)
{
  Claim_measurements m;
  const std::vector<std::size_t> al1_n = c.level.name == "quick" ? std::vector<std::size_t>{100, 300, 1000}
                                                                 : std::vector<std::size_t>{100, 300, 1000, 3000};
  for (std::size_t n : al1_n) {
    c.progress("claims: the paper's AL1 as written, n = " + std::to_string(n));
    const Scene_2<double> scene = staircast::generate_paper_scene(n, 5000 + n);
    std::unique_ptr<staircast::Staircase_partition_2<double>> part;
    const double sweep = time_once([&] { part = std::make_unique<staircast::Staircase_partition_2<double>>(scene, staircast::Quadrant_2::all()[0]); });
    volatile std::size_t sink = 0;
    const double naive = time_once([&] { sink = sink + staircast::naive_al1(part->keys(), n).n1; });
    m.naive_al1_ms.emplace_back(double(n), naive * 1e3);
    m.sweep_ms.emplace_back(double(n), sweep * 1e3);
  }
  m.quadrants_n = c.level.name == "quick" ? 10000 : 100000;
  c.progress("claims: one structure per direction, n = " + std::to_string(m.quadrants_n));
  const Scene_2<double> scene = staircast::generate_paper_scene(m.quadrants_n, 31);
  for (int quadrants : {1, 4}) {
    const std::size_t before = heap_in_use();
    std::unique_ptr<staircast::Staircase_tracer_2<staircast::Ray_shooting_traits_2<staircast::Kernel_epick>>> tr1;
    const double seconds = time_once([&] {
      tr1 = std::make_unique<staircast::Staircase_tracer_2<staircast::Ray_shooting_traits_2<staircast::Kernel_epick>>>(scene);
      for (int q = 0; q < quadrants; ++q) tr1->partition(staircast::Quadrant_2::all()[static_cast<std::size_t>(q)]);
    });
    const double mb = double(heap_growth(before)) / 1048576.0;
    (quadrants == 1 ? m.one_quadrant_mb : m.four_quadrants_mb) = mb;
    (quadrants == 1 ? m.one_quadrant_ms : m.four_quadrants_ms) = seconds * 1e3;
  }
  return m;
}

// The least-squares exponent b of y = a x^b over the medians of two measurements of a sweep.
double sweep_exponent(const std::vector<Sweep_point>& sweep, const std::function<double(const Sweep_point&)>& x,
                      const std::function<double(const Sweep_point&)>& y)
{
  std::vector<std::pair<double, double>> points;
  for (const auto& p : sweep) points.emplace_back(x(p), y(p));
  return fitted_exponent(points);
}

std::vector<Claim> paper_claims(const Paper_results& paper, const Formula_results& f, const Peer_summary& peers, const Claim_measurements& m)
{
  const double inf = std::numeric_limits<double>::infinity();
  const auto& f5 = paper.fig5;
  const auto& f6 = paper.fig6;
  const Sweep_point& big5 = f5.back();
  const Sweep_point& big6 = f6.back();
  const auto n_of = [](const Sweep_point& p) { return double(p.n); };
  const auto med = [](std::vector<double> Sweep_point::*v) { return [v](const Sweep_point& p) { return median(p.*v); }; };
  const std::string span6 = "n = " + std::to_string(f6.front().n) + " ... " + std::to_string(big6.n);
  const std::string span5 = "n = " + std::to_string(f5.front().n) + " ... " + std::to_string(big5.n);
  std::vector<Claim> claims;
  const auto add = [&](Claim c) { claims.push_back(std::move(c)); };

  add({"formulas", "2",
       "the vertices, edges and regions number m_p = 3n + n1 - n2 + 4, m_e = 4n + 2n1 - 2n2 + 4, m_b = n + n1 - n2 + 1",
       std::to_string(f.partitions) + " quadrant partitions (random, degenerate, real): formula = partition = CGAL arrangement in " +
           std::to_string(f.partitions - f.inconsistent) + "; n2 read as the drops that end in free space (the project's reading: "
           "the paper's definition says points on the sides, its count 2(n - n2) forces this one)",
       "partitions that disagree", double(f.inconsistent), {0, 0}, {0, 0}});

  const auto& ch = f.chains.back();
  const auto& ch0 = f.chains.front();
  add({"regions_sqrt_2n", "2, appendix",
       "for very small, uniformly spread rectangles the number of regions is sqrt(2n) on average (the appendix's model: n points)",
       "the point model (c = 0): " + num(ch.chains_points, 1) + " chains at n = " + std::to_string(ch.n) + " against sqrt(2n) = " +
           num(ch.sqrt_2n, 1) + " (BDJ's mean " + num(ch.bdj, 1) + "); " + num(ch0.chains_points, 1) + " against " + num(ch0.sqrt_2n, 1) +
           " at n = " + std::to_string(ch0.n) + "; the paper's rectangles (c = 2.5) have m_b = " + num(ch.regions_paper, 1) + " regions",
       "chains / sqrt(2n) at the largest n", ch.chains_points / ch.sqrt_2n, {0.9, 1.1}, {0.5, 2}});

  add({"regions_crossed_sqrt_n", "3",
       "with the ray's path length fixed, the regions a ray crosses are proportional to all regions, so to sqrt(n)",
       "regions crossed per ray ~ n^" + num(fig6_exponent(f6, &Sweep_point::regions), 3) + " (least squares, " + span6 + ")",
       "exponent of regions crossed", fig6_exponent(f6, &Sweep_point::regions), {0.4, 0.6}, {0.25, 0.75}});

  const auto traversal = [](const Sweep_point& p) { return median(p.tr1_ns) - median(p.locate_ns); };
  const double trav_exp = sweep_exponent(f6, n_of, traversal);
  add({"tr1_tracing_time_sqrt_n", "4, Fig. 6", "the time spent tracing (point location apart) is about proportional to sqrt(n)",
       "TR1 traversal ns per ray ~ n^" + num(trav_exp, 3) + " (" + sig(traversal(f6.front())) + " ns to " + sig(traversal(big6)) +
           " ns, " + span6 + ", epick; beyond the caches each region waits for memory)",
       "exponent of traversal time", trav_exp, {0.4, 0.6}, {0.25, 0.75}});

  const auto searched = [](const Sweep_point& p) { return median(p.regions) * median(p.range); };
  const double work_exp = sweep_exponent(f6, n_of, searched);
  add({"tr1_tracing_work_sqrt_n", "4, Fig. 6", "the same statement read as work: what tracing does grows about as sqrt(n)",
       "candidate edges searched per ray (regions x range) ~ n^" + num(work_exp, 3) + " (" + span6 + ")", "exponent of edges searched",
       work_exp, {0.4, 0.6}, {0.25, 0.75}});

  const double loc_ratio = median(big6.locate_ns) / median(f6.front().locate_ns);
  add({"location_time_constant", "4, Fig. 6", "the time of point location is almost constant whatever n",
       "point location " + sig(median(f6.front().locate_ns)) + " ns at n = " + std::to_string(f6.front().n) + ", " + sig(median(big6.locate_ns)) +
           " ns at n = " + std::to_string(big6.n) + " (the project's anchor grid, not Asano's bucketing)",
       "location time, largest n / smallest n", loc_ratio, {0, 2}, {0, 2}});
  const double loc_work = (median(big6.location_regions) + 1) / (median(f6.front().location_regions) + 1);
  add({"location_work_constant", "4, Fig. 6", "the same statement read as work: point location does about the same whatever n",
       "regions walked by point location " + num(median(f6.front().location_regions), 2) + " and " + num(median(big6.location_regions), 2) +
           " (one anchor lookup each)",
       "(regions walked + 1), largest n / smallest n", loc_work, {0, 2}, {0, 2}});

  const double tr2_exp = sweep_exponent(f5, n_of, med(&Sweep_point::tr2_double_ms));
  add({"tr2_linear", "4, Fig. 5", "TR2's time is proportional to the number of rectangles (it examines every one)",
       "TR2 time ~ n^" + num(tr2_exp, 3) + " under double (" + span5 + ")", "exponent of TR2 time", tr2_exp, {0.9, 1.1}, {0.7, 1.3}});

  add({"tr3_fewer_rectangles", "4, Fig. 5", "TR3 examines fewer rectangles than TR2",
       "TR3 examines " + num(median(big5.tr3_examined), 1) + " rectangles per ray at n = " + std::to_string(big5.n) + " (TR2: all " +
           std::to_string(big5.n) + "); " + num(median(f5.front().tr3_examined), 1) + " of " + std::to_string(f5.front().n) + " at n = " +
           std::to_string(f5.front().n),
       "TR3 rectangles examined / n at the largest n", median(big5.tr3_examined) / double(big5.n), {0, 0.5}, {0, 1}});

  // TR3 ns per ray = a * examined + b * log2(n): the binary searches' share at the smallest n.
  double sxx = 0, sxy = 0, syy = 0, sxt = 0, syt = 0;
  for (const auto& p : f5) {
    const double x = median(p.tr3_examined), y = std::log2(double(p.n)), t = median(p.tr3_double_ms) * 1e6 / 2025.0;
    sxx += x * x, sxy += x * y, syy += y * y, sxt += x * t, syt += y * t;
  }
  const double det = sxx * syy - sxy * sxy;
  const double a = det > 0 ? (sxt * syy - syt * sxy) / det : std::nan(""), b = det > 0 ? (sxx * syt - sxy * sxt) / det : std::nan("");
  const double t0 = median(f5.front().tr3_double_ms) * 1e6 / 2025.0;
  const double log_share = b * std::log2(double(f5.front().n)) / t0;
  add({"tr3_log_term", "4, Fig. 5", "TR3's time is not proportional to n: the log(n) term of its binary search appears",
       "least squares TR3 ns per ray = " + num(a, 2) + " x examined + " + num(b, 2) + " x log2(n) (double, " + span5 +
           "); at n = " + std::to_string(f5.front().n) + " the log term is " + sig(b * std::log2(double(f5.front().n))) + " ns of TR3's " +
           sig(t0) + " ns" + (log_share > 1 ? std::string(" (a share above 1: the fit has no constant term)") : std::string()),
       "log term / TR3's time at the smallest n", log_share, {0.1, inf}, {0, inf}});

  const double x12 = crossover_n(f5, &Sweep_point::tr1_double_ms, &Sweep_point::tr2_double_ms, &Sweep_point::rng_ms);
  const double x13 = crossover_n(f5, &Sweep_point::tr1_double_ms, &Sweep_point::tr3_double_ms, &Sweep_point::rng_ms);
  const auto crossing = [&](double x) { return std::isfinite(x) ? "n = " + num(x, 0) : std::string("never up to n = ") + std::to_string(big5.n); };
  add({"crossover_tr1_tr2", "4, Fig. 5", "TR1 is better from about n = 80 (after comparing all three methods)",
       "TR1 overtakes TR2 at " + crossing(x12) + " under double with the rays' generation in every time (the paper's setting); " +
           crossing(crossover_n(f5, &Sweep_point::tr1_double_ms, &Sweep_point::tr2_double_ms)) + " without it; " +
           crossing(crossover_n(f5, &Sweep_point::tr1_ms, &Sweep_point::tr2_ms)) + " under epick",
       "crossover n", x12, {40, 160}, {0, double(big5.n)}});
  add({"crossover_tr1_tr3", "4, Fig. 5", "TR1 is better from about n = 80 (after comparing all three methods)",
       "TR1 overtakes TR3 at " + crossing(x13) + " under double with the rays' generation; " +
           crossing(crossover_n(f5, &Sweep_point::tr1_double_ms, &Sweep_point::tr3_double_ms)) + " without it; " +
           crossing(crossover_n(f5, &Sweep_point::tr1_ms, &Sweep_point::tr3_ms)) + " under epick",
       "crossover n", x13, {40, 160}, {0, double(big5.n)}});

  double hmin = 1, hmax = 0;
  for (const auto& p : f6) {
    hmin = std::min(hmin, median(p.hit_fraction));
    hmax = std::max(hmax, median(p.hit_fraction));
  }
  add({"free_path_constant", "4", "sides drawn from (0, 2.5/n) keep the ray's path length independent of n on average",
       "the fraction of rays that hit a rectangle is between " + num(100 * hmin, 1) + "% and " + num(100 * hmax, 1) + "% (" + span6 + ")",
       "spread of the hit fraction", hmax - hmin, {0, 0.1}, {0, 0.2}});

  const double steps = (std::log2(median(big6.range)) + 1) / (std::log2(median(big6.chain_length)) + 1);
  add({"narrowing_below_log", "3",
       "passing one region takes at most O(log(edges on its boundary)), and less, since the range of the next edges is limited",
       "at n = " + std::to_string(big6.n) + " a region's lower chain has " + num(median(big6.chain_length), 1) + " edges, the search " +
           num(median(big6.range), 2) + " candidates (the project's edge span); TR1 " + sig(median(big6.tr1_ns)) + " ns per ray, " +
           sig(median(big6.tr1_mf_ns)) + " ns with the paper's steps 5-6 (Mf pieces, then [Ms, Mt])",
       "search steps narrowed / over the whole chain", steps, {0, 0.9}, {0, 1}});

  const double naive_exp = fitted_exponent(m.naive_al1_ms), sweep_exp = fitted_exponent(m.sweep_ms);
  add({"al1_quadratic", "2", "the computing time of AL1 is O(n^2)",
       "the paper's AL1 as written: time ~ n^" + num(naive_exp, 2) + " (n = " + num(m.naive_al1_ms.front().first, 0) + " ... " +
           num(m.naive_al1_ms.back().first, 0) + ", " + sig(m.naive_al1_ms.back().second) + " ms at the largest); the project's sweep "
           "(docs/algorithm.md section 11, with keys, AL2 and Mf): n^" + num(sweep_exp, 2) + ", " + sig(m.sweep_ms.back().second) + " ms",
       "exponent of the paper's AL1", naive_exp, {1.7, 2.3}, {0, 2.3}});

  const auto after_keys = [](const Sweep_point& p) { return median(p.partition_ms) - median(p.keys_ms); };
  const double al2_exp = sweep_exponent(f6, med(&Sweep_point::m_e), after_keys);
  add({"al2_linear", "2", "the computing time of AL2 is O(m_e)",
       "AL2 is not timed apart: the build after the keys (AL1 sweep, AL2, Mf/Ms/Mt) ~ m_e^" + num(al2_exp, 3) + " (" + span6 + ")",
       "exponent in m_e of the build after the keys", al2_exp, {0.8, 1.2}, {0.8, 1.5}});

  const double loc_build_exp = sweep_exponent(f6, med(&Sweep_point::m_p), med(&Sweep_point::location_ms));
  add({"location_preprocessing_linear", "2", "the preprocessing of point location takes O(m_p) time on average (Asano's bucketing)",
       "the project's anchor grid: build time ~ m_p^" + num(loc_build_exp, 3) + " (" + span6 + ")", "exponent in m_p of the location build",
       loc_build_exp, {0.8, 1.2}, {0.8, 1.5}});

  const double tr1_tests = median(big5.regions) + 1, tr2_tests = median(big5.paper_tr2_tests);
  add({"few_intersection_tests", "5", "the number of intersection computations is small",
       "per ray at n = " + std::to_string(big5.n) + ": TR1 " + num(tr1_tests, 1) + " (one crossing per region crossed, the answer's "
           "included), the paper's TR2 " + num(tr2_tests, 1) + " (every rectangle its filter passes), TR3 " + num(median(big5.tr3_examined), 1),
       "TR1 / TR2 intersection computations", tr1_tests / tr2_tests, {0, 0.5}, {0, 1}});

  add({"separate_data_per_direction", "5", "a drawback: separate data must be prepared for each direction of the rays",
       "at n = " + std::to_string(m.quadrants_n) + ": one quadrant's structure " + sig(m.one_quadrant_mb) + " MB in " + sig(m.one_quadrant_ms) +
           " ms, all four " + sig(m.four_quadrants_mb) + " MB in " + sig(m.four_quadrants_ms) + " ms (the keys' sort shared)",
       "memory of four structures / one", m.four_quadrants_mb / m.one_quadrant_mb, {3, 5}, {1.5, inf}});

  const double best_baseline = std::min(median(big5.tr2_double_ms), median(big5.tr3_double_ms));
  add({"effective_method", "5", "the numerical experiments confirm it is an effective method (against TR2 and TR3)",
       "at n = " + std::to_string(big5.n) + " TR1 takes " + sig(median(big5.tr1_double_ms)) + " ms for the 2025 rays, TR2 " +
           sig(median(big5.tr2_double_ms)) + ", TR3 " + sig(median(big5.tr3_double_ms)) + " (double)",
       "TR1 / the faster of TR2, TR3 at the largest n", median(big5.tr1_double_ms) / best_baseline, {0, 1}, {0, 1}});
  add({"effective_against_peers", "5, set against section 6",
       "the same conclusion against what a user would choose today (not the paper's comparison)",
       "W1 at n = " + std::to_string(peers.n) + ": TR1 (epick) " + sig(peers.tr1_ns) + " ns per ray, the fastest peer (" + peers.best_peer +
           ") " + sig(peers.best_peer_ns) + " ns",
       "TR1 / the fastest peer", peers.tr1_ns / peers.best_peer_ns, {0, 1}, {0, 2}});
  add({"partition_in_subdivision_pays", "5 (future work)",
       "the partition can serve as the data structure inside the cells of a conventional space subdivision",
       peers.overlap_row + ": the hybrid (grid of n/16 cells, TR1 in the " + peers.hybrid_locals + " of 32 or more) " + sig(peers.hybrid_ns) +
           " ns per ray, " + sig(double(peers.hybrid_bytes) / 1048576.0) + " MB; the grid's lists alone " + sig(peers.grid_ns) + " ns, " +
           sig(double(peers.grid_bytes) / 1048576.0) + " MB; TR1 alone " + sig(peers.overlap_tr1_ns) + " ns, " +
           sig(double(peers.overlap_tr1_bytes) / 1048576.0) + " MB",
       "hybrid / the faster of the grid and TR1, ns per ray", peers.hybrid_ns / std::min(peers.grid_ns, peers.overlap_tr1_ns), {0, 1}, {0, 1}});
  // (On W4 G = 256 the hybrid is not built: its local partitions would take gigabytes, section 6.)
  return claims;
}

// Fig. 7's builds again, at the end of the run, one quadrant per scene as in section 3 (median of 5 scenes),
// with their page faults: by then the allocator reuses memory this process has touched before, where each
// build of section 3 was the first of its size and faulted in memory fresh from the kernel.
std::string fig7_rebuilt(Context& c, const std::vector<Sweep_point>& sweep)
{
  Markdown_table t({"n", "section 3: build ms", "page faults", "rebuilt at the end: build ms", "page faults"});
  for (const Sweep_point& p : sweep) {
    if (p.n > 100000) break;
    c.progress("Fig. 7: rebuilt at the end, n = " + std::to_string(p.n));
    std::vector<double> ms, faults;
    for (int rep = 0; rep < 5; ++rep) {
      const Scene_2<double> scene = staircast::generate_paper_scene(p.n, 7000 + static_cast<std::uint64_t>(rep));
      const std::size_t before = minor_page_faults();
      ms.push_back(time_once([&] { staircast::Staircase_partition_2<double> part(scene, staircast::Quadrant_2::all()[0]); }) * 1e3);
      faults.push_back(double(minor_page_faults() - before));
    }
    t.row({std::to_string(p.n), sig(median(p.partition_ms)), num(median(p.page_faults), 0), sig(median(ms)), num(median(faults), 0)});
  }
  return "The same partitions built again at the end of the run, when the allocator hands out memory this process has "
         "touched before (each build of the table above was the first of its size: its arrays came fresh from the "
         "kernel, a page fault for each page first touched; glibc maps blocks above its mmap threshold, 128 KiB at "
         "first, anew):\n\n" + t.str() + "\n";
}

// ------------------------------------------------------------------------------------------------------
// Section 8: accuracy over many bounces (scenes with materials, staircast simulate).

void section_bounces(Context& c, const std::vector<std::string>& scenes)
{
  c.md << "## 8. Accuracy over many bounces\n\n"
       << "The scenes with materials of `scenes/` (docs/simulate.md) simulated under every kernel with TR1; the reference "
          "is the exact kernel's path. Per kernel: time per interaction (path event), how many paths leave the exact hit "
          "points (`first_inexact`: rounding has moved a point) and how many leave the exact sequence of rectangles and "
          "features (`first_divergent`: the rounded path has gone elsewhere), with the earliest such bounce.\n\n";
  Markdown_table t({"scene", "kernel", "paths", "events", "us per event", "paths off the exact points", "paths diverged",
                    "earliest divergent bounce"});
  Csv_file csv(c.dir + "/bounces.csv", {"scene", "kernel", "paths", "events", "us_per_event", "inexact", "diverged"});
  for (const std::string& path : scenes) {
    const std::string name = std::filesystem::path(path).stem().string();
    Simulate_args a;
    a.scene = path;
    c.progress("bounces: " + name + " under exact");
    const Sim_result exact = simulate_by_kernel("exact", a);
    for (const char* k : kernel_names) {
      c.progress(std::string("bounces: ") + name + " under " + k);
      const Sim_result r = std::string(k) == "exact" ? exact : simulate_by_kernel(k, a);
      std::size_t events = 0, inexact = 0, diverged = 0;
      long long earliest = -1;
      for (std::size_t i = 0; i < r.paths.size(); ++i) {
        events += r.paths[i].events.size();
        const Path_divergence d = divergence(r.paths[i], exact.paths.at(i));
        inexact += d.first_inexact >= 0;
        diverged += d.first_divergent >= 0;
        if (d.first_divergent >= 0 && (earliest < 0 || d.first_divergent < earliest)) earliest = d.first_divergent;
      }
      const double us = r.seconds * 1e6 / double(std::max<std::size_t>(1, events));
      csv.row(name, k, r.paths.size(), events, us, inexact, diverged);
      t.row({name, k, std::to_string(r.paths.size()), std::to_string(events), sig(us), std::to_string(inexact), std::to_string(diverged),
             earliest < 0 ? "never" : std::to_string(earliest)});
    }
  }
  // An all-absorber scene: the simulator must cost what the tracer costs.
  const auto scene = staircast::generate_paper_scene(10000, 21);
  const Rays rays = staircast::generate_paper_rays(scene.box(), 45, 22, staircast::Ray_quadrants::all);
  c.progress("bounces: absorber-only overhead");
  const auto [trace_ns, simulate_ns] = absorber_overhead<staircast::Kernel_epick>(scene, rays, std::max(5, c.level.reps));
  const double overhead = simulate_ns / trace_ns - 1;
  c.md << t.str() << '\n'
       << "Simulation time includes building the TR1 structures the paths need. The `exact` rows are the reference "
          "(zero by definition). In the glass scene `epeck` and `exact` run as `epeck-sqrt` (exact refraction, "
          "docs/simulate.md), and points are compared as their nearest doubles there.\n\n"
       << "All-absorber scene (paper scene n = 10^4, 2025 rays in all quadrants, epick, structures built beforehand, "
          "median of interleaved passes): `first_hit` " << sig(trace_ns) << " ns/ray, the simulator " << sig(simulate_ns)
       << " ns/ray: " << (overhead >= 0 ? "+" : "") << num(100 * overhead, 1) << "% (target within 5%: "
       << (std::abs(overhead) <= 0.05 ? "met" : "**missed**") << ").\n\n";
}

// ------------------------------------------------------------------------------------------------------

std::string machine_description()
{
  std::string model = "unknown CPU";
  std::ifstream cpu("/proc/cpuinfo");
  for (std::string line; std::getline(cpu, line);)
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  std::ostringstream s;
  s << model << ", " << std::thread::hardware_concurrency() << " hardware threads; g++ " << __VERSION__ << "; CGAL " << CGAL_VERSION_STR
    << ", Boost " << BOOST_VERSION / 100000 << "." << BOOST_VERSION / 100 % 1000;
  return s.str();
}

}  // namespace

int run_report(const Report_args& args)
{
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    throw std::runtime_error("report: gnuplot not found (Debian package gnuplot-nox; .ci/install-deps.sh installs it)");
  Context c;
  c.dir = args.out;
  c.level = level_of(args.level);
  // Input first: a bad scene file stops the report before anything is written.
  for (const auto& path : args.real_scenes) c.real_scenes.emplace_back(std::filesystem::path(path).stem().string(), staircast::read_scene<double>(path));
  for (const auto& path : args.optical_scenes) staircast::read_optical_scene<double>(path);
  std::filesystem::create_directories(c.dir);

  // One core for every single-thread measurement (section 6 leaves it for the batch test only).
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(sched_getcpu() >= 0 ? sched_getcpu() : 0, &one);
  sched_setaffinity(0, sizeof(one), &one);

  const Stopwatch clock;
  const Paper_results paper = section_paper(c);
  const Formula_results formulas = section_formulas(c);
  const std::size_t claims_at = c.md.str().size();  // the claims close section 4, judged once section 6 is measured
  section_accuracy(c);
  const Peer_summary peers = section_peers(c, paper);
  section_failure_map(c);
  const std::vector<Claim> claims = paper_claims(paper, formulas, peers, measure_for_claims(c));
  write_claims_csv(c.dir + "/claims.csv", claims);
  std::string body = c.md.str();
  body.insert(claims_at, claims_section(claims));
  c.md.str(body);
  c.md.seekp(0, std::ios_base::end);
  c.progress("pictures");
  c.md << "## 7. Pictures\n\n" << write_partition_pictures(c.dir) << '\n';
  section_bounces(c, args.optical_scenes);
  {
    std::string text = c.md.str();
    text.insert(paper.fig7_text_at, fig7_rebuilt(c, paper.fig6));
    c.md.str(text);
    c.md.seekp(0, std::ios_base::end);
  }

  std::ofstream out(c.dir + "/report.md");
  out << "# staircast report\n\n"
      << "Level `" << c.level.name << "` (`staircast report" << (c.level.name == "default" ? "" : " --" + c.level.name) << "`), written in " << num(clock.seconds(), 0)
      << " s on: " << machine_description() << ". Embree: " << (peer_available("embree3") ? "3.13 (libembree-dev)" : "not built in")
      << ". Real scenes: " << (c.real_scenes.empty() ? "none found" : std::to_string(c.real_scenes.size()) + " from " + args.real_scenes_origin)
      << ".\n\nRaw numbers: the CSV files beside this report; figures drawn by gnuplot from them.\n\n"
      << c.md.str();
  if (!out) throw std::runtime_error("report: cannot write " + c.dir + "/report.md");
  c.progress.line.clear();
  std::cout << "report written to " << c.dir << "/report.md\n";
  return 0;
}

}  // namespace staircast_app
