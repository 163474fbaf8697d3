// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// What the comparison peers (apps/peers/) answer: the first rectangle a ray reaches and its parameter, in
// floating point. The peers are what a practitioner would write or download instead of staircast; they are
// measured against the exact oracle in `staircast report`, never trusted.
#ifndef STAIRCAST_APPS_PEERS_PEER_HIT_H
#define STAIRCAST_APPS_PEERS_PEER_HIT_H

#include <staircast/kernel/Query_ray_2.h>
#include <staircast/kernel/Scene_2.h>

#include <cstddef>
#include <cstdint>
#include <limits>

namespace staircast_peers {

struct Peer_hit {
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  std::size_t rect = none;  // none: the ray leaves the box (or misses it) without reaching a rectangle
  double t = std::numeric_limits<double>::infinity();
  bool is_hit() const { return rect != none; }
};

// The parameter interval [enter, leave] of a ray inside a closed axis-parallel box, in double arithmetic
// (the slab method). An axis-parallel ray is inside a slab for all t or for none: tested without dividing,
// because 0 * inf would be NaN.
struct Slab_interval {
  double enter, leave;
  bool empty() const { return !(enter <= leave); }
};

inline Slab_interval slab_interval(const staircast::Rectangle_2<double>& r, const staircast::Query_ray_2<double>& ray,
                                   double inv_dx, double inv_dy)
{
  constexpr double inf = std::numeric_limits<double>::infinity();
  double enter = -inf, leave = inf;
  if (ray.dx == 0) {
    if (ray.ox < r.xmin || ray.ox > r.xmax) return {inf, -inf};
  } else {
    const double a = (r.xmin - ray.ox) * inv_dx, b = (r.xmax - ray.ox) * inv_dx;
    enter = a < b ? a : b;
    leave = a < b ? b : a;
  }
  if (ray.dy == 0) {
    if (ray.oy < r.ymin || ray.oy > r.ymax) return {inf, -inf};
  } else {
    const double a = (r.ymin - ray.oy) * inv_dy, b = (r.ymax - ray.oy) * inv_dy;
    enter = enter > (a < b ? a : b) ? enter : (a < b ? a : b);
    leave = leave < (a < b ? b : a) ? leave : (a < b ? b : a);
  }
  return {enter, leave};
}

// The first parameter t >= 0 at which the ray is in the closed box, or infinity.
inline double slab_entry(const staircast::Rectangle_2<double>& r, const staircast::Query_ray_2<double>& ray,
                         double inv_dx, double inv_dy)
{
  const Slab_interval s = slab_interval(r, ray, inv_dx, inv_dy);
  const double enter = s.enter > 0 ? s.enter : 0;
  return enter <= s.leave ? enter : std::numeric_limits<double>::infinity();
}

}  // namespace staircast_peers

#endif
