// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Query_ray_2<FT>: a ray o + t*d, t >= 0, kept as its input numbers. Not CGAL's Ray_2: reading coordinates
// back from an Epeck point creates lazy nodes on every access, and a direction made from two points under
// Epick would be rounded. A ray through two double points keeps its direction exactly as the rounded
// difference plus its rounding error (dx_lo, dy_lo): through(). Precondition of every query: d != 0.
// The residual is read by the traits of the kernels whose numbers can be doubles (Epick, Epeck).
#ifndef STAIRCAST_KERNEL_QUERY_RAY_2_H
#define STAIRCAST_KERNEL_QUERY_RAY_2_H

#include <staircast/kernel/internal/number_traits.h>

#include <CGAL/number_type_basic.h>
#include <CGAL/number_utils.h>

#include <cmath>

#include <type_traits>

namespace staircast {

template <class FT_>
struct Query_ray_2 {
  using FT = FT_;
  FT ox, oy;  // origin
  FT dx, dy;  // direction, not normalised: t is measured in units of |d|
  // The direction is exactly (dx + dx_lo, dy + dy_lo). Non-zero only for a ray made by through() from
  // doubles whose difference is not a double: then dx is the rounded difference, |dx_lo| at most half an
  // ulp of it, so the signs and zeros of the direction are those of dx and dy.
  double dx_lo = 0, dy_lo = 0;

  Query_ray_2() = default;
  Query_ray_2(const FT& ox_, const FT& oy_, const FT& dx_, const FT& dy_) : ox(ox_), oy(oy_), dx(dx_), dy(dy_) {}

  // The ray from (ox, oy) through (qx, qy), its direction exactly q - o: in FT, unless the four numbers
  // are doubles (FT = double, or lazy numbers made from doubles), which give a double direction and its
  // residual (a lazy difference of doubles would send every side test to exact arithmetic).
  static Query_ray_2 through(const FT& ox, const FT& oy, const FT& qx, const FT& qy)
  {
    double o_x, o_y, q_x, q_y;
    if (as_double(ox, o_x) && as_double(oy, o_y) && as_double(qx, q_x) && as_double(qy, q_y)) {
      const double hx = q_x - o_x, hy = q_y - o_y;
      if (std::isfinite(hx) && std::isfinite(hy)) {
        Query_ray_2 r(ox, oy, FT(hx), FT(hy));
        r.dx_lo = difference_error(q_x, o_x, hx);
        r.dy_lo = difference_error(q_y, o_y, hy);
        return r;
      }
    }
    return Query_ray_2(ox, oy, qx - ox, qy - oy);
  }

  bool has_zero_direction() const { return CGAL::sign(dx) == CGAL::ZERO && CGAL::sign(dy) == CGAL::ZERO; }
  bool has_residual() const { return dx_lo != 0 || dy_lo != 0; }

 private:
  // Whether x is exactly a double, and which.
  static bool as_double(const FT& x, double& value)
  {
    if constexpr (std::is_same<FT, double>::value) {
      value = x;
      return true;
    } else if constexpr (internal::Is_lazy_exact_nt<FT>::value) {
      const std::pair<double, double> iv = CGAL::to_interval(x);
      value = iv.first;
      return iv.first == iv.second;
    } else {
      (void)x;
      (void)value;
      return false;
    }
  }
  // Knuth's TwoSum: a - b == s + error exactly for s = fl(a - b) finite.
  static double difference_error(double a, double b, double s)
  {
    const double minus_b = -b;
    const double b_virtual = s - a;
    const double a_virtual = s - b_virtual;
    return (a - a_virtual) + (minus_b - b_virtual);
  }
};

}  // namespace staircast

#endif
