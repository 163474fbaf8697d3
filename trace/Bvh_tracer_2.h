// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The exact bounding-box hierarchy (docs/bvh.md): a four-wide tree of boxes over the Morton order of the
// rectangles, traversed nearest child first, the boxes culled by a conservative floating-point filter and
// every rectangle decided by TR2's exact predicates. Models RayTracer_2; name "bvh".
#ifndef STAIRCAST_TRACE_BVH_TRACER_2_H
#define STAIRCAST_TRACE_BVH_TRACER_2_H

#include <staircast/kernel/internal/Large_array.h>
#include <staircast/kernel/internal/Parallel_chunks.h>
#include <staircast/trace/Ray_tracer_concept.h>
#include <staircast/trace/internal/Bvh_build_2.h>
#include <staircast/trace/internal/Canonical_query_2.h>
#include <staircast/trace/internal/Ray_box_filter_2.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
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
    const internal::Bvh_build_2 build(n, [&](std::size_t i) { return internal::enclosing_box(in[i]); }, box, id_);
    root_ = build.tree([&](std::size_t k) { return internal::enclosing_box(in[id_[k]]); }, nodes_);
    nodes_.shrink_to_fit();
  }

  static constexpr const char* name() { return "bvh"; }
  // Whether its leaf order can name the scene's rectangles (fewer than 2^28).
  static bool accepts(const Scene& scene) { return scene.size() < max_rectangles; }
  const Scene& scene() const { return scene_; }
  std::size_t nodes() const { return nodes_.size(); }

  // An upper bound of the structure's bytes beyond the scene, known before building: every node has at
  // least two children, so there are fewer than n.
  static std::size_t estimated_bytes(const Scene& scene)
  {
    const std::size_t n = scene.size();
    return (n - 1) * sizeof(internal::Bvh_wide_node_2) + n * sizeof(std::uint32_t);
  }
  // ... and a bound of the build's peak: the nodes twice (arrays that grow by doubling, and the join of the
  // two threads' parts), and 40 bytes per rectangle (the sort's records and their scratch copy; then the codes).
  static std::size_t estimated_build_bytes(const Scene& scene) { return 2 * estimated_bytes(scene) + scene.size() * 40; }
  std::size_t bytes() const
  {
    return nodes_.capacity() * sizeof(internal::Bvh_wide_node_2) + id_.capacity() * sizeof(std::uint32_t);
  }

  Hit first_hit(const Ray& ray, Origin_mode mode = Origin_mode::closed) const { return first_hit(ray, mode, internal::No_skip()); }

  // The first hit among the rectangles i with skip(i) false. Precondition: !ray.has_zero_direction().
  template <class Skip>
  Hit first_hit(const Ray& ray, Origin_mode mode, const Skip& skip) const
  {
    const Query q(traits_, ray, &scene_.box());
    const Filter f(ray, magnitude_);
    internal::Entry<FT> best;
    std::size_t inside = Hit::no_rectangle;
    double h = std::numeric_limits<double>::infinity();
    traverse(f, h, [&](std::size_t k) {
      const std::size_t i = id_[k];
      if (skip(i)) return false;
      const Rectangle_2<FT>& r = scene_.rectangles()[i];
      if (q.origin_in(r)) {
        if (mode == Origin_mode::closed && i < inside) {
          inside = i;
          h = 0;
        }
        return false;
      }
      if (inside != Hit::no_rectangle) return false;
      const internal::Entry<FT> e = q.entry(r, i);
      if (q.before(e, best)) {
        best = e;
        h = std::min(h, f.upper_at_line(e.vertical, *e.coordinate));
      }
      return false;
    });
    if (inside != Hit::no_rectangle) return q.make_inside(inside);
    if (best.valid()) return q.make_hit(best);
    const internal::Entry<FT> exit = q.box_exit(scene_.box());
    return exit.valid() ? q.make_hit(exit) : Hit::make_miss();
  }

  // The rays' first hits on `threads` threads (0: all cores).
  std::vector<Hit> trace_batch(const std::vector<Ray>& rays, Origin_mode mode = Origin_mode::closed, unsigned threads = 0) const
  {
    return internal::first_hits(*this, rays, mode, threads, 1024);
  }

  // Is some rectangle met at a parameter 0 <= t <= t_max? Precondition: t_max >= 0, d != 0.
  bool any_hit(const Ray& ray, const FT& t_max, Origin_mode mode = Origin_mode::closed) const
  {
    const Query q(traits_, ray, &scene_.box());
    const Filter f(ray, magnitude_);
    const auto compare_t = traits_.compare_ray_parameter_2_object();
    double h = f.upper_of_parameter(t_max);
    bool found = false;
    traverse(f, h, [&](std::size_t k) {
      const Rectangle_2<FT>& r = scene_.rectangles()[id_[k]];
      if (q.origin_in(r)) return found = mode == Origin_mode::closed;
      const internal::Entry<FT> e = q.entry(r, id_[k]);
      return found = e.valid() && internal::entry_not_after(q, compare_t, e, t_max);
    });
    return found;
  }

  // Calls f(i) for every rectangle i that contains the point (closed), in leaf order.
  template <class F>
  void for_each_containing(const FT& x, const FT& y, F f) const
  {
    const auto xi = internal::enclosing_interval(x), yi = internal::enclosing_interval(y);
    const auto may_contain = [&](double xmin, double ymin, double xmax, double ymax) {
      return xmin <= xi.second && xi.first <= xmax && ymin <= yi.second && yi.first <= ymax;
    };
    const auto leaf = [&](std::uint32_t word) {
      for (std::size_t k = word >> 4; k < (word >> 4) + (word & 15); ++k)
        if (scene_.rectangles()[id_[k]].contains(x, y)) f(static_cast<std::size_t>(id_[k]));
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
  static constexpr std::size_t max_rectangles = std::size_t(1) << 28;  // a child word keeps 28 bits of position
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

  // Asks the memory of the node that `word` names into the cache (a leaf's: its entry of id_).
  void prefetch(std::uint32_t word) const
  {
    if ((word & 15) == 0) internal::prefetch(&nodes_[word >> 4]);
    else internal::prefetch(&id_[word >> 4]);
  }

  // Visits, nearest box first, every rectangle k (leaf order) whose box the filter passes against the bound
  // h; visit(k) may lower h, and true ends the traversal. A box is dropped only when nothing in it can be
  // met at a parameter <= h (docs/bvh.md, "Why it is safe").
  template <class Visit>
  void traverse(const Filter& f, double& h, Visit visit) const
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
        unsigned mask = f.meets_wide<width>(node.bounds, h, key);
        for (int c = 0; c < width; ++c) mask &= ~(static_cast<unsigned>(node.child[c] == 0) << c);
        if (mask != 0) {
          const int a = first_bit(mask);
          mask &= mask - 1;
          if (mask == 0) {  // one child met: the common case of a sparse scene
            current = node.child[a];
            continue;
          }
          const int b = first_bit(mask);
          mask &= mask - 1;
          // The nearer of the first two is walked, the farther pushed; any others pushed first, unordered
          // (they are rare, and a popped entry is dropped by its key).
          for (; mask != 0; mask &= mask - 1) {
            const int c = first_bit(mask);
            stack[top++] = Pending{node.child[c], key[c]};
          }
          const bool b_nearer = key[b] < key[a];
          const int near = b_nearer ? b : a, far = b_nearer ? a : b;
          stack[top++] = Pending{node.child[far], key[far]};
          prefetch(node.child[far]);  // its miss overlaps the walk below the nearer
          current = node.child[near];
          continue;
        }
      } else if (visit(current >> 4)) {  // a leaf: one rectangle, whose box passed as part of its parent's node
        return;
      }
      do {
        if (top == 0) return;
        --top;
      } while (stack[top].key > h);
      current = stack[top].word;
    }
  }

  Scene scene_;
  Traits traits_;
  double magnitude_ = 0;  // the largest coordinate of the scene box in magnitude (its enclosing doubles)
  std::uint32_t root_ = 0;  // the root's word (Bvh_wide_node_2)
  internal::Large_vector<internal::Bvh_wide_node_2> nodes_;
  internal::Large_vector<std::uint32_t> id_;  // the scene's index of the k-th rectangle in leaf order
};

}  // namespace staircast

#endif
