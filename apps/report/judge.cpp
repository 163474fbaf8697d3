// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "judge.h"

#include <CGAL/Exact_rational.h>

#include <optional>
#include <stdexcept>

namespace staircast_app {

namespace {

using Q = CGAL::Exact_rational;

// The least t >= 0 with origin + t d in the closed rectangle, exactly; none when there is no such t.
std::optional<Q> exact_entry(const staircast::Rectangle_2<double>& r, const staircast::Query_ray_2<double>& ray)
{
  std::optional<Q> enter, leave;  // unset: unbounded
  const auto clip = [&](double lo, double hi, double o, double d) {
    if (d == 0) return o >= lo && o <= hi;
    Q a = (Q(lo) - Q(o)) / Q(d), b = (Q(hi) - Q(o)) / Q(d);
    if (b < a) std::swap(a, b);
    if (!enter || *enter < a) enter = a;
    if (!leave || b < *leave) leave = b;
    return true;
  };
  if (!clip(r.xmin, r.xmax, ray.ox, ray.dx) || !clip(r.ymin, r.ymax, ray.oy, ray.dy)) return std::nullopt;
  Q t = enter && Q(0) < *enter ? *enter : Q(0);
  if (leave && *leave < t) return std::nullopt;
  return t;
}

}  // namespace

Judgement judge_strict(const std::vector<Answer>& answers, const std::vector<Answer>& oracle, const std::vector<double>& oracle_t)
{
  Judgement j;
  j.rays = answers.size();
  for (std::size_t i = 0; i < answers.size(); ++i) {
    if (answers[i] == oracle.at(i)) continue;
    ++j.wrong;
    if (oracle[i].kind == staircast::Hit_kind::hit && oracle_t.at(i) == 0) ++j.wrong_origin_in_rectangle;
  }
  return j;
}

Judgement judge_first_rectangle(const staircast::Scene_2<double>& scene, const std::vector<staircast::Query_ray_2<double>>& rays,
                                const std::vector<Answer>& answers, const std::vector<Answer>& oracle)
{
  Judgement j;
  j.rays = answers.size();
  for (std::size_t i = 0; i < answers.size(); ++i) {
    const Answer& a = answers[i];
    const Answer& o = oracle.at(i);
    const bool a_hit = a.kind == staircast::Hit_kind::hit, o_hit = o.kind == staircast::Hit_kind::hit;
    if (!a_hit && !o_hit) continue;
    bool right = a_hit && o_hit && a.rect == o.rect;
    std::optional<Q> t_oracle;
    if (o_hit) {
      t_oracle = exact_entry(scene.rectangle(o.rect), rays[i]);
      if (!t_oracle) throw std::logic_error("judge: the oracle's rectangle is not on the ray");
    }
    if (!right && a_hit && o_hit) {
      const std::optional<Q> t = exact_entry(scene.rectangle(a.rect), rays[i]);
      right = t && *t == *t_oracle;
    }
    if (right) continue;
    ++j.wrong;
    if (t_oracle && CGAL::is_zero(*t_oracle)) ++j.wrong_origin_in_rectangle;
  }
  return j;
}

}  // namespace staircast_app
