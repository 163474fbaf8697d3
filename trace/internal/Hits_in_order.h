// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Every rectangle a ray meets, in order along the ray (docs/manual.md, "All intersections"), from any model
// of RayTracer_2: its own hits_in_order when it has one (the bvh, the grid), else one first-hit query whose
// skip functor collects the rectangles it is asked about and passes over those met up to the bound.
#ifndef STAIRCAST_TRACE_INTERNAL_HITS_IN_ORDER_H
#define STAIRCAST_TRACE_INTERNAL_HITS_IN_ORDER_H

#include <staircast/trace/Ray_tracer_concept.h>
#include <staircast/trace/internal/Canonical_query_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

namespace staircast {
namespace internal {

// Whether a tracer finds all its hits in one traversal (Bvh_tracer_2, Uniform_grid_tracer_2::hits_in_order).
template <class Tracer, class = void>
struct has_hits_in_order : std::false_type {};
template <class Tracer>
struct has_hits_in_order<Tracer, std::void_t<decltype(std::declval<const Tracer&>().hits_in_order(
                                     std::declval<const typename Tracer::Ray&>(), static_cast<const typename Tracer::FT*>(nullptr),
                                     Origin_mode::closed, No_skip()))>> : std::true_type {};

// Sorts hits by their rounded t, ties by rectangle: the order of a kernel whose predicates round, under which
// the exact comparison of entries need not be an order (a sort by a comparator that is not one may read past
// the range). NaN sorts last.
template <class Iterator>
void sort_by_rounded_t(Iterator first, Iterator last)
{
  const auto key = [](const auto& h) {
    const double t = CGAL::to_double(h.t());
    return std::make_pair(std::isnan(t) ? std::numeric_limits<double>::infinity() : t, h.rectangle());
  };
  std::sort(first, last, [&key](const auto& a, const auto& b) { return key(a) < key(b); });
}

// What a traversal for all the hits of a ray finds: take(r, i) for every rectangle whose box or cell the
// ray may meet (the same rectangle any number of times), then hits(): the rectangles containing the origin
// (t = 0, mode closed) by index, then those entered at t <= *t_max (any t when t_max is null) by the exact
// (t, index), each once; under rounded predicates the entries by index, to drop the repeats, then the hits
// by their rounded t.
template <class Traits>
class Found_hits {
 public:
  using FT = typename Traits::FT;
  Found_hits(const Canonical_query_2<Traits>& q, const Traits& traits, const FT* t_max, Origin_mode mode)
      : q_(q), compare_t_(traits.compare_ray_parameter_2_object()), t_max_(t_max), mode_(mode)
  {
  }
  void take(const Rectangle_2<FT>& r, std::size_t i) { (void)keeps(r, i); }
  // The same, and false when the ray meets r only beyond t_max (true for every rectangle kept, and for
  // those it does not meet at all, or, in mode exclude_origin, contains the origin of).
  bool keeps(const Rectangle_2<FT>& r, std::size_t i)
  {
    if (q_.origin_in(r)) {
      if (mode_ == Origin_mode::closed) inside_.push_back(i);
      return true;
    }
    const Entry<FT> e = q_.entry(r, i);
    if (!e.valid()) return true;
    if (t_max_ && !entry_not_after(q_, compare_t_, e, *t_max_)) return false;
    entries_.push_back(e);
    return true;
  }
  std::vector<Ray_hit_2<FT>> hits()
  {
    using E = Entry<FT>;
    std::sort(inside_.begin(), inside_.end());
    inside_.erase(std::unique(inside_.begin(), inside_.end()), inside_.end());
    if constexpr (Traits::has_exact_predicates) std::sort(entries_.begin(), entries_.end(), [this](const E& a, const E& b) { return q_.before(a, b); });
    else std::sort(entries_.begin(), entries_.end(), [](const E& a, const E& b) { return a.index < b.index; });
    entries_.erase(std::unique(entries_.begin(), entries_.end(), [](const E& a, const E& b) { return a.index == b.index; }), entries_.end());
    std::vector<Ray_hit_2<FT>> hits;
    hits.reserve(inside_.size() + entries_.size());
    for (const std::size_t i : inside_) hits.push_back(q_.make_inside(i));
    for (const E& e : entries_) hits.push_back(q_.make_hit(e));
    if constexpr (!Traits::has_exact_predicates) sort_by_rounded_t(hits.begin() + static_cast<std::ptrdiff_t>(inside_.size()), hits.end());
    return hits;
  }

 private:
  const Canonical_query_2<Traits>& q_;
  typename Traits::Compare_ray_parameter_2 compare_t_;
  const FT* t_max_;
  Origin_mode mode_;
  std::vector<std::size_t> inside_;
  std::vector<Entry<FT>> entries_;
};

// The hits of the rectangles i with skip(i) false that the ray meets at a parameter t <= *t_max (at any t
// when t_max is null), ordered by the exact t of their entries, ties by i; in mode exclude_origin those that
// contain the origin are left out. Precondition: !ray.has_zero_direction(), t_max null or *t_max >= 0.
//
// Without the tracer's own: one first_hit whose skip functor passes over (and collects) every rectangle the
// ray meets no later than t_max. That finds them all, because a tracer that answers rightly whatever the
// skip functor must ask it about each of them: were one, S, never asked, the same query with S alone not
// passed over would take the same course and give the same answer, though its right answer is S (every
// other rectangle left is met beyond t_max, or not at all). Exact predicates are what make the tracer right;
// under rounded ones the list is what its decisions give.
template <class Tracer, class Skip>
std::vector<typename Tracer::Hit> hits_in_order(const Tracer& tracer, const typename Tracer::Ray& ray, const typename Tracer::FT* t_max,
                                                Origin_mode mode, const Skip& skip)
{
  if constexpr (has_hits_in_order<Tracer>::value) {
    return tracer.hits_in_order(ray, t_max, mode, skip);
  } else {
    using Traits = typename Tracer::Traits;
    const Traits traits;  // a model of RayShootingTraits_2 is default-constructible, as every tracer's default argument
    const Canonical_query_2<Traits> query(traits, ray);
    Found_hits<Traits> found(query, traits, t_max, mode);
    (void)tracer.first_hit(ray, mode, [&](std::size_t i) { return skip(i) || found.keeps(tracer.scene().rectangle(i), i); });
    return found.hits();
  }
}

}  // namespace internal
}  // namespace staircast

#endif
