// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The exact bounding-box hierarchy (docs/bvh.md): a four-wide tree of boxes over the Morton order of the
// rectangles, traversed nearest child first (a batch: several rays' traversals interleaved), the boxes culled
// by a conservative floating-point filter and every rectangle decided by TR2's exact predicates. Models
// RayTracer_2; name "bvh".
#ifndef STAIRCAST_TRACE_BVH_TRACER_2_H
#define STAIRCAST_TRACE_BVH_TRACER_2_H

#include <staircast/kernel/internal/Large_array.h>
#include <staircast/kernel/internal/Parallel_chunks.h>
#include <staircast/trace/Ray_tracer_concept.h>
#include <staircast/trace/internal/Bvh_build_2.h>
#include <staircast/trace/internal/Canonical_query_2.h>
#include <staircast/trace/internal/Hits_in_order.h>
#include <staircast/trace/internal/Ray_box_filter_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

namespace staircast {

template <class Traits_>
class Bvh_tracer_2 {
 public:
  using Traits = Traits_;
  using FT = typename Traits::FT;
  using Ray = Query_ray_2<FT>;
  using Hit = Ray_hit_2<FT>;
  using Scene = Scene_2<FT>;
  static_assert(internal::is_ray_shooting_traits<Traits>::value, STAIRCAST_TRAITS_CONCEPT_MESSAGE);

  // O(n log n) (docs/bvh.md, "The tree"); two threads from 2^16 rectangles.
  explicit Bvh_tracer_2(Scene scene, const Traits& traits = Traits()) : scene_(std::move(scene)), traits_(traits)
  {
    const auto& in = scene_.rectangles();
    const std::size_t n = in.size();
    if (n >= max_rectangles) throw std::length_error("the hierarchy takes fewer than 2^28 rectangles");
    const internal::Double_box_2 box = internal::enclosing_box(scene_.box());
    magnitude_ = std::max(std::max(std::fabs(box.xmin), std::fabs(box.xmax)), std::max(std::fabs(box.ymin), std::fabs(box.ymax)));
    internal::Large_vector<std::uint32_t> order;  // the scene's index of the k-th rectangle in leaf order
    const internal::Bvh_build_2 build(n, [&](std::size_t i) { return internal::enclosing_box(in[i]); }, box, order);
    root_ = build.tree([&](std::size_t k) { return internal::enclosing_box(in[order[k]]); }, [&](std::size_t k) { return order[k]; }, nodes_);
    nodes_.shrink_to_fit();
    prefetching_ = bytes() + n * sizeof(Rectangle_2<FT>) >= prefetch_from_bytes;
  }

  static constexpr const char* name() { return "bvh"; }
  // Whether a child word can name every rectangle of the scene (fewer than 2^28).
  static bool accepts(const Scene& scene) { return scene.size() < max_rectangles; }
  const Scene& scene() const { return scene_; }
  std::size_t nodes() const { return nodes_.size(); }

  // An upper bound of the structure's bytes beyond the scene, known before building: every node has at
  // least two children, so there are fewer than n.
  static std::size_t estimated_bytes(const Scene& scene)
  {
    const std::size_t n = scene.size();
    return (n - 1) * sizeof(internal::Bvh_wide_node_2);
  }
  // ... and a bound of the build's peak: the nodes twice (arrays that grow by doubling, and the join of the
  // two threads' parts), and 44 bytes per rectangle (the sort's records and their scratch copy, then the
  // codes; the leaf order).
  static std::size_t estimated_build_bytes(const Scene& scene) { return 2 * estimated_bytes(scene) + scene.size() * 44; }
  std::size_t bytes() const { return nodes_.capacity() * sizeof(internal::Bvh_wide_node_2); }

  Hit first_hit(const Ray& ray, Origin_mode mode = Origin_mode::closed) const { return first_hit(ray, mode, internal::No_skip()); }

  // The first hit among the rectangles i with skip(i) false. Precondition: !ray.has_zero_direction().
  template <class Skip>
  Hit first_hit(const Ray& ray, Origin_mode mode, const Skip& skip) const
  {
    First_hit_search<Skip> search(*this, ray, mode, skip);
    traverse(search.filter(), search.bound, [&](std::size_t i) {
      search.visit(i);
      return false;
    });
    return search.answer();
  }

  // The rays' first hits on `threads` threads (0: all cores): in each thread, `lanes` rays' traversals
  // interleaved a step at a time (docs/bvh.md, "Batches"). Precondition: no ray has a zero direction.
  std::vector<Hit> trace_batch(const std::vector<Ray>& rays, Origin_mode mode = Origin_mode::closed, unsigned threads = 0) const
  {
    std::vector<Hit> hits;
    trace_batch(rays, hits, mode, threads);
    return hits;
  }
  // The same into `hits`, resized to the rays' count: a caller that keeps it across batches reuses its
  // storage, and the batch allocates nothing. After an exception its content is unspecified.
  void trace_batch(const std::vector<Ray>& rays, std::vector<Hit>& hits, Origin_mode mode = Origin_mode::closed, unsigned threads = 0) const
  {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    hits.resize(rays.size(), Hit::make_miss());
    internal::for_chunks(rays.size(), threads, chunk, [&](std::size_t begin, std::size_t end) { trace_lanes(rays, begin, end, mode, hits); });
  }

  // Is some rectangle met at a parameter 0 <= t <= t_max? Precondition: t_max >= 0, d != 0.
  bool any_hit(const Ray& ray, const FT& t_max, Origin_mode mode = Origin_mode::closed) const
  {
    const Query q(traits_, ray, &scene_.box());
    const Filter f(ray, magnitude_);
    const auto compare_t = traits_.compare_ray_parameter_2_object();
    Bound bound;
    bound.lower_to(f.upper_of_parameter(t_max));
    bool found = false;
    traverse(f, bound, [&](std::size_t i) {
      const Rectangle_2<FT>& r = scene_.rectangles()[i];
      if (q.origin_in(r)) return found = mode == Origin_mode::closed;
      const internal::Entry<FT> e = q.entry(r, i);
      return found = e.valid() && internal::entry_not_after(q, compare_t, e, t_max);
    });
    return found;
  }

  // The hits of the rectangles i with skip(i) false that the ray meets at a parameter t <= *t_max (any t
  // when t_max is null), by the exact t of their entries, ties by i (internal::hits_in_order); in mode
  // exclude_origin those containing the origin left out. One traversal with the bound fixed at t_max, then
  // a sort of the k entries (internal::Found_hits). Precondition: d != 0, t_max null or *t_max >= 0.
  template <class Skip>
  std::vector<Hit> hits_in_order(const Ray& ray, const FT* t_max, Origin_mode mode, const Skip& skip) const
  {
    const Query q(traits_, ray, &scene_.box());
    const Filter f(ray, magnitude_);
    Bound bound;
    if (t_max) bound.lower_to(f.upper_of_parameter(*t_max));
    internal::Found_hits<Traits> found(q, traits_, t_max, mode);
    traverse(f, bound, [&](std::size_t i) {
      if (!skip(i)) found.take(scene_.rectangles()[i], i);
      return false;
    });
    return found.hits();
  }

  // Calls f(i) for every rectangle i that contains the point (closed), in the tree's order.
  template <class F>
  void for_each_containing(const FT& x, const FT& y, F f) const
  {
    const auto xi = internal::enclosing_interval(x), yi = internal::enclosing_interval(y);
    const auto may_contain = [&](double xmin, double ymin, double xmax, double ymax) {
      return xmin <= xi.second && xi.first <= xmax && ymin <= yi.second && yi.first <= ymax;
    };
    const auto leaf = [&](std::uint32_t word) {
      const std::size_t i = word >> 4;
      if (scene_.rectangles()[i].contains(x, y)) f(i);
    };
    if (!scene_.box().contains(x, y)) return;
    std::uint32_t stack[stack_size];
    std::size_t top = 0;
    stack[top++] = root_;
    while (top > 0) {
      const std::uint32_t word = stack[--top];
      if ((word & 15) != 0) {
        leaf(word);
        continue;
      }
      const internal::Bvh_wide_node_2& node = nodes_[word >> 4];
      for (int c = 0; c < width; ++c)
        if (node.child[c] != 0 && may_contain(node.bounds[c], node.bounds[width + c], node.bounds[2 * width + c], node.bounds[3 * width + c]))
          stack[top++] = node.child[c];
    }
  }

 private:
  using Query = internal::Canonical_query_2<Traits>;
  using Filter = internal::Ray_box_filter_2;
  // Rays whose traversals a batch interleaves in one thread (docs/bvh.md, "Batches").
  static constexpr std::size_t lanes = 8;
  static constexpr std::size_t chunk = 1024;  // rays a batch's lanes take at a time
  static_assert(chunk <= 65536, "a chunk's positions are kept in 16 bits");
  static constexpr std::size_t max_rectangles = std::size_t(1) << 28;  // a child word keeps 28 bits of reference
  // A batch asks for the next step's memory ahead from this size of nodes and rectangles on; below, they
  // stay in the caches and the request only costs instructions (docs/bvh.md, "Batches").
  static constexpr std::size_t prefetch_from_bytes = std::size_t(1) << 20;
  static constexpr int width = internal::Bvh_wide_node_2::width;
  // Each level of the wide tree pushes at most width - 1 children; its depth is at most the binary tree's.
  static constexpr std::size_t stack_size = (width - 1) * internal::Bvh_build_2::max_depth + 1;
  static int first_bit(unsigned mask)  // mask != 0
  {
#if defined(__GNUC__)
    return __builtin_ctz(mask);
#else
    int c = 0;
    while ((mask >> c & 1) == 0) ++c;
    return c;
#endif
  }

  // Asks the memory of the node that `word` names into the cache (both lines it may span; a leaf's: its
  // rectangle and the line after it). The address is selected by masks, not a branch: whether the next
  // step is a node or a leaf is as random as the scene. It is only handed to a prefetch, never read.
  void prefetch(std::uint32_t word) const
  {
    const std::uintptr_t node = -static_cast<std::uintptr_t>((word & 15) == 0), i = word >> 4;
    const std::uintptr_t at = (node & (reinterpret_cast<std::uintptr_t>(nodes_.data()) + i * sizeof(internal::Bvh_wide_node_2))) |
                              (~node & (reinterpret_cast<std::uintptr_t>(scene_.rectangles().data()) + i * sizeof(Rectangle_2<FT>)));
    internal::prefetch(reinterpret_cast<const char*>(at));
    internal::prefetch(reinterpret_cast<const char*>(at + sizeof(internal::Bvh_wide_node_2) - 1));
  }

  // The bound h of a traversal (docs/bvh.md, "Why it is safe"), and h rounded up to a float.
  struct Bound {
    double h = std::numeric_limits<double>::infinity();
    float hf = std::numeric_limits<float>::infinity();
    void lower_to(double v)
    {
      if (v < h) h = v, hf = internal::float_toward_plus_infinity(v);
    }
  };

  // One ray's first-hit query: steps 2 and 3 of docs/bvh.md, "One query", whatever the order of the visits.
  template <class Skip>
  class First_hit_search {
   public:
    First_hit_search(const Bvh_tracer_2& tree, const Ray& ray, Origin_mode mode, const Skip& skip)
        : tree_(&tree), query_(tree.traits_, ray, &tree.scene_.box()), filter_(ray, tree.magnitude_), skip_(&skip), mode_(mode)
    {
    }
    const Filter& filter() const { return filter_; }
    // Rectangle i, whose box passed.
    void visit(std::size_t i)
    {
      if ((*skip_)(i)) return;
      const Rectangle_2<FT>& r = tree_->scene_.rectangles()[i];
      if (query_.origin_in(r)) {
        if (mode_ == Origin_mode::closed && i < inside_) {
          inside_ = i;
          bound.lower_to(0);
        }
        return;
      }
      if (inside_ != Hit::no_rectangle) return;
      const internal::Entry<FT> e = query_.entry(r, i);
      if (query_.before(e, best_)) {
        best_ = e;
        bound.lower_to(filter_.upper_at_line(e.vertical, *e.coordinate));
      }
    }
    Hit answer() const
    {
      if (inside_ != Hit::no_rectangle) return query_.make_inside(inside_);
      if (best_.valid()) return query_.make_hit(best_);
      const internal::Entry<FT> exit = query_.box_exit(tree_->scene_.box());
      return exit.valid() ? query_.make_hit(exit) : Hit::make_miss();
    }
    Bound bound;

   private:
    const Bvh_tracer_2* tree_;
    Query query_;
    Filter filter_;
    const Skip* skip_;
    Origin_mode mode_;
    internal::Entry<FT> best_;
    std::size_t inside_ = Hit::no_rectangle;
  };

  // Visits, nearest box first, every rectangle i (its index in the scene) whose box the filter passes against
  // the bound h; visit(i) may lower the bound, and true ends the traversal. A box is dropped only when nothing in it can be
  // met at a parameter <= h (docs/bvh.md, "Why it is safe").
  template <class Visit>
  void traverse(const Filter& f, Bound& bound, Visit visit) const
  {
    struct Pending {
      std::uint32_t word;
      double key;
    };
    Pending stack[stack_size];
    std::size_t top = 0;
    std::uint32_t current = root_;
    for (;;) {
      if ((current & 15) == 0) {
        const internal::Bvh_wide_node_2& node = nodes_[current >> 4];
        float key[width];
        unsigned mask = f.meets_node(node.bounds, bound.h, bound.hf, key);
        if (mask != 0) {
          const int a = first_bit(mask);
          mask &= mask - 1;
          if (mask == 0) {  // one child met: the common case of a sparse scene
            current = node.child[a];
            continue;
          }
          // Two or more: by key, the farthest first; all but the nearest pushed, the nearest walked.
          int by_key[width] = {a};
          int count = 1;
          for (; mask != 0; mask &= mask - 1, ++count) {
            const int c = first_bit(mask);
            int j = count;
            for (; j > 0 && key[by_key[j - 1]] < key[c]; --j) by_key[j] = by_key[j - 1];
            by_key[j] = c;
          }
          for (int j = 0; j + 1 < count; ++j) stack[top++] = Pending{node.child[by_key[j]], key[by_key[j]]};
          prefetch(node.child[by_key[count - 2]]);  // the next nearest: its miss overlaps the walk below the nearest
          current = node.child[by_key[count - 1]];
          continue;
        }
      } else if (visit(current >> 4)) {  // a leaf: one rectangle, whose box passed as part of its parent's node
        return;
      }
      do {
        if (top == 0) return;
        --top;
      } while (stack[top].key > bound.h);
      current = stack[top].word;
    }
  }

  // For a child order s and a mask of passing children, the children a lane pushes, first to last: those
  // in the mask among c XOR s for c = 3, 2, 1, 0 (the nearest, roughly, last, on top), and how many pass.
  // The bytes beyond the count are 0: a step copies child 0 into those slots, above the top, where nothing
  // reads it.
  struct Push_plan {
    std::uint8_t child[width];
    std::uint32_t count;
  };
  static constexpr std::array<std::array<Push_plan, 16>, 4> make_push_plans()
  {
    std::array<std::array<Push_plan, 16>, 4> plans{};
    for (unsigned s = 0; s < 4; ++s)
      for (unsigned mask = 0; mask < 16; ++mask) {
        Push_plan& plan = plans[s][mask];
        for (int j = width - 1; j >= 0; --j) {
          const unsigned c = static_cast<unsigned>(j) ^ s;
          if (mask >> c & 1) plan.child[plan.count++] = static_cast<std::uint8_t>(c);
        }
      }
    return plans;
  }
  static constexpr std::array<std::array<Push_plan, 16>, 4> push_plans = make_push_plans();

  // One ray of a batch in a lane: its query and its traversal, a node or a leaf a step. Every child that
  // passes is pushed, in the filter's child order (the nearest, roughly, on top), without a branch on the
  // test's outcome: interleaved with the other lanes' steps, a step's dependent reads and compares overlap
  // theirs. Which boxes it visits depends on that order (the bound falls at other times); the answer does not.
  struct Lane {
    Lane(const Bvh_tracer_2& tree, std::size_t ray_, const Ray& r, Origin_mode mode, const internal::No_skip& none)
        : ray(ray_), search(tree, r, mode, none), current(tree.root_)
    {
    }
    // Walks the current node or leaf and pops the next; false when nothing is left.
    bool step(const Bvh_tracer_2& tree)
    {
      // Locals, not members: the stack's stores would otherwise make the compiler reload them.
      std::size_t t = top;
      if ((current & 15) == 0) {
        const internal::Bvh_wide_node_2& node = tree.nodes_[current >> 4];
        float key[width];
        const unsigned mask = search.filter().meets_node(node.bounds, search.bound.h, search.bound.hf, key);
        Pending child[width];
        pair_up(node.child, key, child);
        // The passing children in their push order, looked up: all four slots written, the top moved by
        // the count.
        const Push_plan& plan = push_plans[search.filter().child_order()][mask];
        for (int j = 0; j < width; ++j) stack[t + j] = child[plan.child[j]];
        t += plan.count;
      } else {
        search.visit(current >> 4);
      }
      const float hf = search.bound.hf;
      do {
        if (t == 0) {
          top = 0;
          return false;
        }
        --t;
      } while (stack[t].key > hf);
      top = t;
      current = stack[t].word;
      if (tree.prefetching_) tree.prefetch(current);
      return true;
    }

    struct Pending {
      std::uint32_t word;
      float key;
    };
    // child[c] = {word[c], key[c]}: with GCC and Clang, two interleaving shuffles of the four words and keys.
    static void pair_up(const std::uint32_t* word, const float* key, Pending* child)
    {
#if defined(__GNUC__)
      static_assert(width == 4 && sizeof(Pending) == 8, "two vectors of two pairs");
      internal::Integer_quad w, k;
      std::memcpy(&w, word, sizeof w);
      std::memcpy(&k, key, sizeof k);
#if defined(__clang__)
      const internal::Integer_quad low = __builtin_shufflevector(w, k, 0, 4, 1, 5), high = __builtin_shufflevector(w, k, 2, 6, 3, 7);
#else
      const internal::Integer_quad low = __builtin_shuffle(w, k, internal::Integer_quad{0, 4, 1, 5});
      const internal::Integer_quad high = __builtin_shuffle(w, k, internal::Integer_quad{2, 6, 3, 7});
#endif
      std::memcpy(child, &low, sizeof low);
      std::memcpy(child + 2, &high, sizeof high);
#else
      for (int c = 0; c < width; ++c) child[c] = Pending{word[c], key[c]};
#endif
    }
    std::size_t ray;  // its position in the batch
    First_hit_search<internal::No_skip> search;
    std::uint32_t current;
    std::size_t top = 0;
    // Each node on the path leaves at most width - 1 children pushed; a step writes up to width slots.
    Pending stack[stack_size + width];
  };

  // The node test's form for a ray (docs/bvh.md, "The filter"): 0 moving along both axes, 1 still along x,
  // 2 still along y. A batch walks the rays of each form in turn: lanes that alternated between forms would
  // mispredict the choice at every step.
  static int form_of(const Ray& r)
  {
    const bool still_x = internal::sign_of(r.dx) == CGAL::ZERO, still_y = internal::sign_of(r.dy) == CGAL::ZERO;
    return static_cast<int>(still_x) + 2 * static_cast<int>(!still_x & still_y);
  }

  // The lanes' supply of rays: those at base + order[k] for k in [next, end), answers into `out` at their
  // positions.
  struct Lane_feed {
    const Bvh_tracer_2& tree;
    const std::vector<Ray>& rays;
    std::size_t base;
    const std::uint16_t* order;
    std::size_t next, end;
    Origin_mode mode;
    std::vector<Hit>& out;
    internal::No_skip none;

    void start(std::optional<Lane>& l)
    {
      if (next == end) return;
      const std::size_t i = base + order[next++];
      l.emplace(tree, i, rays[i], mode, none);
    }
    // Out of line: once a ray, and the lanes' loop keeps its registers for the steps.
    [[gnu::noinline]] void finish(std::optional<Lane>& l)
    {
      out[l->ray] = l->search.answer();
      l.reset();
      start(l);
    }
  };

  // The rays [begin, end) of a batch, `chunk` at a time: of each, those of form 0 first, then 1, then 2,
  // each form in the batch's order, their positions sorted by counting into an array on the stack.
  void trace_lanes(const std::vector<Ray>& rays, std::size_t begin, std::size_t end, Origin_mode mode, std::vector<Hit>& out) const
  {
    for (; end - begin > chunk; begin += chunk) trace_chunk(rays, begin, begin + chunk, mode, out);
    trace_chunk(rays, begin, end, mode, out);
  }
  void trace_chunk(const std::vector<Ray>& rays, std::size_t begin, std::size_t end, Origin_mode mode, std::vector<Hit>& out) const
  {
    std::uint16_t order[chunk];  // positions from begin
    std::size_t first[3] = {0, 0, 0};
    for (std::size_t k = begin; k < end; ++k) ++first[form_of(rays[k])];
    first[2] = first[0] + first[1];
    first[1] = first[0];
    first[0] = 0;
    for (std::size_t k = begin; k < end; ++k) order[first[form_of(rays[k])]++] = static_cast<std::uint16_t>(k - begin);
    Lane_feed feed{*this, rays, begin, order, 0, end - begin, mode, out, {}};
    std::array<std::optional<Lane>, lanes> lane;
    for (auto& l : lane) feed.start(l);
    for (bool any = true; any;) {
      any = false;
      for (auto& l : lane) {
        if (!l) continue;
        any = true;
        if (!l->step(*this)) feed.finish(l);
      }
    }
  }

  Scene scene_;
  Traits traits_;
  double magnitude_ = 0;  // the largest coordinate of the scene box in magnitude (its enclosing doubles)
  std::uint32_t root_ = 0;  // the root's word (Bvh_wide_node_2)
  bool prefetching_ = false;  // trace_batch asks for memory ahead (prefetch_from_bytes)
  internal::Large_vector<internal::Bvh_wide_node_2> nodes_;
};

}  // namespace staircast

#endif
