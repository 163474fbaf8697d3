// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// TR3 (docs/algorithm.md section 8): the rectangles sorted by their near x side and by their near y side, for each
// quadrant. A query scans the x list from the origin while the near x side is not beyond the best entry so
// far (t grows with canonical x), then the y list likewise. O(n log n) preprocessing, O(log n + scanned) per
// ray, Theta(n) in the paper's setting with a small constant.
#ifndef STAIRCAST_TRACE_SORTED_LIST_TRACER_2_H
#define STAIRCAST_TRACE_SORTED_LIST_TRACER_2_H

#include <staircast/trace/Ray_tracer_concept.h>
#include <staircast/trace/internal/Canonical_query_2.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace staircast {

template <class Traits_>
class Sorted_list_tracer_2 {
 public:
  using Traits = Traits_;
  using FT = typename Traits::FT;
  using Ray = Query_ray_2<FT>;
  using Hit = Ray_hit_2<FT>;
  using Scene = Scene_2<FT>;
  static_assert(internal::is_ray_shooting_traits<Traits>::value, STAIRCAST_TRAITS_CONCEPT_MESSAGE);

  // O(n log n): four sorted lists serve the four quadrants (a canonical near side is xmin or xmax, ymax or ymin).
  explicit Sorted_list_tracer_2(Scene scene, const Traits& traits = Traits()) : scene_(std::move(scene)), traits_(traits)
  {
    const auto& r = scene_.rectangles();
    const auto by = [&](auto key, bool ascending) {
      std::vector<std::uint32_t> order(r.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
      std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return ascending ? key(r[a]) < key(r[b]) : key(r[b]) < key(r[a]);
      });
      return order;
    };
    by_xmin_ascending_ = by([](const auto& x) -> const FT& { return x.xmin; }, true);
    by_xmax_descending_ = by([](const auto& x) -> const FT& { return x.xmax; }, false);
    by_ymax_descending_ = by([](const auto& x) -> const FT& { return x.ymax; }, false);
    by_ymin_ascending_ = by([](const auto& x) -> const FT& { return x.ymin; }, true);
  }

  const Scene& scene() const { return scene_; }
  static constexpr const char* name() { return "tr3"; }

  Hit first_hit(const Ray& ray, Origin_mode mode = Origin_mode::closed) const { return first_hit(ray, mode, internal::No_skip()); }

  // The first hit among the rectangles i for which skip(i) is false (skip: a callable bool(std::size_t)).
  template <class Skip>
  Hit first_hit(const Ray& ray, Origin_mode mode, const Skip& skip) const
  {
    const internal::Canonical_query_2<Traits> q(traits_, ray, &scene_.box());
    const internal::Entry<FT> exit = q.box_exit(scene_.box());
    if (!exit.valid()) return Hit::make_miss();
    if (mode == Origin_mode::closed) {
      const std::size_t stabbed = least_rectangle_containing_origin(ray, skip);
      if (stabbed != Hit::no_rectangle) return q.make_inside(stabbed);
    }
    const internal::Entry<FT> best = first_entry(q, exit, skip);
    return q.make_hit(best.valid() ? best : exit);
  }

  // How many rectangles first_hit examines for the ray (entry tests after the binary searches of the
  // sorted lists), for reports: the paper's comparison of TR3 with TR2, which examines all n.
  std::size_t rectangles_examined(const Ray& ray) const
  {
    const internal::Canonical_query_2<Traits> q(traits_, ray, &scene_.box());
    const internal::Entry<FT> exit = q.box_exit(scene_.box());
    if (!exit.valid()) return 0;
    std::size_t examined = 0;
    first_entry(q, exit, internal::No_skip(), &examined);
    return examined;
  }

  bool any_hit(const Ray& ray, const FT& t_max, Origin_mode mode = Origin_mode::closed) const
  {
    if (mode == Origin_mode::closed && least_rectangle_containing_origin(ray, internal::No_skip()) != Hit::no_rectangle) return true;
    const internal::Canonical_query_2<Traits> q(traits_, ray, &scene_.box());
    const internal::Entry<FT> best = first_entry(q, internal::Entry<FT>(), internal::No_skip());
    return best.valid() && best.index != Hit::no_rectangle &&
           internal::entry_not_after(q, traits_.compare_ray_parameter_2_object(), best, t_max);
  }

  // Every rectangle containing (x, y) lies in all four prefixes {xmin <= x}, {xmax >= x}, {ymin <= y},
  // {ymax >= y}; f(i) for each of those in the shortest one, in its order.
  template <class F>
  void for_each_containing(const FT& x, const FT& y, F f) const
  {
    const auto& rects = scene_.rectangles();
    const auto prefix = [&](const std::vector<std::uint32_t>& list, auto in_prefix) {
      return static_cast<std::size_t>(std::partition_point(list.begin(), list.end(), in_prefix) - list.begin());
    };
    const std::vector<std::uint32_t>* lists[4] = {&by_xmin_ascending_, &by_xmax_descending_, &by_ymin_ascending_,
                                                  &by_ymax_descending_};
    const std::size_t lengths[4] = {
        prefix(by_xmin_ascending_, [&](std::uint32_t i) { return !(x < rects[i].xmin); }),
        prefix(by_xmax_descending_, [&](std::uint32_t i) { return !(rects[i].xmax < x); }),
        prefix(by_ymin_ascending_, [&](std::uint32_t i) { return !(y < rects[i].ymin); }),
        prefix(by_ymax_descending_, [&](std::uint32_t i) { return !(rects[i].ymax < y); })};
    const std::size_t shortest = static_cast<std::size_t>(std::min_element(lengths, lengths + 4) - lengths);
    const std::vector<std::uint32_t>& list = *lists[shortest];
    for (std::size_t k = 0; k < lengths[shortest]; ++k)
      if (rects[list[k]].contains(x, y)) f(static_cast<std::size_t>(list[k]));
  }

 private:
  // The least (t, index) entry among rectangles that do not contain the origin, starting from `bound` (the
  // box exit, or nothing). Only rectangles whose near x side is strictly ahead of the origin can be entered
  // through it, and likewise for y, so neither scan ever sees a rectangle that contains the origin.
  template <class Skip>
  internal::Entry<FT> first_entry(const internal::Canonical_query_2<Traits>& q, internal::Entry<FT> best, const Skip& skip,
                                  std::size_t* examined = nullptr) const
  {
    const auto& rects = scene_.rectangles();
    const Quadrant_2 quad = q.quadrant();
    const Ray& ray = q.ray();
    if (q.moves_x()) {
      const std::vector<std::uint32_t>& list = quad.flip_x() ? by_xmax_descending_ : by_xmin_ascending_;
      auto it = std::partition_point(list.begin(), list.end(), [&](std::uint32_t i) {
        return q.compare_x(q.near_x(rects[i]), ray.ox) != CGAL::LARGER;
      });
      for (; it != list.end(); ++it) {
        const FT& near_x = q.near_x(rects[*it]);
        if (best.valid() && !q.vertical_line_not_after(near_x, best)) break;  // early exit: t only grows
        if (skip(*it)) continue;
        if (examined) ++*examined;
        const internal::Entry<FT> e = q.entry(rects[*it], *it);
        if (q.before(e, best)) best = e;
      }
    }
    if (q.moves_y()) {
      const std::vector<std::uint32_t>& list = quad.flip_y() ? by_ymin_ascending_ : by_ymax_descending_;
      auto it = std::partition_point(list.begin(), list.end(), [&](std::uint32_t i) {
        return q.compare_y(q.near_y(rects[i]), ray.oy) != CGAL::SMALLER;
      });
      for (; it != list.end(); ++it) {
        const FT& near_y = q.near_y(rects[*it]);
        if (best.valid() && !q.horizontal_line_not_after(near_y, best)) break;
        if (skip(*it)) continue;
        if (examined) ++*examined;
        const internal::Entry<FT> e = q.entry(rects[*it], *it);
        if (q.before(e, best)) best = e;
      }
    }
    return best;
  }

  template <class Skip>
  std::size_t least_rectangle_containing_origin(const Ray& ray, const Skip& skip) const
  {
    std::size_t least = Hit::no_rectangle;
    for_each_containing(ray.ox, ray.oy, [&](std::size_t i) {
      if (!skip(i)) least = std::min(least, i);
    });
    return least;
  }

  Scene scene_;
  Traits traits_;
  std::vector<std::uint32_t> by_xmin_ascending_, by_xmax_descending_, by_ymax_descending_, by_ymin_ascending_;
};

}  // namespace staircast

#endif
