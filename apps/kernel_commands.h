// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Definitions of the kernel-dependent commands; included by exactly one translation unit per kernel.
#ifndef STAIRCAST_APPS_KERNEL_COMMANDS_H
#define STAIRCAST_APPS_KERNEL_COMMANDS_H

#include "commands.h"
#include "output_file.h"
#include "progress.h"
#include "report/measure_impl.h"

#include <staircast/io/optical_scene_io.h>
#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/internal/Parallel_chunks.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/io/number_text.h>
#include <staircast/trace/Brute_force_tracer_2.h>
#include <staircast/trace/Sorted_list_tracer_2.h>
#include <staircast/trace/Auto_tracer_2.h>
#include <staircast/simulate/Simulator_2.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/io/scene_io.h>
#include <staircast/validate/robustness.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <iomanip>
#include <sstream>
#include <ostream>
#include <stdexcept>

namespace staircast_app {

inline staircast::Number_reading number_reading(bool exact_input)
{
  return exact_input ? staircast::Number_reading::exact : staircast::Number_reading::nearest_double;
}

template <class FT>
Answer answer_of(const staircast::Ray_hit_2<FT>& h)
{
  return Answer{h.kind(), h.feature(), h.is_hit() ? h.rectangle() : staircast::Ray_hit_2<FT>::no_rectangle};
}

// The exact parameter of a hit or exit of `ray` (docs/file-formats.md: a t beyond the double range), from
// the input numbers alone: entering the closed rectangle, the latest of its near sides' parameters; leaving
// the box, the earliest of its far sides'. Only the ray's components that are not zero count.
template <class FT>
CGAL::Exact_rational exact_parameter(const staircast::Query_ray_2<FT>& ray, const staircast::Rectangle_2<FT>& r, bool leaving)
{
  using Q = CGAL::Exact_rational;
  const auto exact = [](const FT& v) { return Q(staircast::internal::exact_value(v)); };
  std::optional<Q> t;
  const auto take = [&](const FT& o, const FT& d, const FT& lo, const FT& hi) {
    if (CGAL::is_zero(d)) return;
    const bool ahead_is_hi = CGAL::is_positive(d) != leaving;  // the near side is lo when d > 0
    const Q candidate = (exact(ahead_is_hi ? lo : hi) - exact(o)) / exact(d);
    if (!t || (leaving ? candidate < *t : candidate > *t)) t = candidate;
  };
  take(ray.ox, ray.dx, r.xmin, r.xmax);
  take(ray.oy, ray.dy, r.ymin, r.ymax);
  return t ? *t : Q(0);
}

// The t column: the shortest decimal of the double nearest t, or, where that double would be infinite (t
// beyond the double range, |d| tiny), 17 significant digits of the exact t.
template <class FT>
std::string t_text(const staircast::Ray_hit_2<FT>& h, const staircast::Query_ray_2<FT>& ray, const staircast::Scene_2<FT>& scene)
{
  const double t = staircast::nearest_double(h.t());
  if (std::isfinite(t)) return staircast::shortest_decimal(t);
  if constexpr (!std::is_floating_point<FT>::value) {
    return staircast::decimal_digits(CGAL::Exact_rational(staircast::internal::exact_value(h.t())), 17);
  } else {
    return staircast::decimal_digits(h.is_exit() ? exact_parameter(ray, scene.box(), true) : exact_parameter(ray, scene.rectangle(h.rectangle()), false), 17);
  }
}

// Appends the hits of rays [first, first + hits.size()) as CSV rows to `out` (docs/file-formats.md).
template <class FT>
void append_hits(std::string& out, std::size_t first, const std::vector<staircast::Ray_hit_2<FT>>& hits,
                 const std::vector<staircast::Query_ray_2<FT>>& rays, const staircast::Scene_2<FT>& scene, bool exact_column)
{
  using staircast::nearest_double;
  using staircast::shortest_decimal;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    const auto& h = hits[i];
    out += std::to_string(first + i);
    out += ',';
    out += h.is_hit() ? std::to_string(h.rectangle()) : std::string("-1");
    out += ',';
    out += to_string(h.feature());
    if (h.is_miss()) {
      out += exact_column ? ",,,,\n" : ",,,\n";
      continue;
    }
    out += ',';
    out += t_text(h, rays[i], scene);
    out += ',';
    out += shortest_decimal(nearest_double(h.x()));
    out += ',';
    out += shortest_decimal(nearest_double(h.y()));
    if (exact_column) {
      out += ',';
      out += staircast::exact_fraction(h.t());
    }
    out += '\n';
  }
}

// Every ray's first hit, one after another on this thread (the demo's timing of one query at a time).
template <class Tracer>
std::vector<typename Tracer::Hit> trace_all(const Tracer& tracer, const std::vector<typename Tracer::Ray>& rays,
                                            staircast::Origin_mode mode)
{
  std::vector<typename Tracer::Hit> hits;
  hits.reserve(rays.size());
  for (const auto& r : rays) hits.push_back(tracer.first_hit(r, mode));
  return hits;
}

// --explain for auto: the method its rule chose and the numbers it chose from (docs/manual.md, "Choosing a
// method"); sizes are each build's peak, estimated before building ("-" where the rule did not need one).
inline std::string explain_choice(const staircast::Method_choice& c)
{
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  const auto size = [](std::size_t bytes) { return bytes == 0 ? std::string("-") : readable_bytes(bytes); };
  s << "method auto chose " << c.name() << ": K = " << c.cells_per_free_path << " cells per free path (the hierarchy from "
    << c.bvh_from << "), builds: hierarchy " << size(c.bvh_bytes) << ", grid " << size(c.grid_bytes) << ", tr1 " << size(c.tr1_bytes);
  if (c.tr1_bytes != 0) s << " (up to " << c.tr1_crossings << " crossings per direction)";
  s << ", budget " << readable_bytes(c.budget);
  if (c.probe) {
    s.precision(0);
    s << "; probe: grid " << c.probe_grid_ns << " ns, hierarchy " << c.probe_bvh_ns << " ns per ray";
  }
  return s.str();
}

// Rays are read, traced and written a chunk at a time: memory does not grow with their number.
constexpr std::size_t rays_per_chunk = std::size_t(1) << 16;

template <class K>
int run_trace(const Trace_args& a)
{
  using Traits = staircast::Ray_shooting_traits_2<K>;
  using FT = typename K::FT;
  using Ray = staircast::Query_ray_2<FT>;
  const auto reading = number_reading(a.exact_input);
  const auto mode = a.mode == "exclude-origin" ? staircast::Origin_mode::exclude_origin : staircast::Origin_mode::closed;
  Progress_line progress;
  const auto reading_scene = [&](std::size_t bytes, std::size_t size) { progress.show("reading " + a.scene + Progress_line::percent(bytes, size)); };
  staircast::Scene_2<FT> scene = staircast::read_scene<FT>(a.scene, reading, nullptr, reading_scene);
  Output_file out(a.out);
  // Output that cannot be taken back (standard output, a FIFO) is written only after the whole rays file
  // has been checked: a bad line late in it must leave no partial output.
  if (!out.can_take_back()) {
    staircast::Ray_reader<FT> check(a.rays, reading);
    std::vector<Ray> chunk;
    while (check.read(chunk, rays_per_chunk) > 0) {
      chunk.clear();
      progress.show("checking " + a.rays + Progress_line::percent(check.bytes_read(), check.size()));
    }
  }
  const auto stream = [&](const auto& tracer, auto trace_chunk) {
    staircast::Ray_reader<FT> reader(a.rays, reading);
    std::string text = std::string("ray,rect,feature,t,x,y") + (Traits::has_exact_constructions ? ",t_exact" : "") + "\n";
    std::vector<Ray> chunk;
    std::vector<typename std::decay_t<decltype(tracer)>::Hit> hits;  // kept from chunk to chunk
    std::size_t first = 0;
    while (reader.read(chunk, rays_per_chunk) > 0) {
      progress.show((first == 0 ? std::string("building and tracing") : "tracing " + std::to_string(first) + " rays") +
                    Progress_line::percent(reader.bytes_read(), reader.size()));
      trace_chunk(chunk, hits);
      append_hits(text, first, hits, chunk, tracer.scene(), Traits::has_exact_constructions);
      out.stream() << text;
      text.clear();
      first += chunk.size();
      chunk.clear();
    }
    progress.clear();
    out.commit();
    return 0;
  };
  const std::size_t budget = memory_budget_bytes(a.memory_budget_gb);
  // --explain for a method named on the command line: its name, after the answers.
  const auto named = [&](int status) {
    if (a.explain) std::fprintf(stderr, "method %s, as named by --method\n", a.method.c_str());
    return status;
  };
  const auto over_budget = [&](const std::string& structure, std::size_t need, const std::string& instead) {
    return staircast::Input_error(a.scene, 0, structure + " would need about " + readable_bytes(need) + " for " + std::to_string(scene.size()) +
                                                  " rectangles, beyond the memory budget of " + readable_bytes(budget) + ": use " + instead +
                                                  " or raise --memory-budget");
  };
  if (a.method == "tr1") {
    // Before anything is built: the four quadrant structures (rays may come in every direction) against the
    // budget, so that a scene of too many crossings gets one line instead of an out-of-memory death.
    using Tracer = staircast::Staircase_tracer_2<Traits>;
    std::size_t crossings = 0;
    const std::size_t need = Tracer::estimated_build_bytes(scene, &crossings);
    if (need > budget)
      throw over_budget("the staircase structures (up to " + std::to_string(crossings) + " crossings per direction)", need,
                        "--method auto (it picks a method that fits) or --method sorted-lists (O(n) memory)");
    const Tracer tracer(std::move(scene));
    return named(stream(tracer, [&](const std::vector<Ray>& rays, auto& hits) { tracer.trace_batch(rays, hits, mode, a.threads); }));
  }
  if (a.method == "grid") {
    using Tracer = staircast::Uniform_grid_tracer_2<Traits>;
    const std::size_t need = Tracer::estimated_build_bytes(scene);
    if (need > budget) throw over_budget("the grid's cell lists", need, "--method auto or --method sorted-lists (O(n) memory)");
    const Tracer tracer(std::move(scene));
    return named(stream(tracer, [&](const std::vector<Ray>& rays, auto& hits) { tracer.trace_batch(rays, hits, mode, a.threads); }));
  }
  if (a.method == "bvh") {
    using Tracer = staircast::Bvh_tracer_2<Traits>;
    const std::size_t need = Tracer::estimated_build_bytes(scene);
    if (need > budget) throw over_budget("the bounding-box hierarchy", need, "--method sorted-lists (O(n) memory)");
    const Tracer tracer(std::move(scene));
    return named(stream(tracer, [&](const std::vector<Ray>& rays, auto& hits) { tracer.trace_batch(rays, hits, mode, a.threads); }));
  }
  if (a.method == "auto") {
    const staircast::Auto_tracer_2<Traits> tracer(std::move(scene), Traits(), budget);
    const int status = stream(tracer, [&](const std::vector<Ray>& rays, auto& hits) { tracer.trace_batch(rays, hits, mode, a.threads); });
    if (a.explain) std::fprintf(stderr, "%s\n", explain_choice(tracer.choice()).c_str());
    return status;
  }
  if (a.method == "tr2") {
    const staircast::Brute_force_tracer_2<Traits> tracer(std::move(scene));
    return named(stream(tracer, [&](const std::vector<Ray>& rays, auto& hits) { staircast::internal::first_hits(tracer, rays, mode, a.threads, 1024, hits); }));
  }
  if (a.method == "tr3") {
    const staircast::Sorted_list_tracer_2<Traits> tracer(std::move(scene));
    return named(stream(tracer, [&](const std::vector<Ray>& rays, auto& hits) { staircast::internal::first_hits(tracer, rays, mode, a.threads, 1024, hits); }));
  }
  throw std::invalid_argument("unknown method '" + a.method + "'");
}

// Times whole passes over the rays: the median of three, or a single pass when one takes over a second
// (the exact kernel on large scenes).
template <class Tracer>
Demo_row demo_row(const char* kernel, const Tracer& tracer, const std::vector<typename Tracer::Ray>& rays)
{
  Demo_row row;
  row.kernel = kernel;
  row.method = Tracer::name();
  row.rays = rays.size();
  std::vector<typename Tracer::Hit> hits;
  std::vector<double> ns;
  while (ns.size() < 3) {
    ns.push_back(time_once([&] { hits = trace_all(tracer, rays, staircast::Origin_mode::closed); }) * 1e9 / static_cast<double>(rays.size()));
    if (ns.back() * static_cast<double>(rays.size()) > 1e9) break;
  }
  std::sort(ns.begin(), ns.end());
  row.ns_per_ray = ns[ns.size() / 2];
  row.passes = static_cast<int>(ns.size());
  for (const auto& h : hits) {
    row.hits += h.is_hit();
    row.exits += h.is_exit();
    row.misses += h.is_miss();
    row.answers.push_back(answer_of(h));
  }
  return row;
}

template <class K>
std::vector<Demo_row> run_demo(const Demo_input& in)
{
  using Traits = staircast::Ray_shooting_traits_2<K>;
  using FT = typename K::FT;
  const char* name = staircast::Kernel_name<K>::value;
  const auto scene = staircast::convert_scene<FT>(in.scene);
  std::vector<staircast::Query_ray_2<FT>> rays;
  for (const auto& r : in.rays) rays.emplace_back(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy));
  std::vector<Demo_row> rows;
  rows.push_back(demo_row(name, staircast::Staircase_tracer_2<Traits>(scene), rays));
  rows.push_back(demo_row(name, staircast::Brute_force_tracer_2<Traits>(scene), rays));
  rows.push_back(demo_row(name, staircast::Sorted_list_tracer_2<Traits>(scene), rays));
  return rows;
}

// A path point as text that is equal exactly when the numbers are: the fraction in lowest terms; under the
// square-root kernel (irrational points) 40 significant digits marked with '~' (compared as nearest doubles).
template <class FT>
std::string exact_text(const FT& v)
{
  if constexpr (staircast::internal::has_exact_sqrt<FT>()) {
    return '~' + decimal_digits(v, 40);  // found by argument-dependent lookup (kernel/Kernel_with_sqrt.h)
  } else {
    return staircast::exact_fraction(v);
  }
}

// With `picture`, also every rectangle side of a scene with lights in pieces, lit or not (for the SVG);
// their shadow queries are counted apart (picture_shadow_queries).
template <class Simulator, class Scene>
Sim_result simulate_with(const Scene& scene, bool picture, const Path_sink& sink)
{
  Sim_result out;
  out.kernel = staircast::Kernel_name<typename Simulator::Traits::Kernel>::value;
  out.exact_kernel = Simulator::Traits::has_exact_constructions;
  staircast::Simulation_statistics stats;
  const staircast::internal::Stopwatch clock;
  const Simulator sim(scene);
  double sink_seconds = 0;  // writing the paths is not simulating them
  scene.for_each_emitted_ray([&](const auto& ray) {
    const auto p = sim.trace_path(ray, &stats);
    Sim_path sp;
    sp.end = staircast::to_string(p.end);
    for (const auto& e : p.events)
      sp.events.push_back(Sim_event{e.rect == staircast::Ray_hit_2<typename Simulator::FT>::no_rectangle ? -1LL : static_cast<long long>(e.rect),
                                    e.feature, staircast::nearest_double(e.x), staircast::nearest_double(e.y),
                                    exact_text(e.x), exact_text(e.y), e.exact, e.lit});
    if (sink) {
      const staircast::internal::Stopwatch writing;
      sink(out.path_count, sp);
      sink_seconds += writing.seconds();
    } else {
      out.paths.push_back(std::move(sp));
    }
    ++out.path_count;
  });
  out.seconds = clock.seconds() - sink_seconds;
  out.queries = stats.queries;
  out.shadow_queries = stats.shadow_queries;
  out.refractions = stats.refractions;
  if (picture && !scene.lights.empty()) {
    staircast::Simulation_statistics picture_stats;
    // Each side in 16 pieces, lit when some light sees the piece's midpoint (exactly, in the kernel).
    using FT = typename Simulator::FT;
    constexpr int pieces = 16;
    for (std::size_t i = 0; i < scene.geometry.size(); ++i) {
      const auto& r = scene.geometry.rectangle(i);
      const FT xs[4][2] = {{r.xmin, r.xmax}, {r.xmax, r.xmax}, {r.xmax, r.xmin}, {r.xmin, r.xmin}};
      const FT ys[4][2] = {{r.ymin, r.ymin}, {r.ymin, r.ymax}, {r.ymax, r.ymax}, {r.ymax, r.ymin}};
      for (int side = 0; side < 4; ++side)
        for (int k = 0; k < pieces; ++k) {
          const FT a = FT(k) / FT(pieces), b = FT(k + 1) / FT(pieces), m = (a + b) / FT(2);
          const auto at = [&](const FT& f, const FT (&v)[2]) { return FT(v[0] + f * (v[1] - v[0])); };
          out.sides.push_back({staircast::nearest_double(at(a, xs[side])), staircast::nearest_double(at(a, ys[side])),
                               staircast::nearest_double(at(b, xs[side])), staircast::nearest_double(at(b, ys[side])),
                               sim.lights_visible_from(i, at(m, xs[side]), at(m, ys[side]), &picture_stats) > 0});
        }
    }
    out.picture_shadow_queries = picture_stats.shadow_queries;
  }
  return out;
}

template <class K>
Sim_result simulate_scene(const Simulate_args& a, const Path_sink& sink)
{
  using Traits = staircast::Ray_shooting_traits_2<K>;
  using FT = typename K::FT;
  const staircast::Optical_scene_2<FT> scene = staircast::read_optical_scene<FT>(a.scene, number_reading(a.exact_input));
  const bool picture = !a.svg.empty();
  if (a.method == "tr2") return simulate_with<staircast::Simulator_2<Traits, staircast::Brute_force_tracer_2<Traits>>>(scene, picture, sink);
  if (a.method == "grid") return simulate_with<staircast::Simulator_2<Traits, staircast::Uniform_grid_tracer_2<Traits>>>(scene, picture, sink);
  if (a.method == "bvh") return simulate_with<staircast::Simulator_2<Traits, staircast::Bvh_tracer_2<Traits>>>(scene, picture, sink);
  if (a.method == "auto") return simulate_with<staircast::Simulator_2<Traits, staircast::Auto_tracer_2<Traits>>>(scene, picture, sink);
  if (a.method != "tr1") throw std::invalid_argument("simulate: method must be auto, tr1, grid, bvh or tr2");
  return simulate_with<staircast::Simulator_2<Traits>>(scene, picture, sink);
}

}  // namespace staircast_app

#define STAIRCAST_INSTANTIATE_COMMANDS(K)                                                                   \
  template staircast::Robustness_outcome staircast::run_robustness_case<K>(const staircast::Robustness_case&,  \
                                                                            const staircast::Robustness_oracle&); \
  template int staircast_app::run_trace<K>(const staircast_app::Trace_args&);                                \
  template std::vector<staircast_app::Demo_row> staircast_app::run_demo<K>(const staircast_app::Demo_input&);    \
  template staircast_app::Method_result staircast_app::measure_method<K>(                                    \
      const std::string&, const staircast::Scene_2<double>&, const std::vector<staircast::Query_ray_2<double>>&,  \
      const staircast_app::Measure_options&);                                                                 \
  template std::unique_ptr<staircast_app::Prepared_method> staircast_app::prepare_method<K>(                \
      const std::string&, const staircast::Scene_2<double>&);                                                 \
  template std::pair<double, double> staircast_app::batch_throughput<K>(                                     \
      const staircast::Scene_2<double>&, const std::vector<staircast::Query_ray_2<double>>&, int);          \
  template std::vector<std::pair<double, double>> staircast_app::interleaved_tr1<K>(                          \
      const std::vector<staircast_app::Tr1_workload>&, int);                                                 \
  template staircast_app::Sim_result staircast_app::simulate_scene<K>(const staircast_app::Simulate_args&,     \
                                                                      const staircast_app::Path_sink&);      \
  template std::pair<double, double> staircast_app::absorber_overhead<K>(                                    \
      const staircast::Scene_2<double>&, const std::vector<staircast::Query_ray_2<double>>&, int);

#endif
