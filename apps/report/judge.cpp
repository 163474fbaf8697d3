// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "judge.h"

#include <staircast/validate/Judge_2.h>

#include <optional>
#include <stdexcept>

namespace staircast_app {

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
  // The same judge as `staircast judge` (validate/Judge_2.h), ties allowed, no t given.
  Judgement j;
  j.rays = answers.size();
  const auto rect_of = [](const Answer& a) { return a.kind == staircast::Hit_kind::hit ? a.rect : staircast::Claimed_hit::none; };
  for (std::size_t i = 0; i < answers.size(); ++i) {
    const staircast::Judged_ray r = staircast::judge_ray(scene, rays[i], staircast::Claimed_hit{rect_of(answers[i]), std::nullopt}, rect_of(oracle.at(i)));
    if (r.counts_as_right(staircast::Tie_rule::any)) continue;
    ++j.wrong;
    if (r.origin_on_rectangle) ++j.wrong_origin_in_rectangle;
  }
  return j;
}

}  // namespace staircast_app
