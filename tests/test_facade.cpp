// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Ray_shooting_2 against a brute force made of CGAL's own intersections under Epeck: for every rectangle
// CGAL::intersection(query, Iso_rectangle_2), the point nearest the source by exact distance, ties by
// position; skipped ids left out.
#include <staircast/Ray_shooting_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/trace/Brute_force_tracer_2.h>
#include <staircast/trace/Sorted_list_tracer_2.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/trace/Bvh_tracer_2.h>
#include <staircast/trace/Uniform_grid_tracer_2.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/intersections.h>
#include <CGAL/property_map.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace staircast;
using EK = Kernel_epeck;

struct Box {
  int xmin, ymin, xmax, ymax;
};
struct Shot {
  double px, py, qx, qy;
};

// The oracle's answer: the id of the first rectangle met and the point, exactly.
struct Expected {
  std::size_t id;
  EK::Point_2 point;
};

// Every rectangle the query meets, with its entry (the point nearest the source), in order along the
// query: by exact distance from the source, ties by position.
template <class Query>
std::vector<Expected> oracle_all(const std::vector<EK::Iso_rectangle_2>& rects, const Query& query, const std::function<bool(std::size_t)>& skip)
{
  std::vector<Expected> met;
  const EK::Point_2 source = query.source();
  for (std::size_t i = 0; i < rects.size(); ++i) {
    if (skip(i)) continue;
    const auto x = CGAL::intersection(query, rects[i]);
    if (!x) continue;
    if (const EK::Point_2* pt = boost::get<EK::Point_2>(&*x)) {
      met.push_back({i, *pt});
    } else {
      const EK::Segment_2& s = boost::get<EK::Segment_2>(*x);
      met.push_back({i, CGAL::compare_distance_to_point(source, s.source(), s.target()) == CGAL::LARGER ? s.target() : s.source()});
    }
  }
  std::sort(met.begin(), met.end(), [&](const Expected& a, const Expected& b) {
    const CGAL::Comparison_result c = CGAL::compare_distance_to_point(source, a.point, b.point);
    return c == CGAL::SMALLER || (c == CGAL::EQUAL && a.id < b.id);
  });
  return met;
}

// The first of them.
template <class Query>
std::optional<Expected> oracle(const std::vector<EK::Iso_rectangle_2>& rects, const Query& query, const std::function<bool(std::size_t)>& skip)
{
  const std::vector<Expected> met = oracle_all(rects, query, skip);
  if (met.empty()) return std::nullopt;
  return met.front();
}

// Degenerate integer scenes: coordinates on a small grid, so sides are shared, boxes abut, overlap, nest
// and have zero width or height.
std::vector<Box> integer_scene(std::mt19937& rng, int n, int size)
{
  std::uniform_int_distribution<int> coord(0, size), extent(0, 3);
  std::vector<Box> boxes;
  for (int i = 0; i < n; ++i) {
    const int x = coord(rng), y = coord(rng);
    boxes.push_back({x, y, x + extent(rng), y + extent(rng)});
  }
  return boxes;
}

// Rays and segments from grid points through grid points (corners, along sides) and half-grid points.
std::vector<Shot> grid_shots(std::mt19937& rng, int count, int size)
{
  std::uniform_int_distribution<int> coord(-1, 2 * size + 4);
  std::vector<Shot> shots;
  while (static_cast<int>(shots.size()) < count) {
    const Shot s{coord(rng) / 2.0, coord(rng) / 2.0, coord(rng) / 2.0, coord(rng) / 2.0};
    if (s.px != s.qx || s.py != s.qy) shots.push_back(s);
  }
  return shots;
}

template <class K>
std::vector<typename K::Iso_rectangle_2> kernel_rectangles(const std::vector<Box>& boxes)
{
  std::vector<typename K::Iso_rectangle_2> out;
  for (const Box& b : boxes) out.emplace_back(typename K::Point_2(b.xmin, b.ymin), typename K::Point_2(b.xmax, b.ymax));
  return out;
}

// An integer scene of n rectangles in kernel K, and the same under Epeck for the oracle.
template <class K>
struct Integer_case {
  std::vector<typename K::Iso_rectangle_2> rects;
  std::vector<EK::Iso_rectangle_2> exact_rects;
};
template <class K>
Integer_case<K> integer_case(std::mt19937& rng, int n, int size)
{
  const std::vector<Box> boxes = integer_scene(rng, n, size);
  return {kernel_rectangles<K>(boxes), kernel_rectangles<EK>(boxes)};
}

template <class K>
double to_d(const typename K::FT& x)
{
  return CGAL::to_double(x);
}

// The facade's answer equals the oracle's: the same id, and the same point (exactly under exact
// constructions, within rounding under Epick).
template <class K, class Answer>
void require_same(const Answer& got, const std::optional<Expected>& want)
{
  REQUIRE(got.has_value() == want.has_value());
  if (!got) return;
  REQUIRE(got->second == want->id);
  if constexpr (Ray_shooting_traits_2<K>::has_exact_constructions) {
    REQUIRE(EK::FT(got->first.x()) == want->point.x());
    REQUIRE(EK::FT(got->first.y()) == want->point.y());
  } else {
    const double scale = 1 + std::abs(CGAL::to_double(want->point.x())) + std::abs(CGAL::to_double(want->point.y()));
    REQUIRE(std::abs(to_d<K>(got->first.x()) - CGAL::to_double(want->point.x())) <= 1e-12 * scale);
    REQUIRE(std::abs(to_d<K>(got->first.y()) - CGAL::to_double(want->point.y())) <= 1e-12 * scale);
  }
}

const auto skip_nothing = [](std::size_t) { return false; };

// all_intersections, all_intersected_primitives and number_of_intersected_primitives of one query against
// the oracle's list.
template <class K, class Shooter, class Query, class Skip>
void check_all_intersections(const Shooter& shooter, const Query& query, const std::vector<Expected>& want, const Skip& skip)
{
  using Intersection = typename Shooter::Intersection;
  std::vector<Intersection> got;
  shooter.all_intersections(query, std::back_inserter(got), skip);
  REQUIRE(got.size() == want.size());
  for (std::size_t k = 0; k < got.size(); ++k) require_same<K>(std::optional<Intersection>(got[k]), std::optional<Expected>(want[k]));
  std::vector<std::size_t> ids;
  shooter.all_intersected_primitives(query, std::back_inserter(ids), skip);
  REQUIRE(ids.size() == want.size());
  for (std::size_t k = 0; k < ids.size(); ++k) REQUIRE(ids[k] == want[k].id);
  REQUIRE(shooter.number_of_intersected_primitives(query, skip) == want.size());
}

// Every query of a point against CGAL's own test of each rectangle (Iso_rectangle_2::has_on_unbounded_side
// under Epeck): the rectangles holding it, by position, each met at the point.
template <class K, class Shooter, class Skip>
void check_point_against_oracle(const Shooter& shooter, const std::vector<EK::Iso_rectangle_2>& exact_rects, double x, double y, const Skip& skip)
{
  using P = typename K::Point_2;
  const P p(x, y);
  std::vector<std::size_t> want;
  for (std::size_t i = 0; i < exact_rects.size(); ++i)
    if (!skip(i) && !exact_rects[i].has_on_unbounded_side(EK::Point_2(x, y))) want.push_back(i);
  INFO("point (" << x << ", " << y << ")");
  std::vector<std::pair<P, std::size_t>> met;
  shooter.all_intersections(p, std::back_inserter(met), skip);
  REQUIRE(met.size() == want.size());
  for (std::size_t k = 0; k < met.size(); ++k) {
    REQUIRE(met[k].second == want[k]);
    REQUIRE(met[k].first == p);
  }
  std::vector<std::size_t> ids;
  shooter.all_intersected_primitives(p, std::back_inserter(ids), skip);
  REQUIRE(ids == want);
  REQUIRE(shooter.number_of_intersected_primitives(p, skip) == want.size());
  REQUIRE(shooter.do_intersect(p, skip) == !want.empty());
  const auto first = shooter.first_intersection(p, skip);
  REQUIRE(first.has_value() == !want.empty());
  if (first) {
    REQUIRE(first->first == p);
    REQUIRE(first->second == want.front());
    REQUIRE(shooter.first_intersected_primitive(p, skip) == first->second);
  }
}

template <class K, class Shooter>
void check_against_oracle(const Shooter& shooter, const std::vector<EK::Iso_rectangle_2>& exact_rects, const std::vector<Shot>& shots,
                          const std::function<bool(std::size_t)>& skip)
{
  using P = typename K::Point_2;
  const auto skip_id = [&](std::size_t id) { return skip(id); };
  for (const Shot& s : shots) {
    const typename K::Ray_2 ray(P(s.px, s.py), P(s.qx, s.qy));
    const typename K::Segment_2 seg(P(s.px, s.py), P(s.qx, s.qy));
    const EK::Ray_2 eray(EK::Point_2(s.px, s.py), EK::Point_2(s.qx, s.qy));
    const EK::Segment_2 eseg(EK::Point_2(s.px, s.py), EK::Point_2(s.qx, s.qy));
    const std::optional<Expected> want_ray = oracle(exact_rects, eray, skip), want_seg = oracle(exact_rects, eseg, skip);
    INFO("ray (" << s.px << ", " << s.py << ") through (" << s.qx << ", " << s.qy << ")");
    require_same<K>(shooter.first_intersection(ray, skip_id), want_ray);
    require_same<K>(shooter.first_intersection(seg, skip_id), want_seg);
    REQUIRE(shooter.do_intersect(ray, skip_id) == want_ray.has_value());
    REQUIRE(shooter.do_intersect(seg, skip_id) == want_seg.has_value());
    // Without a skip functor a segment is asked as any_hit up to its target.
    REQUIRE(shooter.do_intersect(seg) == oracle(exact_rects, eseg, skip_nothing).has_value());
    const auto primitive = shooter.first_intersected_primitive(seg, skip_id);
    REQUIRE(primitive.has_value() == want_seg.has_value());
    if (primitive) REQUIRE(*primitive == want_seg->id);
    check_all_intersections<K>(shooter, ray, oracle_all(exact_rects, eray, skip), skip_id);
    check_all_intersections<K>(shooter, seg, oracle_all(exact_rects, eseg, skip), skip_id);
    check_point_against_oracle<K>(shooter, exact_rects, s.px, s.py, skip_id);  // corners, sides, inside, outside
  }
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("Ray_shooting_2 equals CGAL's intersections on degenerate integer scenes", "[facade]", Exact_predicates_kernels)
{
  using K = TestType;
  std::mt19937 rng(20261217);
  for (int scene = 0; scene < 40; ++scene) {
    const int size = 4 + scene % 5;
    const auto [rects, exact_rects] = integer_case<K>(rng, 1 + scene % 13, size);
    const std::vector<Shot> shots = grid_shots(rng, 60, size);
    using Traits = Ray_shooting_traits_2<K>;
    const Ray_shooting_2<K> shooter(rects.begin(), rects.end());  // Auto_tracer_2
    const Ray_shooting_2<K, std::size_t, Staircase_tracer_2<Traits>> tr1(rects.begin(), rects.end());
    const Ray_shooting_2<K, std::size_t, Uniform_grid_tracer_2<Traits>> grid(rects.begin(), rects.end());
    const Ray_shooting_2<K, std::size_t, Bvh_tracer_2<Traits>> bvh(rects.begin(), rects.end());
    for (const auto& skip : std::vector<std::function<bool(std::size_t)>>{skip_nothing, [](std::size_t i) { return i % 3 == 1; },
                                                                          [](std::size_t i) { return i == 0; }}) {
      // Nothing skipped, every third rectangle (ids are positions), one that is hit often: the first.
      check_against_oracle<K>(shooter, exact_rects, shots, skip);
      check_against_oracle<K>(tr1, exact_rects, shots, skip);
      check_against_oracle<K>(grid, exact_rects, shots, skip);
      check_against_oracle<K>(bvh, exact_rects, shots, skip);
    }
    if (scene % 4 == 0) {
      const Ray_shooting_2<K, std::size_t, Brute_force_tracer_2<Traits>> tr2(rects.begin(), rects.end());
      const Ray_shooting_2<K, std::size_t, Sorted_list_tracer_2<Traits>> tr3(rects.begin(), rects.end());
      check_against_oracle<K>(tr2, exact_rects, shots, [](std::size_t i) { return i % 2 == 0; });
      check_against_oracle<K>(tr3, exact_rects, shots, [](std::size_t i) { return i % 2 == 0; });
    }
  }
}

TEMPLATE_LIST_TEST_CASE("insert adds ranges to the set: the answers are those of the whole set", "[facade]", Exact_predicates_kernels)
{
  using K = TestType;
  using Traits = Ray_shooting_traits_2<K>;
  std::mt19937 rng(20261227);
  for (int scene = 0; scene < 12; ++scene) {
    const int size = 4 + scene % 5;
    const auto [rects, exact_rects] = integer_case<K>(rng, 3 + scene % 11, size);
    const std::vector<Shot> shots = grid_shots(rng, 40, size);
    // In three ranges: a constructor and two insertions, or an empty set and three.
    const auto third = rects.begin() + static_cast<std::ptrdiff_t>(rects.size() / 3), two_thirds = rects.begin() + static_cast<std::ptrdiff_t>(2 * rects.size() / 3);
    Ray_shooting_2<K> shooter(rects.begin(), third);
    shooter.insert(third, two_thirds);
    shooter.insert(two_thirds, rects.end());
    Ray_shooting_2<K, std::size_t, Bvh_tracer_2<Traits>> bvh;
    shooter.insert(rects.end(), rects.end());  // an empty range changes nothing
    bvh.insert(rects.begin(), third);
    bvh.insert(third, two_thirds);
    bvh.insert(two_thirds, rects.end());
    REQUIRE(shooter.size() == rects.size());
    REQUIRE(bvh.size() == rects.size());
    check_against_oracle<K>(shooter, exact_rects, shots, skip_nothing);
    check_against_oracle<K>(bvh, exact_rects, shots, [](std::size_t i) { return i % 3 == 2; });
  }
}

TEST_CASE("insert keeps the ids, mixes positions and id maps, leaves the set unchanged when it throws; clear empties it", "[facade]")
{
  using K = Kernel_epick;
  using P = K::Point_2;
  const std::vector<K::Iso_rectangle_2> first = {{P(1, 0), P(2, 1)}, {P(3, 0), P(4, 1)}};
  Ray_shooting_2<K> shooter(first.begin(), first.end());  // ids 0 and 1: positions
  using Cell = std::pair<K::Iso_rectangle_2, std::size_t>;
  const std::vector<Cell> named = {{{P(0.5, 0), P(0.75, 1)}, 100}, {{P(5, 0), P(6, 1)}, 101}};
  shooter.insert(named.begin(), named.end(), CGAL::First_of_pair_property_map<Cell>(), CGAL::Second_of_pair_property_map<Cell>());
  const std::vector<K::Iso_rectangle_2> last = {{P(7, 0), P(8, 1)}};
  shooter.insert(last.begin(), last.end());  // a position again: 4
  std::vector<std::size_t> ids;
  shooter.all_intersected_primitives(K::Ray_2(P(0, 0.5), P(1, 0.5)), std::back_inserter(ids));
  REQUIRE(ids == std::vector<std::size_t>{100, 0, 1, 101, 4});
  REQUIRE(shooter.id(2) == 100);

  // A bad rectangle in the range: one clear error, and the set as it was.
  const std::vector<CGAL::Bbox_2> bad = {CGAL::Bbox_2(10, 0, 11, 1), CGAL::Bbox_2(12, 0, 11, 1)};
  REQUIRE_THROWS_WITH(shooter.insert(bad.begin(), bad.end()), Catch::Contains("position 1 of the range") && Catch::Contains("xmin > xmax"));
  REQUIRE(shooter.size() == 5);
  REQUIRE(shooter.number_of_intersected_primitives(K::Ray_2(P(0, 0.5), P(1, 0.5))) == 5);

  shooter.clear();
  REQUIRE(shooter.empty());
  REQUIRE(!shooter.do_intersect(K::Ray_2(P(0, 0.5), P(1, 0.5))));
  shooter.insert(last.begin(), last.end());
  REQUIRE(shooter.first_intersected_primitive(K::Ray_2(P(0, 0.5), P(1, 0.5))) == std::optional<std::size_t>(0));

  // Ids of another type: every insertion names its rectangles.
  using Named = std::pair<K::Iso_rectangle_2, std::string>;
  const std::vector<Named> a = {{{P(1, 0), P(2, 1)}, "a"}}, b = {{{P(-2, 0), P(-1, 1)}, "b"}};
  Ray_shooting_2<K, std::string> by_name(a.begin(), a.end(), CGAL::First_of_pair_property_map<Named>(), CGAL::Second_of_pair_property_map<Named>());
  by_name.insert(b.begin(), b.end(), CGAL::First_of_pair_property_map<Named>(), CGAL::Second_of_pair_property_map<Named>());
  REQUIRE(by_name.first_intersected_primitive(K::Ray_2(P(0, 0.5), P(-1, 0.5))) == std::optional<std::string>("b"));
  REQUIRE(by_name.first_intersected_primitive(K::Ray_2(P(0, 0.5), P(1, 0.5))) == std::optional<std::string>("a"));
}

TEMPLATE_LIST_TEST_CASE("Ray_shooting_2 decides on the ray's two points, not a rounded direction", "[facade]", Exact_predicates_kernels)
{
  using K = TestType;
  using P = typename K::Point_2;
  // 1.1 - 0.1 rounds to 1 in double: the direction (1, 1) would pass just above the corner (1.1, 1.0) of the
  // rectangle [1.1, 2] x [-1, 1], which the ray from (0.1, 0) through (1.1, 1) meets exactly there.
  const std::vector<typename K::Iso_rectangle_2> rects = {{P(1.1, -1), P(2, 1)}};
  REQUIRE(1.1 - 0.1 == 1.0);  // the premise: the rounded direction is (1, 1)
  const Ray_shooting_2<K> shooter(rects.begin(), rects.end());
  const typename K::Ray_2 ray(P(0.1, 0), P(1.1, 1));
  const auto got = shooter.first_intersection(ray);
  REQUIRE(got.has_value());
  REQUIRE(got->first.x() == 1.1);  // the side's own coordinate, exact in every kernel (docs/contract.md)
  if constexpr (Ray_shooting_traits_2<K>::has_exact_constructions) REQUIRE(got->first.y() == 1);
  else REQUIRE(std::abs(CGAL::to_double(got->first.y()) - 1) <= 4 * std::numeric_limits<double>::epsilon());  // constructed: rounded
  REQUIRE(shooter.first_hit(ray).feature() == Hit_feature::corner);
  // The rounded direction misses: the test above could fail.
  const Brute_force_tracer_2<Ray_shooting_traits_2<K>> tr2(Scene_2<typename K::FT>({{1.1, -1, 2, 1}}));
  REQUIRE(!tr2.first_hit(Query_ray_2<typename K::FT>(0.1, 0, 1, 1)).is_hit());
}

TEST_CASE("Ray_shooting_2 under Epick equals the Epeck oracle on double points whose differences round", "[facade]")
{
  using K = Kernel_epick;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::size_t rounded_directions = 0;
  for (int scene = 0; scene < 20; ++scene) {
    std::vector<K::Iso_rectangle_2> rects;
    std::vector<EK::Iso_rectangle_2> exact_rects;
    for (int i = 0; i < 30; ++i) {
      const double x = u(rng), y = u(rng), w = 0.2 * u(rng), h = 0.2 * u(rng);
      rects.emplace_back(K::Point_2(x, y), K::Point_2(x + w, y + h));
      exact_rects.emplace_back(EK::Point_2(x, y), EK::Point_2(x + w, y + h));
    }
    std::vector<Shot> shots;
    for (int i = 0; i < 100; ++i) {
      // Half the rays aim at a corner of a rectangle: the exact ray passes through it.
      const K::Iso_rectangle_2& r = rects[static_cast<std::size_t>(i) % rects.size()];
      const double qx = i % 2 ? r.xmin() : u(rng), qy = i % 2 ? r.ymax() : u(rng);
      shots.push_back({u(rng), u(rng), qx, qy});
    }
    const Ray_shooting_2<K> shooter(rects.begin(), rects.end());
    check_against_oracle<K>(shooter, exact_rects, shots, skip_nothing);
    for (const Shot& s : shots) rounded_directions += Query_ray_2<double>::through(s.px, s.py, s.qx, s.qy).has_residual();
  }
  CHECK(rounded_directions > 500);  // the premise: most of these directions are not doubles
}

TEST_CASE("Ray_shooting_2 takes Bbox_2, property maps with ids of the tool's own, and empty ranges", "[facade]")
{
  using K = Kernel_epeck;
  using P = K::Point_2;
  SECTION("CGAL::Bbox_2 input")
  {
    const std::vector<CGAL::Bbox_2> boxes = {{0, 0, 1, 1}, {2, 0, 3, 1}};
    const Ray_shooting_2<K> shooter(boxes.begin(), boxes.end());
    REQUIRE(shooter.size() == 2);
    const auto h = shooter.first_intersection(K::Ray_2(P(5, 0.5), P(4, 0.5)));
    REQUIRE(h);
    REQUIRE(h->second == 1);
    REQUIRE(h->first == P(3, 0.5));
    const std::vector<CGAL::Bbox_2> bad = {{0, 0, 1, 1}, CGAL::Bbox_2()};
    REQUIRE_THROWS_AS(Ray_shooting_2<K>(bad.begin(), bad.end()), std::invalid_argument);
  }
  SECTION("a property map of rectangles and one of string ids; the skip functor sees the ids")
  {
    using Cell = std::pair<K::Iso_rectangle_2, std::string>;
    const std::vector<Cell> cells = {{{P(1, 0), P(2, 1)}, "near"}, {{P(3, 0), P(4, 1)}, "far"}};
    const Ray_shooting_2<K, std::string> shooter(cells.begin(), cells.end(), CGAL::First_of_pair_property_map<Cell>(),
                                                 CGAL::Second_of_pair_property_map<Cell>());
    const K::Ray_2 ray(P(0, 0.5), P(1, 0.5));
    REQUIRE(shooter.first_intersected_primitive(ray) == std::optional<std::string>("near"));
    REQUIRE(shooter.first_intersected_primitive(ray, [](const std::string& id) { return id == "near"; }) == std::optional<std::string>("far"));
    REQUIRE(!shooter.do_intersect(ray, [](const std::string&) { return true; }));
    REQUIRE(!shooter.do_intersect(K::Segment_2(P(0, 0.5), P(0.99, 0.5))));
    REQUIRE(shooter.do_intersect(K::Segment_2(P(0, 0.5), P(1, 0.5))));  // closed: the end touches the side
  }
  SECTION("an empty range answers no intersection")
  {
    const std::vector<K::Iso_rectangle_2> none;
    const Ray_shooting_2<K> shooter(none.begin(), none.end());
    REQUIRE(shooter.empty());
    REQUIRE(shooter.size() == 0);
    const K::Ray_2 ray(P(0, 0), P(1, 1));
    REQUIRE(!shooter.first_intersection(ray));
    REQUIRE(!shooter.do_intersect(K::Segment_2(P(0, 0), P(1, 1))));
    REQUIRE(shooter.first_hit(ray).is_miss());
    std::vector<std::optional<Ray_shooting_2<K>::Intersection>> out;
    const std::vector<K::Ray_2> rays(3, ray);
    shooter.first_intersections(rays.begin(), rays.end(), std::back_inserter(out));
    REQUIRE(out.size() == 3);
    REQUIRE(!out[0]);
  }
  SECTION("degenerate queries raise")
  {
    const std::vector<K::Iso_rectangle_2> rects = {{P(0, 0), P(1, 1)}};
    const Ray_shooting_2<K> shooter(rects.begin(), rects.end());
    REQUIRE_THROWS_AS(shooter.first_intersection(K::Ray_2(P(2, 2), P(2, 2))), std::invalid_argument);
    REQUIRE_THROWS_AS(shooter.do_intersect(K::Segment_2(P(2, 2), P(2, 2))), std::invalid_argument);
    const Ray_shooting_2<K> empty;
    REQUIRE_THROWS_AS(empty.first_intersection(K::Ray_2(P(2, 2), P(2, 2))), std::invalid_argument);
  }
}

TEMPLATE_LIST_TEST_CASE("first_intersections equals the one-by-one queries, sequential and parallel", "[facade]", Exact_predicates_kernels)
{
  using K = TestType;
  using P = typename K::Point_2;
  std::mt19937 rng(3);
  const std::vector<Box> boxes = integer_scene(rng, 300, 40);
  const auto rects = kernel_rectangles<K>(boxes);
  const std::vector<Shot> shots = grid_shots(rng, 3000, 40);
  std::vector<typename K::Ray_2> rays;
  std::vector<typename K::Segment_2> segments;
  for (const Shot& s : shots) {
    rays.emplace_back(P(s.px, s.py), P(s.qx, s.qy));
    segments.emplace_back(P(s.px, s.py), P(s.qx, s.qy));
  }
  const auto check = [&](const auto& shooter) {
    using Answer = std::optional<typename std::decay_t<decltype(shooter)>::Intersection>;
    std::vector<Answer> sequential, parallel, seg_parallel;
    shooter.first_intersections(rays.begin(), rays.end(), std::back_inserter(sequential));
    shooter.template first_intersections<CGAL::Parallel_tag>(rays.begin(), rays.end(), std::back_inserter(parallel));
    shooter.template first_intersections<CGAL::Parallel_tag>(segments.begin(), segments.end(), std::back_inserter(seg_parallel));
    REQUIRE(sequential.size() == rays.size());
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Answer one = shooter.first_intersection(rays[i]), seg = shooter.first_intersection(segments[i]);
      REQUIRE(sequential[i] == one);
      REQUIRE(parallel[i] == one);
      REQUIRE(seg_parallel[i] == seg);
    }
  };
  check(Ray_shooting_2<K>(rects.begin(), rects.end()));
  check(Ray_shooting_2<K, std::size_t, Sorted_list_tracer_2<Ray_shooting_traits_2<K>>>(rects.begin(), rects.end()));
}

namespace {

// The hand-worked scene of the all-intersections test, ray from (-1, 1) to +x: rectangles 3 and 4 (a point)
// contain the origin, 1 is entered at x = 0, 0 at x = 1 (the side it shares with 1), 2 at its corner (3, 1)
// and then along its bottom side.
template <class K, class Shooter>
void check_hand_worked_order(const Shooter& shooter)
{
  using P = typename K::Point_2;
  const typename K::Ray_2 ray(P(-1, 1), P(0, 1));
  const typename K::Segment_2 seg(P(-1, 1), P(1, 1));
  std::vector<std::size_t> ids;
  shooter.all_intersected_primitives(ray, std::back_inserter(ids));
  REQUIRE(ids == std::vector<std::size_t>{3, 4, 1, 0, 2});
  ids.clear();
  shooter.all_intersected_primitives(seg, std::back_inserter(ids));  // 0 is touched at the target
  REQUIRE(ids == std::vector<std::size_t>{3, 4, 1, 0});
  ids.clear();
  shooter.all_intersected_primitives(ray, std::back_inserter(ids), [](std::size_t id) { return id == 1 || id == 4; });
  REQUIRE(ids == std::vector<std::size_t>{3, 0, 2});
  std::vector<typename Shooter::Intersection> met;
  shooter.all_intersections(ray, std::back_inserter(met));
  REQUIRE(met.size() == 5);
  const P want[5] = {P(-1, 1), P(-1, 1), P(0, 1), P(1, 1), P(3, 1)};
  for (std::size_t k = 0; k < 5; ++k) REQUIRE(met[k].first == want[k]);
  REQUIRE(shooter.number_of_intersected_primitives(typename K::Segment_2(P(5, 1), P(6, 1))) == 0);
  REQUIRE(shooter.number_of_intersected_primitives(typename K::Ray_2(P(5, 1), P(4, 1))) == 5);  // 2, 0, 1, 3, 4
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("all_intersections lists every rectangle met, in exact order along the query", "[facade]", Exact_predicates_kernels)
{
  using K = TestType;
  using P = typename K::Point_2;
  using Traits = Ray_shooting_traits_2<K>;
  const std::vector<typename K::Iso_rectangle_2> rects = {{P(1, 0), P(2, 2)}, {P(0, 0), P(1, 2)}, {P(3, 1), P(4, 3)}, {P(-2, 0), P(0, 2)}, {P(-1, 1), P(-1, 1)}};
  check_hand_worked_order<K>(Ray_shooting_2<K>(rects.begin(), rects.end()));
  check_hand_worked_order<K>(Ray_shooting_2<K, std::size_t, Bvh_tracer_2<Traits>>(rects.begin(), rects.end()));
  check_hand_worked_order<K>(Ray_shooting_2<K, std::size_t, Staircase_tracer_2<Traits>>(rects.begin(), rects.end()));
  check_hand_worked_order<K>(Ray_shooting_2<K, std::size_t, Uniform_grid_tracer_2<Traits>>(rects.begin(), rects.end()));
  check_hand_worked_order<K>(Ray_shooting_2<K, std::size_t, Brute_force_tracer_2<Traits>>(rects.begin(), rects.end()));
  check_hand_worked_order<K>(Ray_shooting_2<K, std::size_t, Sorted_list_tracer_2<Traits>>(rects.begin(), rects.end()));

  // Ids of the tool's own come back in the same order; an empty set meets nothing.
  using Cell = std::pair<typename K::Iso_rectangle_2, std::string>;
  std::vector<Cell> cells;
  for (std::size_t i = 0; i < rects.size(); ++i) cells.emplace_back(rects[i], std::string(1, char('a' + i)));
  const Ray_shooting_2<K, std::string> named(cells.begin(), cells.end(), CGAL::First_of_pair_property_map<Cell>(), CGAL::Second_of_pair_property_map<Cell>());
  std::vector<std::string> names;
  named.all_intersected_primitives(typename K::Ray_2(P(-1, 1), P(0, 1)), std::back_inserter(names), [](const std::string& id) { return id == "b"; });
  REQUIRE(names == std::vector<std::string>{"d", "e", "a", "c"});
  names.clear();
  named.all_intersected_primitives(P(1, 1), std::back_inserter(names));
  REQUIRE(names == std::vector<std::string>{"a", "b"});  // on a's left side and b's right side
  names.clear();
  named.all_intersected_primitives(P(1, 1), std::back_inserter(names), [](const std::string& id) { return id == "a"; });
  REQUIRE(names == std::vector<std::string>{"b"});
  REQUIRE(named.first_intersected_primitive(P(-1, 1)) == std::optional<std::string>("d"));  // d and e: d comes first
  const Ray_shooting_2<K> none;
  REQUIRE(none.number_of_intersected_primitives(typename K::Ray_2(P(0, 0), P(1, 1))) == 0);
  REQUIRE(!none.do_intersect(P(0, 0)));
  REQUIRE(!none.first_intersection(P(0, 0)));
  REQUIRE_THROWS_AS(none.number_of_intersected_primitives(typename K::Segment_2(P(0, 0), P(0, 0))), std::invalid_argument);
}

TEST_CASE("Point queries are exact under the double kernel too: coordinate comparisons only", "[facade][double]")
{
  using K = Kernel_double;
  using Traits = Ray_shooting_traits_2<K>;
  std::mt19937 rng(20261226);
  for (int scene = 0; scene < 20; ++scene) {
    const int size = 4 + scene % 5;
    const auto [rects, exact_rects] = integer_case<K>(rng, 1 + scene % 13, size);
    const Ray_shooting_2<K> shooter(rects.begin(), rects.end());
    const Ray_shooting_2<K, std::size_t, Bvh_tracer_2<Traits>> bvh(rects.begin(), rects.end());
    const Ray_shooting_2<K, std::size_t, Uniform_grid_tracer_2<Traits>> grid(rects.begin(), rects.end());
    const Ray_shooting_2<K, std::size_t, Staircase_tracer_2<Traits>> tr1(rects.begin(), rects.end());
    const Ray_shooting_2<K, std::size_t, Sorted_list_tracer_2<Traits>> tr3(rects.begin(), rects.end());
    for (int ix = -1; ix <= 2 * size + 8; ++ix)
      for (int iy = -1; iy <= 2 * size + 8; ++iy) {
        const double x = ix / 2.0, y = iy / 2.0;
        check_point_against_oracle<K>(shooter, exact_rects, x, y, skip_nothing);
        check_point_against_oracle<K>(bvh, exact_rects, x, y, skip_nothing);
        check_point_against_oracle<K>(grid, exact_rects, x, y, skip_nothing);
        check_point_against_oracle<K>(tr1, exact_rects, x, y, [](std::size_t i) { return i % 2 == 1; });
        check_point_against_oracle<K>(tr3, exact_rects, x, y, skip_nothing);
      }
  }
}

TEST_CASE("all_intersections under the double kernel: well-formed lists, whatever its rounding decides", "[facade][double]")
{
  // Rounded predicates may decide wrongly, so nothing is compared with the exact answers; but every list
  // names each rectangle once, and each point lies in its rectangle (the hierarchy and the grid sort by the
  // rounded t, TR1 repeats its first hit).
  using K = Kernel_double;
  using Traits = Ray_shooting_traits_2<K>;
  std::mt19937 rng(20261225);
  for (int scene = 0; scene < 20; ++scene) {
    const std::vector<Box> boxes = integer_scene(rng, 1 + scene % 13, 4 + scene % 5);
    const auto rects = kernel_rectangles<K>(boxes);
    const Ray_shooting_2<K, std::size_t, Bvh_tracer_2<Traits>> bvh(rects.begin(), rects.end());
    const Ray_shooting_2<K, std::size_t, Uniform_grid_tracer_2<Traits>> grid(rects.begin(), rects.end());
    const Ray_shooting_2<K, std::size_t, Staircase_tracer_2<Traits>> tr1(rects.begin(), rects.end());
    std::uniform_real_distribution<double> coord(-1, 10);
    for (int shot = 0; shot < 60; ++shot) {
      const K::Point_2 p(coord(rng), coord(rng)), q(coord(rng), coord(rng));  // arbitrary doubles: the rounding is real
      if (p == q) continue;
      INFO("from (" << p << ") through (" << q << ")");
      const auto well_formed = [&](const auto& shooter, const auto& query) {
        std::vector<std::pair<K::Point_2, std::size_t>> met;
        shooter.all_intersections(query, std::back_inserter(met));
        std::vector<std::size_t> ids;
        for (const auto& [point, id] : met) {
          REQUIRE(id < rects.size());
          CHECK(rects[id].has_on_bounded_side(point) | rects[id].has_on_boundary(point));
          ids.push_back(id);
        }
        std::sort(ids.begin(), ids.end());
        CHECK(std::adjacent_find(ids.begin(), ids.end()) == ids.end());
        CHECK(shooter.number_of_intersected_primitives(query) == met.size());
      };
      well_formed(bvh, K::Ray_2(p, q));
      well_formed(bvh, K::Segment_2(p, q));
      well_formed(grid, K::Ray_2(p, q));
      well_formed(grid, K::Segment_2(p, q));
      well_formed(tr1, K::Ray_2(p, q));
    }
  }
}
