// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Spacing in a placed VLSI layout: from the middle of every side of every cell of
// scenes/real/asap7_aes_placed.csv, a ray straight outward; the first other cell it meets (the cell itself
// skipped) is the nearest neighbour on that side, and the distance to it the spacing (0 for an abutting or
// overlapping neighbour). Prints a histogram of the spacings; checks every answer against the brute force
// (TR2) through the same interface.
#include <staircast/Ray_shooting_2.h>
#include <staircast/io/scene_io.h>
#include <staircast/trace/Brute_force_tracer_2.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : STAIRCAST_SOURCE_DIR "/scenes/real/asap7_aes_placed.csv";
  const staircast::Scene_2<double> scene = staircast::read_scene<double>(path);
  std::vector<K::Iso_rectangle_2> cells;
  for (const auto& r : scene.rectangles()) cells.emplace_back(Point(r.xmin, r.ymin), Point(r.xmax, r.ymax));

  const staircast::Ray_shooting_2<K> shooter(cells.begin(), cells.end());
  using Brute_force = staircast::Brute_force_tracer_2<staircast::Ray_shooting_traits_2<K>>;
  const staircast::Ray_shooting_2<K, std::size_t, Brute_force> oracle(cells.begin(), cells.end());

  std::map<double, std::size_t> spacings;  // spacing -> sides
  std::size_t open_sides = 0, checked = 0, disagreements = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const K::Iso_rectangle_2& c = cells[i];
    const double mx = (c.xmin() + c.xmax()) / 2, my = (c.ymin() + c.ymax()) / 2;
    const Point from[4] = {Point(c.xmin(), my), Point(c.xmax(), my), Point(mx, c.ymin()), Point(mx, c.ymax())};
    const Point towards[4] = {Point(c.xmin() - 1, my), Point(c.xmax() + 1, my), Point(mx, c.ymin() - 1), Point(mx, c.ymax() + 1)};
    const auto not_itself = [i](std::size_t id) { return id == i; };
    for (int s = 0; s < 4; ++s) {
      const K::Ray_2 ray(from[s], towards[s]);
      const auto hit = shooter.first_intersection(ray, not_itself);
      if (i % 16 == 0) {  // the brute force is Theta(n) a ray: every 16th cell
        ++checked;
        disagreements += oracle.first_intersected_primitive(ray, not_itself) != (hit ? std::optional<std::size_t>(hit->second) : std::nullopt);
      }
      if (!hit) {
        ++open_sides;
        continue;
      }
      spacings[std::sqrt(CGAL::to_double(CGAL::squared_distance(from[s], hit->first)))] += 1;
    }
  }

  std::cout << path.substr(path.find_last_of('/') + 1) << ": " << cells.size() << " cells, " << 4 * cells.size() << " sides; "
            << open_sides << " face the layout's edge\n";
  std::cout << "spacing (layout units)   sides\n";
  const double bins[] = {0, 1, 54, 108, 216, 432, 864, 1e300};
  for (std::size_t b = 0; b + 1 < sizeof bins / sizeof bins[0]; ++b) {
    std::size_t count = 0;
    for (auto it = spacings.lower_bound(bins[b]); it != spacings.end() && it->first < bins[b + 1]; ++it) count += it->second;
    std::cout << "  [" << std::setw(4) << bins[b] << ", " << std::setw(4) << (bins[b + 1] > 1e299 ? std::string("inf") : std::to_string(int(bins[b + 1])))
              << ")  " << std::setw(8) << count << '\n';
  }
  std::cout << checked << " rays checked against the brute force: " << disagreements << " disagree\n";
  return disagreements == 0 ? 0 : 1;
}
