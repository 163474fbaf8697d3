// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// TR1 (ALGORITHM.md sections 8, 12, 13): the paper's tracer on the staircase partition. Per region the ray
// crosses, one binary search of the lower chain El(k) (restricted to the candidate range [s, t] found in the
// Mf pieces of the edge it entered by), one wall test against the edge's owner, and on to the region below.
// Decisions are signs of Side_of_ray_2 at partition vertices, extended by the symbolic rule of the keys;
// t and the hit point are constructed once, from the real coordinates of the line crossed.
//
// Point location walks the ray's own line from where it enters the box (region 0, B1) and starts reporting
// once the walk has passed the origin; the origin's t = 0 answer comes from a Stabbing_grid_2.
// The four quadrant structures are built on first use (thread-safe), or all at once with build_all().
#ifndef STAIRCAST_TRACE_STAIRCASE_TRACER_2_H
#define STAIRCAST_TRACE_STAIRCASE_TRACER_2_H

#include <staircast/partition/Staircase_partition_2.h>
#include <staircast/trace/Ray_tracer_concept.h>
#include <staircast/trace/Stabbing_grid_2.h>
#include <staircast/trace/internal/Canonical_query_2.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace staircast {

// What one trace did (for benchmarks and reports).
struct Trace_statistics {
  std::size_t location_regions = 0;   // regions walked before the origin
  std::size_t traversal_regions = 0;  // regions from the origin to the answer
  std::size_t candidate_edges = 0;    // sum of the candidate ranges searched after the origin
};

template <class Traits_>
class Staircase_tracer_2 {
 public:
  using Traits = Traits_;
  using FT = typename Traits::FT;
  using Ray = Query_ray_2<FT>;
  using Hit = Ray_hit_2<FT>;
  using Scene = Scene_2<FT>;
  using Partition = Staircase_partition_2<FT>;
  using Index = typename Partition::Index;
  using Rank = typename Partition::Rank;
  static_assert(internal::is_ray_shooting_traits<Traits>::value, STAIRCAST_TRAITS_CONCEPT_MESSAGE);

  // O(n log n) for the stabbing grid; each quadrant's partition is built when a ray of that quadrant first
  // arrives (O(n log n + n1) each).
  explicit Staircase_tracer_2(Scene scene, const Traits& traits = Traits())
      : scene_(std::make_unique<Scene>(std::move(scene))), traits_(traits), stabbing_(*scene_),
        slots_(std::make_unique<std::array<Slot, 4>>())
  {
  }

  const Scene& scene() const { return *scene_; }
  static constexpr const char* name() { return "tr1"; }

  // Builds all four quadrant structures now (two threads when `parallel`).
  void build_all(bool parallel = false) const
  {
    if (!parallel) {
      for (Quadrant_2 q : Quadrant_2::all()) partition(q);
      return;
    }
    std::thread other([&] { partition(Quadrant_2::all()[0]); partition(Quadrant_2::all()[2]); });
    partition(Quadrant_2::all()[1]);
    partition(Quadrant_2::all()[3]);
    other.join();
  }
  // The structure of one quadrant, built on first use. Safe to call from several threads.
  const Partition& partition(Quadrant_2 q) const
  {
    Slot& slot = (*slots_)[static_cast<std::size_t>(q.index())];
    std::call_once(slot.once, [&] { slot.partition = std::make_unique<Partition>(*scene_, q); });
    return *slot.partition;
  }
  // Whether a quadrant's structure exists (informational: not synchronised with a build in progress).
  bool is_built(Quadrant_2 q) const { return (*slots_)[static_cast<std::size_t>(q.index())].partition != nullptr; }

  Hit first_hit(const Ray& ray, Origin_mode mode = Origin_mode::closed) const { return first_hit(ray, mode, nullptr); }

  Hit first_hit(const Ray& ray, Origin_mode mode, Trace_statistics* stats) const
  {
    const internal::Canonical_query_2<Traits> q(traits_, ray);
    const internal::Entry<FT> exit = q.box_exit(scene_->box());
    if (!exit.valid()) return Hit::make_miss();
    if (mode == Origin_mode::closed) {
      const std::size_t stabbed = stabbing_.least_containing(*scene_, ray.ox, ray.oy);
      if (stabbed != Stabbing_grid_2<FT>::none) return q.make_inside(stabbed);
    }
    const internal::Entry<FT> e = walk(q, partition(q.quadrant()), mode, stats);
    return q.make_hit(e.valid() ? e : exit);
  }

  bool any_hit(const Ray& ray, const FT& t_max, Origin_mode mode = Origin_mode::closed) const
  {
    const Hit h = first_hit(ray, mode);
    if (!h.is_hit()) return false;
    if (h.feature() == Hit_feature::inside) return true;
    // Compare t exactly: recompute the crossing parameter's comparison from the line that was hit.
    const internal::Canonical_query_2<Traits> q(traits_, ray);
    const internal::Entry<FT> e = q.entry(scene_->rectangle(h.rectangle()), h.rectangle());
    return e.valid() && internal::entry_not_after(q, traits_.compare_ray_parameter_2_object(), e, t_max);
  }

  // Traces every ray, on `threads` threads (0: all cores); the answers are in input order and identical to
  // tracing one by one. Builds the quadrant structures the rays need first.
  std::vector<Hit> trace_batch(const std::vector<Ray>& rays, Origin_mode mode = Origin_mode::closed, unsigned threads = 0) const
  {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<Hit> out(rays.size(), Hit::make_miss());
    const std::size_t chunk = 256;
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      for (;;) {
        const std::size_t begin = next.fetch_add(chunk);
        if (begin >= rays.size()) return;
        const std::size_t end = std::min(rays.size(), begin + chunk);
        for (std::size_t i = begin; i < end; ++i) out[i] = first_hit(rays[i], mode);
      }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    return out;
  }

 private:
  struct Slot {
    std::once_flag once;
    std::unique_ptr<Partition> partition;
  };

  // Side of the partition vertex (x rank, y rank) with the symbolic rule (ALGORITHM.md section 13): when
  // the real side is zero, the perturbation term of smaller index decides; in the canonical frame it is
  // |dx| s_y e_{r_y} + |dy| s_x e_{r_x}, so only the signs of the keys and which components of d are zero
  // matter. Never zero: x and y symbols have different parity.
  static CGAL::Sign symbolic_side(const internal::Canonical_query_2<Traits>& q, const typename Partition::Keys& keys,
                                  Rank xr, Rank yr)
  {
    const CGAL::Sign s = q.side(keys.x_value(xr), keys.y_value(yr));
    if (s != CGAL::ZERO) return s;
    const auto kx = keys.x_key(xr), ky = keys.y_key(yr);
    const bool y_term_first = ky.symbol < kx.symbol;
    const int sign = y_term_first ? (q.moves_x() ? ky.sign : kx.sign) : (q.moves_y() ? kx.sign : ky.sign);
    return sign > 0 ? CGAL::POSITIVE : CGAL::NEGATIVE;
  }

  // Is the origin before the crossing of the El edge at pos (i.e. has the walk passed the origin)? The
  // crossing lies on the edge's line, a key; the origin is compared with it (degree 1, exact).
  static bool origin_before(const internal::Canonical_query_2<Traits>& q, const Partition& p, Index pos)
  {
    const auto& keys = p.keys();
    const auto& r = q.ray();
    if (p.lower_edge_is_vertical(pos)) {  // line x = key; moving in canonical +x
      const auto k = keys.x_key(p.lower_x(pos));
      const CGAL::Comparison_result c = q.compare_x(r.ox, *k.value);
      return c == CGAL::SMALLER || (c == CGAL::EQUAL && k.sign > 0);
    }
    const auto k = keys.y_key(p.lower_y(pos));  // line y = key; moving in canonical -y
    const CGAL::Comparison_result c = q.compare_y(r.oy, *k.value);
    return c == CGAL::LARGER || (c == CGAL::EQUAL && k.sign < 0);
  }

  // The walk: from region 0 along the ray's line; crossings before the origin only locate it. Returns the
  // wall entry that ends the ray, or an invalid entry when it reaches the box boundary.
  internal::Entry<FT> walk(const internal::Canonical_query_2<Traits>& q, const Partition& p, Origin_mode mode,
                           Trace_statistics* stats) const
  {
    const auto& keys = p.keys();
    Index k = 0;
    Index lo = 0, hi = p.lower_position_end(0) - p.lower_position_begin(0) - 2;  // candidate edges of El(k)
    bool started = false;
    const std::size_t limit = p.region_count() + 2;  // a ray visits each region at most once
    for (std::size_t step = 0; step < limit; ++step) {
      const Index base = p.lower_position_begin(k);
      // El(k)[lo..hi] contains the crossing: side < 0 at w_lo, > 0 at w_{hi+1}. Binary search.
      Index a = lo, b = hi + 1;
      while (b - a > 1) {
        const Index mid = a + (b - a) / 2;
        if (symbolic_side(q, keys, p.lower_x(base + mid), p.lower_y(base + mid)) == CGAL::NEGATIVE) a = mid;
        else b = mid;
      }
      const Index pos = base + a;
      if (stats) (started ? stats->traversal_regions : stats->location_regions) += 1;
      if (stats && started) stats->candidate_edges += static_cast<std::size_t>(hi - lo + 1);
      if (!started && origin_before(q, p, pos)) started = true;
      const Index owner = p.lower_edge_owner(pos);
      if (owner < 0) return internal::Entry<FT>();  // the box boundary: the ray exits
      if (started && is_wall_crossing(q, p, pos, owner) &&
          !(mode == Origin_mode::exclude_origin && q.origin_in(scene_->rectangle(static_cast<std::size_t>(owner)))))
        return wall_entry(q, p, pos, owner);
      // On into the region below; its candidate range from the piece of the edge that holds the crossing.
      const Index next = p.lower_edge_below(pos);
      Index pa = p.lower_edge_piece_begin(pos), pb = p.lower_edge_piece_end(pos);
      const bool vertical = p.lower_edge_is_vertical(pos);
      while (pb - pa > 1) {  // the last piece whose breakpoint is before the crossing
        const Index mid = pa + (pb - pa) / 2;
        const Rank bp = p.piece_breakpoint(mid);
        const CGAL::Sign s = vertical ? symbolic_side(q, keys, p.lower_x(pos), bp) : symbolic_side(q, keys, bp, p.lower_y(pos));
        if (s == CGAL::NEGATIVE) pa = mid;
        else pb = mid;
      }
      lo = p.piece_s(pa);
      hi = p.piece_t(pa);
      k = next;
    }
    return internal::Entry<FT>();  // only an inconsistent (rounded) predicate gets here
  }

  // Does the crossing lie on the wall part of the owner's line (AN section 8, step 4)? On h_i: X.x <= H_i.x,
  // i.e. H_i left of the ray; on v_i: X.y >= V_i.y, i.e. V_i right of the ray.
  static bool is_wall_crossing(const internal::Canonical_query_2<Traits>& q, const Partition& p, Index pos, Index owner)
  {
    const auto& keys = p.keys();
    const std::size_t i = static_cast<std::size_t>(owner);
    if (p.lower_edge_is_vertical(pos)) return symbolic_side(q, keys, keys.near_x(i), keys.far_y(i)) == CGAL::NEGATIVE;
    return symbolic_side(q, keys, keys.far_x(i), keys.near_y(i)) == CGAL::POSITIVE;
  }

  internal::Entry<FT> wall_entry(const internal::Canonical_query_2<Traits>& q, const Partition& p, Index pos, Index owner) const
  {
    const Rectangle_2<FT>& r = scene_->rectangle(static_cast<std::size_t>(owner));
    using Sides = Canonical_sides<FT>;
    internal::Entry<FT> e;
    e.rect = &r;
    e.index = static_cast<std::size_t>(owner);
    e.vertical = p.lower_edge_is_vertical(pos);
    e.line = e.vertical ? &Sides::near_x(r, q.quadrant()) : &Sides::near_y(r, q.quadrant());
    e.at_near_corner = q.side(Sides::near_x(r, q.quadrant()), Sides::near_y(r, q.quadrant())) == CGAL::ZERO;
    return e;
  }

  std::unique_ptr<Scene> scene_;  // on the heap: the structures' addresses survive moving the tracer
  Traits traits_;
  Stabbing_grid_2<FT> stabbing_;
  std::unique_ptr<std::array<Slot, 4>> slots_;
};

}  // namespace staircast

#endif
