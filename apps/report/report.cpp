// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// `staircast report`: the paper's experiments, the formulas, what accuracy costs, and the peers, as
// Markdown with SVG figures (gnuplot) and the raw CSV beside them. Sections and workloads: docs/report.md.
#include "../commands.h"
#include "../robustness_instances.h"
#include "document.h"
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
#include <staircast/validate/robustness.h>

#include <CGAL/version.h>
#include <boost/version.hpp>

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
  std::vector<double> tr1_ms, tr2_ms, tr3_ms;  // total tracing time of the 45 x 45 rays, per scene
  std::vector<double> tr1_ns, locate_ns, regions, location_regions, range, hit_fraction;
  std::vector<double> keys_ms, partition_ms, location_ms, stabbing_ms, megabytes;
  std::size_t disagreements = 0, rays_checked = 0;
};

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
    const Method_result tr1 = measure("epick", "tr1", scene, rays, o);
    const double to_ms = double(rays.size()) / 1e6;
    p.tr1_ms.push_back(tr1.ns_per_ray * to_ms);
    p.tr1_ns.push_back(tr1.ns_per_ray);
    p.locate_ns.push_back(tr1.locate_ns_per_ray);
    p.regions.push_back(tr1.regions_per_ray);
    p.location_regions.push_back(tr1.location_regions_per_ray);
    p.range.push_back(tr1.candidate_range);
    p.hit_fraction.push_back(double(std::count_if(tr1.answers.begin(), tr1.answers.end(),
                                                  [](const Answer& a) { return a.kind == staircast::Hit_kind::hit; })) /
                             double(rays.size()));
    p.keys_ms.push_back(tr1.keys_seconds * 1e3);
    p.partition_ms.push_back((tr1.keys_seconds + tr1.partition_seconds) * 1e3);
    p.location_ms.push_back(tr1.location_seconds * 1e3);
    p.stabbing_ms.push_back(tr1.stabbing_seconds * 1e3);
    p.megabytes.push_back(double(tr1.bytes) / 1048576.0);
    if (baselines) {
      const Method_result tr2 = measure("epick", "tr2", scene, rays, o);
      const Method_result tr3 = measure("epick", "tr3", scene, rays, o);
      p.tr2_ms.push_back(tr2.ns_per_ray * to_ms);
      p.tr3_ms.push_back(tr3.ns_per_ray * to_ms);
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

// The n where TR1's time crosses the baseline's, interpolated in log-log between the measured points.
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
};

Paper_results section_paper(Context& c)
{
  Paper_results r;
  for (std::size_t n : c.level.fig5_n) r.fig5.push_back(sweep_point(c, n, c.level.fig5_scenes, true));
  for (std::size_t n : c.level.fig6_n) r.fig6.push_back(sweep_point(c, n, c.level.fig6_scenes, false, true));
  interleave_tr1_times(c, r.fig6, c.level.fig6_scenes);

  // ---- Fig. 5 ----
  {
    Csv_file csv(c.dir + "/fig5.csv", {"n", "tr1_ms", "tr2_ms", "tr3_ms", "scenes"});
    Markdown_table t({"n", "TR1 ms", "TR2 ms", "TR3 ms", "TR2/TR1", "TR3/TR1", "scenes"});
    std::size_t disagree = 0, checked = 0;
    for (const auto& p : r.fig5) {
      const double a = median(p.tr1_ms), b = median(p.tr2_ms), d = median(p.tr3_ms);
      csv.row(p.n, a, b, d, p.tr1_ms.size());
      t.row({std::to_string(p.n), sig(a), sig(b), sig(d), num(b / a, 1), num(d / a, 1), std::to_string(p.tr1_ms.size())});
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
         << "The paper's workload (corners uniform in (0,1)^2, sides U(0, 2.5/n); 45 x 45 origins at cell centres, "
            "directions dx ~ U[0,1), dy ~ U[-1,0)), " << c.level.fig5_scenes
         << " scenes per n (the paper: 50), kernel `epick` (exact answers). Time to trace all 2025 rays, structures "
            "built beforehand, median over the scenes of the median of timed passes.\n\n"
         << t.str() << "\n![Fig. 5](fig5.svg)\n\n"
         << "- TR1 overtakes TR2 at " << crossover(r.fig5, &Sweep_point::tr2_ms) << "; the paper: about n = 80.\n"
         << "- TR1 overtakes TR3 at " << crossover(r.fig5, &Sweep_point::tr3_ms) << ".\n"
         << "- Answers: TR1 and TR3 against TR2, " << disagree << " disagreements in " << checked << " comparisons.\n\n";
  }

  // ---- Fig. 6 ----
  {
    Csv_file csv(c.dir + "/fig6.csv", {"n", "sqrt_n", "tr1_ns", "locate_ns", "traversal_ns", "regions", "regions_per_sqrt_n"});
    Markdown_table t({"n", "sqrt(n)", "TR1 ns/ray", "growth/decade", "location ns", "traversal ns", "regions/ray", "growth/decade",
                      "regions/sqrt(n)", "location regions", "range t-s+1", "hit %"});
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
      csv.row(p.n, sq, total, loc, total - loc, reg, reg / sq);
      t.row({std::to_string(p.n), num(sq, 1), sig(total), time_growth, sig(loc), sig(total - loc), num(reg, 1), region_growth, num(reg / sq, 3),
             num(median(p.location_regions), 2), num(median(p.range), 2), num(100 * median(p.hit_fraction), 1)});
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
            "the machine's drift does not enter the growth from one n to the next. Point location: the anchor grid (docs/tr1.md); "
            "its time measured alone, the traversal is the rest. Regions: crossed from the origin's region to the answer.\n\n"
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
                      "growth/decade", "n log n growth/decade"});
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
      t.row({std::to_string(p.n), sig(median(p.keys_ms)), sig(part), sig(loc), sig(stab), sig(part + loc + stab), growth, nlogn_growth});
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

struct Claim {
  std::string claim, measured;
  bool confirmed;
};

void section_formulas(Context& c, const Paper_results& paper, std::vector<Claim>& claims)
{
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
  claims.push_back({"m_p = 3n + n1 - n2 + 4, m_e = 4n + 2n1 - 2n2 + 4, m_b = n + n1 - n2 + 1 (section 2)",
                    std::to_string(partitions) + " quadrant partitions (random, degenerate, real): formula = partition = arrangement in " +
                        std::to_string(partitions - inconsistent),
                    inconsistent == 0});

  // ---- chains and regions versus n and the side scale ----
  const std::vector<double> scales = {0, 0.5, 2.5, 10};
  Csv_file csv(c.dir + "/chains.csv", {"n", "sqrt2n", "two_sqrt_n", "bdj", "chains_c0", "chains_c05", "chains_c25", "chains_c10", "lds", "m_b_c25"});
  Markdown_table t({"n", "sqrt(2n)", "2 sqrt(n)", "BDJ", "chains c=0", "c=0.5", "c=2.5", "c=10", "LDS(P) c=2.5", "m_b c=2.5",
                    "m_b/sqrt(n)"});
  double last_chains25 = 0, last_bdj = 0, last_sqrt2n = 0, last_lds = 0, last_mb = 0;
  std::size_t last_n = 0;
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
    last_n = n;
    last_chains25 = mean(chains[2]);
    last_bdj = bdj;
    last_sqrt2n = std::sqrt(2 * dn);
    last_lds = mean(lds);
    last_mb = mean(mb);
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
  claims.push_back({"the number of regions is about sqrt(2n) for small uniformly spread rectangles (appendix)",
                    "m_b = " + num(last_mb, 1) + " at n = " + std::to_string(last_n) + " against sqrt(2n) = " + num(last_sqrt2n, 1) +
                        ": regions are about " + num(last_mb / std::sqrt(double(last_n)), 2) +
                        " sqrt(n); the appendix's model (patience sorting of points) counts chains, whose mean is BDJ's " +
                        num(last_bdj, 1) + " (LDS(P) measured " + num(last_lds, 1) + "); the paper's chains (c = 2.5) are " +
                        num(last_chains25, 1) + ", close to sqrt(2n) only by the coincidence of the scale 2.5 (the table's other c)",
                    false});

  // ---- the other claims, from the measurements of sections 1-3 ----
  const auto& f6 = paper.fig6;
  double rmin = 1e300, rmax = 0;
  for (const auto& p : f6) {
    const double r = median(p.regions) / std::sqrt(double(p.n));
    rmin = std::min(rmin, r);
    rmax = std::max(rmax, r);
  }
  claims.push_back({"the number of regions a ray crosses is proportional to sqrt(n) (section 3, Fig. 6)",
                    "regions/ray / sqrt(n) between " + num(rmin, 3) + " and " + num(rmax, 3) + " for n = " + std::to_string(f6.front().n) +
                        " ... " + std::to_string(f6.back().n),
                    rmax / rmin < 1.5});
  const double loc_a = median(f6.front().location_regions), loc_b = median(f6.back().location_regions);
  claims.push_back({"point location takes about constant time whatever n (Fig. 6)",
                    "regions walked per location " + num(loc_a, 2) + " at n = " + std::to_string(f6.front().n) + ", " + num(loc_b, 2) +
                        " at n = " + std::to_string(f6.back().n) + "; time " + sig(median(f6.front().locate_ns)) + " ns and " +
                        sig(median(f6.back().locate_ns)) + " ns (memory latency grows with n)",
                    loc_b < 2 * loc_a + 1});
  // TR1 time ~ sqrt(n): compare the growth of ns/ray with sqrt(n) over the measured span.
  const double growth = median(f6.back().tr1_ns) / median(f6.front().tr1_ns);
  const double sqrt_growth = std::sqrt(double(f6.back().n) / double(f6.front().n));
  std::size_t sqrt_until = f6.front().n;
  for (std::size_t i = 1; i < f6.size(); ++i) {
    const double g = median(f6[i].tr1_ns) / median(f6[0].tr1_ns), sg = std::sqrt(double(f6[i].n) / double(f6[0].n));
    if (g <= 1.25 * sg) sqrt_until = f6[i].n;
  }
  claims.push_back({"TR1's tracing time is about proportional to sqrt(n) (Fig. 6)",
                    "ns/ray grew " + num(growth, 1) + "x from n = " + std::to_string(f6.front().n) + " to " + std::to_string(f6.back().n) +
                        " where sqrt(n) grew " + num(sqrt_growth, 1) + "x; within 1.25x of the sqrt(n) law up to n = " +
                        std::to_string(sqrt_until) + "; fitted n^" + num(fig6_exponent(f6, &Sweep_point::tr1_ns), 3) + " (regions n^" +
                        num(fig6_exponent(f6, &Sweep_point::regions), 3) + ")",
                    growth <= 1.25 * sqrt_growth});
  const auto& f5 = paper.fig5;
  const double tr2_growth = std::pow(median(f5.back().tr2_ms) / median(f5.front().tr2_ms), 1.0 / std::log10(double(f5.back().n) / double(f5.front().n)));
  claims.push_back({"TR2's time is proportional to n (Fig. 5)", "growth " + num(tr2_growth, 1) + "x per decade of n (10x is linear)",
                    tr2_growth > 6 && tr2_growth < 14});
  bool tr3_faster = true;  // from n = 100: below, TR3's binary searches cost more than TR2's few tests
  std::string tr3_slower_at;
  for (const auto& p : f5) {
    if (median(p.tr3_ms) > median(p.tr2_ms)) tr3_slower_at += (tr3_slower_at.empty() ? "" : ", ") + std::to_string(p.n);
    if (p.n >= 100) tr3_faster = tr3_faster && median(p.tr3_ms) <= median(p.tr2_ms);
  }
  const double tr3_growth = std::pow(median(f5.back().tr3_ms) / median(f5.front().tr3_ms), 1.0 / std::log10(double(f5.back().n) / double(f5.front().n)));
  claims.push_back({"TR3 examines fewer rectangles than TR2 and is faster (Fig. 5)",
                    std::string(tr3_faster ? "faster at every n >= 100 measured" : "not faster at every n >= 100") +
                        (tr3_slower_at.empty() ? std::string() : " (slower at n = " + tr3_slower_at + ")") + "; growth " + num(tr3_growth, 1) +
                        "x per decade",
                    tr3_faster});
  claims.push_back({"TR1 is faster than TR2 from about n = 80 (Fig. 5)", "crossover " + crossover(f5, &Sweep_point::tr2_ms),
                    median(f5.back().tr1_ms) < median(f5.back().tr2_ms)});
  double hmin = 1, hmax = 0;
  for (const auto& p : f6) {
    hmin = std::min(hmin, median(p.hit_fraction));
    hmax = std::max(hmax, median(p.hit_fraction));
  }
  claims.push_back({"sides U(0, 2.5/n) keep a ray's free path independent of n (section 4)",
                    "fraction of rays that hit a rectangle between " + num(100 * hmin, 1) + "% and " + num(100 * hmax, 1) + "% over n",
                    hmax - hmin < 0.1});
  double range_max = 0;
  for (const auto& p : f6) range_max = std::max(range_max, median(p.range));
  claims.push_back({"the Mf/Ms/Mt division narrows the next binary search below log(edges) (section 3)",
                    "mean candidates per region crossed (the crossed edge's span: its Mf pieces' ranges together) at most " +
                        num(range_max, 2) + " edges for every n measured",
                    range_max < 8});
  claims.push_back({"AL1 takes O(n^2) time (section 2)",
                    "superseded: the sweep (docs/algorithm.md section 11) is O(n log n + n1); measured growth per decade in section 3", true});
}

void write_claims(Context& c, const std::vector<Claim>& claims)
{
  Markdown_table t({"the paper says", "measured", "verdict"});
  for (const auto& k : claims) t.row({k.claim, k.measured, k.confirmed ? "confirmed" : "**refuted**"});
  c.md << "### The paper's claims\n\n" << t.str() << '\n';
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
  static const std::vector<std::string> m = {"tr1-epick", "tr1-double", "grid-dda", "boost-rtree", "embree3"};
  return m;
}

Peer_row peer_row(Context& c, const std::string& workload, const Scene_2<double>& scene, const Rays& rays)
{
  Peer_row row{workload, scene.size(), {}, {}};
  c.progress("peers: oracle on " + workload + " n = " + std::to_string(scene.size()));
  Measure_options once;
  once.reps = 0;
  const Method_result oracle = measure("epick", "tr2", scene, rays, once);
  Measure_options o;
  o.reps = c.level.reps;
  o.tr1_batch = true;
  for (const auto& m : peer_methods()) {
    c.progress("peers: " + m + " on " + workload + " n = " + std::to_string(scene.size()));
    if (m.rfind("tr1-", 0) == 0) row.methods.push_back(measure(m.substr(4), "tr1", scene, rays, o));
    else if (peer_available(m)) row.methods.push_back(measure_peer(m, scene, rays, o));
    else {
      row.methods.push_back(Method_result{});
      row.methods.back().method = m;
      row.judgements.push_back(Judgement{});
      continue;
    }
    row.judgements.push_back(judge_first_rectangle(scene, rays, row.methods.back().answers, oracle.answers));
  }
  return row;
}

std::string peer_cell(const Method_result& m, const Judgement& j)
{
  if (m.rays == 0) return "not built";
  std::string s = sig(m.ns_per_ray) + " ns, " + sig(m.build_seconds * 1e3) + " ms, " + sig(double(m.bytes) / 1048576.0) + " MB, " +
                  std::to_string(j.wrong) + " wrong";
  if (j.wrong_origin_in_rectangle) s += " (" + std::to_string(j.wrong_origin_in_rectangle) + " at t = 0)";
  return s;
}

void section_peers(Context& c, const Paper_results& paper)
{
  std::vector<Peer_row> rows;
  for (std::size_t n : c.level.peer_n) {
    const auto s = staircast::generate_paper_scene(n, 11);
    rows.push_back(peer_row(c, "W1 paper", s, staircast::generate_paper_rays(s.box(), 45, 12, staircast::Ray_quadrants::all)));
  }
  for (std::size_t n : c.level.peer_n) {
    const auto s = staircast::generate_dense_scene(n, 13);
    rows.push_back(peer_row(c, "W2 dense", s, staircast::generate_paper_rays(s.box(), 45, 14, staircast::Ray_quadrants::all)));
  }
  for (const auto& [name, scene] : c.real_scenes) rows.push_back(peer_row(c, "W3 " + name, scene, staircast::generate_corner_rays(scene, 45, 15)));
  for (std::int64_t g : {64, 256}) {
    const std::size_t n = g == 64 ? 1000 : 10000;
    rows.push_back(peer_row(c, "W4 grid G = " + std::to_string(g), staircast::generate_grid_scene(n, g, 16), staircast::generate_grid_rays(g, 2025, 17)));
  }

  std::vector<std::string> header = {"workload", "n", "n1"};
  for (const auto& m : peer_methods()) header.push_back(m);
  Markdown_table t(header);
  Csv_file csv(c.dir + "/peers.csv", {"workload", "n", "method", "ns_per_ray", "build_ms", "bytes", "wrong", "rays"});
  for (const auto& r : rows) {
    std::vector<std::string> cells = {r.workload, std::to_string(r.n), std::to_string(r.methods[0].crossings)};
    for (std::size_t i = 0; i < r.methods.size(); ++i) {
      cells.push_back(peer_cell(r.methods[i], r.judgements[i]));
      if (r.methods[i].rays)
        csv.row(r.workload, r.n, peer_methods()[i], r.methods[i].ns_per_ray, r.methods[i].build_seconds * 1e3, r.methods[i].bytes,
                r.judgements[i].wrong, r.judgements[i].rays);
    }
    t.row(cells);
  }
  // One CSV per (workload, method) series for the plots.
  for (const std::string w : {"W1 paper", "W2 dense"}) {
    const std::string tag = w.substr(0, 2);
    Csv_file s(c.dir + "/peers_" + tag + ".csv", {"n", "tr1_epick", "tr1_double", "grid_dda", "boost_rtree", "embree3"});
    for (const auto& r : rows)
      if (r.workload == w) {
        std::vector<double> v;
        for (const auto& m : r.methods) v.push_back(m.rays ? m.ns_per_ray : std::nan(""));
        s.row(r.n, v[0], v[1], v[2], v[3], v[4]);
      }
    run_gnuplot(c.dir, "peers_" + tag + ".gp",
                "set output 'peers_" + tag + ".svg'\nset title '" + w + ": ns per ray, one thread'\nset logscale xy\nset xlabel 'n'\n"
                "set ylabel 'ns per ray'\nset datafile missing 'nan'\n"
                "plot 'peers_" + tag + ".csv' using 1:2 with linespoints lw 2 title 'TR1 epick (exact)', "
                "'' using 1:3 with linespoints title 'TR1 double', '' using 1:4 with linespoints title 'grid + DDA (double)', "
                "'' using 1:5 with linespoints title 'Boost rtree path query', '' using 1:6 with linespoints title 'Embree 3 (float)'\n");
  }

  // Targets.
  std::ostringstream targets;
  const auto find = [&](const Peer_row& r, const std::string& m) -> const Method_result& {
    return r.methods[static_cast<std::size_t>(std::find(peer_methods().begin(), peer_methods().end(), m) - peer_methods().begin())];
  };
  for (const auto& r : rows) {
    const bool w1 = r.workload == "W1 paper" && r.n >= 10000;
    const bool w23 = r.workload == "W2 dense" || r.workload.rfind("W3", 0) == 0;
    if (!w1 && !w23) continue;
    const double tr1 = find(r, "tr1-epick").ns_per_ray, grid = find(r, "grid-dda").ns_per_ray;
    const Method_result& e = find(r, "embree3");
    targets << "- " << r.workload << " n = " << r.n << ": TR1/grid " << num(tr1 / grid, 2) << " (target " << (w1 ? "<= 1" : "< 1") << ": "
            << (tr1 <= grid ? "met" : "**missed**") << ")";
    if (e.rays) {
      const double limit = w1 ? 1.5 : 1.0;
      targets << ", TR1/Embree " << num(tr1 / e.ns_per_ray, 2) << " (target " << (w1 ? "<= 1.5" : "< 1") << ": "
              << (tr1 / e.ns_per_ray <= limit ? "met" : "**missed**") << ")";
    }
    targets << '\n';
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
       << "One thread, pinned to one core; each cell: ns per ray (median of " << c.level.reps
       << " passes after a warm-up), build time, memory (heap growth across the build; Embree: its memory monitor when "
          "larger), and wrong answers against the exact oracle (TR2 under `epick`: exact predicates, the test suite checks it "
          "equal to TR2 under exact rationals). A peer names only a rectangle: it is right when the ray reaches that "
          "rectangle exactly at the oracle's first-hit parameter (ties allowed), decided in rational arithmetic; \"at t = 0\" "
          "counts wrong answers where the origin is on or in a rectangle (the contract answers t = 0; peers that model sides "
          "as walls report the far wall). TR1 traces the rays as one batch (`trace_batch` on one thread: the memory scheme "
          "of the quadrant structures the rays use together, and on large scenes the walks of several rays interleaved); the "
          "peers one ray at a time.\n\n"
       << "- **grid-dda**: uniform grid of about n cells over the box, rectangles listed in every cell they meet, "
          "Amanatides-Woo walk, double slab tests, stops when the cell boundary passes the best hit.\n"
       << "- **boost-rtree**: Boost.Geometry R*-tree (16 per node, bulk-loaded) of the rectangles; the query is "
          "`bgi::path(segment, 1)` (experimental in Boost 1.74, enabled with BOOST_GEOMETRY_INDEX_DETAIL_EXPERIMENTAL) on "
          "the segment from the origin to the box exit.\n"
       << "- **embree3**: Intel Embree 3.13 (Debian), each rectangle as four quads standing on its sides, rays in z = 0, "
          "single precision, one build thread.\n"
       << "- CGAL's AABB_tree (optional in the issue) is not measured.\n\n"
       << "Workloads: W1 the paper's scene, rays from the 45 x 45 origins in all quadrants; W2 dense (sides U(0, 0.5/sqrt(n))); "
          "W3 the real layouts with corner-aimed, axis-parallel and integer rays; W4 integer grid scenes with integer rays.\n\n"
       << t.str() << "\n![W1](peers_W1.svg)\n\n![W2](peers_W2.svg)\n\n"
       << "### Targets (TR1 under epick)\n\n" << targets.str() << "\n"
       << "### Where TR1's time goes\n\n"
       << "On W1 a ray travels a distance independent of n (section 4), so TR1 crosses 0.38 sqrt(n) regions and the grid "
          "walk crosses about as many cells: both are Theta(sqrt n) per ray, while Embree's BVH visits O(log n) nodes. "
          "The comparison is then one of constants: the cost per region crossed (paper workload, epick, from section 2):\n\n"
       << where.str() << '\n'
       << "A region step is a binary search of a few candidate edges (exact side tests) and the wall test; the candidates "
          "come from the crossed edge's own record (its span: the ranges of its Mf pieces together), so a step reads the "
          "records of one region, and once the structure outgrows the caches each step waits for memory about once "
          "(less where the structure is large: each probe asks for the next region's first probe, and far beyond the "
          "caches the ray's line is walked in pieces from the anchor rows it crosses, up to eight interleaved, so that "
          "their waits overlap; docs/tr1.md). A grid cell step touches one cell list and a rectangle or "
          "two. docs/benchmarks.md has the profile and the memory latency.\n\n"
       << "### Batch throughput (TR1, epick, 40000 random rays, all cores)\n\n" << bt.str() << '\n';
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
  std::vector<Claim> claims;
  const Paper_results paper = section_paper(c);
  section_formulas(c, paper, claims);
  write_claims(c, claims);
  section_accuracy(c);
  section_peers(c, paper);
  c.progress("pictures");
  c.md << "## 7. Pictures\n\n" << write_partition_pictures(c.dir) << '\n';
  section_bounces(c, args.optical_scenes);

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
