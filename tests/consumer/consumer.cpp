// Built against an installed staircast: the headers come from <prefix>/include/staircast/.
#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/trace/Brute_force_tracer_2.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <iostream>

int main()
{
  using Traits = staircast::Ray_shooting_traits_2<CGAL::Exact_predicates_inexact_constructions_kernel>;
  staircast::Scene_2<double> scene({{1, 0, 2, 1}, {0, 0, 1, 1}});
  const staircast::Brute_force_tracer_2<Traits> tracer(scene);
  // Through the shared corner (1, 1): both rectangles are met at t = 1; the least index wins.
  const auto hit = tracer.first_hit({0, 3, 1, -2});
  const bool ok = hit.is_hit() && hit.rectangle() == 0 && hit.feature() == staircast::Hit_feature::corner && hit.t() == 1;
  std::cout << (ok ? "consumer: ok" : "consumer: WRONG ANSWER") << '\n';
  return ok ? 0 : 1;
}
