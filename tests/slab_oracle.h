// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// An oracle for tests that shares no code with the tracers: the contract computed literally, in exact
// rationals, by clipping the ray against each rectangle's slabs (t intervals with exact division), taking the
// least (t, index), and naming the feature from the exact hit point. Slow and obvious on purpose.
#ifndef STAIRCAST_TESTS_SLAB_ORACLE_H
#define STAIRCAST_TESTS_SLAB_ORACLE_H

#include <staircast/kernel/Query_ray_2.h>
#include <staircast/kernel/number_conversions.h>
#include <staircast/kernel/Ray_hit_2.h>
#include <staircast/kernel/Scene_2.h>

#include <CGAL/Exact_rational.h>

#include <algorithm>
#include <optional>

namespace staircast_test {

using Q = CGAL::Exact_rational;

struct Oracle_answer {
  staircast::Hit_kind kind = staircast::Hit_kind::miss;
  staircast::Hit_feature feature = staircast::Hit_feature::miss;
  std::size_t rect = staircast::Ray_hit_2<double>::no_rectangle;
  Q t, x, y;
};

struct Q_interval {
  Q lo, hi;
  bool empty = false;
};

// The parameters t (any sign) with o + t*d inside [lo, hi] along one axis.
inline Q_interval slab(const Q& o, const Q& d, const Q& lo, const Q& hi)
{
  Q_interval r;
  if (d == 0) {
    r.empty = o < lo || hi < o;
    r.lo = Q(-1);  // unbounded: represented by the other slab's finite bounds below
    r.hi = Q(-1);
    return r;
  }
  Q a = (lo - o) / d, b = (hi - o) / d;
  if (b < a) std::swap(a, b);
  r.lo = a;
  r.hi = b;
  return r;
}

// [t_in, t_out] of the ray o + t d, t >= 0, inside the closed rectangle; nullopt if empty.
inline std::optional<std::pair<Q, Q>> clip(const Q& ox, const Q& oy, const Q& dx, const Q& dy, const Q& x0, const Q& y0,
                                           const Q& x1, const Q& y1)
{
  const Q_interval sx = slab(ox, dx, x0, x1), sy = slab(oy, dy, y0, y1);
  if (sx.empty || sy.empty) return std::nullopt;
  Q t_in(0);
  std::optional<Q> t_out;
  if (dx != 0) {
    t_in = std::max(t_in, sx.lo);
    t_out = sx.hi;
  }
  if (dy != 0) {
    t_in = std::max(t_in, sy.lo);
    t_out = t_out ? std::min(*t_out, sy.hi) : sy.hi;
  }
  if (!t_out || *t_out < t_in) return std::nullopt;
  return std::make_pair(t_in, *t_out);
}

template <class FT>
Oracle_answer slab_oracle(const staircast::Scene_2<FT>& scene, const staircast::Query_ray_2<FT>& ray,
                          staircast::Origin_mode mode)
{
  const auto q = [](const FT& v) { return Q(staircast::internal::exact_value(v)); };
  const Q ox = q(ray.ox), oy = q(ray.oy), dx = q(ray.dx), dy = q(ray.dy);
  Oracle_answer best;
  bool found = false;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const auto& r = scene.rectangle(i);
    const Q x0 = q(r.xmin), y0 = q(r.ymin), x1 = q(r.xmax), y1 = q(r.ymax);
    const bool contains = !(ox < x0) && !(x1 < ox) && !(oy < y0) && !(y1 < oy);
    if (contains && mode == staircast::Origin_mode::exclude_origin) continue;
    const auto c = clip(ox, oy, dx, dy, x0, y0, x1, y1);
    if (!c) continue;
    if (found && !(c->first < best.t)) continue;  // strict: the least index wins ties
    found = true;
    best.kind = staircast::Hit_kind::hit;
    best.rect = i;
    best.t = c->first;
    best.x = ox + best.t * dx;
    best.y = oy + best.t * dy;
    using F = staircast::Hit_feature;
    const bool at_x0 = best.x == x0, at_x1 = best.x == x1, at_y0 = best.y == y0, at_y1 = best.y == y1;
    if (contains) best.feature = F::inside;
    else if ((at_x0 || at_x1) && (at_y0 || at_y1)) best.feature = F::corner;
    else if (at_x0 && dx > 0) best.feature = F::left;
    else if (at_x1 && dx < 0) best.feature = F::right;
    else if (at_y1 && dy < 0) best.feature = F::top;
    else if (at_y0 && dy > 0) best.feature = F::bottom;
    else best.feature = F::miss;  // impossible for a correct clip: makes any comparison fail loudly
  }
  if (found) return best;
  const auto& b = scene.box();
  const auto c = clip(ox, oy, dx, dy, q(b.xmin), q(b.ymin), q(b.xmax), q(b.ymax));
  if (!c) return best;  // miss
  best.kind = staircast::Hit_kind::exit;
  best.feature = staircast::Hit_feature::exit;
  best.t = c->second;
  best.x = ox + best.t * dx;
  best.y = oy + best.t * dy;
  return best;
}

}  // namespace staircast_test

#endif
