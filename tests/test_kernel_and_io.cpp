// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The kernel layer against exact rational arithmetic computed here (not through the code under test), and
// the file readers against every kind of bad input.
#include "test_support.h"

#include <staircast/kernel/Quadrant_2.h>
#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/io/number_text.h>
#include <staircast/io/optical_scene_io.h>
#include <staircast/io/scene_io.h>
#include <staircast/validate/generators.h>

#include <catch2/catch.hpp>
#include <gmp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

using namespace staircast;
using Q = CGAL::Exact_rational;

namespace {

CGAL::Sign reference_side(double dx, double dy, double ox, double oy, double vx, double vy)
{
  return CGAL::sign(Q(dx) * (Q(vy) - Q(oy)) - Q(dy) * (Q(vx) - Q(ox)));
}

// Inputs that make the filter work: nearly collinear triples built by rounding, 1-ulp perturbations,
// exact ties, and every magnitude from subnormal to near overflow.
std::vector<std::array<double, 6>> adversarial_side_inputs()
{
  Random_source rng(42);
  std::vector<std::array<double, 6>> v;
  for (int k = 0; k < 20000; ++k) {
    const double ox = rng.uniform() * 2 - 1, oy = rng.uniform() * 2 - 1;
    const double dx = rng.uniform() * 2 - 1, dy = rng.uniform() * 2 - 1;
    const double s = rng.uniform() * 4;
    double vx = ox + s * dx, vy = oy + s * dy;  // on the line up to rounding
    double ox_short = 0, oy_short = 0, dx_short = 0, dy_short = 0;
    switch (k % 4) {
      case 1: vx = std::nextafter(vx, 10.0); break;
      case 2: vy = std::nextafter(vy, -10.0); break;
      case 3: {  // an exact tie away from the origin: short mantissas, a power-of-two step (no rounding)
        const double step = std::ldexp(1.0, static_cast<int>(rng.integer(-8, 8)));
        ox_short = std::ldexp(static_cast<double>(rng.integer(-4096, 4096)), -10);
        oy_short = std::ldexp(static_cast<double>(rng.integer(-4096, 4096)), -10);
        dx_short = std::ldexp(static_cast<double>(rng.integer(-4096, 4096)), -12);
        dy_short = std::ldexp(static_cast<double>(rng.integer(-4096, 4096)), -12);
        vx = ox_short + step * dx_short;
        vy = oy_short + step * dy_short;
        break;
      }
      default: break;
    }
    const double scale = std::ldexp(1.0, static_cast<int>(rng.integer(-1074, 1000)));  // 2^-1074 .. 2^1000
    const bool tie = k % 4 == 3;
    const double rx = tie ? dx_short : dx, ry = tie ? dy_short : dy, px = tie ? ox_short : ox, py = tie ? oy_short : oy;
    if (k % 3 == 0) v.push_back({rx, ry, px, py, vx, vy});
    else v.push_back({rx, ry, px * scale, py * scale, vx * scale, vy * scale});
  }
  // Overflow of the products, subnormal differences, zeros.
  v.push_back({1e300, 1e300, 0, 0, 1e300, -1e300});
  v.push_back({1e-300, 1e-300, 4.9e-324, 0, 0, 4.9e-324});
  v.push_back({0, 1, 0, 0, 0, 5});
  v.push_back({1, 0, 0, 0, 5, 0});
  v.push_back({0x1p-1074, -0x1p-1074, 0x1p-1073, 0, 0, 0x1p-1074});
  v.push_back({1.7e308, -1.7e308, -1.7e308, 1.7e308, 1.7e308, -1.7e308});
  return v;
}

}  // namespace

TEST_CASE("the filtered side predicate equals exact rational arithmetic", "[kernel]")
{
  // How hard the inputs are, by exact arithmetic alone: exact ties away from the origin, and points whose
  // determinant is not zero but below 10^-12 of its terms' size (the filter cannot decide those).
  std::size_t ties_off_origin = 0, near_ties = 0;
  for (const auto& a : adversarial_side_inputs()) {
    const CGAL::Sign want = reference_side(a[0], a[1], a[2], a[3], a[4], a[5]);
    ties_off_origin += want == CGAL::ZERO && (a[4] != a[2] || a[5] != a[3]);
    {
      const Q left = Q(a[0]) * (Q(a[5]) - Q(a[3])), right = Q(a[1]) * (Q(a[4]) - Q(a[2]));
      const Q det = left - right, size = CGAL::abs(left) + CGAL::abs(right);
      near_ties += want != CGAL::ZERO && CGAL::abs(det) * Q(1e12) < size;
    }
    INFO(a[0] << " " << a[1] << " " << a[2] << " " << a[3] << " " << a[4] << " " << a[5]);
    REQUIRE(internal::filtered_side_sign(a[0], a[1], a[2], a[3], a[4], a[5]) == want);
    const Ray_shooting_traits_2<Kernel_epick>::Side_of_ray_2 side_epick;
    REQUIRE(side_epick(Query_ray_2<double>(a[2], a[3], a[0], a[1]), a[4], a[5]) == want);
    using E = Kernel_epeck::FT;
    const Ray_shooting_traits_2<Kernel_epeck>::Side_of_ray_2 side_epeck;
    const Query_ray_2<E> lazy_ray{E(a[2]), E(a[3]), E(a[0]), E(a[1])};
    REQUIRE(side_epeck(lazy_ray, E(a[4]), E(a[5])) == want);
    const Ray_shooting_traits_2<Kernel_epeck> traits;
    REQUIRE(traits.side_of_prepared_ray_2_object()(traits.prepare_ray(lazy_ray), E(a[4]), E(a[5])) == want);
    // The static filter: the point in boxes of several sizes around it, from the point itself (where the
    // static bound is the tightest) to boxes far larger than the distance to the line (the bound is loose
    // and the semi-static filter decides) and boxes whose bound would overflow (filter switched off).
    const Ray_shooting_traits_2<Kernel_epick> epick;
    const Query_ray_2<double> ray(a[2], a[3], a[0], a[1]);
    for (double grow : {0.0, 1.0, 1e6, 1e300}) {
      const double gx = grow * (std::fabs(a[4]) + 1), gy = grow * (std::fabs(a[5]) + 1);
      const double xmin = a[4] - gx, xmax = a[4] + gx, ymin = a[5] - gy, ymax = a[5] + gy;
      if (!(std::isfinite(xmin) && std::isfinite(xmax) && std::isfinite(ymin) && std::isfinite(ymax))) continue;
      INFO("box grown by " << grow);
      REQUIRE(epick.side_of_prepared_ray_2_object()(epick.prepare_ray(ray, xmin, xmax, ymin, ymax), a[4], a[5]) == want);
      REQUIRE(traits.side_of_prepared_ray_2_object()(traits.prepare_ray(lazy_ray, E(xmin), E(xmax), E(ymin), E(ymax)), E(a[4]), E(a[5]),
                                                     a[4], a[5]) == want);
      // The numbers as callables (the tracer's records under exact kernels): never called when the
      // hints are doubles, called when they are NaN; the same sign either way.
      const E vx(a[4]), vy(a[5]);
      int calls = 0;
      const auto number_x = [&]() -> const E& { ++calls; return vx; };
      const auto number_y = [&]() -> const E& { ++calls; return vy; };
      const auto prepared = traits.prepare_ray(lazy_ray, E(xmin), E(xmax), E(ymin), E(ymax));
      REQUIRE(traits.side_of_prepared_ray_2_object()(prepared, number_x, number_y, a[4], a[5]) == want);
      CHECK(calls == 0);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      REQUIRE(traits.side_of_prepared_ray_2_object()(prepared, number_x, number_y, nan, a[5]) == want);
      CHECK(calls == 2);
    }
  }
  CHECK(ties_off_origin > 2000);
  CHECK(near_ties > 2000);
}

// Count_negative_sides_2 counts a run of points by their doubles, without the side predicate: whenever it
// answers, the count must be the exact one, and it must refuse (-1) whenever a point lies on the line (a tie
// is the symbolic rule's to break, which the doubles cannot see) or is not a double (NaN hint).
TEMPLATE_LIST_TEST_CASE("counting sides by doubles is exact or refuses", "[kernel]", Exact_predicates_kernels)
{
  using Traits = Ray_shooting_traits_2<TestType>;
  using FT = typename Traits::FT;
  const Traits traits;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::size_t answered = 0, refused_with_tie = 0;
  for (const auto& a : adversarial_side_inputs()) {
    const double dx = a[0], dy = a[1], ox = a[2], oy = a[3];
    // Runs of points around the ray: clearly beside its line on either side and ahead of the origin (the
    // count is decided), then with the input's own point, on the line, 1 ulp off it or a tie.
    std::vector<double> xs = {ox + dy, ox - dy, ox + 2 * dx + dy, ox + 3 * dx - dy};
    std::vector<double> ys = {oy - dx, oy + dx, oy + 2 * dy - dx, oy + 3 * dy + dx};
    for (bool with_own_point : {false, true}) {
      if (with_own_point) {
        xs.insert(xs.begin() + 2, a[4]);
        ys.insert(ys.begin() + 2, a[5]);
      }
      const auto [xmin, xmax] = std::minmax_element(xs.begin(), xs.end());
      const auto [ymin, ymax] = std::minmax_element(ys.begin(), ys.end());
      if (!(std::isfinite(*xmin) && std::isfinite(*xmax) && std::isfinite(*ymin) && std::isfinite(*ymax))) continue;
      const Query_ray_2<FT> ray{FT(ox), FT(oy), FT(dx), FT(dy)};
      const auto prepared = traits.prepare_ray(ray, FT(*xmin), FT(*xmax), FT(*ymin), FT(*ymax));
      const auto count = [&](int factor, const std::vector<double>& hx) {
        return traits.count_negative_sides_2_object()(
            prepared, factor, static_cast<int>(hx.size()), [&](int i) { return hx[static_cast<std::size_t>(i)]; },
            [&](int i) { return ys[static_cast<std::size_t>(i)]; });
      };
      for (int factor : {1, -1}) {
        int want = 0;
        bool tie = false;
        for (std::size_t i = 0; i < xs.size(); ++i) {
          const CGAL::Sign s = reference_side(dx, dy, ox, oy, xs[i], ys[i]);
          tie |= s == CGAL::ZERO;
          want += factor * static_cast<int>(s) < 0;
        }
        INFO(dx << " " << dy << " " << ox << " " << oy << " own point " << with_own_point << " factor " << factor);
        const int got = count(factor, xs);
        if (tie) REQUIRE(got == -1);
        if (got >= 0) REQUIRE(got == want);
        answered += got >= 0;
        refused_with_tie += got < 0 && tie;
        std::vector<double> with_nan = xs;  // a coordinate that is not a double: refused
        with_nan[1] = nan;
        REQUIRE(count(factor, with_nan) == -1);
      }
    }
    // Without a box (no static bound) every count is refused: the caller's side tests decide.
    const Query_ray_2<FT> ray{FT(ox), FT(oy), FT(dx), FT(dy)};
    REQUIRE(traits.count_negative_sides_2_object()(traits.prepare_ray(ray), 1, 1, [&](int) { return xs[0]; }, [&](int) { return ys[0]; }) ==
            -1);
  }
  CHECK(answered > 20000);         // the fast path was taken
  CHECK(refused_with_tie > 5000);  // and ties were met
}

TEST_CASE("counting sides in plain doubles counts the determinant's signs", "[kernel]")
{
  // The rounded kernel: its side test is this determinant's sign, so the count must be that of its own
  // side tests (right or wrong), a zero refused.
  using Traits = Ray_shooting_traits_2<Kernel_double>;
  const Traits traits;
  const auto side = traits.side_of_ray_2_object();
  const auto inputs = adversarial_side_inputs();
  std::size_t answered = 0;
  for (std::size_t k = 0; k + 1 < inputs.size(); ++k) {
    const auto& a = inputs[k];
    const Query_ray_2<double> ray(a[2], a[3], a[0], a[1]);
    const double xs[2] = {a[4], inputs[k + 1][4]}, ys[2] = {a[5], inputs[k + 1][5]};
    const auto prepared = traits.prepare_ray(ray, -1, 1, -1, 1);
    int want = 0;
    bool zero = false;
    for (int i = 0; i < 2; ++i) {
      const CGAL::Sign s = side(ray, xs[i], ys[i]);
      zero |= s == CGAL::ZERO;
      want += s == CGAL::NEGATIVE;
    }
    const int got = traits.count_negative_sides_2_object()(prepared, 1, 2, [&](int i) { return xs[i]; }, [&](int i) { return ys[i]; });
    REQUIRE(got == (zero ? -1 : want));
    answered += got >= 0;
  }
  CHECK(answered > 10000);
}

TEST_CASE("the lazy side predicate is exact on numbers that are not doubles", "[kernel]")
{
  using E = Kernel_epeck::FT;
  const Ray_shooting_traits_2<Kernel_epeck>::Side_of_ray_2 side;
  Random_source rng(7);
  for (int k = 0; k < 2000; ++k) {
    const Q third(Q(1) / Q(3));
    const Q ox = Q(rng.integer(-5, 5)) * third, oy = Q(rng.integer(-5, 5)) / Q(7);
    const Q dx = Q(rng.integer(-3, 3)) / Q(11), dy = Q(rng.integer(-3, 3)) * third;
    const Q s = Q(rng.integer(0, 9)) / Q(13);
    Q vx = ox + s * dx, vy = oy + s * dy;  // exactly on the line
    if (k % 2) vy = vy + Q(1) / Q(1000003);
    const CGAL::Sign want = CGAL::sign(dx * (vy - oy) - dy * (vx - ox));
    const Query_ray_2<E> ray{E(ox), E(oy), E(dx), E(dy)};
    REQUIRE(side(ray, E(vx), E(vy)) == want);
    const Ray_shooting_traits_2<Kernel_epeck> traits;  // prepared: the ray is not made of doubles here
    REQUIRE(traits.side_of_prepared_ray_2_object()(traits.prepare_ray(ray), E(vx), E(vy)) == want);
  }
}

TEMPLATE_LIST_TEST_CASE("Compare_ray_parameter_2 is exact", "[kernel]", Exact_predicates_kernels)
{
  using Traits = Ray_shooting_traits_2<TestType>;
  using FT = typename Traits::FT;
  const auto compare = Traits().compare_ray_parameter_2_object();
  Random_source rng(3);
  for (int k = 0; k < 5000; ++k) {
    const double o = rng.uniform() * 10 - 5, d = (rng.uniform() * 2 - 1) * std::ldexp(1.0, int(rng.integer(-20, 20)));
    if (d == 0) continue;
    const double c = rng.uniform() * 10 - 5;
    double t = (c - o) / d;  // rounded: sometimes exact, sometimes 1 ulp off
    if (k % 3 == 1) t = std::nextafter(t, 1e300);
    if (k % 3 == 2) t = std::nextafter(t, -1e300);
    const CGAL::Comparison_result want = CGAL::compare((Q(c) - Q(o)) / Q(d), Q(t));
    REQUIRE(compare(FT(c), FT(o), FT(d), FT(t)) == want);
  }
}

TEMPLATE_TEST_CASE("a ray through two double points is decided on the points, its direction's residual included", "[kernel]", Kernel_epick,
                   Kernel_epeck)
{
  // o and q random doubles, so q - o is rarely a double; v on, near and off the exact line o + s (q - o).
  // Every side test (plain, prepared, prepared for a box, from hints, counted) and every parameter
  // comparison must equal the rational answer for the points themselves.
  using Traits = Ray_shooting_traits_2<TestType>;
  using FT = typename Traits::FT;
  const Traits traits;
  Random_source rng(11);
  std::size_t with_residual = 0, ties = 0;
  for (int k = 0; k < 20000; ++k) {
    // Scaled and shifted: the generator's doubles lie on a grid of 2^-53, on which differences are exact.
    const auto coordinate = [&] { return 0.1 + 0.7 * rng.uniform(); };
    const double ox = coordinate(), oy = coordinate(), qx = coordinate(), qy = coordinate();
    if (ox == qx && oy == qy) continue;
    const Query_ray_2<FT> ray = Query_ray_2<FT>::through(FT(ox), FT(oy), FT(qx), FT(qy));
    with_residual += ray.has_residual();
    REQUIRE(Q(CGAL::exact(ray.dx)) + Q(ray.dx_lo) == Q(qx) - Q(ox));
    REQUIRE(Q(CGAL::exact(ray.dy)) + Q(ray.dy_lo) == Q(qy) - Q(oy));
    // A point of the exact line when s (q - o) is exact in doubles (s a power of two), else the rounded one.
    const double s = std::ldexp(1.0, int(rng.integer(-3, 3)));
    double vx = ox + s * (qx - ox), vy = oy + s * (qy - oy);
    if (k % 4 == 1) vx = qx, vy = qy;  // the second point itself: exactly on the line
    if (k % 4 == 2) vy = std::nextafter(vy, 2.0);
    if (!(vx >= -1 && vx <= 2 && vy >= -1 && vy <= 2)) continue;
    const CGAL::Sign want = CGAL::sign((Q(qx) - Q(ox)) * (Q(vy) - Q(oy)) - (Q(qy) - Q(oy)) * (Q(vx) - Q(ox)));
    ties += want == CGAL::ZERO;
    REQUIRE(traits.side_of_ray_2_object()(ray, FT(vx), FT(vy)) == want);
    const auto plain = traits.prepare_ray(ray);
    const auto boxed = traits.prepare_ray(ray, FT(-1), FT(2), FT(-1), FT(2));
    const auto side = traits.side_of_prepared_ray_2_object();
    REQUIRE(side(plain, FT(vx), FT(vy)) == want);
    REQUIRE(side(boxed, FT(vx), FT(vy)) == want);
    REQUIRE(side(boxed, FT(vx), FT(vy), vx, vy) == want);
    const int counted = traits.count_negative_sides_2_object()(boxed, 1, 1, [&](int) { return vx; }, [&](int) { return vy; });
    if (counted >= 0) REQUIRE(counted == (want == CGAL::NEGATIVE ? 1 : 0));
    // The parameter at which x reaches vx, against t = s and its neighbours.
    if (qx != ox) {
      const auto compare = traits.compare_ray_parameter_2_object();
      for (const double t : {s, std::nextafter(s, 0.0), std::nextafter(s, 10.0)}) {
        const CGAL::Comparison_result c = CGAL::compare((Q(vx) - Q(ox)) / (Q(qx) - Q(ox)), Q(t));
        REQUIRE(compare(FT(vx), FT(ox), ray.dx, ray.dx_lo, FT(t)) == c);
      }
    }
  }
  CHECK(with_residual > 3000);
  CHECK(ties > 3000);
}

// The hit's point when t * d_along overflows a double although the point is finite: from (0, -M), M the
// largest double, in direction (-7, 7) to the line x = -M, t = M/7 and y = -M + (M/7) * 7 = 0 exactly; in
// double (M/7 rounded) * 7 overflows. The construction must come within a few ulps of the ray's scale.
TEST_CASE("Construct_hit_2 survives a product that overflows", "[kernel]")
{
  using Traits = Ray_shooting_traits_2<Kernel_epick>;
  const double M = std::numeric_limits<double>::max();
  const Query_ray_2<double> ray(0, -M, -7, 7);
  double t, x, y;
  Traits().construct_hit_2_object()(ray, true, -M, t, x, y);
  CHECK(x == -M);
  CHECK(std::isfinite(y));
  CHECK(std::fabs(y) <= 8 * std::ldexp(1.0, -52) * 2 * M);  // the exact y is 0; the ray's scale is |oy| + |t dy|
  CHECK(std::fabs(t - M / 7) <= 4 * std::ldexp(1.0, -52) * (M / 7));
}

TEST_CASE("Quadrant_2 maps every direction to the canonical quadrant", "[kernel]")
{
  const auto q = [](double dx, double dy) { return Quadrant_2::of(Query_ray_2<double>(0, 0, dx, dy)); };
  CHECK(q(1, -1).index() == 0);
  CHECK(q(0, -1).index() == 0);  // dx = 0 counts as x+
  CHECK(q(1, 0).index() == 0);   // dy = 0 counts as y-
  CHECK(q(-1, -1).index() == 1);
  CHECK(q(-1, 0).index() == 1);
  CHECK(q(1, 1).index() == 2);
  CHECK(q(0, 1).index() == 2);
  CHECK(q(-1, 1).index() == 3);
  // The canonical side predicate is the original one times the determinant of the reflection.
  for (Quadrant_2 quad : Quadrant_2::all()) {
    const double sx = quad.flip_x() ? -1 : 1, sy = quad.flip_y() ? -1 : 1;
    const double dx = 0.3, dy = -0.7, vx = 0.9, vy = 0.2;
    const double original = dx * vy - dy * vx, canonical = (sx * dx) * (sy * vy) - (sy * dy) * (sx * vx);
    CHECK((canonical > 0) == (quad.side_factor() * original > 0));
  }
}

TEST_CASE("numbers are read as the nearest double or exactly", "[io]")
{
  double d = 0;
  CHECK_FALSE(parse_double("0.1", d));
  CHECK(d == 0.1);
  CHECK_FALSE(parse_double(" -2.5e-3 ", d));
  CHECK(d == -2.5e-3);
  CHECK_FALSE(parse_double("4.9e-324", d));
  CHECK(d == 0x1p-1074);
  CHECK(parse_double("nan", d)->find("not a number") != std::string::npos);
  CHECK(parse_double("-inf", d)->find("infinite") != std::string::npos);
  CHECK(parse_double("1e400", d)->find("range") != std::string::npos);
  CHECK(parse_double("1.2.3", d)->find("malformed") != std::string::npos);
  CHECK(parse_double("12abc", d)->find("malformed") != std::string::npos);
  CHECK(parse_double("", d)->find("empty") != std::string::npos);

  Q q;
  CHECK_FALSE(parse_exact_rational("0.1", q));
  CHECK(q == Q(1) / Q(10));
  CHECK_FALSE(parse_exact_rational("-1.25e-3", q));
  CHECK(q == Q(-125) / Q(100000));
  CHECK_FALSE(parse_exact_rational("3/4", q));
  CHECK(q == Q(3) / Q(4));
  CHECK_FALSE(parse_exact_rational("-7/21", q));
  CHECK(q == Q(-1) / Q(3));
  CHECK_FALSE(parse_exact_rational("12e2", q));
  CHECK(q == Q(1200));
  CHECK(parse_exact_rational("1/0", q)->find("zero denominator") != std::string::npos);
  CHECK(parse_exact_rational("1.5/2", q));
  CHECK(parse_exact_rational("x", q));
}

namespace {

// The exact value of a decimal literal by a route of its own: the literal rewritten as the fraction
// "digits/1" or "digits/10^k" (leading zeros kept) and read by GMP in base 10, printed in lowest terms.
std::string reference_fraction(std::string literal)
{
  bool negative = false;
  if (!literal.empty() && literal[0] == '-') {
    negative = true;
    literal.erase(0, 1);
  }
  std::string p, q;
  const std::size_t slash = literal.find('/');
  if (slash != std::string::npos) {
    p = literal.substr(0, slash);
    q = literal.substr(slash + 1);
  } else {
    long exponent = 0;
    const std::size_t e = literal.find_first_of("eE");
    if (e != std::string::npos) {
      exponent = std::stol(literal.substr(e + 1));
      literal = literal.substr(0, e);
    }
    const std::size_t dot = literal.find('.');
    std::string digits = literal;
    if (dot != std::string::npos) {
      digits = literal.substr(0, dot) + literal.substr(dot + 1);
      exponent -= static_cast<long>(literal.size() - dot - 1);
    }
    p = digits;
    q = "1";
    if (exponent > 0) p += std::string(static_cast<std::size_t>(exponent), '0');
    if (exponent < 0) q += std::string(static_cast<std::size_t>(-exponent), '0');
  }
  mpq_t v;
  mpq_init(v);
  REQUIRE(mpq_set_str(v, (p + "/" + q).c_str(), 10) == 0);
  mpq_canonicalize(v);
  if (negative) mpq_neg(v, v);
  char* text = mpq_get_str(nullptr, 10, v);
  std::string out(text);
  void (*release)(void*, std::size_t);
  mp_get_memory_functions(nullptr, nullptr, &release);
  release(text, std::strlen(text) + 1);
  mpq_clear(v);
  return out;
}

}  // namespace

TEST_CASE("exact literals are read in base 10 in every form the docs accept", "[io]")
{
  // Leading zeros are not octal ("0.25" is 1/4, not 21/100; "010/1" is 10); every form against GMP.
  const std::vector<std::string> literals = {"0.25", "0.9", "0.09", "010", "010/1", "007/008", "-0.0625", "00.5", ".5", "5.",
                                             "-.5e-1", "1e-2", "1E+2", "0.1e1", "0e0", "-0", "000", "09e09", "1.000e-0003",
                                             "123456789012345678901234567890.000000000000000000001", "3/4", "-7/21", "0/5"};
  for (const std::string& s : literals) {
    Q q;
    INFO(s);
    REQUIRE_FALSE(parse_exact_rational(s, q));
    CHECK(exact_fraction(q) == reference_fraction(s));
  }
  // Random literals: digit runs with leading zeros, a dot anywhere, exponents with signs and zeros.
  Random_source rng(2025);
  const auto below = [&](int k) { return static_cast<std::size_t>(rng.integer(0, k - 1)); };
  const auto digits = [&](std::size_t count) {
    std::string d;
    for (std::size_t i = 0; i < count; ++i) d += static_cast<char>('0' + below(10));
    return d;
  };
  for (int k = 0; k < 4000; ++k) {
    std::string s = below(2) ? "-" : "";
    if (below(5) == 0) {
      s += digits(1 + below(12)) + "/" + std::string(below(3), '0') + "1" + digits(below(12));
    } else {
      const std::string int_part = std::string(below(4), '0') + digits(below(8));
      const std::string frac_part = digits(below(10));
      if (int_part.empty() && frac_part.empty()) continue;
      s += int_part;
      if (!frac_part.empty() || below(2)) s += "." + frac_part;
      if (s.back() == '.' && int_part.empty()) continue;
      if (below(2)) s += std::string(below(2) ? "e" : "E") + (below(3) == 0 ? "-" : below(2) ? "+" : "") +
                             std::string(below(3), '0') + std::to_string(below(40));
    }
    Q q;
    INFO(s);
    REQUIRE_FALSE(parse_exact_rational(s, q));
    CHECK(exact_fraction(q) == reference_fraction(s));
  }
  Q q;
  CHECK(parse_exact_rational("+1", q)->find("malformed") != std::string::npos);
  CHECK(parse_exact_rational("0x10", q)->find("malformed") != std::string::npos);
  CHECK(parse_exact_rational("1e99999", q)->find("exponent out of range") != std::string::npos);
  CHECK(parse_exact_rational("1/00", q)->find("zero denominator") != std::string::npos);
  CHECK(parse_exact_rational(".", q)->find("malformed") != std::string::npos);
  CHECK(parse_exact_rational("1e", q)->find("malformed") != std::string::npos);
}

TEST_CASE("exact numbers are written as the nearest double and as fractions", "[io]")
{
  CHECK(exact_fraction(Q(Q(1) / Q(3))) == "1/3");
  CHECK(exact_fraction(Q(Q(-5) / Q(2))) == "-5/2");
  CHECK(exact_fraction(Q(7)) == "7");
  CHECK(exact_fraction(Kernel_epeck::FT(0.5)) == "1/2");
  CHECK(shortest_decimal(0.1) == "0.1");
  CHECK(shortest_decimal(1.0 / 3.0) == "0.3333333333333333");
  // nearest_double: no neighbouring double is closer (checked in exact arithmetic).
  Random_source rng(11);
  for (int k = 0; k < 3000; ++k) {
    const Q x = Q(rng.integer(-1000000007, 1000000007)) / Q(rng.integer(1, 999999937));
    const double d = nearest_double(x);
    const Q err = CGAL::abs(Q(d) - x);
    REQUIRE(CGAL::abs(Q(std::nextafter(d, 1e300)) - x) >= err);
    REQUIRE(CGAL::abs(Q(std::nextafter(d, -1e300)) - x) >= err);
  }
  // Exactly half-way between two doubles: ties to even.
  const Q half_way = (Q(1.0) + Q(std::nextafter(1.0, 2.0))) / Q(2);
  CHECK(nearest_double(half_way) == 1.0);
}

// ---- bad input: one error naming file and line ------------------------------------------------------------

namespace {

struct Temp_file {
  explicit Temp_file(const std::string& name, const std::string& text)
      : path((std::filesystem::temp_directory_path() / ("staircast_test_" + name)).string())
  {
    std::ofstream(path) << text;
  }
  ~Temp_file() { std::remove(path.c_str()); }
  std::string path;
};

template <class F>
void require_input_error(F f, const std::string& path, int line, const std::string& fragment)
{
  try {
    f();
    FAIL("no error for " << path);
  } catch (const Input_error& e) {
    INFO(e.what());
    CHECK(e.file() == path);
    CHECK(e.line() == line);
    CHECK(e.message().find(fragment) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("bad rectangle and ray files are rejected with file and line", "[io]")
{
  struct Case {
    const char* name;
    const char* text;
    int line;
    const char* fragment;
  };
  const Case scenes[] = {
      {"malformed.csv", "xmin,ymin,xmax,ymax\n0,0,1,1\n0,0,1x,1\n", 3, "malformed number"},
      {"columns.csv", "0,0,1,1\n0,0,1\n", 2, "expected 4 columns, found 3"},
      {"nan.csv", "0,0,1,1\n0,nan,1,1\n", 2, "not a number"},
      {"inf.csv", "0,0,1,1\n\n0,0,inf,1\n", 3, "infinite"},
      {"inverted_x.csv", "2,0,1,1\n", 1, "xmin > xmax"},
      {"inverted_y.csv", "0,0,1,1\n0,3,1,1\n", 2, "ymin > ymax"},
      {"empty.csv", "", 0, "no rectangles"},
      {"header_only.csv", "xmin,ymin,xmax,ymax\n", 0, "no rectangles"},
      {"bad_header.csv", "x0,y0,x1,y1\n0,0,1,1\n", 1, "unexpected header"},
      {"syntax.json", "{\"rectangles\": [\n [0,0,1,1],\n [0,0,1,1\n]}\n", 4, "JSON"},
      {"unknown_key.json", "{\"rectangles\": [[0,0,1,1]],\n \"colour\": 3}\n", 2, "unknown key 'colour'"},
      {"not_number.json", "{\"rectangles\": [\n [0,0,\"1\",1]]}\n", 2, "not a number"},
      {"inverted.json", "{\"rectangles\": [\n [0,0,1,1],\n [5,0,1,1]]}\n", 3, "xmin > xmax"},
      {"outside.json", "{\"box\": [0,0,1,1],\n \"rectangles\": [\n [0,0,1,1],\n [0,0,2,1]]}\n", 4, "not inside the box"},
      {"empty.json", "{\"rectangles\": []}\n", 1, "no rectangles"},
      {"missing.json", "{\"box\": [0,0,1,1]}\n", 1, "missing key 'rectangles'"},
  };
  for (const Case& c : scenes) {
    Temp_file f(c.name, c.text);
    require_input_error([&] { read_scene<double>(f.path); }, f.path, c.line, c.fragment);
    require_input_error([&] { read_scene<Kernel_epeck::FT>(f.path); }, f.path, c.line, c.fragment);
  }
  const Case rays[] = {
      {"zero_dir.csv", "ox,oy,dx,dy\n0,0,1,1\n0,0,0,0\n", 3, "zero direction"},
      {"ray_nan.csv", "0,0,NaN,1\n", 1, "not a number"},
      {"ray_cols.csv", "0,0,1,1,5\n", 1, "expected 4 columns, found 5"},
      {"no_rays.csv", "ox,oy,dx,dy\n", 0, "no rays"},
  };
  for (const Case& c : rays) {
    Temp_file f(c.name, c.text);
    require_input_error([&] { read_rays<double>(f.path); }, f.path, c.line, c.fragment);
  }
  require_input_error([] { read_scene<double>("/nonexistent/scene.csv"); }, "/nonexistent/scene.csv", 0, "cannot open");
  Temp_file exact("exact_double.csv", "0,0,1,1\n");
  require_input_error([&] { read_scene<double>(exact.path, Number_reading::exact); }, exact.path, 1, "exact kernel");
}

// The CSV readers read in blocks and hand out lines across block borders: every block size must read the
// same data, whatever falls on a border (inside a number, a line end, a "\r\n", the byte-order mark), and
// name the same line in its errors. Expected: the numbers the text was written from.
TEST_CASE("the readers read the same data and errors with every block size", "[io]")
{
  Random_source rng(17);
  std::vector<Rectangle_2<double>> rects;
  std::vector<Query_ray_2<double>> rays;
  std::string scene_text = "\xEF\xBB\xBFxmin,ymin,xmax,ymax\r\n", ray_text = "ox,oy,dx,dy\n";
  for (int i = 0; i < 700; ++i) {
    const double x = rng.uniform() * 100 - 50, y = std::ldexp(rng.uniform(), static_cast<int>(rng.integer(-60, 60)));
    const Rectangle_2<double> r{x, y, x + rng.uniform(), y + rng.uniform() * 3};
    rects.push_back(r);
    const char* end = i % 3 == 0 ? "\r\n" : "\n";
    scene_text += shortest_decimal(r.xmin) + "," + shortest_decimal(r.ymin) + ", " + shortest_decimal(r.xmax) + " ," +
                  shortest_decimal(r.ymax) + end;
    if (i % 50 == 7) scene_text += "# a comment\n\n   \n";
    const Query_ray_2<double> ray(r.xmin, r.ymax, rng.uniform() - 0.5, -rng.uniform() - 0.1);
    rays.push_back(ray);
    ray_text += shortest_decimal(ray.ox) + "," + shortest_decimal(ray.oy) + "," + shortest_decimal(ray.dx) + "," + shortest_decimal(ray.dy) +
                (i + 1 < 700 ? "\n" : "");  // the last line without '\n'
  }
  for (std::size_t block : {std::size_t(1), std::size_t(2), std::size_t(3), std::size_t(7), std::size_t(64), std::size_t(1000),
                            std::size_t(1) << 22}) {
    INFO("block " << block);
    const Scene_2<double> scene = read_scene_csv_text<double>("scene.csv", scene_text, Number_reading::nearest_double, block);
    REQUIRE(scene.size() == rects.size());
    for (std::size_t i = 0; i < rects.size(); ++i) {
      CHECK(scene.rectangle(i).xmin == rects[i].xmin);
      CHECK(scene.rectangle(i).ymin == rects[i].ymin);
      CHECK(scene.rectangle(i).xmax == rects[i].xmax);
      CHECK(scene.rectangle(i).ymax == rects[i].ymax);
    }
    Ray_reader<double, internal::Memory_source> reader("rays.csv", ray_text, Number_reading::nearest_double, block);
    std::vector<Query_ray_2<double>> got;
    while (reader.read(got, 33) > 0) {
    }
    REQUIRE(got.size() == rays.size());
    for (std::size_t i = 0; i < rays.size(); ++i) {
      CHECK(got[i].ox == rays[i].ox);
      CHECK(got[i].dy == rays[i].dy);
    }
    // A bad number on line 400 (a CRLF text: the '\r' is not part of the field) and a long line.
    std::string bad = scene_text;
    std::size_t at = 0;
    for (int line = 1; line < 400; ++line) at = bad.find('\n', at) + 1;
    bad.insert(at, "1,2,3,4x\r\n");
    require_input_error([&] { read_scene_csv_text<double>("bad.csv", bad, Number_reading::nearest_double, block); }, "bad.csv", 400,
                        "column ymax: malformed number: '4x'");
    require_input_error([&] { read_scene_csv_text<double>("long.csv", "0,0,1,1\n" + std::string(9000, '7'), Number_reading::nearest_double, block); },
                        "long.csv", 2, "line longer than 8192 bytes");
  }
  // No final newline, CRLF line ends and a byte-order mark on the only line.
  const Scene_2<double> one = read_scene_csv_text<double>("one.csv", "\xEF\xBB\xBF" "0,0,1,2\r\n");
  CHECK(one.rectangle(0).ymax == 2.0);
  const Scene_2<double> last = read_scene_csv_text<double>("last.csv", "0,0,1,1\n2,2,3,3");
  CHECK(last.size() == 2);
}

// The scene JSON straight into the rectangles, without a document node per number: the same scene as the
// numbers it was written from, and one FILE:LINE error for each kind of bad rectangle list.
TEST_CASE("the scene JSON reader reads large lists of rectangles and names bad ones", "[io]")
{
  Random_source rng(5);
  std::string text = "{\"box\": [-100, -100, 200, 200],\n \"rectangles\": [\n";
  std::vector<Rectangle_2<double>> rects;
  for (int i = 0; i < 5000; ++i) {
    const double x = rng.uniform() * 100, y = rng.uniform() * 100;
    rects.push_back({x, y, x + rng.uniform(), y + rng.uniform()});
    const auto& r = rects.back();
    const std::string four = shortest_decimal(r.xmin) + ", " + shortest_decimal(r.ymin) + ", " + shortest_decimal(r.xmax) + ", " +
                             shortest_decimal(r.ymax);
    text += (i % 7 == 3 ? "  {\"box\": [" + four + "], \"material\": \"mirror\"}" : "  [" + four + "]") + (i + 1 < 5000 ? ",\n" : "\n");
  }
  text += " ]}\n";
  const Scene_2<double> scene = read_scene_json_text<double>("big.json", text);
  REQUIRE(scene.size() == rects.size());
  for (std::size_t i = 0; i < rects.size(); ++i) {
    CHECK(scene.rectangle(i).xmin == rects[i].xmin);
    CHECK(scene.rectangle(i).ymax == rects[i].ymax);
  }
  CHECK(scene.box().xmax == 200.0);
  const auto optical = read_optical_scene_json_text<double>("big.json", text);
  CHECK(optical.material(3).type == Material_type::mirror);
  CHECK(optical.material(4).type == Material_type::absorber);
  struct Case {
    const char* text;
    int line;
    const char* fragment;
  };
  const Case cases[] = {
      {"[1, 2]", 1, "a scene must be a JSON object"},
      {"{\"rectangles\": 3}", 1, "'rectangles' must be an array"},
      {"{\"rectangles\": [\n 3]}", 2, "rectangle 0 must be an array of 4 numbers"},
      {"{\"rectangles\": [[0,0,1,1],\n [0,0,1]]}", 2, "rectangle 1 must be an array of 4 numbers"},
      {"{\"rectangles\": [[0,0,1,1],\n [0,0,1,1,1]]}", 2, "rectangle 1 must be an array of 4 numbers"},
      {"{\"rectangles\": [[0,0,\n [1],1]]}", 2, "rectangle 0: element 2 is an array, not a number"},
      {"{\"rectangles\": [[0,0,1,\n null]]}", 2, "rectangle 0: element 3 is null, not a number"},
      {"{\"rectangles\": [\n {\"material\": \"m\"}]}", 2, "rectangle 0: missing key 'box'"},
      {"{\"rectangles\": [\n {\"box\": [0,0,1]}]}", 2, "rectangle 0 must be an array of 4 numbers"},
      {"{\"rectangles\": [[0,0,1,1]],\n \"rectangles\": [[5,5,6,6]]}", 2, "duplicate key 'rectangles'"},
      {"{\"box\": [0,0,1,1],\n \"box\": [0,0,2,2], \"rectangles\": [[0,0,1,1]]}", 2, "duplicate key 'box'"},
      {"{\"rectangles\": [[0,0,1,1e999]]}", 1, "JSON number out of double range"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    require_input_error([&] { read_scene_json_text<double>("bad.json", c.text); }, "bad.json", c.line, c.fragment);
  }
}

TEST_CASE("exact input reads decimal and fraction literals exactly", "[io]")
{
  Temp_file f("exact.json", "{\"rectangles\": [[0.1, 1/3, 0.3, 2/3]]}\n");
  // 1/3 is not JSON: a fraction is accepted in CSV only.
  CHECK_THROWS_AS(read_scene<Kernel_exact::FT>(f.path, Number_reading::exact), Input_error);
  Temp_file g("exact.csv", "0.1,1/3,0.3,2/3\n");
  const auto s = read_scene<Kernel_exact::FT>(g.path, Number_reading::exact);
  CHECK(s.rectangle(0).xmin == Q(1) / Q(10));
  CHECK(s.rectangle(0).ymin == Q(1) / Q(3));
  Temp_file h("decimal.csv", "0.1,0.2,0.3,0.4\n");
  const auto nearest = read_scene<Kernel_exact::FT>(h.path, Number_reading::nearest_double);
  CHECK(nearest.rectangle(0).xmin == Q(0.1));  // the double nearest to 0.1, exactly
  CHECK(nearest.rectangle(0).xmin != Q(1) / Q(10));
}

TEST_CASE("the real VLSI scenes load", "[io][data]")
{
  const std::filesystem::path dir = staircast_test::real_scene_dir();
  std::size_t loaded = 0;
  if (std::filesystem::exists(dir))
    for (const char* name : {"asap7_aes_placed.csv", "gcd_nangate45_routed_metal2.csv", "gcd_nangate45_routed_metal3.csv"}) {
      const auto s = read_scene<double>((dir / name).string());
      CHECK(s.size() > 700);
      ++loaded;
    }
  if (loaded == 0) FAIL("scenes/real/ not found: the real scenes are part of the repository");
}
