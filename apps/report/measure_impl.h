// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// measure_method<K>: included by the kernel translation units (apps/kernel_*.cpp) only.
#ifndef STAIRCAST_APPS_REPORT_MEASURE_IMPL_H
#define STAIRCAST_APPS_REPORT_MEASURE_IMPL_H

#include "measure.h"
#include "timing.h"

#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/io/number_text.h>
#include <staircast/trace/Brute_force_tracer_2.h>
#include <staircast/trace/Sorted_list_tracer_2.h>
#include <staircast/trace/Auto_tracer_2.h>
#include <staircast/simulate/Simulator_2.h>
#include <staircast/trace/Staircase_tracer_2.h>

#include <limits>
#include <memory>
#include <set>
#include <stdexcept>

namespace staircast_app {

namespace measure_detail {

template <class Tracer>
void record(Method_result& m, const std::vector<typename Tracer::Hit>& hits)
{
  m.answers.clear();
  m.t.clear();
  for (const auto& h : hits) {
    m.answers.push_back(Answer{h.kind(), h.feature(), h.is_hit() ? h.rectangle() : Tracer::Hit::no_rectangle});
    m.t.push_back(h.is_hit() ? staircast::nearest_double(h.t()) : std::numeric_limits<double>::infinity());
  }
}

template <class Tracer, class Ray>
void time_tracing(Method_result& m, const Tracer& tracer, const std::vector<Ray>& rays, const Measure_options& o)
{
  std::vector<typename Tracer::Hit> hits(rays.size(), Tracer::Hit::make_miss());
  const auto pass = [&] {
    for (std::size_t i = 0; i < rays.size(); ++i) hits[i] = tracer.first_hit(rays[i]);
  };
  const Pass_timing timing = time_passes(o.reps, o.pass_budget_seconds, pass, pass);
  m.ns_per_ray = timing.median_seconds * 1e9 / static_cast<double>(std::max<std::size_t>(1, rays.size()));
  m.passes = timing.passes;
  record<Tracer>(m, hits);
}

template <class Tracer, class Ray>
void tr1_details(Method_result& m, const Tracer& tr1, const std::vector<Ray>& rays, const Measure_options& o)
{
  staircast::Trace_statistics stats;
  for (const auto& r : rays) stats += tr1.statistics(r);
  const double count = static_cast<double>(std::max<std::size_t>(1, rays.size()));
  m.regions_per_ray = static_cast<double>(stats.traversal_regions) / count;
  m.location_regions_per_ray = static_cast<double>(stats.location_regions) / count;
  m.candidate_range = static_cast<double>(stats.candidate_edges) / static_cast<double>(std::max<std::size_t>(1, stats.traversal_regions));
  m.chain_length = static_cast<double>(stats.chain_edges) / static_cast<double>(std::max<std::size_t>(1, stats.traversal_regions));
  volatile std::size_t sink = 0;
  const auto pass = [&] {
    for (const auto& r : rays) sink = sink + static_cast<std::size_t>(tr1.locate_origin(r) + 1);
  };
  m.locate_ns_per_ray = time_passes(o.reps, o.pass_budget_seconds, pass, pass).median_seconds * 1e9 / count;
}

}  // namespace measure_detail


template <class K>
Method_result measure_method(const std::string& method, const staircast::Scene_2<double>& scene0,
                             const std::vector<staircast::Query_ray_2<double>>& rays0, const Measure_options& o)
{
  using Traits = staircast::Ray_shooting_traits_2<K>;
  using FT = typename K::FT;
  using Ray = staircast::Query_ray_2<FT>;
  Method_result m;
  m.kernel = staircast::Kernel_name<K>::value;
  m.method = method;
  const staircast::Scene_2<FT> scene = staircast::convert_scene<FT>(scene0);
  std::vector<Ray> rays;
  for (std::size_t i = 0; i < rays0.size() && i < o.max_rays; ++i)
    rays.emplace_back(FT(rays0[i].ox), FT(rays0[i].oy), FT(rays0[i].dx), FT(rays0[i].dy));
  m.rays = rays.size();
  const std::size_t heap_before = heap_in_use();
  if (method == "tr1") {
    using Tracer = staircast::Staircase_tracer_2<Traits>;
    std::unique_ptr<Tracer> tr1;
    const std::size_t faults_before = minor_page_faults();
    m.build_seconds = time_once([&] {
      staircast::Tracer_options options;
      if (o.paper_narrowing) options.narrowing = staircast::Narrowing::mf_pieces;
      tr1 = std::make_unique<Tracer>(scene, options);
      tr1->build_stabbing_grid();  // what the first closed-mode query would build
      std::set<int> quadrants;  // build what the rays need, one quadrant after the other (one thread)
      for (const auto& r : rays)
        if (!r.has_zero_direction()) quadrants.insert(staircast::Quadrant_2::of(r).index());
      for (int q : quadrants) tr1->partition(staircast::Quadrant_2::all()[static_cast<std::size_t>(q)]);
    });
    m.bytes = heap_growth(heap_before);
    m.page_faults = minor_page_faults() - faults_before;
    for (int q = 0; q < 4; ++q)
      if (tr1->is_built(staircast::Quadrant_2::all()[static_cast<std::size_t>(q)])) {
        const auto& counters = tr1->partition(staircast::Quadrant_2::all()[static_cast<std::size_t>(q)]).counters();
        m.crossings = counters.n1;
        m.m_p = counters.m_p;
        m.m_e = counters.m_e;
        break;
      }
    const staircast::Build_statistics b = tr1->build_statistics();
    m.keys_seconds = b.keys;
    m.stabbing_seconds = b.stabbing;
    for (int q = 0; q < 4; ++q) {
      m.partition_seconds += b.partition[q];
      m.location_seconds += b.location[q];
    }
    measure_detail::time_tracing(m, *tr1, rays, o);
    if (o.tr1_details) measure_detail::tr1_details(m, *tr1, rays, o);
  } else if (method == "tr2") {
    std::unique_ptr<staircast::Brute_force_tracer_2<Traits>> tr2;
    m.build_seconds = time_once([&] { tr2 = std::make_unique<staircast::Brute_force_tracer_2<Traits>>(scene); });
    m.bytes = heap_growth(heap_before);
    measure_detail::time_tracing(m, *tr2, rays, o);
  } else if (method == "tr3") {
    std::unique_ptr<staircast::Sorted_list_tracer_2<Traits>> tr3;
    m.build_seconds = time_once([&] { tr3 = std::make_unique<staircast::Sorted_list_tracer_2<Traits>>(scene); });
    m.bytes = heap_growth(heap_before);
    measure_detail::time_tracing(m, *tr3, rays, o);
    if (o.tr1_details) {
      std::size_t examined = 0;
      for (const auto& r : rays) examined += tr3->rectangles_examined(r);
      m.examined_per_ray = static_cast<double>(examined) / static_cast<double>(std::max<std::size_t>(1, rays.size()));
    }
  } else if (method == "grid") {
    std::unique_ptr<staircast::Uniform_grid_tracer_2<Traits>> grid;
    m.build_seconds = time_once([&] { grid = std::make_unique<staircast::Uniform_grid_tracer_2<Traits>>(scene); });
    m.bytes = heap_growth(heap_before);
    m.chosen = "grid";
    measure_detail::time_tracing(m, *grid, rays, o);
  } else if (method == "bvh") {
    std::unique_ptr<staircast::Bvh_tracer_2<Traits>> bvh;
    m.build_seconds = time_once([&] { bvh = std::make_unique<staircast::Bvh_tracer_2<Traits>>(scene); });
    m.bytes = heap_growth(heap_before);
    m.chosen = "bvh";
    measure_detail::time_tracing(m, *bvh, rays, o);
  } else if (method == "auto") {
    std::unique_ptr<staircast::Auto_tracer_2<Traits>> tracer;
    m.build_seconds = time_once([&] {
      tracer = std::make_unique<staircast::Auto_tracer_2<Traits>>(scene);
      tracer->visit([](const auto& t) {
        if constexpr (std::is_same<std::decay_t<decltype(t)>, staircast::Staircase_tracer_2<Traits>>::value) t.build_all();
      });
    });
    m.bytes = heap_growth(heap_before);
    m.chosen = tracer->method();
    measure_detail::time_tracing(m, *tracer, rays, o);
  } else {
    throw std::invalid_argument("unknown method '" + method + "'");
  }
  return m;
}

namespace measure_detail {

template <class K, class Tracer>
class Prepared_tracer final : public Prepared_method {
  using FT = typename K::FT;

 public:
  Prepared_tracer(const std::string& method, const staircast::Scene_2<double>& scene0)
  {
    result.kernel = staircast::Kernel_name<K>::value;
    result.method = method;
    const std::size_t heap_before = heap_in_use();  // the tracer's own copy of the scene counts
    staircast::Scene_2<FT> scene = staircast::convert_scene<FT>(scene0);
    result.build_seconds = time_once([&] {
      tracer_ = std::make_unique<Tracer>(std::move(scene));
      if constexpr (has_build_all<Tracer>::value) tracer_->build_all();
    });
    result.bytes = heap_growth(heap_before);
    if constexpr (has_method_name<Tracer>::value) result.chosen = tracer_->method();
    if constexpr (has_local_partitions<Tracer>::value) result.chosen = std::to_string(tracer_->local_partitions()) + " local partitions";
    if constexpr (std::is_same<Tracer, staircast::Staircase_tracer_2<staircast::Ray_shooting_traits_2<K>>>::value)
      result.crossings = tracer_->partition(staircast::Quadrant_2::all()[0]).counters().n1;  // n1 of the x+y- quadrant
  }
  double trace(const std::vector<staircast::Query_ray_2<double>>& rays0, bool record) override
  {
    std::vector<staircast::Query_ray_2<FT>> rays;
    rays.reserve(rays0.size());
    for (const auto& r : rays0) rays.emplace_back(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy));
    const double seconds = time_once([&] { tracer_->trace_batch(rays, hits_, staircast::Origin_mode::closed, 1); });
    if (record) {
      result.rays = rays.size();
      measure_detail::record<Tracer>(result, hits_);
    }
    return seconds * 1e9 / static_cast<double>(std::max<std::size_t>(1, rays.size()));
  }

 private:
  template <class T, class = void>
  struct has_build_all : std::false_type {};
  template <class T>
  struct has_build_all<T, std::void_t<decltype(std::declval<const T&>().build_all())>> : std::true_type {};
  template <class T, class = void>
  struct has_local_partitions : std::false_type {};
  template <class T>
  struct has_local_partitions<T, std::void_t<decltype(std::declval<const T&>().local_partitions())>> : std::true_type {};
  template <class T, class = void>
  struct has_method_name : std::false_type {};
  template <class T>
  struct has_method_name<T, std::void_t<decltype(std::declval<const T&>().method())>> : std::true_type {};
  std::unique_ptr<Tracer> tracer_;
  std::vector<typename Tracer::Hit> hits_;  // the answers of the last pass, its storage kept as the peers keep theirs
};

}  // namespace measure_detail

// The paper's section 5 proposal as the report measures it: a grid of about one cell per 16 rectangles
// whose cells listing 32 or more carry the staircase partition of their clipped rectangles.
template <class Traits>
struct Hybrid_grid_2 : staircast::Uniform_grid_tracer_2<Traits> {
  static constexpr double cells_per_rectangle = 1.0 / 16;
  static constexpr std::size_t local_partition_from = 32;
  explicit Hybrid_grid_2(staircast::Scene_2<typename Traits::FT> scene)
      : staircast::Uniform_grid_tracer_2<Traits>(std::move(scene), Traits(), cells_per_rectangle, local_partition_from)
  {
  }
};

template <class K>
std::unique_ptr<Prepared_method> prepare_method(const std::string& method, const staircast::Scene_2<double>& scene)
{
  using Traits = staircast::Ray_shooting_traits_2<K>;
  if (method == "tr1") return std::make_unique<measure_detail::Prepared_tracer<K, staircast::Staircase_tracer_2<Traits>>>(method, scene);
  if (method == "grid") return std::make_unique<measure_detail::Prepared_tracer<K, staircast::Uniform_grid_tracer_2<Traits>>>(method, scene);
  if (method == "auto") return std::make_unique<measure_detail::Prepared_tracer<K, staircast::Auto_tracer_2<Traits>>>(method, scene);
  if (method == "bvh") return std::make_unique<measure_detail::Prepared_tracer<K, staircast::Bvh_tracer_2<Traits>>>(method, scene);
  if (method == "hybrid") return std::make_unique<measure_detail::Prepared_tracer<K, Hybrid_grid_2<Traits>>>(method, scene);
  throw std::invalid_argument("unknown method '" + method + "'");
}

template <class K>
std::pair<double, double> batch_throughput(const staircast::Scene_2<double>& scene0, const std::vector<staircast::Query_ray_2<double>>& rays0,
                                           int reps)
{
  using Traits = staircast::Ray_shooting_traits_2<K>;
  using FT = typename K::FT;
  const staircast::Staircase_tracer_2<Traits> tr1(staircast::convert_scene<FT>(scene0));
  tr1.build_all(true);
  std::vector<staircast::Query_ray_2<FT>> rays;
  for (const auto& r : rays0) rays.emplace_back(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy));
  std::vector<typename staircast::Staircase_tracer_2<Traits>::Hit> hits;
  const auto ns = [&](unsigned threads) {
    const auto pass = [&] { tr1.trace_batch(rays, hits, staircast::Origin_mode::closed, threads); };
    return time_passes(std::max(1, reps), 1e9, pass, pass).median_seconds * 1e9 / static_cast<double>(std::max<std::size_t>(1, rays.size()));
  };
  const double one = ns(1);
  return {one, ns(2)};
}

template <class K>
std::vector<std::pair<double, double>> interleaved_tr1(const std::vector<Tr1_workload>& workloads, int reps)
{
  using Traits = staircast::Ray_shooting_traits_2<K>;
  using FT = typename K::FT;
  using Tracer = staircast::Staircase_tracer_2<Traits>;
  struct Prepared {
    std::unique_ptr<Tracer> tracer;
    std::vector<staircast::Query_ray_2<FT>> rays;
    std::vector<double> trace_ns, locate_ns;
  };
  std::vector<Prepared> prepared(workloads.size());
  volatile std::size_t sink = 0;
  const auto trace_pass = [&](const Prepared& w) {
    for (const auto& r : w.rays) sink = sink + w.tracer->first_hit(r).is_hit();
  };
  const auto locate_pass = [&](const Prepared& w) {
    for (const auto& r : w.rays) sink = sink + static_cast<std::size_t>(w.tracer->locate_origin(r) + 1);
  };
  for (std::size_t i = 0; i < workloads.size(); ++i) {
    Prepared& w = prepared[i];
    for (const auto& r : *workloads[i].rays) w.rays.emplace_back(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy));
    w.tracer = std::make_unique<Tracer>(staircast::convert_scene<FT>(*workloads[i].scene));
    trace_pass(w);  // builds what the rays need (stabbing grid, quadrants) and warms up
    locate_pass(w);
  }
  for (int round = 0; round < std::max(1, reps); ++round)
    for (Prepared& w : prepared) {
      const double count = static_cast<double>(std::max<std::size_t>(1, w.rays.size()));
      w.trace_ns.push_back(time_once([&] { trace_pass(w); }) * 1e9 / count);
      w.locate_ns.push_back(time_once([&] { locate_pass(w); }) * 1e9 / count);
    }
  std::vector<std::pair<double, double>> out;
  for (const Prepared& w : prepared) out.emplace_back(median_of(w.trace_ns), median_of(w.locate_ns));
  return out;
}

template <class K>
std::pair<double, double> absorber_overhead(const staircast::Scene_2<double>& scene0, const std::vector<staircast::Query_ray_2<double>>& rays0,
                                            int reps)
{
  using Traits = staircast::Ray_shooting_traits_2<K>;
  using FT = typename K::FT;
  staircast::Optical_scene_2<FT> scene;
  scene.geometry = staircast::convert_scene<FT>(scene0);
  scene.materials = {{"absorber", staircast::Material_type::absorber, FT(1)}};
  scene.material_of.assign(scene.geometry.size(), 0);
  std::vector<staircast::Query_ray_2<FT>> rays;
  for (const auto& r : rays0) rays.emplace_back(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy));
  const staircast::Staircase_tracer_2<Traits> tracer(scene.geometry);
  const staircast::Simulator_2<Traits> simulator(scene);
  volatile std::size_t sink = 0;
  const auto trace_pass = [&] {
    for (const auto& r : rays) sink = sink + tracer.first_hit(r).is_hit();
  };
  const auto simulate_pass = [&] {
    for (const auto& r : rays) sink = sink + simulator.trace_path(r).events.size();
  };
  const double count = static_cast<double>(std::max<std::size_t>(1, rays.size()));
  // Interleaved, so that both see the same machine state.
  std::vector<double> t, s;
  trace_pass();
  simulate_pass();
  for (int i = 0; i < std::max(3, reps); ++i) {
    t.push_back(time_once(trace_pass) * 1e9 / count);
    s.push_back(time_once(simulate_pass) * 1e9 / count);
  }
  return {median_of(t), median_of(s)};
}

}  // namespace staircast_app

#endif
