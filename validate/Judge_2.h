// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// judge(): another tracer's first hits decided exactly against the contract (docs/judge.md). The oracle is
// TR2 under exact rationals (Simple_cartesian<Exact_rational>), in mode closed; the parameter at which a
// ray reaches a named rectangle is computed in rationals on the double input. Nothing here trusts the
// tracer under judgement or any rounded arithmetic.
#ifndef STAIRCAST_VALIDATE_JUDGE_2_H
#define STAIRCAST_VALIDATE_JUDGE_2_H

#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/Scene_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/trace/Brute_force_tracer_2.h>

#include <CGAL/Exact_rational.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace staircast {

// What the other tracer says of one ray: the rectangle it hits first (none: no hit), and optionally its t.
struct Claimed_hit {
  static constexpr std::size_t none = static_cast<std::size_t>(-1);
  std::size_t rect = none;
  std::optional<double> t;
};

enum class Verdict {
  right,            // the rectangle of the contract (and t within the tolerance, when given)
  other_at_same_t,  // another rectangle met exactly at the first-hit parameter: right under Tie_rule::any
  wrong_rect,       // a rectangle the ray meets later, or never
  missed,           // no hit claimed; there is one
  phantom,          // a hit claimed; there is none
  t_off             // the right rectangle (or a tied one) at a t off by more than the tolerance
};
inline const char* to_string(Verdict v)
{
  static const char* const names[] = {"right", "other-at-same-t", "wrong-rect", "missed", "phantom", "t-off"};
  return names[static_cast<int>(v)];
}
constexpr std::array<Verdict, 6> all_verdicts()
{
  return {Verdict::right, Verdict::other_at_same_t, Verdict::wrong_rect, Verdict::missed, Verdict::phantom, Verdict::t_off};
}

// any: a tied rectangle is right (the contract's least index is one choice among equals); least: only the
// contract's least index is.
enum class Tie_rule { any, least };

struct Judge_options {
  Tie_rule ties = Tie_rule::any;
  double t_tolerance = 1e-9;  // relative to the exact t (absolute when the exact t is 0)
};

struct Judged_ray {
  Verdict verdict = Verdict::right;
  std::size_t their_rect = Claimed_hit::none;
  std::size_t rect = Claimed_hit::none;            // the contract's rectangle, none when the ray hits nothing
  std::optional<CGAL::Exact_rational> t_exact;      // the contract's first-hit parameter, when there is a hit
  bool origin_on_rectangle = false;                 // the origin lies on or in a rectangle (t_exact = 0)
  bool counts_as_right(Tie_rule ties) const
  {
    return verdict == Verdict::right || (verdict == Verdict::other_at_same_t && ties == Tie_rule::any);
  }
};

struct Judge_summary {
  std::size_t rays = 0;
  std::array<std::size_t, 6> by_verdict{};           // indexed by Verdict
  std::array<std::size_t, 6> origin_on_rectangle{};  // of those, the rays whose origin is on or in a rectangle
  std::size_t wrong = 0;                             // rays not counted right under the options' tie rule
  std::size_t wrong_origin_on_rectangle = 0;
};

namespace internal {

// The least t >= 0 with origin + t d in the closed rectangle, exactly; none when there is no such t.
inline std::optional<CGAL::Exact_rational> exact_entry(const Rectangle_2<double>& r, const Query_ray_2<double>& ray)
{
  using Q = CGAL::Exact_rational;
  std::optional<Q> enter, leave;  // unset: unbounded
  const auto clip = [&](double lo, double hi, double o, double d, double d_lo) {
    const Q dq = Q(d) + Q(d_lo);
    if (CGAL::is_zero(dq)) return o >= lo && o <= hi;
    Q a = (Q(lo) - Q(o)) / dq, b = (Q(hi) - Q(o)) / dq;
    if (b < a) std::swap(a, b);
    if (!enter || *enter < a) enter = a;
    if (!leave || b < *leave) leave = b;
    return true;
  };
  if (!clip(r.xmin, r.xmax, ray.ox, ray.dx, ray.dx_lo) || !clip(r.ymin, r.ymax, ray.oy, ray.dy, ray.dy_lo)) return std::nullopt;
  const Q t = enter && Q(0) < *enter ? *enter : Q(0);
  if (leave && *leave < t) return std::nullopt;
  return t;
}

}  // namespace internal

// One ray: the claim against the contract's answer (oracle_rect none: the ray hits nothing).
inline Judged_ray judge_ray(const Scene_2<double>& scene, const Query_ray_2<double>& ray, const Claimed_hit& claim, std::size_t oracle_rect,
                            const Judge_options& options = Judge_options())
{
  using Q = CGAL::Exact_rational;
  Judged_ray j;
  j.their_rect = claim.rect;
  j.rect = oracle_rect;
  if (oracle_rect == Claimed_hit::none) {
    j.verdict = claim.rect == Claimed_hit::none ? Verdict::right : Verdict::phantom;
    return j;
  }
  j.t_exact = internal::exact_entry(scene.rectangle(oracle_rect), ray);
  if (!j.t_exact) throw std::logic_error("judge: the contract's rectangle is not on the ray");
  j.origin_on_rectangle = CGAL::is_zero(*j.t_exact);
  if (claim.rect == Claimed_hit::none) {
    j.verdict = Verdict::missed;
    return j;
  }
  if (claim.rect != oracle_rect) {
    const std::optional<Q> t = internal::exact_entry(scene.rectangle(claim.rect), ray);
    if (!t || *t != *j.t_exact) {
      j.verdict = Verdict::wrong_rect;
      return j;
    }
    j.verdict = Verdict::other_at_same_t;
  }
  if (claim.t) {
    // Allowed: the relative tolerance, and at least one unit in the last place of the double nearest the
    // exact t (a double cannot come closer; below the normal range that unit is large relative to t).
    const double nearest = CGAL::to_double(*j.t_exact);
    const Q ulp = Q(std::nextafter(std::fabs(nearest), std::numeric_limits<double>::infinity())) - Q(std::fabs(nearest));
    const Q error = CGAL::abs(Q(*claim.t) - *j.t_exact);
    Q allowed = Q(options.t_tolerance) * (j.origin_on_rectangle ? Q(1) : CGAL::abs(*j.t_exact));
    if (allowed < ulp) allowed = ulp;
    if (!std::isfinite(*claim.t) || allowed < error) j.verdict = Verdict::t_off;
  }
  return j;
}

// Every ray: the contract's answers computed by the exact oracle (TR2, mode closed), then judge_ray.
// Precondition: claims.size() == rays.size(), every claimed rectangle < scene.size() or none.
inline std::vector<Judged_ray> judge(const Scene_2<double>& scene, const std::vector<Query_ray_2<double>>& rays,
                                     const std::vector<Claimed_hit>& claims, const Judge_options& options = Judge_options())
{
  if (claims.size() != rays.size()) throw std::invalid_argument("judge: one claim per ray is needed");
  using Exact = Ray_shooting_traits_2<Kernel_exact>;
  using Q = CGAL::Exact_rational;
  const Brute_force_tracer_2<Exact> oracle(convert_scene<Q>(scene));
  std::vector<Judged_ray> out;
  out.reserve(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (claims[i].rect != Claimed_hit::none && claims[i].rect >= scene.size())
      throw std::invalid_argument("judge: ray " + std::to_string(i) + " names rectangle " + std::to_string(claims[i].rect) +
                                  " of a scene of " + std::to_string(scene.size()));
    const Query_ray_2<double>& r = rays[i];
    Query_ray_2<Q> exact(Q(r.ox), Q(r.oy), Q(r.dx) + Q(r.dx_lo), Q(r.dy) + Q(r.dy_lo));
    const Ray_hit_2<Q> h = oracle.first_hit(exact, Origin_mode::closed);
    out.push_back(judge_ray(scene, r, claims[i], h.is_hit() ? h.rectangle() : Claimed_hit::none, options));
  }
  return out;
}

inline Judge_summary summarize(const std::vector<Judged_ray>& judged, const Judge_options& options = Judge_options())
{
  Judge_summary s;
  s.rays = judged.size();
  for (const Judged_ray& j : judged) {
    const auto v = static_cast<std::size_t>(j.verdict);
    ++s.by_verdict[v];
    if (j.origin_on_rectangle) ++s.origin_on_rectangle[v];
    if (!j.counts_as_right(options.ties)) {
      ++s.wrong;
      if (j.origin_on_rectangle) ++s.wrong_origin_on_rectangle;
    }
  }
  return s;
}

}  // namespace staircast

#endif
