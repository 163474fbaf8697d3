// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Auto_tracer_2: the exact method chosen for the scene by the rule of docs/manual.md ("Choosing a method"):
// the bounding-box hierarchy (docs/bvh.md) when a ray is expected to cross many grid cells before its first
// hit; else the smaller of the exact grid (docs/grid.md) and TR1's four quadrant structures, by their sizes
// known in advance, among those whose build fits the memory budget; the hierarchy (O(n)) when neither fits,
// TR3 when not even it does. Where the grid is chosen but the hierarchy may be the faster (a small scene in
// the band of K where the two cross), both are built and timed on probe batches, and the faster kept.
// Models RayTracer_2; name "auto", method() the one chosen.
#ifndef STAIRCAST_TRACE_AUTO_TRACER_2_H
#define STAIRCAST_TRACE_AUTO_TRACER_2_H

#include <staircast/kernel/internal/Parallel_chunks.h>
#include <staircast/trace/Bvh_tracer_2.h>
#include <staircast/trace/Memory_budget.h>
#include <staircast/trace/Sorted_list_tracer_2.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/trace/Uniform_grid_tracer_2.h>
#include <staircast/trace/internal/Hits_in_order.h>
#include <staircast/trace/internal/Method_probe.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <thread>
#include <tuple>
#include <variant>
#include <vector>

namespace staircast {

// What the rule decided, and the numbers it decided from (bytes each build needs at its peak).
struct Method_choice {
  enum Method { grid, tr1, tr3, bvh } method = grid;
  double cells_per_free_path = 0;  // K: grid cells a ray is expected to cross before its first hit
  double bvh_from = 0;             // the K from which the hierarchy is chosen (hierarchy_from_cells)
  std::size_t grid_bytes = 0;     // 0: not estimated (the hierarchy was chosen by K)
  std::size_t bvh_bytes = 0;
  std::size_t tr1_bytes = 0;       // 0: not estimated (the grid was smaller than TR1 could ever be)
  std::size_t tr1_crossings = 0;   // the largest crossing bound of the four quadrants, when estimated
  std::size_t budget = 0;
  bool probe = false;            // the grid to be timed against the hierarchy (step 3 of the rule)
  double probe_grid_ns = 0, probe_bvh_ns = 0;  // their ns per ray on the probe batches, once timed

  const char* name() const { return method == grid ? "grid" : method == tr1 ? "tr1" : method == bvh ? "bvh" : "tr3"; }
};

// K of the rule: a random line meets rectangles at a rate of (sum of their perimeters) / (pi A) per unit length
// (Cauchy-Crofton; overlaps ignored, which can only shorten the true free path), so the mean free path is
// pi A / P_sum, never more than the box's mean chord pi A / P_box; a line crosses 4 / (pi s) cells of side s
// per unit length, s = sqrt(A / n) for the grid's n cells. O(n), in doubles (an estimate, not a decision).
template <class FT>
double cells_per_free_path(const Scene_2<FT>& scene)
{
  const auto& b = scene.box();
  const double w = CGAL::to_double(b.xmax) - CGAL::to_double(b.xmin), h = CGAL::to_double(b.ymax) - CGAL::to_double(b.ymin);
  const double area = w * h;
  if (!(area > 0) || !std::isfinite(area)) return 0;  // a flat box: every ray crosses at most one row of cells
  double perimeters = 0;
  for (const auto& r : scene.rectangles())
    perimeters += 2 * ((CGAL::to_double(r.xmax) - CGAL::to_double(r.xmin)) + (CGAL::to_double(r.ymax) - CGAL::to_double(r.ymin)));
  const double pi = 3.14159265358979323846;
  const double chord = pi * area / (2 * (w + h));
  const double free_path = perimeters > 0 ? std::min(pi * area / perimeters, chord) : chord;
  const double cell = std::sqrt(area / static_cast<double>(scene.size()));
  return free_path * 4 / (pi * cell);
}

// The K from which the hierarchy is chosen: where its batches overtake the grid's on the paper's generator,
// whatever the scene's size (docs/manual.md, "Choosing a method").
constexpr double hierarchy_from_cells = 1.5;

// The band of step 3 of the rule: from this K up to hierarchy_from_cells, on scenes of probe_from to
// probe_up_to rectangles, the grid is timed against the hierarchy. Below that K a ray stops within about one
// cell, where the grid's walk is the shorter (docs/manual.md); on smaller scenes a probe costs more than
// building and tracing; on larger ones the second build costs more than a probe is worth to most callers,
// and step 1 alone decides.
constexpr double probe_from_cells = 1.0;
constexpr std::size_t probe_from = 512;
constexpr std::size_t probe_up_to = std::size_t(1) << 17;

// The rule (docs/manual.md, "Choosing a method") as far as it is decided before building: c.probe says that
// Auto_tracer_2 is to time the grid against the hierarchy. O(n) (K, then the grid's size unless K chose the
// hierarchy), or O(n log n) when the crossing bounds are needed.
template <class Traits>
Method_choice choose_method(const Scene_2<typename Traits::FT>& scene, std::size_t budget = default_memory_budget())
{
  using Grid = Uniform_grid_tracer_2<Traits>;
  using Tr1 = Staircase_tracer_2<Traits>;
  using Bvh = Bvh_tracer_2<Traits>;
  Method_choice c;
  c.budget = budget;
  c.cells_per_free_path = cells_per_free_path(scene);
  c.bvh_from = hierarchy_from_cells;
  c.bvh_bytes = Bvh::estimated_build_bytes(scene);
  const bool bvh_fits = c.bvh_bytes <= budget && Bvh::accepts(scene);
  c.method = Method_choice::bvh;
  if (bvh_fits && c.cells_per_free_path >= c.bvh_from) return c;  // long free paths: the hierarchy
  c.grid_bytes = Grid::estimated_build_bytes(scene);
  c.method = Method_choice::grid;
  const bool grid_fits = c.grid_bytes <= budget;
  if (grid_fits && c.grid_bytes <= Tr1::least_build_bytes(scene.size())) {  // TR1 cannot be smaller
    c.probe = bvh_fits && c.cells_per_free_path >= probe_from_cells && scene.size() >= probe_from && scene.size() <= probe_up_to && c.grid_bytes + c.bvh_bytes <= budget;
    return c;
  }
  c.tr1_bytes = Tr1::estimated_build_bytes(scene, &c.tr1_crossings);
  const bool tr1_fits = c.tr1_bytes <= budget;
  if (tr1_fits && (!grid_fits || c.tr1_bytes < c.grid_bytes)) c.method = Method_choice::tr1;
  else if (!grid_fits) c.method = bvh_fits ? Method_choice::bvh : Method_choice::tr3;
  return c;
}

template <class Traits_>
class Auto_tracer_2 {
 public:
  using Traits = Traits_;
  using FT = typename Traits::FT;
  using Ray = Query_ray_2<FT>;
  using Hit = Ray_hit_2<FT>;
  using Scene = Scene_2<FT>;
  using Grid = Uniform_grid_tracer_2<Traits>;
  using Tr1 = Staircase_tracer_2<Traits>;
  using Tr3 = Sorted_list_tracer_2<Traits>;
  using Bvh = Bvh_tracer_2<Traits>;

  explicit Auto_tracer_2(Scene scene, const Traits& traits = Traits(), std::size_t memory_budget = default_memory_budget())
      : choice_(choose_method<Traits>(scene, memory_budget)), tracer_(make(std::move(scene), traits, choice_))
  {
  }

  static constexpr const char* name() { return "auto"; }
  const char* method() const { return choice_.name(); }
  const Method_choice& choice() const { return choice_; }
  const Scene& scene() const { return visit([](const auto& t) -> const Scene& { return t.scene(); }); }

  Hit first_hit(const Ray& ray, Origin_mode mode = Origin_mode::closed) const
  {
    return visit([&](const auto& t) { return t.first_hit(ray, mode); });
  }
  template <class Skip>
  Hit first_hit(const Ray& ray, Origin_mode mode, const Skip& skip) const
  {
    return visit([&](const auto& t) { return t.first_hit(ray, mode, skip); });
  }
  bool any_hit(const Ray& ray, const FT& t_max, Origin_mode mode = Origin_mode::closed) const
  {
    return visit([&](const auto& t) { return t.any_hit(ray, t_max, mode); });
  }
  template <class F>
  void for_each_containing(const FT& x, const FT& y, F f) const
  {
    visit([&](const auto& t) { t.for_each_containing(x, y, f); });
  }
  // The chosen tracer's hits in order along the ray (internal::hits_in_order).
  template <class Skip>
  std::vector<Hit> hits_in_order(const Ray& ray, const FT* t_max, Origin_mode mode, const Skip& skip) const
  {
    return visit([&](const auto& t) { return internal::hits_in_order(t, ray, t_max, mode, skip); });
  }

  // Builds what the chosen tracer builds on first use (TR1's quadrant structures); with `parallel`, on two threads.
  void build_all(bool parallel = false) const
  {
    if (const Tr1* tr1 = std::get_if<Tr1>(&tracer_)) tr1->build_all(parallel);
  }

  // The rays' first hits on `threads` threads (0: all cores).
  std::vector<Hit> trace_batch(const std::vector<Ray>& rays, Origin_mode mode = Origin_mode::closed, unsigned threads = 0) const
  {
    std::vector<Hit> hits;
    trace_batch(rays, hits, mode, threads);
    return hits;
  }
  // The same into `hits`, resized to the rays' count (its storage reused); after an exception its content
  // is unspecified.
  void trace_batch(const std::vector<Ray>& rays, std::vector<Hit>& hits, Origin_mode mode = Origin_mode::closed, unsigned threads = 0) const
  {
    std::visit([&](const auto& tracer) { trace_batch_of(tracer, rays, hits, mode, threads); }, tracer_);
  }

  // The chosen tracer itself.
  template <class F>
  decltype(auto) visit(F f) const { return std::visit(f, tracer_); }

 private:
  using Variant = std::variant<Grid, Tr1, Tr3, Bvh>;
  static Variant make(Scene&& scene, const Traits& traits, Method_choice& c)
  {
    if (c.probe) return probed(std::move(scene), traits, c);
    if (c.method == Method_choice::grid) return Variant(std::in_place_type<Grid>, std::move(scene), traits);
    if (c.method == Method_choice::tr1) return Variant(std::in_place_type<Tr1>, std::move(scene), traits);
    if (c.method == Method_choice::bvh) return Variant(std::in_place_type<Bvh>, std::move(scene), traits);
    return Variant(std::in_place_type<Tr3>, std::move(scene), traits);
  }

  // TR3 has no batch of its own: its rays one by one, in chunks on the threads.
  template <class Tracer>
  static void trace_batch_of(const Tracer& tracer, const std::vector<Ray>& rays, std::vector<Hit>& hits, Origin_mode mode, unsigned threads)
  {
    if constexpr (std::is_same<Tracer, Tr3>::value) internal::first_hits(tracer, rays, mode, threads, 256, hits);
    else tracer.trace_batch(rays, hits, mode, threads);
  }

  // Step 3 of the rule: the grid and the hierarchy both built, timed on the same probe batches, the faster
  // kept (the grid on a tie).
  static Variant probed(Scene&& scene, const Traits& traits, Method_choice& c)
  {
    Grid grid(scene, traits);
    Bvh bvh(std::move(scene), traits);
    std::tie(c.probe_grid_ns, c.probe_bvh_ns) = internal::probe_batches(grid, bvh);
    if (c.probe_bvh_ns < c.probe_grid_ns) {
      c.method = Method_choice::bvh;
      return Variant(std::in_place_type<Bvh>, std::move(bvh));
    }
    c.method = Method_choice::grid;
    return Variant(std::in_place_type<Grid>, std::move(grid));
  }

  Method_choice choice_;
  Variant tracer_;
};

}  // namespace staircast

#endif
