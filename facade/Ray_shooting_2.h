// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Ray_shooting_2<K, Id, Tracer>: first-hit ray and segment shooting among axis-parallel rectangles, in CGAL's
// idiom (docs/manual.md). CGAL objects in and out: a range of K::Iso_rectangle_2 or CGAL::Bbox_2 (directly
// or through property maps), K::Ray_2, K::Segment_2 and K::Point_2 queries, K::Point_2 and the tool's own ids
// back.
#ifndef STAIRCAST_RAY_SHOOTING_2_H
#define STAIRCAST_RAY_SHOOTING_2_H

#include <staircast/facade/internal/Ray_shooting_queries.h>
#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/trace/Auto_tracer_2.h>
#include <staircast/trace/internal/Hits_in_order.h>

#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace staircast {

/// \brief First-hit queries among closed axis-parallel rectangles.
///
/// \tparam K a CGAL 2D kernel: `Epick` and `Epeck` and `Simple_cartesian<Exact_rational>` decide exactly;
///         `Simple_cartesian<double>` rounds (docs/contract.md).
/// \tparam Id what a query names a rectangle by: positions 0 .. n-1 by default, else what `id_map` gives.
/// \tparam Tracer the method, a model of RayTracer_2 over `Ray_shooting_traits_2<K>`: by default `Auto_tracer_2`,
///         which picks the exact bounding-box hierarchy, the exact uniform grid or the staircase tracer (TR1)
///         for the rectangles by a rule on their sizes and free paths, estimated before building, within a
///         memory budget (docs/manual.md, "Choosing a method"); `Bvh_tracer_2`, `Staircase_tracer_2`,
///         `Uniform_grid_tracer_2`, `Brute_force_tracer_2` (TR2) and `Sorted_list_tracer_2` (TR3) plug in the same way.
///
/// The first intersection of a ray is the least parameter at which it meets a rectangle, ties going to the
/// rectangle of least position in the range; an origin on or inside a rectangle meets it at the origin.
/// Every decision is exact under an exact-predicates kernel, made on the points the kernel stores.
template <class K, class Id = std::size_t, class Tracer = Auto_tracer_2<Ray_shooting_traits_2<K>>>
class Ray_shooting_2 {
 public:
  using Kernel = K;
  using FT = typename K::FT;
  using Point_2 = typename K::Point_2;
  using Ray_2 = typename K::Ray_2;
  using Segment_2 = typename K::Segment_2;
  using Iso_rectangle_2 = typename K::Iso_rectangle_2;
  using Tracer_type = Tracer;
  using Hit = Ray_hit_2<FT>;
  /// A first intersection: the point and the id of the rectangle.
  using Intersection = std::pair<Point_2, Id>;
  static_assert(std::is_same<typename Tracer::FT, FT>::value, "staircast: the Tracer must trace in K's number type");

  /// An empty set: every query answers "no intersection".
  Ray_shooting_2() = default;

  /// The rectangles of [first, last) (K::Iso_rectangle_2 or CGAL::Bbox_2), their ids their positions.
  /// The method's structures are built here (the grid: O(n + listings)) or on first use (TR1's, per direction
  /// quadrant; `build()` builds them now).
  /// \throws std::invalid_argument for a CGAL::Bbox_2 with min > max or a coordinate that is not finite.
  template <class InputIterator>
  Ray_shooting_2(InputIterator first, InputIterator last)
  {
    insert(first, last);
  }

  /// The rectangles `get(rectangle_map, *it)` (K::Iso_rectangle_2 or CGAL::Bbox_2) for it in [first, last),
  /// named by `get(id_map, *it)`: readable property maps keyed by the range's value type.
  template <class InputIterator, class RectangleMap, class IdMap>
  Ray_shooting_2(InputIterator first, InputIterator last, RectangleMap rectangle_map, IdMap id_map)
  {
    insert(first, last, rectangle_map, id_map);
  }

  /// Adds the rectangles of [first, last), their ids their positions (from size() on), and builds the
  /// method's structure again over the whole set (docs/manual.md, "Construction"): O(the build of all
  /// rectangles) per call. Strong guarantee: if reading or building throws, the set is unchanged.
  template <class InputIterator>
  void insert(InputIterator first, InputIterator last)
  {
    static_assert(std::is_convertible<std::size_t, Id>::value, "staircast: without an id map, the ids are positions (std::size_t)");
    using Value = typename std::iterator_traits<InputIterator>::value_type;
    append(first, last, CGAL::Identity_property_map<Value>(), static_cast<const Positions_as_ids*>(nullptr));
  }
  /// The same with readable property maps: `get(rectangle_map, *it)` the rectangle, `get(id_map, *it)` its id.
  template <class InputIterator, class RectangleMap, class IdMap>
  void insert(InputIterator first, InputIterator last, RectangleMap rectangle_map, IdMap id_map)
  {
    append(first, last, rectangle_map, &id_map);
  }
  /// The empty set.
  void clear()
  {
    tracer_.reset();
    ids_.clear();
  }

  std::size_t size() const { return tracer_ ? tracer_->scene().size() : 0; }
  bool empty() const { return !tracer_; }

  /// Builds the method's structures now (else each is built by the first query that needs it).
  void build() const
  {
    if constexpr (has_build_all<Tracer>::value)
      if (tracer_) tracer_->build_all();
  }

  /// The first intersection of the ray from `r.source()` through `r.second_point()`, or none.
  /// \throws std::invalid_argument for a degenerate ray.
  std::optional<Intersection> first_intersection(const Ray_2& r) const { return first_intersection(r, internal::No_skip()); }
  /// The first intersection of the closed segment from `s.source()` to `s.target()` (parameter in [0, 1]).
  std::optional<Intersection> first_intersection(const Segment_2& s) const { return first_intersection(s, internal::No_skip()); }
  /// For a point: the point and the least position among the rectangles containing it (closed), or none.
  /// Every query below takes a point the same way: the rectangles that contain it, by position.
  std::optional<Intersection> first_intersection(const Point_2& p) const { return first_intersection(p, internal::No_skip()); }
  /// The same, the rectangles whose id `skip(id)` names (true) left out as if absent.
  template <class Query, class Skip>
  std::optional<Intersection> first_intersection(const Query& query, const Skip& skip) const
  {
    const std::optional<Hit> h = hit_of(query, skip);
    if (!h) return std::nullopt;
    return Intersection(Point_2(h->x(), h->y()), id(h->rectangle()));
  }

  /// The id of the first rectangle the ray, segment or point meets, or none.
  template <class Query>
  std::optional<Id> first_intersected_primitive(const Query& query) const { return first_intersected_primitive(query, internal::No_skip()); }
  template <class Query, class Skip>
  std::optional<Id> first_intersected_primitive(const Query& query, const Skip& skip) const
  {
    const std::optional<Hit> h = hit_of(query, skip);
    if (!h) return std::nullopt;
    return id(h->rectangle());
  }

  /// Whether the ray, segment or point meets a rectangle. A segment without a skip functor is asked as the
  /// tracer's `any_hit` up to its target (t = 1), which may stop at any rectangle it meets, not the first.
  template <class Query>
  bool do_intersect(const Query& query) const
  {
    if constexpr (std::is_same<Query, Segment_2>::value) {
      const Query_ray_2<FT> q = query_of(query);
      return tracer_ && tracer_->any_hit(q, FT(1));
    } else {
      return do_intersect(query, internal::No_skip());
    }
  }
  template <class Query, class Skip>
  bool do_intersect(const Query& query, const Skip& skip) const { return hit_of(query, skip).has_value(); }

  /// Every rectangle the ray or segment meets, as (entry point, id), in order along the query: by the
  /// parameter of the entry (the source when it lies in the rectangle), decided exactly, ties by position in
  /// the range (docs/manual.md, "All intersections"). For a point: those containing it, by position.
  template <class Query, class OutputIterator>
  OutputIterator all_intersections(const Query& query, OutputIterator out) const { return all_intersections(query, out, internal::No_skip()); }
  template <class Query, class OutputIterator, class Skip>
  OutputIterator all_intersections(const Query& query, OutputIterator out, const Skip& skip) const
  {
    for (const Hit& h : hits_in_order_of(query, skip)) *out++ = Intersection(Point_2(h.x(), h.y()), id(h.rectangle()));
    return out;
  }
  /// The ids of the rectangles the ray, segment or point meets, in order along the query.
  template <class Query, class OutputIterator>
  OutputIterator all_intersected_primitives(const Query& query, OutputIterator out) const
  {
    return all_intersected_primitives(query, out, internal::No_skip());
  }
  template <class Query, class OutputIterator, class Skip>
  OutputIterator all_intersected_primitives(const Query& query, OutputIterator out, const Skip& skip) const
  {
    for (const Hit& h : hits_in_order_of(query, skip)) *out++ = id(h.rectangle());
    return out;
  }
  /// How many rectangles the ray, segment or point meets.
  template <class Query>
  std::size_t number_of_intersected_primitives(const Query& query) const { return number_of_intersected_primitives(query, internal::No_skip()); }
  template <class Query, class Skip>
  std::size_t number_of_intersected_primitives(const Query& query, const Skip& skip) const { return hits_in_order_of(query, skip).size(); }

  /// The rich answer for a ray: hit, box exit or miss; the rectangle's position (`id(h.rectangle())` is its
  /// id), the feature met, t in units of |second_point - source| and the point (docs/contract.md).
  Hit first_hit(const Ray_2& r) const { return first_hit(r, internal::No_skip()); }
  template <class Skip>
  Hit first_hit(const Ray_2& r, const Skip& skip) const
  {
    const Query_ray_2<FT> q = query_of(r);
    if (!tracer_) return Hit::make_miss();
    return trace(q, skip);
  }

  /// The first intersection of every ray or segment of [first, last), in order, to `out` (each a
  /// `std::optional<Intersection>`). With CGAL::Parallel_tag on every core; answers equal the one-by-one
  /// queries'. Rays are traced in chunks, so memory does not grow with the range.
  template <class Concurrency_tag = CGAL::Sequential_tag, class InputIterator, class OutputIterator>
  OutputIterator first_intersections(InputIterator first, InputIterator last, OutputIterator out) const
  {
    using Query = typename std::iterator_traits<InputIterator>::value_type;
    static_assert(std::is_same<Query, Ray_2>::value || std::is_same<Query, Segment_2>::value,
                  "staircast: first_intersections takes a range of K::Ray_2 or K::Segment_2 (points are asked one by one)");
    constexpr bool parallel = std::is_same<Concurrency_tag, CGAL::Parallel_tag>::value;
    std::vector<Query_ray_2<FT>> rays;
    std::vector<Point_2> ends;
    std::vector<Hit> hits;
    while (first != last) {
      rays.clear();
      ends.clear();
      for (; first != last && rays.size() < batch_chunk; ++first) {
        rays.push_back(query_of(*first));
        if constexpr (std::is_same<Query, Segment_2>::value) ends.push_back(first->target());
      }
      trace_all(rays, parallel, hits);
      for (std::size_t i = 0; i < rays.size(); ++i) {
        const bool met = hits[i].is_hit() && (ends.empty() || internal::segment_reaches(hits[i], tracer_->scene(), rays[i], ends[i]));
        *out++ = met ? std::optional<Intersection>(Intersection(Point_2(hits[i].x(), hits[i].y()), id(hits[i].rectangle())))
                     : std::optional<Intersection>();
      }
    }
    return out;
  }

  /// The id of the rectangle at `position` in the input range.
  Id id(std::size_t position) const
  {
    if constexpr (std::is_convertible<std::size_t, Id>::value)
      if (ids_.empty()) return Id(position);
    return ids_[position];
  }
  /// The method underneath, for what only it offers (statistics, memory, its own queries in its ray type).
  /// Precondition: !empty().
  const Tracer& tracer() const { return *tracer_; }

 private:
  static constexpr std::size_t batch_chunk = 65536;
  struct Positions_as_ids {};

  template <class T, class = void>
  struct has_build_all : std::false_type {};
  template <class T>
  struct has_build_all<T, std::void_t<decltype(std::declval<const T&>().build_all())>> : std::true_type {};

  // The set's rectangles and ids with those of the range appended, then the tracer built over all of them;
  // nothing of the set changes until both are complete. Ids stay empty while every id is a position.
  template <class InputIterator, class RectangleMap, class IdMap>
  void append(InputIterator first, InputIterator last, RectangleMap rectangle_map, const IdMap* id_map)
  {
    constexpr bool positions = std::is_same<IdMap, Positions_as_ids>::value;
    std::vector<Rectangle_2<FT>> rectangles;
    if (tracer_) rectangles = tracer_->scene().rectangles();
    const std::size_t old_size = rectangles.size();
    if constexpr (std::is_base_of<std::forward_iterator_tag, typename std::iterator_traits<InputIterator>::iterator_category>::value)
      rectangles.reserve(old_size + static_cast<std::size_t>(std::distance(first, last)));
    std::vector<Id> ids;
    for (; first != last; ++first) {
      rectangles.push_back(internal::rectangle_of<FT>(get(rectangle_map, *first), rectangles.size() - old_size));
      if constexpr (!positions) ids.push_back(get(*id_map, *first));
    }
    if (rectangles.size() == old_size) return;
    std::vector<Id> all_ids;
    if (!positions || !ids_.empty()) {
      all_ids = ids_;
      all_ids.reserve(rectangles.size());
      for (std::size_t i = all_ids.size(); i < old_size; ++i) all_ids.push_back(position_id(i));
      if constexpr (positions) {
        for (std::size_t i = old_size; i < rectangles.size(); ++i) all_ids.push_back(position_id(i));
      } else {
        all_ids.insert(all_ids.end(), std::make_move_iterator(ids.begin()), std::make_move_iterator(ids.end()));
      }
    }
    auto tracer = std::make_unique<const Tracer>(Scene_2<FT>(std::move(rectangles)));
    tracer_ = std::move(tracer);
    ids_ = std::move(all_ids);
  }
  // The id of a rectangle named by its position (only where positions convert to Id: a set that has
  // rectangles without ids of their own).
  static Id position_id(std::size_t position)
  {
    if constexpr (std::is_convertible<std::size_t, Id>::value) return Id(position);
    else throw std::logic_error("staircast::Ray_shooting_2: a rectangle without an id");  // not reached
  }

  Query_ray_2<FT> query_of(const Ray_2& r) const
  {
    return internal::query_through<FT>(r.source(), r.second_point(), "ray (source equal to second point)");
  }
  Query_ray_2<FT> query_of(const Segment_2& s) const { return internal::query_through<FT>(s.source(), s.target(), "segment (source equal to target)"); }

  // The first hit of a ray, or of a segment within its end; none for a miss, an exit or an empty set.
  template <class Skip>
  std::optional<Hit> hit_of(const Ray_2& r, const Skip& skip) const
  {
    const Query_ray_2<FT> q = query_of(r);
    if (!tracer_) return std::nullopt;
    Hit h = trace(q, skip);
    if (!h.is_hit()) return std::nullopt;
    return h;
  }
  template <class Skip>
  std::optional<Hit> hit_of(const Segment_2& s, const Skip& skip) const
  {
    const Query_ray_2<FT> q = query_of(s);
    if (!tracer_) return std::nullopt;
    Hit h = trace(q, skip);
    if (!internal::segment_reaches(h, tracer_->scene(), q, s.target())) return std::nullopt;
    return h;
  }

  // The rectangles containing the point, not skipped, by position; each met at the point (t = 0).
  template <class Skip>
  std::vector<Hit> hits_in_order_of(const Point_2& p, const Skip& skip) const
  {
    if (!tracer_) return {};
    std::vector<std::size_t> positions;
    const FT x = p.x(), y = p.y();
    tracer_->for_each_containing(x, y, [&](std::size_t i) {
      if (kept(skip, i)) positions.push_back(i);
    });
    std::sort(positions.begin(), positions.end());
    std::vector<Hit> hits;
    hits.reserve(positions.size());
    for (std::size_t i : positions) hits.push_back(Hit::make_hit(i, Hit_feature::inside, FT(0), x, y));
    return hits;
  }
  // The least of those positions, found without a list.
  template <class Skip>
  std::optional<Hit> hit_of(const Point_2& p, const Skip& skip) const
  {
    if (!tracer_) return std::nullopt;
    const FT x = p.x(), y = p.y();
    std::size_t least = Hit::no_rectangle;
    tracer_->for_each_containing(x, y, [&](std::size_t i) {
      if (i < least && kept(skip, i)) least = i;
    });
    if (least == Hit::no_rectangle) return std::nullopt;
    return Hit::make_hit(least, Hit_feature::inside, FT(0), x, y);
  }

  // Whether the skip functor on ids leaves the rectangle at `position` in.
  template <class Skip>
  bool kept(const Skip& skip, std::size_t position) const
  {
    if constexpr (std::is_same<Skip, internal::No_skip>::value) return true;
    else return !on_positions(skip)(position);
  }

  // A skip functor on ids as the tracers ask it, by position (stored ids by reference, not copied).
  template <class Skip>
  auto on_positions(const Skip& skip) const
  {
    return [this, &skip](std::size_t i) -> bool {
      if (!ids_.empty()) return skip(ids_[i]);
      if constexpr (std::is_convertible<std::size_t, Id>::value) return skip(Id(i));
      else return false;  // not reached: without an id map the ids are positions, so Id converts
    };
  }

  template <class Skip>
  Hit trace(const Query_ray_2<FT>& q, const Skip& skip) const
  {
    if constexpr (std::is_same<Skip, internal::No_skip>::value) return tracer_->first_hit(q);
    else return tracer_->first_hit(q, Origin_mode::closed, on_positions(skip));
  }

  // The hits of a ray, or of a segment up to its target (t = 1), in order along it.
  template <class Query, class Skip>
  std::vector<Hit> hits_in_order_of(const Query& query, const Skip& skip) const
  {
    const Query_ray_2<FT> q = query_of(query);
    if (!tracer_) return {};
    const FT target(1);
    const FT* t_max = std::is_same<Query, Segment_2>::value ? &target : nullptr;
    if constexpr (std::is_same<Skip, internal::No_skip>::value) return internal::hits_in_order(*tracer_, q, t_max, Origin_mode::closed, skip);
    else return internal::hits_in_order(*tracer_, q, t_max, Origin_mode::closed, on_positions(skip));
  }

  void trace_all(const std::vector<Query_ray_2<FT>>& rays, bool parallel, std::vector<Hit>& hits) const
  {
    if (!tracer_) {
      hits.assign(rays.size(), Hit::make_miss());
      return;
    }
    const unsigned threads = parallel ? std::max(1u, std::thread::hardware_concurrency()) : 1u;
    if constexpr (internal::has_trace_batch_into<Tracer>::value) {
      tracer_->trace_batch(rays, hits, Origin_mode::closed, threads);
    } else if constexpr (internal::has_trace_batch<Tracer>::value) {
      hits = tracer_->trace_batch(rays, Origin_mode::closed, threads);
    } else {
      internal::first_hits(*tracer_, rays, Origin_mode::closed, threads, 1024, hits);
    }
  }

  std::unique_ptr<const Tracer> tracer_;  // null: the empty set
  std::vector<Id> ids_;  // empty: the ids are the positions
};

}  // namespace staircast

#endif
