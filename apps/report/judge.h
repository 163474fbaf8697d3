// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Wrong answers against the oracle, two ways.
//  - strict: kind, feature and rectangle all equal to the oracle's (staircast's own methods, which follow
//    the contract's tie rules, docs/contract.md);
//  - first rectangle: for methods that name only a rectangle (the peers). Right when the method names a
//    rectangle that the ray reaches exactly at the oracle's first-hit parameter (any one of tied
//    rectangles), or names none when the oracle's ray leaves the box. Decided in exact rational arithmetic
//    on the double input, independently of every tracer.
#ifndef STAIRCAST_APPS_REPORT_JUDGE_H
#define STAIRCAST_APPS_REPORT_JUDGE_H

#include "../commands.h"

#include <vector>

namespace staircast_app {

struct Judgement {
  std::size_t rays = 0;
  std::size_t wrong = 0;
  std::size_t wrong_origin_in_rectangle = 0;  // of `wrong`: the oracle's answer is t = 0 (origin on or in a rectangle)
};

// oracle_t: the oracle's t per ray (0 exactly when the origin is on or in a rectangle).
Judgement judge_strict(const std::vector<Answer>& answers, const std::vector<Answer>& oracle, const std::vector<double>& oracle_t);
Judgement judge_first_rectangle(const staircast::Scene_2<double>& scene, const std::vector<staircast::Query_ray_2<double>>& rays,
                                const std::vector<Answer>& answers, const std::vector<Answer>& oracle);

}  // namespace staircast_app

#endif
