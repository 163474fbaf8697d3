// Built against an installed staircast: the headers come from <prefix>/include/staircast/. The interface's
// snippet of docs/manual.md, as written, for each of the three exact kernels, and a lower-level tracer.
#include <staircast/Ray_shooting_2.h>
#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/trace/Brute_force_tracer_2.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <iostream>
#include <iterator>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace {

bool check(bool ok, const char* what)
{
  if (!ok) std::cout << "consumer: WRONG ANSWER: " << what << '\n';
  return ok;
}

// One block per kernel: the snippet needs a concrete K (no `template` keyword before first_intersections).
#define STAIRCAST_SNIPPET(KERNEL, FUNCTION)                                                                      \
  bool FUNCTION()                                                                                                \
  {                                                                                                              \
    using K = KERNEL;                                                                                            \
    const K::Point_2 p(0, 0.5), q(1, 0.5);                                                                       \
    std::vector<K::Iso_rectangle_2> boxes;                                                                       \
    for (int i = 0; i < 10; ++i) boxes.emplace_back(K::Point_2(2 * i + 1, 0), K::Point_2(2 * i + 2, 1));         \
    const K::Ray_2 ray(p, q);                                                                                    \
    const std::vector<K::Ray_2> rays(5, ray);                                                                    \
    std::vector<std::optional<std::pair<K::Point_2, std::size_t>>> out;                                          \
    std::vector<std::pair<K::Point_2, std::size_t>> met;                                                         \
    std::vector<std::size_t> ids;                                                                                \
                                                                                                                 \
    staircast::Ray_shooting_2<K> shooter(boxes.begin(), boxes.end());                                            \
    std::optional<std::pair<K::Point_2, std::size_t>> h = shooter.first_intersection(K::Ray_2(p, q));            \
    std::optional<std::pair<K::Point_2, std::size_t>> s = shooter.first_intersection(K::Segment_2(p, q));        \
    std::optional<std::size_t> id = shooter.first_intersected_primitive(K::Ray_2(p, q));                         \
    bool blocked = shooter.do_intersect(K::Segment_2(p, q));                                                     \
    auto past = shooter.first_intersection(ray, [](std::size_t id) { return id == 7; });                         \
    staircast::Ray_hit_2<K::FT> full = shooter.first_hit(ray);                                                   \
    shooter.first_intersections<CGAL::Parallel_tag>(rays.begin(), rays.end(), std::back_inserter(out));          \
    shooter.all_intersections(K::Segment_2(p, q), std::back_inserter(met));                                      \
    shooter.all_intersected_primitives(K::Segment_2(p, q), std::back_inserter(ids));                             \
    std::size_t crossed = shooter.number_of_intersected_primitives(K::Segment_2(p, q));                          \
    bool covered = shooter.do_intersect(p);                                                                      \
    std::vector<std::size_t> holding;                                                                            \
    shooter.all_intersected_primitives(q, std::back_inserter(holding));                                          \
    std::size_t n = shooter.size();                                                                              \
    bool e = shooter.empty();                                                                                    \
    staircast::Ray_shooting_2<K> grown(boxes.begin(), boxes.begin() + 5);                                        \
    grown.insert(boxes.begin() + 5, boxes.end());                                                                \
    const bool grown_ok = grown.size() == 10 && grown.number_of_intersected_primitives(ray) == 10;               \
    grown.clear();                                                                                               \
                                                                                                                 \
    using Cell = std::pair<K::Iso_rectangle_2, std::string>;                                                     \
    const std::vector<Cell> cells = {{boxes[0], "first"}, {boxes[1], "second"}};                                 \
    staircast::Ray_shooting_2<K, std::string> named(cells.begin(), cells.end(),                                  \
                                                    CGAL::First_of_pair_property_map<Cell>(),                    \
                                                    CGAL::Second_of_pair_property_map<Cell>());                  \
    const auto named_id = named.first_intersected_primitive(ray, [](const std::string& i) { return i == "first"; }); \
                                                                                                                 \
    return check(h && h->second == 0 && h->first == K::Point_2(1, 0.5), "ray") &&                                \
           check(s && s->second == 0, "segment ending on the first side") &&                                     \
           check(id && *id == 0 && blocked, "primitive, blocked") &&                                             \
           check(past && past->second == 0, "skip of an id that is not first") &&                                \
           check(full.is_hit() && full.feature() == staircast::Hit_feature::left && full.t() == 1, "first_hit") &&   \
           check(out.size() == 5 && out[4] == h, "batch") && check(n == 10 && !e, "size") &&                     \
           check(met.size() == 1 && met[0] == *h && ids == std::vector<std::size_t>{0} && crossed == 1,           \
                 "all intersections of the segment touching the first side") &&                                 \
           check(shooter.number_of_intersected_primitives(ray) == 10, "all intersections of the ray") &&          \
           check(!covered && holding == std::vector<std::size_t>{0}, "points: p in none, q on the first side") &&    \
           check(grown_ok && grown.empty(), "insert, clear") &&                                                  \
           check(named_id && *named_id == "second", "property maps");                                            \
  }

STAIRCAST_SNIPPET(CGAL::Exact_predicates_inexact_constructions_kernel, snippet_epick)
STAIRCAST_SNIPPET(CGAL::Exact_predicates_exact_constructions_kernel, snippet_epeck)
STAIRCAST_SNIPPET(CGAL::Simple_cartesian<CGAL::Exact_rational>, snippet_exact)

}  // namespace

int main()
{
  using Traits = staircast::Ray_shooting_traits_2<CGAL::Exact_predicates_inexact_constructions_kernel>;
  staircast::Scene_2<double> scene({{1, 0, 2, 1}, {0, 0, 1, 1}});
  const staircast::Brute_force_tracer_2<Traits> tracer(scene);
  // Through the shared corner (1, 1): both rectangles are met at t = 1; the least index wins.
  const auto hit = tracer.first_hit({0, 3, 1, -2});
  const bool low_level = check(hit.is_hit() && hit.rectangle() == 0 && hit.feature() == staircast::Hit_feature::corner && hit.t() == 1,
                               "tracer");
  const bool ok = low_level && snippet_epick() && snippet_epeck() && snippet_exact();
  std::cout << (ok ? "consumer: ok" : "consumer: failed") << '\n';
  return ok ? 0 : 1;
}
