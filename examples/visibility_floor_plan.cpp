// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The exact visibility polygon of a viewpoint in a floor plan with rectangular obstacles, from first-hit
// queries: one ray at every corner of every obstacle and of the room; a ray that reaches its corner and
// only grazes the obstacle there is continued past it (the far end of the shadow's edge). The vertices,
// ordered by angle around the viewpoint, are the polygon. Its area is checked against CGAL's Visibility_2
// (triangular expansion) on the same floor plan; both are exact under Epeck.
#include <staircast/Ray_shooting_2.h>

#include <CGAL/Arr_naive_point_location.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Triangular_expansion_visibility_2.h>

#include <algorithm>
#include <iostream>
#include <vector>

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = K::Point_2;
using Box = K::Iso_rectangle_2;

namespace {

// Angular order around v, counterclockwise from the +x axis; points in the same direction compare equal.
struct By_angle {
  Point v;
  static bool lower_half(const K::Vector_2& d) { return d.y() < 0 || (d.y() == 0 && d.x() < 0); }
  bool operator()(const Point& a, const Point& b) const
  {
    const bool ha = lower_half(a - v), hb = lower_half(b - v);
    if (ha != hb) return hb;
    return CGAL::orientation(v, a, b) == CGAL::LEFT_TURN;
  }
};

// Does the ray in direction d through corner c of the closed box enter its interior there?
bool enters_at_corner(const Box& r, const Point& c, const K::Vector_2& d)
{
  const CGAL::Sign inward_x = c.x() == r.xmin() ? CGAL::POSITIVE : CGAL::NEGATIVE;
  const CGAL::Sign inward_y = c.y() == r.ymin() ? CGAL::POSITIVE : CGAL::NEGATIVE;
  return CGAL::sign(d.x()) == inward_x && CGAL::sign(d.y()) == inward_y;
}

std::vector<Point> corners(const Box& r) { return {r.vertex(0), r.vertex(1), r.vertex(2), r.vertex(3)}; }

// The vertices of the visibility polygon of v among `boxes` (walls included), counterclockwise.
std::vector<Point> visibility_polygon(const std::vector<Box>& boxes, const std::vector<Point>& targets, const Point& v)
{
  const staircast::Ray_shooting_2<K> shooter(boxes.begin(), boxes.end());
  std::vector<Point> vertices;
  for (const Point& c : targets) {
    const auto hit = shooter.first_intersection(K::Ray_2(v, c));
    if (!hit || hit->first != c) continue;  // the corner is hidden
    const Box& r = boxes[hit->second];
    const bool at_corner = (c.x() == r.xmin() || c.x() == r.xmax()) && (c.y() == r.ymin() || c.y() == r.ymax());
    if (!at_corner || enters_at_corner(r, c, c - v)) {
      vertices.push_back(c);
      continue;
    }
    // Grazing: the ray goes on past the corner, its own box skipped, to the far end of the shadow's edge.
    const std::size_t own = hit->second;
    const auto beyond = shooter.first_intersection(K::Ray_2(c, c + (c - v)), [own](std::size_t id) { return id == own; });
    const Point far = beyond->first;  // the walls close the room: something is always met
    // Counterclockwise, the side of the ray the box lies on comes second.
    const bool box_on_left = CGAL::orientation(v, c, CGAL::midpoint(r.min(), r.max())) == CGAL::LEFT_TURN;
    if (box_on_left) {
      vertices.push_back(far);
      vertices.push_back(c);
    } else {
      vertices.push_back(c);
      vertices.push_back(far);
    }
  }
  std::stable_sort(vertices.begin(), vertices.end(), By_angle{v});
  return vertices;
}

// CGAL's own answer: the room with its obstacles as an arrangement, the face that holds v, and the
// regularized visibility polygon by triangular expansion.
K::FT visibility_area_by_cgal(const Box& room, const std::vector<Box>& obstacles, const Point& v)
{
  using Traits = CGAL::Arr_segment_traits_2<K>;
  using Arrangement = CGAL::Arrangement_2<Traits>;
  std::vector<K::Segment_2> segments;
  const auto add_outline = [&](const Box& r) {
    for (int i = 0; i < 4; ++i) segments.emplace_back(r.vertex(i), r.vertex(i + 1));
  };
  add_outline(room);
  for (const Box& o : obstacles) add_outline(o);
  Arrangement environment;
  CGAL::insert_non_intersecting_curves(environment, segments.begin(), segments.end());
  CGAL::Arr_naive_point_location<Arrangement> locator(environment);
  const auto located = locator.locate(v);
  const Arrangement::Face_const_handle* face = boost::get<Arrangement::Face_const_handle>(&located);
  CGAL::Triangular_expansion_visibility_2<Arrangement, CGAL::Tag_true> visibility(environment);
  Arrangement output;
  const Arrangement::Face_handle visible = visibility.compute_visibility(v, *face, output);
  CGAL::Polygon_2<K> polygon;
  Arrangement::Ccb_halfedge_circulator e = visible->outer_ccb(), first = e;
  do polygon.push_back(e->source()->point());
  while (++e != first);
  return polygon.area();
}

}  // namespace

int main()
{
  const Box room(Point(0, 0), Point(20, 12));
  const std::vector<Box> obstacles = {{Point(2, 2), Point(4, 3)},     {Point(6, 1), Point(7, 5)},   {Point(9, 7), Point(13, 8)},
                                      {Point(15, 2), Point(17, 4)},   {Point(3, 8), Point(5, 10)},  {Point(11, 3), Point(12, 4)},
                                      {Point(16, 8), Point(18, 11)},  {Point(8.5, 9.5), Point(9.5, 10.5)}};
  const Point viewpoint(8.3, 5.7);

  // The walls: four boxes around the room, so that every ray meets something.
  std::vector<Box> boxes = obstacles;
  boxes.emplace_back(Point(-1, -1), Point(0, 13));
  boxes.emplace_back(Point(20, -1), Point(21, 13));
  boxes.emplace_back(Point(-1, -1), Point(21, 0));
  boxes.emplace_back(Point(-1, 12), Point(21, 13));
  std::vector<Point> targets = corners(room);
  for (const Box& o : obstacles)
    for (const Point& c : corners(o)) targets.push_back(c);

  const std::vector<Point> vertices = visibility_polygon(boxes, targets, viewpoint);
  const CGAL::Polygon_2<K> polygon(vertices.begin(), vertices.end());
  const K::FT area = polygon.area();
  const K::FT cgal_area = visibility_area_by_cgal(room, obstacles, viewpoint);
  std::cout << "visibility polygon of (8.3, 5.7): " << vertices.size() << " vertices, simple: " << (polygon.is_simple() ? "yes" : "no")
            << ", area " << CGAL::to_double(area) << '\n'
            << "CGAL Visibility_2 (triangular expansion): area " << CGAL::to_double(cgal_area) << '\n';
  const bool same = polygon.is_simple() && area == cgal_area;
  std::cout << (same ? "the areas are equal (exactly)" : "THE AREAS DIFFER") << '\n';
  return same ? 0 : 1;
}
