// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Where two routed layers of a VLSI layout cross: for every wire of scenes/real/gcd_nangate45_routed_metal3.csv,
// the wires of the metal2 layer that its centre line meets, from one end to the other, in order along it
// (all_intersected_primitives of a segment; a wire touched at an end or along a side counts). Prints how many
// metal3 wires cross how many metal2 wires; checks every list against the brute force (TR2) through the same
// interface.
#include <staircast/Ray_shooting_2.h>
#include <staircast/io/scene_io.h>
#include <staircast/trace/Brute_force_tracer_2.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <iomanip>
#include <iostream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;

namespace {

std::vector<K::Iso_rectangle_2> wires_of(const std::string& path)
{
  const staircast::Scene_2<double> scene = staircast::read_scene<double>(path);
  std::vector<K::Iso_rectangle_2> wires;
  for (const auto& r : scene.rectangles()) wires.emplace_back(Point(r.xmin, r.ymin), Point(r.xmax, r.ymax));
  return wires;
}

}  // namespace

int main(int argc, char** argv)
{
  const std::string lower = argc > 2 ? argv[1] : STAIRCAST_SOURCE_DIR "/scenes/real/gcd_nangate45_routed_metal2.csv";
  const std::string upper = argc > 2 ? argv[2] : STAIRCAST_SOURCE_DIR "/scenes/real/gcd_nangate45_routed_metal3.csv";
  const std::vector<K::Iso_rectangle_2> metal2 = wires_of(lower), metal3 = wires_of(upper);

  const staircast::Ray_shooting_2<K> shooter(metal2.begin(), metal2.end());
  using Brute_force = staircast::Brute_force_tracer_2<staircast::Ray_shooting_traits_2<K>>;
  const staircast::Ray_shooting_2<K, std::size_t, Brute_force> oracle(metal2.begin(), metal2.end());

  std::map<std::size_t, std::size_t> wires_by_crossings;  // crossings -> metal3 wires
  std::size_t crossings = 0, dots = 0, disagreements = 0;
  std::vector<std::size_t> crossed, expected;
  for (const K::Iso_rectangle_2& w : metal3) {
    // The centre line along the wire's longer side (the halves of integers are exact doubles).
    const bool horizontal = w.xmax() - w.xmin() >= w.ymax() - w.ymin();
    const double cx = (w.xmin() + w.xmax()) / 2, cy = (w.ymin() + w.ymax()) / 2;
    const Point from = horizontal ? Point(w.xmin(), cy) : Point(cx, w.ymin());
    const Point to = horizontal ? Point(w.xmax(), cy) : Point(cx, w.ymax());
    if (from == to) {  // a square via pad of zero size has no centre line
      ++dots;
      continue;
    }
    const K::Segment_2 centre(from, to);
    crossed.clear();
    shooter.all_intersected_primitives(centre, std::back_inserter(crossed));
    expected.clear();
    oracle.all_intersected_primitives(centre, std::back_inserter(expected));
    disagreements += crossed != expected;
    crossings += crossed.size();
    wires_by_crossings[crossed.size()] += 1;
  }

  std::cout << upper.substr(upper.find_last_of('/') + 1) << " over " << lower.substr(lower.find_last_of('/') + 1) << ": " << metal3.size()
            << " wires over " << metal2.size() << "; " << crossings << " crossings; wires of zero size, without a centre line: " << dots << '\n';
  std::cout << "metal2 wires crossed   metal3 wires\n";
  for (const auto& [count, wires] : wires_by_crossings) std::cout << std::setw(20) << count << std::setw(15) << wires << '\n';
  std::cout << metal3.size() - dots << " lists checked against the brute force: " << disagreements << " disagree\n";
  return disagreements == 0 && crossings > 0 ? 0 : 1;
}
