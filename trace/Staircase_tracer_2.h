// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// TR1 (ALGORITHM.md sections 8, 12, 13): the paper's tracer on the staircase partition. Per region the ray
// crosses, one binary search of the lower chain El(k), restricted to candidates [s, t] that the edge it
// entered by gives (its span, the union of its Mf pieces' ranges, by default; or, as in the paper, the range
// of the Mf piece holding the crossing), one wall test against the edge's owner, and on to the region below.
// Decisions are signs of Side_of_ray_2 at partition vertices, extended by the symbolic rule of the keys;
// t and the hit point are constructed once, from the real coordinates of the line crossed.
//
// Point location (docs/tr1.md): a grid of anchor points per quadrant, each with the edge whose region below
// holds it, precomputed from one pass over the lower chains; a query walks from the anchor up-left of the
// origin horizontally, then vertically, to the origin: axis-parallel walks, so exact in every kernel. Or, as
// the paper's prototype did, along the ray's own line from where it enters the box. The t = 0 answer comes
// from a Stabbing_grid_2.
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
#include <chrono>
#include <cmath>
#include <cstdint>
#include <future>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>
#include <vector>

namespace staircast {

// What one trace did (for benchmarks and reports).
struct Trace_statistics {
  std::size_t location_regions = 0;   // regions walked before the origin
  std::size_t traversal_regions = 0;  // regions from the origin to the answer
  std::size_t candidate_edges = 0;    // sum of the candidate ranges searched after the origin
};

enum class Point_location : std::uint8_t {
  anchor_grid,  // walk from the nearest anchor up-left of the origin (default; O(1) regions expected)
  line_walk     // walk the ray's line from the box boundary (no extra structure; O(sqrt n) regions)
};

// How a step finds the candidate edges of the next region (docs/tr1.md). The ray's line crosses a lower
// chain once, so any run of the chain holding the crossing will do for the binary search; the two differ in
// the memory they read.
enum class Narrowing : std::uint8_t {
  edge_span,  // default: the span of the edge crossed, El(B_e)[s..t] over all its Mf pieces together, read
              // from the edge's own record (one search over about 6.0 candidates on the paper workload)
  mf_pieces   // the paper's step 5: binary search of the edge's Mf pieces for the one holding the crossing,
              // then El(B_e)[Ms..Mt] (about 2.5 pieces, 4.0 candidates); one more dependent memory read per region
};

// Wall-clock seconds spent building (for benchmarks and reports); zero for what was not built.
struct Build_statistics {
  double stabbing = 0;           // the stabbing grid for the t = 0 answers (first closed-mode query)
  double keys = 0;               // the one sort of the keys, shared by all quadrants
  double partition[4] = {};      // per quadrant (Quadrant_2::index()): keys by reflection, AL1, AL2, Mf/Ms/Mt
  double location[4] = {};       // per quadrant: the anchor grid of point location
};

struct Tracer_options {
  Point_location location = Point_location::anchor_grid;
  // Anchors per axis and quadrant = anchor_density * sqrt(n) (at least 1).
  double anchor_density = 1.0;
  // trace_batch interleaves the walks of several rays (trace_lanes) from this many rectangles on: once the
  // quadrant structures (about 130 bytes per rectangle each) outgrow the caches, each region costs a memory
  // round trip that other rays' walks can overlap; below, the interleaving is pure overhead. Time against
  // one ray after another, 20,000 random rays in all quadrants, one thread, one process (session 6, the
  // first whose prefetches reach the machine code: docs/tr1.md): 1.12-1.17 at 10^3, 1.0 at 10^4, 0.87 at
  // 2 * 10^4, 0.46 at 3 * 10^4, 0.6 at 10^5, 0.32 at 10^6.
  std::size_t interleave_from = 20000;
  Narrowing narrowing = Narrowing::edge_span;
  // Once the quadrant structures rays have walked hold at least this many bytes together, single walks ask for
  // memory ahead (asks_ahead; docs/tr1.md); a quadrant's partition of this size asks for its Mf pieces
  // ahead (Partition_options::large_from_bytes). Tests set 0 to run those paths on small scenes.
  std::size_t large_from_bytes = std::size_t(8) << 20;
  // Once the quadrant structures rays have walked hold this many bytes together (well beyond the caches), a
  // single ray's walk that is not walked in pieces (pieces_from_bytes) looks ahead along its line over the
  // anchor grid and asks for the records of the chains it will meet (docs/tr1.md, "Looking ahead along the
  // line"); below, that costs more than it saves (time against the same walk without it, paper workload,
  // one process, session 6: 1.17 at 10^5, 0.95-1.0 at 3 * 10^5, 0.82-0.94 at 10^6). Needs the anchor grid.
  // Tests set 0 to run it on small scenes.
  std::size_t lookahead_from_bytes = std::size_t(32) << 20;
  // Once the quadrant structures rays have walked hold this many bytes together, a single ray's line is walked
  // in pieces that start at the anchor rows (or columns) it crosses, up to eight walks interleaved
  // (docs/tr1.md, "Walking one ray in pieces"), instead of one walk (statistics, Trace_statistics, always
  // count the one walk). Time against one walk, one process (session 10): the paper's rays in one quadrant
  // 1.28 at 16.6 MB (1.3 * 10^5 rectangles), 1.09 at 21.7 MB, 0.90 at 25.4 MB, 0.60 at 10^6; in all four
  // quadrants (four structures) 1.09 at 20.4 MB (4 * 10^4), 0.93 at 25.6 MB, 0.63 at 51 MB (10^5). Needs the
  // anchor grid. Tests set 0 to run it on small scenes.
  std::size_t pieces_from_bytes = std::size_t(24) << 20;
  // A piece starts at every piece_lines-th anchor row (column) after the origin's (of about sqrt(n)): at
  // 10^6, 8, 16, 32, 48, 64, 96 measured 0.95, 0.87, 0.76-0.87, 0.81, 0.81-0.83, 0.87 of the time of one walk.
  std::size_t piece_lines = 32;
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

  // O(n) (the scene is copied). Everything else is built on first use: the stabbing grid (O(n log n)) by
  // the first query that needs it, each quadrant's partition (O(n log n + n1)) when a ray of that quadrant
  // first arrives; or all of it by build_all().
  explicit Staircase_tracer_2(Scene scene, const Traits& traits = Traits(), Tracer_options options = Tracer_options())
      : scene_(std::make_unique<Scene>(std::move(scene))), traits_(traits), options_(options),
        stabbing_slot_(std::make_unique<Stabbing_slot>()), slots_(std::make_unique<std::array<Slot, 4>>()),
        key_slot_(std::make_unique<Key_slot>()), traced_bytes_(std::make_unique<std::atomic<std::size_t>>(0))
  {
  }
  Staircase_tracer_2(Scene scene, Tracer_options options) : Staircase_tracer_2(std::move(scene), Traits(), options) {}

  const Scene& scene() const { return *scene_; }
  static constexpr const char* name() { return "tr1"; }

  // Builds all four quadrant structures (the shared key sort, the partitions, their anchor grids) and the
  // stabbing grid now; with `parallel`, on two threads (build_quadrants, then the grid's two axes at once).
  void build_all(bool parallel = false) const
  {
    build_quadrants(parallel);
    stabbing(parallel);
  }
  // The four quadrant structures alone. With `parallel`: the key sort first, one axis per core (the other
  // thread waits for it), then each thread builds two quadrants. Each thread builds its quadrants one after
  // another on the memory the one before freed.
  void build_quadrants(bool parallel = false) const
  {
    if (!parallel) {
      const internal::Block_reuse_scope reuse;
      base_keys();  // sorted once; every quadrant derives its keys from it
      for (Quadrant_2 q : Quadrant_2::all()) partition(q);
      return;
    }
    // A future, not a bare thread: an exception on either thread reaches the caller (the future's
    // destructor waits for the other thread first).
    std::future<void> other = std::async(std::launch::async, [&] {
      const internal::Block_reuse_scope reuse;
      partition(Quadrant_2::all()[0]);  // waits for the keys
      partition(Quadrant_2::all()[2]);
    });
    {
      const internal::Block_reuse_scope reuse;
      base_keys(true);
      partition(Quadrant_2::all()[1]);
      partition(Quadrant_2::all()[3]);
    }
    other.get();
  }
  // The stabbing grid (t = 0 answers in mode closed), built now if it is not yet. Safe from several threads.
  void build_stabbing_grid() const { stabbing(); }
  // The structure of one quadrant, built on first use. Safe to call from several threads.
  const Partition& partition(Quadrant_2 q) const
  {
    return structure(q).partition;
  }
  // Memory of one quadrant's structure (its share of the key tables the quadrants share included).
  std::size_t bytes(Quadrant_2 q) const { return structure(q).partition.bytes() + structure(q).anchors.bytes(); }
  // Memory of everything built so far: the quadrants built, the shared key tables, the stabbing grid.
  std::size_t bytes() const
  {
    std::size_t total = 0;
    for (const Slot& slot : *slots_)
      if (slot.partition) total += slot.structure->partition.bytes() + slot.structure->anchors.bytes();
    if (key_slot_->keys) total += key_slot_->keys->bytes();
    if (stabbing_slot_->grid) total += stabbing_slot_->grid->bytes();
    return total;
  }
  // Build times so far. Read it after the builds it reports on have finished.
  Build_statistics build_statistics() const
  {
    Build_statistics b;
    b.stabbing = stabbing_slot_->seconds;
    b.keys = key_slot_->seconds;
    for (std::size_t i = 0; i < 4; ++i) {
      b.partition[i] = (*slots_)[i].partition_seconds;
      b.location[i] = (*slots_)[i].location_seconds;
    }
    return b;
  }
  // Whether a quadrant's structure exists (informational: not synchronised with a build in progress).
  bool is_built(Quadrant_2 q) const { return (*slots_)[static_cast<std::size_t>(q.index())].partition != nullptr; }
  // Memory of the quadrant structures that rays have walked (first_hit, any_hit, trace_batch), each counted
  // once: what decides how single walks meet memory (Tracer_options::large_from_bytes and the two after it).
  std::size_t traced_bytes() const { return traced_bytes_->load(std::memory_order_relaxed); }

  Hit first_hit(const Ray& ray, Origin_mode mode = Origin_mode::closed) const { return first_hit(ray, mode, nullptr); }

  Hit first_hit(const Ray& ray, Origin_mode mode, Trace_statistics* stats) const
  {
    const internal::Canonical_query_2<Traits> q(traits_, ray, &scene_->box());
    const internal::Entry<FT> exit = q.box_exit(scene_->box());
    if (const std::optional<Hit> h = answer_without_walk(q, exit, mode)) return *h;
    const internal::Entry<FT> e = trace(q, traced_structure(q.quadrant()), mode, stats);
    return q.make_hit(e.valid() ? e : exit);
  }

  // Point location alone (for benchmarks and tests): the region of the ray's quadrant structure that
  // contains the origin, or -1 when the origin is outside the closed box.
  Index locate_origin(const Ray& ray, Trace_statistics* stats = nullptr) const
  {
    const internal::Canonical_query_2<Traits> q(traits_, ray, &scene_->box());
    if (!q.origin_in(scene_->box())) return -1;
    const Structure& st = structure(q.quadrant());
    if (options_.location == Point_location::anchor_grid) return locate(q, st, stats).k;
    return -1;
  }

  bool any_hit(const Ray& ray, const FT& t_max, Origin_mode mode = Origin_mode::closed) const
  {
    const Hit h = first_hit(ray, mode);
    if (!h.is_hit()) return false;
    if (h.feature() == Hit_feature::inside) return true;
    // Compare t exactly: recompute the crossing parameter's comparison from the line that was hit.
    const internal::Canonical_query_2<Traits> q(traits_, ray, &scene_->box());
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
    threads = static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(threads, (rays.size() + chunk - 1) / chunk)));
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      for (;;) {
        const std::size_t begin = next.fetch_add(chunk);
        if (begin >= rays.size()) return;
        const std::size_t end = std::min(rays.size(), begin + chunk);
        if (scene_->size() >= options_.interleave_from) {
          trace_lanes(rays, begin, end, mode, out);
        } else {
          for (std::size_t i = begin; i < end; ++i) out[i] = first_hit(rays[i], mode);
        }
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
    return out;
  }

 private:
  // Anchors of one quadrant: canonical columns (ascending) and rows (ascending), and per anchor the El
  // position of its west edge: the last vertical edge spanning its row west of it, whose B_e holds the
  // anchor (none: the anchor lies in region 0, whose upper chain is the box's west side).
  struct Anchor_grid {
    std::vector<FT> columns, rows;
    std::vector<double> column_hints, row_hints;  // exact kernels: the anchors as doubles (Keys::hint_of)
    std::vector<Index> west_edge;  // rows.size() x columns.size(), row-major
    std::vector<double> column_at, row_at;  // the columns and rows in the canonical frame, rounded (for looking ahead)
    std::size_t bytes() const
    {
      return (columns.capacity() + rows.capacity()) * sizeof(FT) +
             (column_hints.capacity() + row_hints.capacity() + column_at.capacity() + row_at.capacity()) * sizeof(double) +
             west_edge.capacity() * sizeof(Index);
    }
  };
  struct Structure {
    Partition partition;
    Anchor_grid anchors;
    Narrowing narrowing;
    mutable std::atomic<bool> traced{false};  // a ray has walked it (traced_bytes_ counts it)
  };
  // Each slot: built once (std::call_once); `ready` publishes the result, so that a query after the build
  // pays one acquire load instead of a call into call_once.
  struct Slot {
    std::once_flag once;
    std::atomic<const Structure*> ready{nullptr};
    std::unique_ptr<Structure> structure;
    const Partition* partition = nullptr;
    double partition_seconds = 0, location_seconds = 0;
  };

  // The stabbing grid, built on first use (thread-safe).
  struct Stabbing_slot {
    std::once_flag once;
    std::atomic<const Stabbing_grid_2<FT>*> ready{nullptr};  // as Slot::ready
    std::unique_ptr<Stabbing_grid_2<FT>> grid;
    double seconds = 0;
  };
  // With `parallel`, its two axes are sorted on two threads.
  const Stabbing_grid_2<FT>& stabbing(bool parallel = false) const
  {
    if (const Stabbing_grid_2<FT>* built = stabbing_slot_->ready.load(std::memory_order_acquire)) return *built;
    std::call_once(stabbing_slot_->once, [&] {
      stabbing_slot_->grid = timed(stabbing_slot_->seconds, [&] { return std::make_unique<Stabbing_grid_2<FT>>(*scene_, parallel); });
      stabbing_slot_->ready.store(stabbing_slot_->grid.get(), std::memory_order_release);
    });
    return *stabbing_slot_->grid;
  }

  // The keys of quadrant x+y-, sorted once (O(n log n)); the other quadrants derive theirs in O(n).
  struct Key_slot {
    std::once_flag once;
    std::unique_ptr<typename Partition::Keys> keys;
    double seconds = 0;
  };
  // With `parallel`, its two axes are sorted on two threads.
  const typename Partition::Keys& base_keys(bool parallel = false) const
  {
    std::call_once(key_slot_->once, [&] {
      key_slot_->keys =
          timed(key_slot_->seconds, [&] { return std::make_unique<typename Partition::Keys>(*scene_, Quadrant_2(false, false), parallel); });
    });
    return *key_slot_->keys;
  }

  const Structure& structure(Quadrant_2 q) const
  {
    Slot& slot = (*slots_)[static_cast<std::size_t>(q.index())];
    if (const Structure* built = slot.ready.load(std::memory_order_acquire)) return *built;
    std::call_once(slot.once, [&] {
      const auto& keys = base_keys();
      Partition_options build;
      build.keep_pieces = options_.narrowing == Narrowing::mf_pieces;
      build.large_from_bytes = options_.large_from_bytes;
      auto st = timed(slot.partition_seconds,
                      [&] { return std::unique_ptr<Structure>(new Structure{Partition(*scene_, keys, q, build), Anchor_grid(), options_.narrowing}); });
      if (options_.location == Point_location::anchor_grid) {
        timed(slot.location_seconds, [&] { build_anchors(*st, q); return 0; });
      }
      slot.partition = &st->partition;
      slot.structure = std::move(st);
      slot.ready.store(slot.structure.get(), std::memory_order_release);
    });
    return *slot.structure;
  }

  template <class F>
  static auto timed(double& seconds, F f)
  {
    const auto start = std::chrono::steady_clock::now();
    auto result = f();
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

  // Side of the partition vertex (x rank, y rank) with the symbolic rule (ALGORITHM.md section 13): when
  // the real side is zero, the perturbation term of smaller index decides; in the canonical frame it is
  // |dx| s_y e_{r_y} + |dy| s_x e_{r_x}, so only the signs of the keys and which components of d are zero
  // matter. Never zero: x and y symbols have different parity.
  // The hints are passed in (read from the chain records: contiguous memory), the numbers as callables
  // (exact kernels find them by rank: read only when the hints do not decide); the ranks serve ties only.
  template <class Number_x, class Number_y>
  static CGAL::Sign symbolic_side(const internal::Canonical_query_2<Traits>& q, const typename Partition::Keys& keys,
                                  Rank xr, Rank yr, Number_x xv, Number_y yv, double xh, double yh)
  {
    const CGAL::Sign s = q.side_of_numbers(xv, yv, xh, yh);
    if (s != CGAL::ZERO) return s;
    return symbolic_tie(q, keys, xr, yr);
  }
  // The coordinates of the chain vertex (wall end) at pos as callables, for side_of_numbers.
  static auto x_number(const Partition& p, Index pos)
  {
    return [&p, pos]() -> const FT& { return p.lower_x_value(pos); };
  }
  static auto y_number(const Partition& p, Index pos)
  {
    return [&p, pos]() -> const FT& { return p.lower_y_value(pos); };
  }
  static auto wall_number(const Partition& p, Index pos)
  {
    return [&p, pos]() -> const FT& { return p.lower_edge_wall_value(pos); };
  }
  // An anchor column's or row's coordinate as a callable, likewise.
  static auto anchor_number(const std::vector<FT>& lines, std::size_t i)
  {
    return [&lines, i]() -> const FT& { return lines[i]; };
  }
  // The side of the lower-chain vertex at pos; its ranks are read only for a tie.
  static CGAL::Sign symbolic_side_at(const internal::Canonical_query_2<Traits>& q, const Partition& p, Index pos)
  {
    const CGAL::Sign s = q.side_of_numbers(x_number(p, pos), y_number(p, pos), p.lower_x_hint(pos), p.lower_y_hint(pos));
    if (s != CGAL::ZERO) return s;
    return symbolic_tie(q, p.keys(), p.lower_x(pos), p.lower_y(pos));
  }
  static CGAL::Sign symbolic_tie(const internal::Canonical_query_2<Traits>& q, const typename Partition::Keys& keys, Rank xr, Rank yr)
  {
    const auto kx = keys.x_key(xr), ky = keys.y_key(yr);
    const bool y_term_first = ky.symbol < kx.symbol;
    const int sign = y_term_first ? (q.moves_x() ? ky.sign : kx.sign) : (q.moves_y() ? kx.sign : ky.sign);
    return sign > 0 ? CGAL::POSITIVE : CGAL::NEGATIVE;
  }

  // ---- the steps every walk is made of ----

  // The El(k) edge, among the candidate positions lo..hi, that the ray's line crosses: side < 0 at w_lo and
  // > 0 at w_{hi+1} (ALGORITHM.md section 7); binary search, the last few candidates counted. Returns its
  // position.
  // With `ahead` (a structure out of the caches), every probe asks for the record the next search will
  // probe first if this probe is the crossing (docs/tr1.md, "What one region costs"). A template argument,
  // not a test: the extra branch and code cost 7% per ray at n <= 10^4.
  template <bool ahead = false>
  static Index crossing_position(const internal::Canonical_query_2<Traits>& q, const Structure& st, Index lo, Index hi)
  {
    const Partition& p = st.partition;
    const auto below = [&](Index mid) { return symbolic_side_at(q, p, mid) == CGAL::NEGATIVE; };
    if (st.narrowing == Narrowing::edge_span) {
      if constexpr (ahead) {
        return count_or_search(q, p, lo, hi + 1, [&](Index mid) {
          p.prefetch_first_probe_below(mid);
          return below(mid);
        });
      } else {
        return count_or_search(q, p, lo, hi + 1, below);
      }
    }
    // With pieces, the crossed edge's pieces are the next read; their address is in the records the
    // search reads, so the pieces of every probe are requested on the way (the crossed edge is a probe or
    // the first).
    p.prefetch_pieces(lo);
    return last_below(lo, hi + 1, [&](Index mid) {
      p.prefetch_pieces(mid);
      return below(mid);
    });
  }
  // Runs of at most this many candidates are counted, not searched (count_below; docs/tr1.md, "Counting":
  // 16 measured the same).
  static constexpr Index counted_run = 8;
  // last_below(first, end, below) over lower-chain positions: binary search until at most counted_run
  // candidates are left, then count them, or, when the count refuses, search on.
  template <class Below>
  static Index count_or_search(const internal::Canonical_query_2<Traits>& q, const Partition& p, Index first, Index end, Below below)
  {
    bisect_to(first, end, counted_run, below);
    const Index counted = count_below(q, p, first, end);
    return counted != Partition::none ? counted : last_below(first, end, below);
  }
  // last_below(first, end, below) for the lower-chain vertices, by counting: the line crosses the chain
  // once, so the vertices w_{first+1..end-1} below it are a prefix of them, and the crossing is first plus
  // their number. The tests are independent, so their loads overlap and no branch waits on a sign (a binary
  // search mispredicts about every other probe). none when the doubles do not decide every test (a vertex
  // on or near the line, whose symbolic or exact sign the search then finds; an exact kernel's number that
  // is not a double).
  static Index count_below(const internal::Canonical_query_2<Traits>& q, const Partition& p, Index first, Index end)
  {
    const Index from = first + 1;
    const int negative = q.count_negative(
        static_cast<int>(end - from), [&](int i) { return p.lower_x_hint(from + i); }, [&](int i) { return p.lower_y_hint(from + i); });
    return negative < 0 ? Partition::none : first + negative;
  }
  // The last i in [first, end) with below(i), given below(first) and a monotone below: the binary search
  // every walk step is made of (over candidate positions, over Mf pieces).
  template <class Below>
  static Index last_below(Index first, Index end, Below below)
  {
    bisect_to(first, end, 1, below);
    return first;
  }
  // Binary search steps of last_below until [first, end) holds at most `run` candidates.
  template <class Below>
  static void bisect_to(Index& first, Index& end, Index run, Below below)
  {
    while (end - first > run) {
      const Index mid = first + (end - first) / 2;
      if (below(mid)) first = mid;
      else end = mid;
    }
  }

  // Through the El edge at pos into the region below it; the candidate range there: the edge's span, or
  // (mf_pieces) the range of the Mf piece that holds the crossing (the last piece whose breakpoint lies
  // before the crossing).
  static void enter_below(const internal::Canonical_query_2<Traits>& q, const Structure& st, Index pos, Index& k, Index& lo, Index& hi)
  {
    const Partition& p = st.partition;
    k = p.lower_edge_below(pos);
    if (st.narrowing == Narrowing::edge_span) {
      lo = p.lower_edge_span_first(pos);
      hi = p.lower_edge_span_last(pos);
      return;
    }
    const bool vertical = p.lower_edge_is_vertical(pos);
    const Index pa = last_below(p.lower_edge_piece_begin(pos), p.lower_edge_piece_end(pos), [&](Index mid) {
      const Index at = p.piece_vertex(mid);  // the breakpoint is a vertex of the chain below
      const CGAL::Sign s = vertical ? symbolic_side(q, p.keys(), p.lower_x(pos), p.lower_y(at), x_number(p, pos), y_number(p, at),
                                                    p.lower_x_hint(pos), p.lower_y_hint(at))
                                    : symbolic_side(q, p.keys(), p.lower_x(at), p.lower_y(pos), x_number(p, at), y_number(p, pos),
                                                    p.lower_x_hint(at), p.lower_y_hint(pos));
      return s == CGAL::NEGATIVE;
    });
    lo = p.piece_s(pa);
    hi = p.piece_t(pa);
  }

  // The candidate positions of a walk starting inside region k: every edge of El(k).
  static Index first_candidate(const Partition& p, Index k) { return p.lower_position_begin(k); }
  static Index last_candidate(const Partition& p, Index k) { return p.lower_position_end(k) - 2; }

  // v < key in the canonical order, for a plain (unperturbed) value v.
  static bool before_key_x(const internal::Canonical_query_2<Traits>& q, const FT& v, const typename Partition::Keys::Key& key)
  {
    const CGAL::Comparison_result c = q.compare_x(v, *key.value);
    return c == CGAL::SMALLER || (c == CGAL::EQUAL && key.sign > 0);
  }
  // The canonical comparison of a coordinate (a callable returning it, and its double hint) with the
  // origin's x (or y): by the doubles when the kernel is exact and both are exactly doubles, else by the
  // numbers. Point location's anchor searches are made of these.
  template <class Number>
  static CGAL::Comparison_result compare_with_origin_x(const internal::Canonical_query_2<Traits>& q, Number a, double hint)
  {
    if constexpr (!std::is_floating_point<FT>::value) {
      if (q.prepared().doubles && hint == hint) return canonical_compare_x(hint, q.prepared().ox, q.quadrant());
    }
    return q.compare_x(a(), q.ray().ox);
  }
  // Is the origin before the x (y) key of the vertex at pos (before_key_x of the origin)? By the value and
  // hint in the vertex's record; its rank (a separate array) and key only for a tie.
  static bool origin_before_vertex_x(const internal::Canonical_query_2<Traits>& q, const Partition& p, Index pos)
  {
    const CGAL::Comparison_result c = compare_with_origin_x(q, x_number(p, pos), p.lower_x_hint(pos));
    return c == CGAL::LARGER || (c == CGAL::EQUAL && p.keys().x_key(p.lower_x(pos)).sign > 0);
  }
  static bool origin_before_vertex_y(const internal::Canonical_query_2<Traits>& q, const Partition& p, Index pos)
  {
    const CGAL::Comparison_result c = compare_with_origin_y(q, y_number(p, pos), p.lower_y_hint(pos));
    return c == CGAL::LARGER || (c == CGAL::EQUAL && p.keys().y_key(p.lower_y(pos)).sign > 0);
  }
  template <class Number>
  static CGAL::Comparison_result compare_with_origin_y(const internal::Canonical_query_2<Traits>& q, Number a, double hint)
  {
    if constexpr (!std::is_floating_point<FT>::value) {
      if (q.prepared().doubles && hint == hint) return canonical_compare_y(hint, q.prepared().oy, q.quadrant());
    }
    return q.compare_y(a(), q.ray().oy);
  }
  static bool before_key_y(const internal::Canonical_query_2<Traits>& q, const FT& v, const typename Partition::Keys::Key& key)
  {
    const CGAL::Comparison_result c = q.compare_y(v, *key.value);
    return c == CGAL::SMALLER || (c == CGAL::EQUAL && key.sign > 0);
  }

  // Axis-parallel rays of quadrant q (in original coordinates): canonical +x and canonical -y. The unit
  // numbers are made once: a lazy-exact number would allocate a node for every FT(1).
  Ray canonical_east(Quadrant_2 q, const FT& x, const FT& y) const { return Ray(x, y, q.flip_x() ? units_.minus_one : units_.one, units_.zero); }
  Ray canonical_south(Quadrant_2 q, const FT& x, const FT& y) const { return Ray(x, y, units_.zero, q.flip_y() ? units_.one : units_.minus_one); }
  struct Units {
    FT zero = FT(0), one = FT(1), minus_one = FT(-1);
  };

  // ---- point location by anchors ----

  // Columns at evenly spaced x ranks (the first is the box's near side), rows at evenly spaced y ranks (the
  // last is the box's near side, the top); every anchor's west edge from one pass over the lower chains.
  void build_anchors(Structure& st, Quadrant_2 quadrant) const
  {
    const Partition& p = st.partition;
    const auto& keys = p.keys();
    Anchor_grid& g = st.anchors;
    const std::size_t ranks = keys.rank_count();
    const std::size_t count = std::max<std::size_t>(
        1, std::min(ranks, static_cast<std::size_t>(options_.anchor_density * std::sqrt(static_cast<double>(scene_->size())))));
    for (std::size_t j = 0; j < count; ++j) g.columns.push_back(keys.x_value(static_cast<Rank>(j * ranks / count)));
    for (std::size_t j = 1; j <= count; ++j) g.rows.push_back(keys.y_value(static_cast<Rank>(j * ranks / count - (j == count ? 1 : 0))));
    if constexpr (!std::is_floating_point<FT>::value) {
      for (const FT& x : g.columns) g.column_hints.push_back(Partition::Keys::hint_of(x));
      for (const FT& y : g.rows) g.row_hints.push_back(Partition::Keys::hint_of(y));
    }
    for (const FT& x : g.columns) g.column_at.push_back(canonical_double(x, quadrant.flip_x()));
    for (const FT& y : g.rows) g.row_at.push_back(canonical_double(y, quadrant.flip_y()));
    // The anchors' coordinates are key values, so every decision compares ranks, never numbers: a vertex
    // lies below the eastward line at height Y iff its y rank is before the first key after Y, and the x
    // key at rank r lies after the column C iff r >= the first key after C.
    const std::size_t columns = g.columns.size(), rows = g.rows.size();
    std::vector<Rank> column_cut(columns), row_cut(rows);
    for (std::size_t c = 0; c < columns; ++c) column_cut[c] = first_key_after(keys, g.columns[c], quadrant, false);
    for (std::size_t r = 0; r < rows; ++r) row_cut[r] = first_key_after(keys, g.rows[r], quadrant, true);
    // The eastward line through a row crosses exactly the vertical edges that span it (symbolically it
    // meets no vertex), each from the region west of it into the one east of it (B_e); every vertical edge
    // but the box's left side is in one lower chain. So the anchor (c, r) lies in B_e of the last vertical
    // edge spanning row r west of column c (its west edge), or in region 0 (its upper chain is the box's
    // west side) when there is none. One pass over the lower chains notes, per row and per first column
    // east of each spanning edge, the easternmost such edge; one pass per row carries it eastwards. Memory
    // is read in order, where walking each row region by region waits for memory at every region
    // (measured: 2.1x slower at n = 10^6). O(m_e log G + G * regions crossed by a row + G^2).
    g.west_edge.assign(rows * columns, Partition::none);
    std::vector<Rank> west_x(rows * columns, -1);  // per anchor: x rank of the easternmost edge noted there
    for (Index k = 0; k < static_cast<Index>(p.region_count()); ++k) {
      const Index end = p.lower_position_end(k) - 1;  // the chain's end vertex has no edge
      for (Index pos = p.lower_position_begin(k); pos < end; ++pos) {
        const Rank x = p.lower_x(pos);
        if (x != p.lower_x(pos + 1)) continue;  // horizontal
        const Rank y0 = p.lower_y(pos), y1 = p.lower_y(pos + 1);
        // rows with y0 < cut <= y1
        const std::size_t r0 = count_at_most(row_cut, y0);
        if (r0 == rows || row_cut[r0] > y1) continue;
        const std::size_t c0 = count_at_most(column_cut, x);
        if (c0 == columns) continue;  // east of every column
        for (std::size_t r = r0; r < rows && row_cut[r] <= y1; ++r) {
          const std::size_t cell = r * columns + c0;
          if (x > west_x[cell]) {
            west_x[cell] = x;
            g.west_edge[cell] = pos;
          }
        }
      }
    }
    for (std::size_t r = 0; r < rows; ++r) {
      Index current = Partition::none;
      for (std::size_t c = 0; c < columns; ++c) {
        const std::size_t cell = r * columns + c;
        if (west_x[cell] >= 0) current = g.west_edge[cell];
        g.west_edge[cell] = current;
      }
    }
  }

  // The number of entries <= v of a sorted, non-empty array (std::upper_bound's index), without branches:
  // the anchor build asks it for a million edges whose answers follow no pattern (measured: the branching
  // search's mispredictions were most of the anchor build).
  static std::size_t count_at_most(const std::vector<Rank>& sorted, Rank v)
  {
    const Rank* base = sorted.data();
    std::size_t length = sorted.size();
    while (length > 1) {
      const std::size_t half = length / 2;
      base = base[half] <= v ? base + half : base;
      length -= half;
    }
    return static_cast<std::size_t>(base - sorted.data()) + (*base <= v ? 1 : 0);
  }

  // The first rank whose key lies after the plain value v on its axis in the canonical order (a greater
  // value, or an equal one with sign +1: the symbolic rule for a tie). Binary search, exact comparisons.
  static Rank first_key_after(const typename Partition::Keys& keys, const FT& v, Quadrant_2 quadrant, bool y_axis)
  {
    Rank lo = 0, hi = static_cast<Rank>(keys.rank_count());
    while (lo < hi) {
      const Rank mid = lo + (hi - lo) / 2;
      const auto key = y_axis ? keys.y_key(mid) : keys.x_key(mid);
      const CGAL::Comparison_result c = y_axis ? canonical_compare_y(*key.value, v, quadrant) : canonical_compare_x(*key.value, v, quadrant);
      if (c == CGAL::LARGER || (c == CGAL::EQUAL && key.sign > 0)) hi = mid;
      else lo = mid + 1;
    }
    return lo;
  }


  // The region containing the origin (inside the closed box): from the anchor up-left of it, east along the
  // anchor's row to the origin's x, then south to the origin.
  // Neither walk searches a whole chain. The anchor lies east of its west edge e, at a height e spans: the
  // eastward ray from it leaves B_e at a point X with X.x > e.x and X.y = the height of the crossing Q of
  // e with the row, so X lies in El(B_e)[s(Q)..t(Q)] (ALGORITHM.md section 7), which is within e's span
  // and is the range enter_below gives for the row's line in either narrowing. Each later region of the
  // east walk is entered through such an edge the same way. The southward ray from (o.x, row), o.x after
  // the last edge the east walk passed, leaves the final region at X with X.x = o.x > Q.x and X.y <= Q.y:
  // in the same range again, so the south walk starts with the east walk's last candidates. And the ray
  // itself leaves the origin's region at X with X.x >= o.x >= Q.x and X.y <= o.y <= Q.y for the crossing Q
  // of the last edge passed: its walk starts with the south walk's last candidates.
  struct Location {
    Index k, lo, hi;  // the region and the candidates in El(k) that hold the ray's exit
    std::size_t column, row;  // the anchor the walk started from
  };
  // The anchors' coordinates as doubles for the exact kernels' side tests (NaN: none kept).
  static double column_hint(const Anchor_grid& g, std::size_t i)
  {
    return g.column_hints.empty() ? std::numeric_limits<double>::quiet_NaN() : g.column_hints[i];
  }
  static double row_hint(const Anchor_grid& g, std::size_t i)
  {
    return g.row_hints.empty() ? std::numeric_limits<double>::quiet_NaN() : g.row_hints[i];
  }
  // The anchor up-left of the origin: the last column with x <= o.x and the first row with y >= o.y
  // (canonical), both of which exist for an origin in the box.
  static std::pair<std::size_t, std::size_t> origin_anchor(const internal::Canonical_query_2<Traits>& q, const Anchor_grid& g)
  {
    std::size_t c_lo = 0, c_hi = g.columns.size();  // first column with x > o.x
    while (c_lo < c_hi) {
      const std::size_t mid = c_lo + (c_hi - c_lo) / 2;
      if (compare_with_origin_x(q, anchor_number(g.columns, mid), column_hint(g, mid)) != CGAL::LARGER) c_lo = mid + 1;
      else c_hi = mid;
    }
    std::size_t r_lo = 0, r_hi = g.rows.size();  // first row with y >= o.y
    while (r_lo < r_hi) {
      const std::size_t mid = r_lo + (r_hi - r_lo) / 2;
      if (compare_with_origin_y(q, anchor_number(g.rows, mid), row_hint(g, mid)) == CGAL::SMALLER) r_lo = mid + 1;
      else r_hi = mid;
    }
    return {c_lo - 1, r_lo};
  }
  Location locate(const internal::Canonical_query_2<Traits>& q, const Structure& st, Trace_statistics* stats) const
  {
    const Partition& p = st.partition;
    const Anchor_grid& g = st.anchors;
    const Ray& ray = q.ray();
    const auto [c, r] = origin_anchor(q, g);
    const Ray east = canonical_east(q.quadrant(), g.columns[c], g.rows[r]);
    const internal::Canonical_query_2<Traits> qe(traits_, east, q.quadrant(), &scene_->box());
    Index k = 0, lo = first_candidate(p, 0), hi = last_candidate(p, 0);  // region 0: no west edge
    if (const Index west = g.west_edge[r * g.columns.size() + c]; west != Partition::none) enter_below(qe, st, west, k, lo, hi);
    for (std::size_t step = 0; step <= p.region_count(); ++step) {
      const Index pos = crossing_position(qe, st, lo, hi);
      if (origin_before_vertex_x(q, p, pos) || p.lower_edge_owner(pos) < 0) break;
      enter_below(qe, st, pos, k, lo, hi);
      if (stats) ++stats->location_regions;
    }
    const Ray south = canonical_south(q.quadrant(), ray.ox, g.rows[r]);
    const internal::Canonical_query_2<Traits> qs(traits_, south, q.quadrant(), &scene_->box());
    for (std::size_t step = 0; step <= p.region_count(); ++step) {
      const Index pos = crossing_position(qs, st, lo, hi);
      if (!origin_before_vertex_y(q, p, pos) || p.lower_edge_owner(pos) < 0) break;
      enter_below(qs, st, pos, k, lo, hi);
      if (stats) ++stats->location_regions;
    }
    return Location{k, lo, hi, c, r};
  }

  // Is the origin before the crossing of the El edge at pos (line_walk: has the walk passed the origin)?
  static bool origin_before(const internal::Canonical_query_2<Traits>& q, const Partition& p, Index pos)
  {
    const auto& r = q.ray();
    if (p.lower_edge_is_vertical(pos)) return before_key_x(q, r.ox, p.keys().x_key(p.lower_x(pos)));
    return !before_key_y(q, r.oy, p.keys().y_key(p.lower_y(pos)));
  }

  // ---- the trace ----

  // From the region of the origin (or region 0 when the origin is outside the box, or for line_walk) to the
  // wall entry that ends the ray; an invalid entry when the ray reaches the box boundary.
  // The answers that need no walk: a ray that misses the box, an origin on or in a rectangle (mode closed).
  std::optional<Hit> answer_without_walk(const internal::Canonical_query_2<Traits>& q, const internal::Entry<FT>& exit, Origin_mode mode) const
  {
    if (!exit.valid()) return Hit::make_miss();
    if (mode == Origin_mode::closed) {
      const std::size_t stabbed = stabbing().least_containing(*scene_, q.ray().ox, q.ray().oy);
      if (stabbed != Stabbing_grid_2<FT>::none) return q.make_inside(stabbed);
    }
    return std::nullopt;
  }

  // TR1's walk from the origin's region, one region per step (ALGORITHM.md section 8), so that a batch can
  // interleave the walks of several rays (trace_lanes) with exactly the steps of a single one.
  struct Walk {
    Index k = 0, lo = 0, hi = 0;  // the current region and its candidate positions
    bool started = false;         // past the origin (line_walk location starts before it)
    std::size_t step = 0;
    Index pos = 0;                // the edge crossed last
  };
  Walk begin_walk(const internal::Canonical_query_2<Traits>& q, const Structure& st, Trace_statistics* stats) const
  {
    const Partition& p = st.partition;
    Walk w;
    w.started = !q.origin_in(scene_->box());  // outside: the ray enters the box in region 0
    if (!w.started && options_.location == Point_location::anchor_grid) {
      const Location at = locate(q, st, stats);
      return Walk{at.k, at.lo, at.hi, true};
    }
    w.lo = first_candidate(p, w.k);
    w.hi = last_candidate(p, w.k);
    return w;
  }
  // One region of the walk in two halves. cross: the crossed edge of El(k) and the wall test; true when the
  // walk has ended, with the wall entered in `e` (invalid: the ray leaves the box). enter: into the region
  // below that edge, with its candidate range from the Mf pieces.
  template <bool ahead = false>
  bool walk_cross(const internal::Canonical_query_2<Traits>& q, const Structure& st, Origin_mode mode, Trace_statistics* stats, Walk& w,
                  internal::Entry<FT>& e) const
  {
    const Partition& p = st.partition;
    if (w.step++ >= p.region_count() + 2) {  // a ray visits each region at most once; only an inconsistent (rounded) predicate gets here
      e = internal::Entry<FT>();
      return true;
    }
    const Index pos = crossing_position<ahead>(q, st, w.lo, w.hi);
    if (stats) {
      (w.started ? stats->traversal_regions : stats->location_regions) += 1;
      if (w.started) stats->candidate_edges += static_cast<std::size_t>(w.hi - w.lo + 1);
    }
    if (!w.started && origin_before(q, p, pos)) w.started = true;
    const Index owner = p.lower_edge_owner(pos);
    if (owner < 0) {  // the box boundary: the ray exits
      e = internal::Entry<FT>();
      return true;
    }
    if (w.started && is_wall_crossing(q, p, pos, owner) &&
        !(mode == Origin_mode::exclude_origin && q.origin_in(scene_->rectangle(static_cast<std::size_t>(owner))))) {
      e = wall_entry(q, p, pos, owner);
      return true;
    }
    w.pos = pos;
    return false;
  }
  void walk_enter(const internal::Canonical_query_2<Traits>& q, const Structure& st, Walk& w) const
  {
    enter_below(q, st, w.pos, w.k, w.lo, w.hi);
  }
  // The structure of a ray's quadrant, counted in traced_bytes_ the first time a ray walks it.
  const Structure& traced_structure(Quadrant_2 q) const
  {
    const Structure& st = structure(q);
    if (!st.traced.load(std::memory_order_relaxed) && !st.traced.exchange(true, std::memory_order_relaxed))
      traced_bytes_->fetch_add(st.partition.bytes() + st.anchors.bytes(), std::memory_order_relaxed);
    return st;
  }
  // How a single walk meets the memory it waits for (docs/tr1.md) depends on the size of all the quadrant
  // structures rays have walked so far, not on the walk's own: rays in all quadrants keep four structures
  // in the caches at once. Structures built (build_all) but not walked do not count: one quadrant's rays
  // would pay for pieces they do not need (1.28 at 1.3 * 10^5). Asking ahead (Tracer_options::
  // large_from_bytes) measured 0.84 of the time at 3 * 10^4 and 0.85 at 10^5 for rays in all quadrants,
  // where one structure alone is under the size, and costs one quadrant's rays 4-12% below it; pieces
  // (pieces_from_bytes) 0.63 at 10^5 for rays in all quadrants (four 12.8 MB structures).
  bool asks_ahead() const { return traced_bytes() >= options_.large_from_bytes; }
  bool looks_ahead() const { return has_anchors() && traced_bytes() >= options_.lookahead_from_bytes; }
  bool walks_in_pieces() const { return has_anchors() && traced_bytes() >= options_.pieces_from_bytes; }
  bool has_anchors() const { return options_.location == Point_location::anchor_grid; }

  internal::Entry<FT> trace(const internal::Canonical_query_2<Traits>& q, const Structure& st, Origin_mode mode,
                            Trace_statistics* stats) const
  {
    if (!stats && walks_in_pieces() && q.origin_in(scene_->box())) return trace_in_pieces(q, st, mode);
    Walk w = begin_walk(q, st, stats);
    internal::Entry<FT> e;
    if (!asks_ahead()) {
      while (!walk_cross(q, st, mode, stats, w, e)) walk_enter(q, st, w);
      return e;
    }
    // Out of the caches: the next search's first probe is asked for by this one's probes, its later probes
    // as soon as its range is known.
    if (!looks_ahead()) {
      while (!walk_cross<true>(q, st, mode, stats, w, e)) {
        walk_enter(q, st, w);
        st.partition.prefetch_positions(w.lo, w.hi);
      }
      return e;
    }
    Line_lookahead ahead(q, st.anchors);
    while (!walk_cross<true>(q, st, mode, stats, w, e)) {
      walk_enter(q, st, w);
      st.partition.prefetch_positions(w.lo, w.hi);
      ahead.advance(st, w.pos);
    }
    return e;
  }

  // Looking ahead along the line (docs/tr1.md). Each step's address is in the record the step before read,
  // so no request within the walk can be more than one region early. But the chains the ray will meet are
  // known roughly from its line alone: near each anchor it passes lies the anchor's west edge, in the lower
  // chain of the region up-left of the anchor. A cursor runs over the anchor grid's cells along the line, in
  // rounded doubles (it only guesses), a dozen cells ahead of the walk, and asks for the records around each
  // new west edge it sees. Nothing here changes an answer: it reads the grid and issues prefetches.
  class Line_lookahead {
   public:
    Line_lookahead(const internal::Canonical_query_2<Traits>& q, const Anchor_grid& g)
        : column_at_(g.column_at.data()), row_at_(g.row_at.data()), west_edge_(g.west_edge.data()), columns_(g.column_at.size())
    {
      const Ray& r = q.ray();
      flip_x_ = q.quadrant().flip_x();
      flip_y_ = q.quadrant().flip_y();
      ox_ = canonical_double(r.ox, flip_x_);
      oy_ = canonical_double(r.oy, flip_y_);
      const double dx = std::abs(CGAL::to_double(r.dx)), dy = -std::abs(CGAL::to_double(r.dy));
      const std::size_t columns = g.column_at.size(), rows = g.row_at.size();
      if (columns == 0 || rows == 0 || !std::isfinite(ox_) || !std::isfinite(oy_) || !std::isfinite(dx) || !std::isfinite(dy)) return;
      const double width = g.column_at.back() - g.column_at.front(), height = g.row_at.back() - g.row_at.front();
      // The walk's progress is read off the crossed vertex's coordinate on the line's major axis.
      by_x_ = dx >= -dy;
      const double major = by_x_ ? dx : -dy;
      // One cell along the line, in t: it crosses about G dx / width + G |dy| / height cell borders per unit t.
      const double borders_per_t =
          static_cast<double>(columns) * (width > 0 ? dx / width : 0) + static_cast<double>(rows) * (height > 0 ? -dy / height : 0);
      if (!(major > 0) || !(borders_per_t > 0) || !std::isfinite(borders_per_t)) return;
      per_major_ = 1 / major;
      reach_ = cells_ahead / borders_per_t;
      inverse_dx_ = dx > 0 ? 1 / dx : 0;
      inverse_dy_ = dy < 0 ? 1 / dy : 0;
      // The cell of the line's first point in the grid's box (the origin's, for an origin inside).
      double t = 0;
      if (dx > 0 && ox_ < g.column_at.front()) t = std::max(t, (g.column_at.front() - ox_) * inverse_dx_);
      if (dy < 0 && oy_ > g.row_at.back()) t = std::max(t, (g.row_at.back() - oy_) * inverse_dy_);
      if (!std::isfinite(t)) return;
      const double x = ox_ + t * dx, y = oy_ + t * dy;
      const std::size_t after = static_cast<std::size_t>(std::upper_bound(g.column_at.begin(), g.column_at.end(), x) - g.column_at.begin());
      c_ = after == 0 ? 0 : after - 1;
      r_ = std::min(rows - 1, static_cast<std::size_t>(std::lower_bound(g.row_at.begin(), g.row_at.end(), y) - g.row_at.begin()));
      next_column_ = column_border();
      next_row_ = row_border();
      cursor_ = t;
      live_ = true;
    }
    // The walk has crossed the El edge at pos: keep the cursor a dozen cells ahead of it.
    void advance(const Structure& st, Index pos)
    {
      if (!live_) return;
      const Partition& p = st.partition;
      double v;  // exact kernels: the vertex's double hint (NaN when it is not a double: no progress known)
      if constexpr (std::is_floating_point<FT>::value) v = by_x_ ? p.lower_x_value(pos) : p.lower_y_value(pos);
      else v = by_x_ ? p.lower_x_hint(pos) : p.lower_y_hint(pos);
      if (by_x_ ? flip_x_ : flip_y_) v = -v;
      const double walked = (by_x_ ? v - ox_ : oy_ - v) * per_major_;
      while (cursor_ < walked + reach_ && step()) {
        const Index e = west_edge_[r_ * columns_ + c_];
        if (e == Partition::none || e == last_edge_) continue;
        last_edge_ = e;
        p.prefetch_around(e);
      }
    }

   private:
    static constexpr double cells_ahead = 12;  // about three regions on the paper workload (8 and 24 measure the same)
    static double infinity() { return std::numeric_limits<double>::infinity(); }
    double column_border() const
    {
      return inverse_dx_ > 0 && c_ + 1 < columns_ ? (column_at_[c_ + 1] - ox_) * inverse_dx_ : infinity();
    }
    double row_border() const { return inverse_dy_ < 0 && r_ > 0 ? (row_at_[r_ - 1] - oy_) * inverse_dy_ : infinity(); }
    // Into the next cell along the line; false past the grid.
    bool step()
    {
      if (next_column_ <= next_row_) {
        if (!(next_column_ < infinity())) return live_ = false;
        cursor_ = next_column_;
        ++c_;
        next_column_ = column_border();
      } else {
        if (!(next_row_ < infinity())) return live_ = false;
        cursor_ = next_row_;
        --r_;
        next_row_ = row_border();
      }
      return true;
    }

    const double* column_at_;  // the grid's arrays (read at every cell: no indirection through the vectors)
    const double* row_at_;
    const Index* west_edge_;
    std::size_t columns_;
    bool live_ = false, by_x_ = true, flip_x_ = false, flip_y_ = false;
    double ox_ = 0, oy_ = 0, inverse_dx_ = 0, inverse_dy_ = 0, per_major_ = 0, reach_ = 0;
    double cursor_ = 0, next_column_ = 0, next_row_ = 0;  // the cursor's t and where it leaves its cell
    std::size_t c_ = 0, r_ = 0;
    Index last_edge_ = Partition::none;
  };
  static double canonical_double(const FT& v, bool flip) { return flip ? -CGAL::to_double(v) : CGAL::to_double(v); }

  // ---- one ray walked in pieces (docs/tr1.md, "Walking one ray in pieces") ----
  //
  // Out of the caches every region costs a wait for memory, and one walk cannot ask for its next region
  // before it has read this one. But walks of the same line from several starts are independent: every
  // anchor row the line crosses after the origin (or every anchor column, for a line that crosses more
  // columns) is such a start. Its crossing S with the line is reached from the anchor next to it by the
  // axis-parallel walk of point location, along the row (column) up to the first edge past S; from the
  // region holding S, the walk of the line goes on as from an origin. Pieces of the line walk interleaved,
  // a step each in turn, so their waits overlap. Piece i stops where it enters the region piece i + 1 started
  // in: the line meets a region in one interval (it crosses each chain once, ALGORITHM.md section 7), so
  // from there on both cross the same edges and piece i's answer is piece i + 1's. The answer is the first
  // piece's. No answer depends on a piece meeting its successor: one that does not is a whole walk of the
  // line from its own start, and simply walks on to its own end.
  struct Piece {
    enum Phase : std::uint8_t { anchor_cell, west_record, toward_s, walk, merged, ended };
    Piece() = default;
    Piece(const Piece&) = delete;  // `along` refers to `along_ray`
    Piece& operator=(const Piece&) = delete;
    Phase phase = walk;
    std::size_t cell = 0;           // the anchor's cell in the grid
    Index west = Partition::none;   // its west edge
    Index start_k = 0;              // from phase walk on: the region holding S
    Walk w;                         // the axis-parallel walk to S, then the walk of the line
    std::size_t along_steps = 0;
    internal::Entry<FT> e;          // phase ended: the wall entered (invalid: the box exit)
    std::optional<Ray> along_ray;
    std::optional<internal::Canonical_query_2<Traits>> along;
  };
  // Which lines start pieces: every `every`-th anchor row below the origin's, or column east of its.
  struct Piece_lines {
    bool by_row = true;
    std::ptrdiff_t next = -1, step = 0, end = 0;
    bool more() const { return step != 0 && next != end && (step > 0 ? next < end : next > end); }
    std::size_t take()
    {
      const std::size_t line = static_cast<std::size_t>(next);
      next += step;
      return line;
    }
    void stop() { step = 0; }
  };
  // (c0, r0): the origin's anchor.
  Piece_lines piece_lines(const internal::Canonical_query_2<Traits>& q, const Anchor_grid& g, std::size_t c0, std::size_t r0) const
  {
    Piece_lines lines;
    const std::size_t columns = g.columns.size(), rows = g.rows.size();
    // The axis whose lines the ray crosses more often, from rounded numbers (a choice of speed only).
    const double width = g.column_at.back() - g.column_at.front(), height = g.row_at.back() - g.row_at.front();
    const double dx = std::abs(CGAL::to_double(q.ray().dx)), dy = std::abs(CGAL::to_double(q.ray().dy));
    const double per_column = width > 0 ? dx * static_cast<double>(columns) / width : 0;
    const double per_row = height > 0 ? dy * static_cast<double>(rows) / height : 0;
    lines.by_row = q.moves_y() && (!q.moves_x() || !(per_column > per_row));  // columns only for a ray moving in x
    const std::ptrdiff_t every = static_cast<std::ptrdiff_t>(std::max<std::size_t>(1, options_.piece_lines));
    // Rows before r0 lie strictly below the origin, columns after c0 strictly east of it: their crossings
    // with the line come after the origin.
    if (lines.by_row) {
      lines.next = static_cast<std::ptrdiff_t>(r0) - every;
      lines.step = -every;
      lines.end = -1;
    } else {
      lines.next = static_cast<std::ptrdiff_t>(c0) + every;
      lines.step = every;
      lines.end = static_cast<std::ptrdiff_t>(columns);
    }
    return lines;
  }
  // Starts a piece at the crossing S of the line with anchor row (column) `line`: picks the anchor on that
  // line before S (exact side tests, from a rounded guess) and asks for its cell. False when S lies outside
  // the box.
  bool start_piece(const internal::Canonical_query_2<Traits>& q, const Structure& st, bool by_row, std::size_t line, Piece& piece) const
  {
    const Anchor_grid& g = st.anchors;
    const std::size_t columns = g.columns.size(), rows = g.rows.size();
    const Ray& r = q.ray();
    const bool fx = q.quadrant().flip_x(), fy = q.quadrant().flip_y();
    const double ox = canonical_double(r.ox, fx), oy = canonical_double(r.oy, fy);
    const double dx = std::abs(CGAL::to_double(r.dx)), dy = -std::abs(CGAL::to_double(r.dy));
    std::size_t c = line, rr = line;
    if (by_row) {
      // The last column whose anchor lies on or before S (west: side not positive).
      const auto after_s = [&](std::size_t i) { return q.side(g.columns[i], g.rows[line], column_hint(g, i), row_hint(g, line)) == CGAL::POSITIVE; };
      const double x = ox + (g.row_at[line] - oy) * (dx / dy);
      c = static_cast<std::size_t>(std::upper_bound(g.column_at.begin(), g.column_at.end(), x) - g.column_at.begin());
      c = std::min(columns - 1, c == 0 ? 0 : c - 1);
      while (c + 1 < columns && !after_s(c + 1)) ++c;
      while (c > 0 && after_s(c)) --c;
      if (after_s(c)) return false;
    } else {
      // The first row whose anchor lies on or above S (north: side not negative).
      const auto below_s = [&](std::size_t i) { return q.side(g.columns[line], g.rows[i], column_hint(g, line), row_hint(g, i)) == CGAL::NEGATIVE; };
      const double y = oy + (g.column_at[line] - ox) * (dy / dx);
      rr = static_cast<std::size_t>(std::lower_bound(g.row_at.begin(), g.row_at.end(), y) - g.row_at.begin());
      rr = std::min(rows - 1, rr);
      while (rr > 0 && !below_s(rr - 1)) --rr;
      while (rr + 1 < rows && below_s(rr)) ++rr;
      if (below_s(rr)) return false;
    }
    piece.cell = rr * columns + c;
    piece.along_ray.emplace(by_row ? canonical_east(q.quadrant(), g.columns[c], g.rows[rr]) : canonical_south(q.quadrant(), g.columns[c], g.rows[rr]));
    piece.along.emplace(traits_, *piece.along_ray, q.quadrant(), &scene_->box());
    piece.w.started = true;
    piece.phase = Piece::anchor_cell;
    internal::prefetch(&g.west_edge[piece.cell]);
    return true;
  }
  // Is the edge the axis-parallel walk to S crossed at pos past S? Along a row: its vertical edge (x key,
  // row) lies east of the line (the row is a plain value: a tie falls to the x key's sign, the ray moving
  // in y); along a column: its horizontal edge (column, y key) lies south of it. On a tie the line passes
  // through the edge at S, so both regions the edge separates meet the line there, and a piece may start in
  // either: from the earlier one it crosses that edge first (tested: flipping the tie's rule changes no
  // answer of the suite; starting one anchor too far does).
  bool past_s(const internal::Canonical_query_2<Traits>& q, const Structure& st, bool by_row, const Piece& piece, Index pos) const
  {
    const Partition& p = st.partition;
    const Anchor_grid& g = st.anchors;
    const std::size_t columns = g.columns.size();
    if (by_row) {
      const std::size_t rr = piece.cell / columns;
      const CGAL::Sign s = q.side_of_numbers(x_number(p, pos), anchor_number(g.rows, rr), p.lower_x_hint(pos), row_hint(g, rr));
      if (s != CGAL::ZERO) return s == CGAL::POSITIVE;
      return p.keys().x_key(p.lower_x(pos)).sign > 0;
    }
    const std::size_t c = piece.cell % columns;
    const CGAL::Sign s = q.side_of_numbers(anchor_number(g.columns, c), y_number(p, pos), column_hint(g, c), p.lower_y_hint(pos));
    if (s != CGAL::ZERO) return s == CGAL::NEGATIVE;
    return p.keys().y_key(p.lower_y(pos)).sign < 0;
  }
  // One step of a piece still on its way to S; false when S turns out to lie outside the box.
  bool locate_step(const internal::Canonical_query_2<Traits>& q, const Structure& st, bool by_row, Piece& piece) const
  {
    const Partition& p = st.partition;
    Walk& w = piece.w;
    switch (piece.phase) {
      case Piece::anchor_cell:
        piece.west = st.anchors.west_edge[piece.cell];
        if (piece.west == Partition::none) {  // region 0
          w.k = 0;
          w.lo = first_candidate(p, 0);
          w.hi = last_candidate(p, 0);
          p.prefetch_positions(w.lo, w.hi);
          piece.phase = Piece::toward_s;
        } else {
          p.prefetch_records(static_cast<std::size_t>(piece.west), static_cast<std::size_t>(piece.west));
          piece.phase = Piece::west_record;
        }
        return true;
      case Piece::west_record:
        enter_west_edge(st, by_row, piece);
        p.prefetch_positions(w.lo, w.hi);
        piece.phase = Piece::toward_s;
        return true;
      default: {
        if (piece.along_steps++ > p.region_count()) return false;  // only a rounded predicate gets here
        const Index pos = crossing_position(*piece.along, st, w.lo, w.hi);
        if (past_s(q, st, by_row, piece, pos)) {
          piece.start_k = w.k;
          piece.phase = Piece::walk;
          return true;
        }
        if (p.lower_edge_owner(pos) < 0) return false;  // the box side lies before S
        enter_below(*piece.along, st, pos, w.k, w.lo, w.hi);
        p.prefetch_positions(w.lo, w.hi);
        return true;
      }
    }
  }
  // Into the anchor's region through its west edge, with the eastward ray's candidates (for mf_pieces, the
  // piece that holds the eastward ray's crossing: found with that ray, as point location does).
  void enter_west_edge(const Structure& st, bool by_row, Piece& piece) const
  {
    Walk& w = piece.w;
    if (st.narrowing == Narrowing::edge_span || by_row) {  // the span needs no ray; along a row, `along` is the eastward ray
      enter_below(*piece.along, st, piece.west, w.k, w.lo, w.hi);
      return;
    }
    const Quadrant_2 quadrant = piece.along->quadrant();
    const Ray east = canonical_east(quadrant, piece.along_ray->ox, piece.along_ray->oy);
    const internal::Canonical_query_2<Traits> qe(traits_, east, quadrant, &scene_->box());
    enter_below(qe, st, piece.west, w.k, w.lo, w.hi);
  }

  // TR1 for one ray in a structure out of the caches, its line walked in pieces (above); the same answer
  // as trace()'s single walk. The origin lies in the box (anchor point location).
  internal::Entry<FT> trace_in_pieces(const internal::Canonical_query_2<Traits>& q, const Structure& st, Origin_mode mode) const
  {
    const Partition& p = st.partition;
    constexpr std::size_t slots = 8;
    std::array<std::optional<Piece>, slots> ring;
    std::size_t front = 0, count = 0;
    const auto at = [&](std::size_t i) -> Piece& { return *ring[(front + i) % slots]; };
    const auto drop_from = [&](std::size_t i) {
      for (std::size_t j = i; j < count; ++j) ring[(front + j) % slots].reset();
      count = i;
    };
    const Location origin = locate(q, st, nullptr);
    {
      Piece& first = ring[0].emplace();
      first.w = Walk{origin.k, origin.lo, origin.hi, true};
      first.start_k = first.w.k;
      count = 1;
    }
    Piece_lines lines = piece_lines(q, st.anchors, origin.column, origin.row);
    const auto add_pieces = [&] {
      while (count < slots && lines.more()) {
        Piece& piece = ring[(front + count) % slots].emplace();
        if (!start_piece(q, st, lines.by_row, lines.take(), piece)) {
          ring[(front + count) % slots].reset();
          lines.stop();
          return;
        }
        ++count;
      }
    };
    add_pieces();
    for (;;) {
      for (std::size_t i = 0; i < count; ++i) {
        Piece& piece = at(i);
        if (piece.phase == Piece::merged || piece.phase == Piece::ended) continue;
        if (piece.phase != Piece::walk) {
          if (!locate_step(q, st, lines.by_row, piece)) {
            drop_from(i);  // S and every later start lie outside the box
            lines.stop();
          }
          continue;
        }
        if (i + 1 < count) {
          const Piece& next = at(i + 1);
          if (next.phase >= Piece::walk && piece.w.k == next.start_k) {
            piece.phase = Piece::merged;
            continue;
          }
        } else if (lines.more()) {
          continue;  // waits for a successor to stop at
        }
        if (walk_cross(q, st, mode, nullptr, piece.w, piece.e)) {
          piece.phase = Piece::ended;
          drop_from(i + 1);  // the answer lies no further than this piece's end
          lines.stop();
          continue;
        }
        walk_enter(q, st, piece.w);
        p.prefetch_positions(piece.w.lo, piece.w.hi);  // used a turn later (the probes' own requests add nothing then)
      }
      while (at(0).phase == Piece::merged) {
        ring[front].reset();
        front = (front + 1) % slots;
        --count;
      }
      if (at(0).phase == Piece::ended) return at(0).e;
      add_pieces();
    }
  }

  // first_hit for rays[begin, end) into out, the walks of `lanes` rays interleaved step by step: each step
  // reads memory at a random place (the candidates' records; with mf_pieces, in a half-step of its own, the
  // crossed edge's pieces), which the same lane's step before, `lanes` steps earlier, has asked for; walks
  // of different rays are independent. The answers are those of first_hit: the same steps in another order.
  void trace_lanes(const std::vector<Ray>& rays, std::size_t begin, std::size_t end, Origin_mode mode, std::vector<Hit>& out) const
  {
    struct Lane {
      Lane(std::size_t i_, const internal::Canonical_query_2<Traits>& q_, const internal::Entry<FT>& exit_, const Structure& st_, const Walk& w_)
          : i(i_), q(q_), exit(exit_), st(&st_), w(w_)
      {
      }
      std::size_t i;
      internal::Canonical_query_2<Traits> q;
      internal::Entry<FT> exit;
      const Structure* st;
      Walk w;
      bool entering = false;  // the next half-step enters the region below w.pos
    };
    constexpr std::size_t lanes = 8;
    std::array<std::optional<Lane>, lanes> lane;
    std::size_t next = begin;
    // The next ray that needs a walk into the lane; rays answered without one (misses, origins inside a
    // rectangle) are answered here.
    const auto fill = [&](std::optional<Lane>& l) {
      l.reset();
      while (next < end) {
        const std::size_t i = next++;
        const internal::Canonical_query_2<Traits> q(traits_, rays[i], &scene_->box());
        const internal::Entry<FT> exit = q.box_exit(scene_->box());
        if (const std::optional<Hit> h = answer_without_walk(q, exit, mode)) {
          out[i] = *h;
          continue;
        }
        const Structure& st = traced_structure(q.quadrant());
        l.emplace(i, q, exit, st, begin_walk(q, st, nullptr));
        return;
      }
    };
    for (auto& l : lane) fill(l);
    for (bool any = true; any;) {
      any = false;
      for (auto& l : lane) {
        if (!l) continue;
        any = true;
        const Partition& p = l->st->partition;
        if (l->entering) {
          walk_enter(l->q, *l->st, l->w);
          p.prefetch_positions(l->w.lo, l->w.hi);
          l->entering = false;
          continue;
        }
        internal::Entry<FT> e;
        if (!walk_cross(l->q, *l->st, mode, nullptr, l->w, e)) {
          if (l->st->narrowing == Narrowing::edge_span) {  // the crossed record holds the next range: on at once
            walk_enter(l->q, *l->st, l->w);
            p.prefetch_positions(l->w.lo, l->w.hi);
          } else {
            p.prefetch_pieces(l->w.pos);
            l->entering = true;
          }
          continue;
        }
        out[l->i] = l->q.make_hit(e.valid() ? e : l->exit);
        fill(l);
      }
    }
  }

  // Does the crossing lie on the wall part of the owner's line (AN section 8, step 4)? On h_i: X.x <= H_i.x,
  // i.e. H_i left of the ray; on v_i: X.y >= V_i.y, i.e. V_i right of the ray.
  static bool is_wall_crossing(const internal::Canonical_query_2<Traits>& q, const Partition& p, Index pos, Index)
  {
    const bool vertical = p.lower_edge_is_vertical(pos);
    // The wall end as a point, decided by its doubles when they suffice: selects, not a branch on whether
    // the edge is vertical, which follows no pattern along a walk (about half the crossings mispredicted).
    const double wall = p.lower_edge_wall_hint(pos);
    // (Indexed: GCC turns the conditional operator on loaded values back into a branch.)
    const double xs[2] = {wall, p.lower_x_hint(pos)}, ys[2] = {p.lower_y_hint(pos), wall};
    const double hx = xs[vertical], hy = ys[vertical];
    const int below = q.count_negative(1, [&](int) { return hx; }, [&](int) { return hy; });
    if (below >= 0) return (below == 1) == vertical;  // v_i: side(V_i) < 0; h_i: side(H_i) > 0
    const auto& keys = p.keys();
    const Rank wall_end = p.lower_edge_wall_end(pos);  // V_i.y on v_i, H_i.x on h_i
    if (vertical)
      return symbolic_side(q, keys, p.lower_x(pos), wall_end, x_number(p, pos), wall_number(p, pos), p.lower_x_hint(pos),
                           p.lower_edge_wall_hint(pos)) == CGAL::NEGATIVE;
    return symbolic_side(q, keys, wall_end, p.lower_y(pos), wall_number(p, pos), y_number(p, pos), p.lower_edge_wall_hint(pos),
                         p.lower_y_hint(pos)) == CGAL::POSITIVE;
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
  Tracer_options options_;
  Units units_;
  std::unique_ptr<Stabbing_slot> stabbing_slot_;  // slots on the heap: once_flags do not move
  std::unique_ptr<std::array<Slot, 4>> slots_;
  std::unique_ptr<Key_slot> key_slot_;
  // The quadrant structures rays have walked so far, in bytes: the memory their walks share the caches with.
  std::unique_ptr<std::atomic<std::size_t>> traced_bytes_;
};

}  // namespace staircast

#endif
