// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Query_ray_2<FT>: a ray o + t*d, t >= 0, kept as its four input numbers. Not CGAL's Ray_2: that class
// stores a second point o + d, which under Epick is a rounded construction; and reading coordinates back
// from an Epeck point creates lazy nodes on every access. Precondition of every query: d != 0.
#ifndef STAIRCAST_KERNEL_QUERY_RAY_2_H
#define STAIRCAST_KERNEL_QUERY_RAY_2_H

#include <CGAL/number_type_basic.h>
#include <CGAL/number_utils.h>

namespace staircast {

template <class FT_>
struct Query_ray_2 {
  using FT = FT_;
  FT ox, oy;  // origin
  FT dx, dy;  // direction, not normalised: t is measured in units of |d|

  Query_ray_2() = default;
  Query_ray_2(const FT& ox_, const FT& oy_, const FT& dx_, const FT& dy_) : ox(ox_), oy(oy_), dx(dx_), dy(dy_) {}

  bool has_zero_direction() const { return CGAL::is_zero(dx) && CGAL::is_zero(dy); }
};

}  // namespace staircast

#endif
