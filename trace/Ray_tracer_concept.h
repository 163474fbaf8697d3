// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The RayTracer_2 concept (docs/concepts/RayTracer_2.md) and the compile-time check of the traits concept
// (docs/concepts/RayShootingTraits_2.md), with messages a user can act on.
#ifndef STAIRCAST_TRACE_RAY_TRACER_CONCEPT_H
#define STAIRCAST_TRACE_RAY_TRACER_CONCEPT_H

#include <staircast/kernel/Query_ray_2.h>
#include <staircast/kernel/Ray_hit_2.h>

#include <CGAL/enum.h>

#include <cstddef>

#include <type_traits>
#include <utility>

#define STAIRCAST_TRAITS_CONCEPT_MESSAGE                                                                     \
  "staircast: the Traits parameter must model RayShootingTraits_2 (FT, Side_of_ray_2, Prepared_ray, "         \
  "Compare_ray_parameter_2, Construct_hit_2 and their *_2_object() accessors). "                              \
  "Use staircast::Ray_shooting_traits_2<YourCGALKernel>."

namespace staircast {
namespace internal {

template <class T, class = void>
struct is_ray_shooting_traits : std::false_type {};

template <class T>
struct is_ray_shooting_traits<
    T, std::void_t<typename T::FT, typename T::Side_of_ray_2, typename T::Compare_ray_parameter_2,
                   typename T::Construct_hit_2, typename T::Prepared_ray, typename T::Side_of_prepared_ray_2,
                   typename T::Count_negative_sides_2, decltype(std::declval<const T&>().side_of_ray_2_object()),
                   decltype(std::declval<const T&>().side_of_prepared_ray_2_object()),
                   decltype(std::declval<const T&>().count_negative_sides_2_object()),
                   decltype(std::declval<const T&>().compare_ray_parameter_2_object()),
                   decltype(std::declval<const T&>().construct_hit_2_object())>> : std::true_type {};

// The skip functor of a query that skips nothing: skip(i) names rectangle i as one to ignore.
struct No_skip {
  constexpr bool operator()(std::size_t) const { return false; }
};

// Is the entry e reached at a parameter t <= t_max?
template <class Query, class Compare_t, class Entry, class FT>
bool entry_not_after(const Query& q, const Compare_t& compare_t, const Entry& e, const FT& t_max)
{
  const auto& r = q.ray();
  const CGAL::Comparison_result c =
      e.vertical ? compare_t(*e.coordinate, r.ox, r.dx, r.dx_lo, t_max) : compare_t(*e.coordinate, r.oy, r.dy, r.dy_lo, t_max);
  return c != CGAL::LARGER;
}

}  // namespace internal
}  // namespace staircast

#endif
