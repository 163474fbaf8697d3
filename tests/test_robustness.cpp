// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The robustness suite's named cases (validate/robustness.h): the exact-predicate kernels give the exact
// oracle's answer on every ray, with exact t scaling under exact transforms and monotone answers under ulp
// turns; every kernel, double included, gives finite numbers inside the box. How often double is wrong is
// measured by `staircast robustness`, not asserted.
#include <staircast/validate/robustness.h>

#include <CGAL/Cartesian.h>
#include <CGAL/Exact_rational.h>

#include <catch2/catch.hpp>

using namespace staircast;

namespace {

template <class K>
void check_exact_kernel(const Robustness_case& c, const Robustness_oracle& o)
{
  INFO(c.name << " under " << Kernel_name<K>::value);
  const Robustness_outcome r = run_robustness_case<K>(c, o);
  CHECK(r.rays > 0);
  CHECK(r.wrong == 0);
  CHECK(r.non_finite == 0);
  CHECK(r.outside_box == 0);
  CHECK(r.t_not_scaled == 0);
  CHECK(r.non_monotone == 0);
}

void check_case(const std::string& name)
{
  for (const Robustness_case& c : robustness_cases()) {
    if (c.name != name) continue;
    const Robustness_oracle o = robustness_oracle(c);
    // The transforms are exact, so the oracle itself must be invariant (a check of the oracle and the data).
    if (c.compare_with_reference)
      for (std::size_t g = 1; g < c.groups.size(); ++g)
        for (std::size_t i = 0; i < o.answers[g].size(); ++i) REQUIRE(c.groups[g].to_reference(o.answers[g][i]) == o.answers[0][i]);
    check_exact_kernel<Kernel_epick>(c, o);
    check_exact_kernel<Kernel_epeck>(c, o);
    check_exact_kernel<Kernel_exact>(c, o);
    const Robustness_outcome d = run_robustness_case<Kernel_double>(c, o);
    INFO(name << " under double: " << d.wrong << " wrong of " << d.rays);
    CHECK(d.non_finite == 0);
    CHECK(d.outside_box == 0);
    return;
  }
  FAIL("no robustness case " << name);
}

}  // namespace

TEST_CASE("robustness: ulp grid of origins aimed at a shared corner", "[robustness][ulp_grid]") { check_case("ulp_grid"); }
TEST_CASE("robustness: a direction turned by single ulps through a corner", "[robustness][ulp_turn]") { check_case("ulp_turn"); }
TEST_CASE("robustness: rays along side lines and one ulp off", "[robustness][side_lines]") { check_case("side_lines"); }
TEST_CASE("robustness: invariance under exact transforms", "[robustness][exact_transforms]") { check_case("exact_transforms"); }
TEST_CASE("robustness: extreme magnitudes and subnormals", "[robustness][extreme_magnitudes]") { check_case("extreme_magnitudes"); }

// The suite as a user with a kernel of their own runs it: here CGAL::Cartesian over exact rationals, a kernel
// no other test instantiates (reference-counted points, unlike Simple_cartesian).
TEST_CASE("robustness: the whole suite under a user's kernel", "[robustness][suite]")
{
  const auto outcomes = run_robustness_suite<CGAL::Cartesian<CGAL::Exact_rational>>();
  CHECK(outcomes.size() == robustness_cases().size());
  for (const auto& [name, r] : outcomes) {
    INFO(name << ": " << r.wrong << " wrong of " << r.rays);
    CHECK(r.wrong == 0);
  }
  CHECK(robustness_suite_passed(outcomes));
}
