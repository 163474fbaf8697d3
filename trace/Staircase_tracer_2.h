// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Staircase_tracer_2: TR1, the paper's tracer on the staircase partition (docs/tr1.md), a model of
// RayTracer_2. A query takes its direction's quadrant structure (built on first use), answers at once what
// needs no walk (a ray that misses the box; an origin on or in a rectangle, from the stabbing grid), finds
// the origin's region by its point location, and walks region by region: per region one binary search of
// the lower chain over the candidates the edge it entered by gives, one wall test against the edge's owner,
// and on to the region below. Decisions are signs of the side predicate at partition vertices, extended by
// the symbolic rule of the keys; t and the hit point are constructed once, from the line crossed.
//
// How the walks meet memory (docs/tr1.md, "Memory-access schemes") is decided once per structure from its
// size, and per batch from the sizes of the structures it uses; it never changes an answer.
#ifndef STAIRCAST_TRACE_STAIRCASE_TRACER_2_H
#define STAIRCAST_TRACE_STAIRCASE_TRACER_2_H

#include <staircast/partition/Crossing_count_2.h>
#include <staircast/trace/Anchor_grid_point_location_2.h>
#include <staircast/trace/Ray_tracer_concept.h>
#include <staircast/trace/Staircase_tracer_options.h>
#include <staircast/trace/internal/Interleaved_lanes.h>
#include <staircast/trace/internal/Line_lookahead.h>
#include <staircast/trace/internal/Staircase_structures.h>
#include <staircast/trace/internal/Walk_in_pieces.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <exception>
#include <mutex>
#include <memory>
#include <optional>
#include <system_error>
#include <thread>
#include <type_traits>
#include <vector>

namespace staircast {

// PointLocation: a model of StaircasePointLocation_2 (docs/concepts/StaircasePointLocation_2.md):
// Anchor_grid_point_location_2 (the default) or Line_walk_point_location_2.
template <class Traits_, class PointLocation = Anchor_grid_point_location_2<Traits_>>
class Staircase_tracer_2 {
 public:
  using Traits = Traits_;
  using Point_location = PointLocation;
  using FT = typename Traits::FT;
  using Ray = Query_ray_2<FT>;
  using Hit = Ray_hit_2<FT>;
  using Scene = Scene_2<FT>;
  using Partition = Staircase_partition_2<FT>;
  using Index = typename Partition::Index;
  static_assert(internal::is_ray_shooting_traits<Traits>::value, STAIRCAST_TRAITS_CONCEPT_MESSAGE);

  // O(n) (the scene is copied). Everything else is built on first use: the stabbing grid (O(n log n)) by
  // the first query that needs it, each quadrant's structure (O(n log n + n1)) when a ray of that quadrant
  // first arrives; or all of it by build_all(). The tuning (internal::Tr1_tuning) is for tests.
  explicit Staircase_tracer_2(Scene scene, const Traits& traits = Traits(), Tracer_options options = Tracer_options(),
                              const internal::Tr1_tuning& tuning = internal::Tr1_tuning())
      : s_(std::make_unique<Structures>(std::move(scene), traits, options, tuning))
  {
  }
  Staircase_tracer_2(Scene scene, Tracer_options options) : Staircase_tracer_2(std::move(scene), Traits(), options) {}

  const Scene& scene() const { return s_->scene(); }
  static constexpr const char* name() { return "tr1"; }

  // An estimate of the memory one quadrant's structure keeps, known before it is built: about 180 bytes per
  // rectangle and 170 per crossing of overlapping rectangles (crossing_bound: an upper bound on n1). Its
  // build needs about as much again while it runs. Bytes, for a memory budget.
  static std::size_t estimated_bytes(const Scene& scene, Quadrant_2 q)
  {
    return quadrant_bytes(scene.size(), crossing_bound(scene, q));
  }
  // What building all four quadrant structures one after another needs at its peak: their sizes and the
  // largest once more (the last build in progress). `crossings`, when given, receives the largest bound.
  static std::size_t estimated_build_bytes(const Scene& scene, std::size_t* crossings = nullptr)
  {
    std::size_t need = 0, largest = 0;
    for (Quadrant_2 q : Quadrant_2::all()) {
      const std::size_t bound = crossing_bound(scene, q);
      const std::size_t one = quadrant_bytes(scene.size(), bound);
      need += one;
      largest = std::max(largest, one);
      if (crossings) *crossings = std::max(*crossings, bound);
    }
    return need + largest;
  }
  // A floor of estimated_build_bytes for n rectangles (no crossings), known without counting.
  static std::size_t least_build_bytes(std::size_t n) { return 5 * quadrant_bytes(n, 0); }
  // One quadrant's structure for n rectangles and n1 crossings.
  static std::size_t quadrant_bytes(std::size_t n, std::size_t n1)
  {
    return static_cast<std::size_t>(180 * static_cast<double>(n) + 170 * static_cast<double>(n1));
  }

  // Builds the four quadrant structures and the stabbing grid now; with `parallel`, on two threads.
  void build_all(bool parallel = false) const
  {
    build_quadrants(parallel);
    s_->stabbing(parallel);
  }
  // The four quadrant structures alone (the shared key sort, the partitions, their point location).
  void build_quadrants(bool parallel = false) const { s_->build_quadrants(parallel); }
  // The stabbing grid (t = 0 answers in mode closed). Safe from several threads.
  void build_stabbing_grid() const { s_->stabbing(); }
  // The partition of one quadrant, built on first use. Safe from several threads.
  const Partition& partition(Quadrant_2 q) const { return s_->structure(q).partition; }
  // Memory of one quadrant's structure (its share of the key tables included), of everything built so far.
  std::size_t bytes(Quadrant_2 q) const { return s_->structure(q).bytes(); }
  std::size_t bytes() const { return s_->bytes(); }
  Build_statistics build_statistics() const { return s_->build_statistics(); }
  // Whether a quadrant's structure exists.
  bool is_built(Quadrant_2 q) const { return s_->is_built(q); }

  Hit first_hit(const Ray& ray, Origin_mode mode = Origin_mode::closed) const { return first_hit(ray, mode, internal::No_skip()); }

  // The first hit among the rectangles i for which skip(i) is false (skip: a callable bool(std::size_t));
  // a skipped rectangle is as if it were absent. The same walk, through the walls of skipped rectangles.
  template <class Skip>
  Hit first_hit(const Ray& ray, Origin_mode mode, const Skip& skip) const
  {
    const Query q = s_->context().query(ray, Quadrant_2::of(ray));
    const internal::Entry<FT> exit = q.box_exit(scene().box());
    if (const std::optional<Hit> h = answer_without_walk(q, exit, mode, skip)) return *h;
    const Structure& st = s_->structure(q.quadrant());
    const internal::Entry<FT> e = trace(q, st, st.scheme, mode, skip);
    return q.make_hit(e.valid() ? e : exit);
  }

  bool any_hit(const Ray& ray, const FT& t_max, Origin_mode mode = Origin_mode::closed) const
  {
    const Hit h = first_hit(ray, mode);
    if (!h.is_hit()) return false;
    if (h.feature() == Hit_feature::inside) return true;
    // Compare t exactly: recompute the crossing parameter's comparison from the line that was hit.
    const Query q = s_->context().query(ray, Quadrant_2::of(ray));
    const internal::Entry<FT> e = q.entry(scene().rectangle(h.rectangle()), h.rectangle());
    return e.valid() && internal::entry_not_after(q, s_->traits().compare_ray_parameter_2_object(), e, t_max);
  }

  // Traces every ray, on `threads` threads (0: all cores); the answers are in input order and identical to
  // tracing one by one. Builds the quadrant structures the rays need first; their sizes together decide how
  // the walks meet memory. An exception on any thread (std::bad_alloc of a lazy build) stops the others and
  // is rethrown here.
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
    constexpr std::size_t chunk = internal::Tr1_tuning::batch_chunk;
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    threads = static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(threads, (rays.size() + chunk - 1) / chunk)));
    const internal::Memory_scheme scheme = batch_scheme(rays);
    const bool interleaved = scene().size() >= s_->tuning().interleave_from;
    hits.resize(rays.size(), Hit::make_miss());
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::once_flag failed;
    const auto work = [&] {
      try {
        for (;;) {
          const std::size_t begin = next.fetch_add(chunk);
          if (begin >= rays.size()) return;
          const std::size_t end = std::min(rays.size(), begin + chunk);
          if (interleaved) trace_lanes(rays, begin, end, mode, hits);
          else
            for (std::size_t i = begin; i < end; ++i) hits[i] = first_hit_with_scheme(rays[i], mode, scheme);
        }
      } catch (...) {
        std::call_once(failed, [&] { failure = std::current_exception(); });
        next.store(rays.size());  // the other threads stop at their next chunk
      }
    };
    std::vector<std::thread> pool;
    try {
      for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    } catch (const std::system_error&) {
      // The system refused another thread: the ones started, and this one, share the work.
    }
    work();
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
  }

  // Calls f(i) for every rectangle i that contains the point (closed), in increasing i (the stabbing grid).
  template <class F>
  void for_each_containing(const FT& x, const FT& y, F f) const
  {
    s_->stabbing().for_each_containing(scene(), x, y, f);
  }

  // Point location alone (for benchmarks and tests): the region of the ray's quadrant structure that
  // contains the origin, or -1 when the origin is outside the closed box.
  Index locate_origin(const Ray& ray) const
  {
    const Query q = s_->context().query(ray, Quadrant_2::of(ray));
    if (!q.origin_in(scene().box())) return -1;
    const Structure& st = s_->structure(q.quadrant());
    return st.location.locate(q, st, s_->context(), nullptr).region;
  }

  // What the plain walk of the ray does: the regions of point location and of the traversal, and the
  // candidates searched (for reports; the answer and every other query are unaffected).
  Trace_statistics statistics(const Ray& ray, Origin_mode mode = Origin_mode::closed) const
  {
    Trace_statistics stats;
    const Query q = s_->context().query(ray, Quadrant_2::of(ray));
    const internal::Entry<FT> exit = q.box_exit(scene().box());
    if (answer_without_walk(q, exit, mode)) return stats;
    const Structure& st = s_->structure(q.quadrant());
    typename Walk::State w = Walk::begin(start(q, st, &stats));
    Walk::template to_end<false>(q, st, scene(), mode, &stats, w, [](const typename Walk::State&) {});
    return stats;
  }

 private:
  using Structures = internal::Staircase_structures<Traits, Point_location>;
  using Structure = typename Structures::Structure;
  using Query = internal::Canonical_query_2<Traits>;
  using Walk = internal::Region_walk<Traits>;

  Hit first_hit_with_scheme(const Ray& ray, Origin_mode mode, const internal::Memory_scheme& scheme) const
  {
    const Query q = s_->context().query(ray, Quadrant_2::of(ray));
    const internal::Entry<FT> exit = q.box_exit(scene().box());
    if (const std::optional<Hit> h = answer_without_walk(q, exit, mode)) return *h;
    const internal::Entry<FT> e = trace(q, s_->structure(q.quadrant()), scheme, mode);
    return q.make_hit(e.valid() ? e : exit);
  }

  // The answers that need no walk: a ray that misses the box, an origin on or in a rectangle that is not
  // skipped (mode closed).
  template <class Skip = internal::No_skip>
  std::optional<Hit> answer_without_walk(const Query& q, const internal::Entry<FT>& exit, Origin_mode mode, const Skip& skip = Skip()) const
  {
    if (!exit.valid()) return Hit::make_miss();
    if (mode == Origin_mode::closed) {
      const std::size_t stabbed = s_->stabbing().least_containing(scene(), q.ray().ox, q.ray().oy, skip);
      if (stabbed != Stabbing_grid_2<FT>::none) return q.make_inside(stabbed);
    }
    return std::nullopt;
  }

  // Where the walk starts: region 0 for an origin outside the box (the ray enters it there), else the
  // point location's answer.
  internal::Walk_start<Index> start(const Query& q, const Structure& st, Trace_statistics* stats) const
  {
    if (!q.origin_in(scene().box()))
      return {0, internal::Chain_search<Traits>::first_candidate(st.partition, 0), internal::Chain_search<Traits>::last_candidate(st.partition, 0),
              true};
    return st.location.locate(q, st, s_->context(), stats);
  }

  // From the origin's region to the wall entry that ends the ray; an invalid entry when the ray reaches the
  // box boundary. The scheme chooses how the walk asks for memory; every one takes the same steps. Walls of
  // skipped rectangles are passed (walks in pieces skip nothing: with a skip the walk is one piece).
  template <class Skip = internal::No_skip>
  internal::Entry<FT> trace(const Query& q, const Structure& st, const internal::Memory_scheme& scheme, Origin_mode mode,
                            const Skip& skip = Skip()) const
  {
    if constexpr (Point_location::has_anchor_grid && std::is_same<Skip, internal::No_skip>::value) {
      if (scheme.in_pieces && q.origin_in(scene().box()))
        return internal::Walk_in_pieces<Traits>::trace(q, st, st.location, s_->context(), mode, s_->tuning().piece_lines);
    }
    typename Walk::State w = Walk::begin(start(q, st, nullptr));
    const Partition& p = st.partition;
    const auto nothing = [](const typename Walk::State&) {};
    if (!scheme.ask_ahead) return Walk::template to_end<false>(q, st, scene(), mode, nullptr, w, nothing, skip);
    // Out of the caches: the next search's first probe is asked for by this one's probes, its later probes
    // as soon as its range is known.
    const auto ask_for_search = [&](const typename Walk::State& s) { internal::prefetch_search(p, s.first, s.last); };
    if constexpr (Point_location::has_anchor_grid) {
      if (scheme.look_ahead) {
        internal::Line_lookahead<Traits> ahead(q, st.location.grid());
        return Walk::template to_end<true>(
            q, st, scene(), mode, nullptr, w,
            [&](const typename Walk::State& s) {
              ask_for_search(s);
              ahead.advance(p, s.crossed);
            },
            skip);
      }
    }
    return Walk::template to_end<true>(q, st, scene(), mode, nullptr, w, ask_for_search, skip);
  }

  // The scheme of a batch's walks: from the sizes of the quadrant structures its rays use together (rays in
  // all quadrants share the caches among four structures), which are built here.
  internal::Memory_scheme batch_scheme(const std::vector<Ray>& rays) const
  {
    std::array<bool, 4> used{};
    for (const Ray& r : rays) used[static_cast<std::size_t>(Quadrant_2::of(r).index())] = true;
    std::size_t bytes = 0;
    for (Quadrant_2 q : Quadrant_2::all())
      if (used[static_cast<std::size_t>(q.index())]) bytes += s_->structure(q).bytes();
    return internal::memory_scheme_for(bytes, s_->tuning(), Point_location::has_anchor_grid);
  }

  // first_hit for rays[begin, end) into out, the walks of several rays interleaved step by step.
  void trace_lanes(const std::vector<Ray>& rays, std::size_t begin, std::size_t end, Origin_mode mode, std::vector<Hit>& out) const
  {
    using Lane = internal::Lane<Traits, Structure>;
    internal::trace_interleaved<Traits, Structure>(begin, end, scene(), mode, out, [&](std::size_t i, std::optional<Lane>& lane) {
      const Query q = s_->context().query(rays[i], Quadrant_2::of(rays[i]));
      const internal::Entry<FT> exit = q.box_exit(scene().box());
      if (const std::optional<Hit> h = answer_without_walk(q, exit, mode)) {
        out[i] = *h;
        return false;
      }
      const Structure& st = s_->structure(q.quadrant());
      lane.emplace(i, q, exit, st, Walk::begin(start(q, st, nullptr)));
      return true;
    });
  }

  std::unique_ptr<Structures> s_;
};

}  // namespace staircast

#endif
