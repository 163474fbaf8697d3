// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The machinery of Ray_shooting_2 (docs/manual.md): CGAL objects to staircast's value types and back, the
// segment's end, and batches in chunks on threads.
#ifndef STAIRCAST_FACADE_INTERNAL_RAY_SHOOTING_QUERIES_H
#define STAIRCAST_FACADE_INTERNAL_RAY_SHOOTING_QUERIES_H

#include <staircast/kernel/Query_ray_2.h>
#include <staircast/kernel/Ray_hit_2.h>
#include <staircast/kernel/Scene_2.h>
#include <staircast/kernel/internal/Parallel_chunks.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace staircast {
namespace internal {

template <class FT>
bool is_finite_number(const FT& x)
{
  if constexpr (std::is_floating_point<FT>::value) return std::isfinite(x);
  else return true;  // exact and lazy numbers are finite by construction
}

[[noreturn]] inline void throw_bad_rectangle(std::size_t position, const char* what)
{
  throw std::invalid_argument("staircast::Ray_shooting_2: the rectangle at position " + std::to_string(position) + " of the range " + what);
}

// A closed rectangle from a kernel's Iso_rectangle_2 (always min <= max) or from a Bbox_2 (checked).
template <class FT, class Iso_rectangle_2, std::enable_if_t<!std::is_same<Iso_rectangle_2, CGAL::Bbox_2>::value, int> = 0>
Rectangle_2<FT> rectangle_of(const Iso_rectangle_2& r, std::size_t position)
{
  Rectangle_2<FT> out{r.xmin(), r.ymin(), r.xmax(), r.ymax()};
  if (!is_finite_number(out.xmin) || !is_finite_number(out.ymin) || !is_finite_number(out.xmax) || !is_finite_number(out.ymax))
    throw_bad_rectangle(position, "has a coordinate that is not finite");
  return out;
}
template <class FT>
Rectangle_2<FT> rectangle_of(const CGAL::Bbox_2& b, std::size_t position)
{
  if (!std::isfinite(b.xmin()) || !std::isfinite(b.ymin()) || !std::isfinite(b.xmax()) || !std::isfinite(b.ymax()))
    throw_bad_rectangle(position, "has a coordinate that is not finite (an empty CGAL::Bbox_2?)");
  if (b.xmax() < b.xmin() || b.ymax() < b.ymin()) throw_bad_rectangle(position, "has xmin > xmax or ymin > ymax");
  return Rectangle_2<FT>{FT(b.xmin()), FT(b.ymin()), FT(b.xmax()), FT(b.ymax())};
}

// The query of the ray from p through q, its direction exactly q - p. std::invalid_argument when p == q.
template <class FT, class Point_2>
Query_ray_2<FT> query_through(const Point_2& p, const Point_2& q, const char* what)
{
  Query_ray_2<FT> r = Query_ray_2<FT>::through(p.x(), p.y(), q.x(), q.y());
  if (r.has_zero_direction()) throw std::invalid_argument(std::string("staircast::Ray_shooting_2: a degenerate ") + what);
  return r;
}

// Does the segment from the ray's origin to `end` (= origin + d) reach the hit h of that ray (t <= 1)? The
// ray meets the closed rectangle first where it has entered both slabs, at the larger of the two entering
// parameters; each is at most 1 exactly when the slab's near side is not beyond the end. Coordinate
// comparisons only, so exact in every kernel, whatever corner or side the hit is on.
template <class FT, class Point_2>
bool segment_reaches(const Ray_hit_2<FT>& h, const Scene_2<FT>& scene, const Query_ray_2<FT>& ray, const Point_2& end)
{
  if (!h.is_hit()) return false;
  if (h.feature() == Hit_feature::inside) return true;  // t = 0
  const Rectangle_2<FT>& r = scene.rectangle(h.rectangle());
  const CGAL::Sign sx = CGAL::sign(ray.dx), sy = CGAL::sign(ray.dy);
  const bool x_reached = sx == CGAL::ZERO || (sx == CGAL::POSITIVE ? !(end.x() < r.xmin) : !(r.xmax < end.x()));
  const bool y_reached = sy == CGAL::ZERO || (sy == CGAL::POSITIVE ? !(end.y() < r.ymin) : !(r.ymax < end.y()));
  return x_reached && y_reached;
}

// Whether a tracer traces batches itself (RayTracer_2's optional trace_batch), and whether into a vector
// the caller keeps.
template <class Tracer, class = void>
struct has_trace_batch : std::false_type {};
template <class Tracer>
struct has_trace_batch<Tracer, std::void_t<decltype(std::declval<const Tracer&>().trace_batch(
                                   std::declval<const std::vector<typename Tracer::Ray>&>(), Origin_mode::closed, 1u))>>
    : std::true_type {};
template <class Tracer, class = void>
struct has_trace_batch_into : std::false_type {};
template <class Tracer>
struct has_trace_batch_into<Tracer, std::void_t<decltype(std::declval<const Tracer&>().trace_batch(
                                        std::declval<const std::vector<typename Tracer::Ray>&>(),
                                        std::declval<std::vector<typename Tracer::Hit>&>(), Origin_mode::closed, 1u))>>
    : std::true_type {};

}  // namespace internal
}  // namespace staircast

#endif
