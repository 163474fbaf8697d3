// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Query_ray_2<FT>: a ray o + t*d, t >= 0, kept as its input numbers. Not CGAL's Ray_2: reading coordinates
// back from an Epeck point creates lazy nodes on every access, and a direction made from two points under
// Epick would be rounded. A ray through two double points keeps its direction exactly as the rounded
// difference plus its rounding error (dx_lo, dy_lo): through(). Precondition of every query: d != 0.
#ifndef STAIRCAST_KERNEL_QUERY_RAY_2_H
#define STAIRCAST_KERNEL_QUERY_RAY_2_H

#include <CGAL/number_type_basic.h>
#include <CGAL/number_utils.h>

#include <type_traits>

namespace staircast {

template <class FT_>
struct Query_ray_2 {
  using FT = FT_;
  FT ox, oy;  // origin
  FT dx, dy;  // direction, not normalised: t is measured in units of |d|
  // With FT = double, the direction is exactly (dx + dx_lo, dy + dy_lo); |dx_lo| is at most half an ulp of
  // dx, so the signs and zeros of the direction are those of dx and dy. Zero for every ray given by its
  // direction, and for every other FT (the difference is formed exactly in FT).
  double dx_lo = 0, dy_lo = 0;

  Query_ray_2() = default;
  Query_ray_2(const FT& ox_, const FT& oy_, const FT& dx_, const FT& dy_) : ox(ox_), oy(oy_), dx(dx_), dy(dy_) {}

  // The ray from (ox, oy) through (qx, qy), its direction exactly q - o.
  static Query_ray_2 through(const FT& ox, const FT& oy, const FT& qx, const FT& qy)
  {
    Query_ray_2 r(ox, oy, qx - ox, qy - oy);
    if constexpr (std::is_same<FT, double>::value) {
      r.dx_lo = difference_error(qx, ox, r.dx);
      r.dy_lo = difference_error(qy, oy, r.dy);
    }
    return r;
  }

  bool has_zero_direction() const { return CGAL::is_zero(dx) && CGAL::is_zero(dy); }
  bool has_residual() const { return dx_lo != 0 || dy_lo != 0; }

 private:
  // Knuth's TwoSum: a - b == s + error exactly when s = fl(a - b) is finite. An overflowing difference
  // keeps no residual (the predicates' exact fallback then sees an infinite direction, as before).
  static double difference_error(double a, double b, double s)
  {
    if (!(s - s == 0)) return 0;  // infinite or NaN
    const double minus_b = -b;
    const double b_virtual = s - a;
    const double a_virtual = s - b_virtual;
    return (a - a_virtual) + (minus_b - b_virtual);
  }
};

}  // namespace staircast

#endif
