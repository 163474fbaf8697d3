// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The exact mirror path of scenes/hall_of_mirrors.json from C++: the scene read with its materials, the
// simulator over TR1 under Epeck, and the first emitter's path (from (5, 0) in direction (7, 3), between
// the mirror faces x = 0 and x = 10) checked against its closed form, worked out by hand: the k-th bounce
// is on x = 10 for odd k and on x = 0 for even k, at y = 15/7 + (k - 1) * 30/7, while that is at most 4275
// (the mirrors' top): 998 bounces, the last at y = 4275 exactly, the mirror's corner; then the ray leaves
// the box.
#include <staircast/io/optical_scene_io.h>
#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/simulate/Simulator_2.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <iostream>
#include <string>

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = K::FT;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : STAIRCAST_SOURCE_DIR "/scenes/hall_of_mirrors.json";
  // Number_reading::exact: the decimals of the file read as the rationals they write.
  const staircast::Optical_scene_2<FT> scene = staircast::read_optical_scene<FT>(path, staircast::Number_reading::exact);
  const staircast::Simulator_2<staircast::Ray_shooting_traits_2<K>> simulator(scene);
  const auto paths = simulator.simulate();
  const auto& first = paths.front();

  std::size_t agree = 0;
  for (std::size_t k = 1; k <= first.events.size(); ++k) {
    const auto& e = first.events[k - 1];
    const FT y = FT(15) / 7 + FT(static_cast<int>(k) - 1) * 30 / 7;
    if (y > 4275) break;
    const FT x = k % 2 == 1 ? FT(10) : FT(0);
    if (e.x != x || e.y != y || !e.exact) break;
    ++agree;
  }
  const auto& last = first.events.back();
  std::cout << path.substr(path.find_last_of('/') + 1) << ": " << paths.size() << " emitters; the first path has " << first.events.size()
            << " events and ends by " << staircast::to_string(first.end) << '\n'
            << "its bounces 1.." << agree << " are the closed form's points exactly; the last event: (" << CGAL::to_double(last.x) << ", "
            << CGAL::to_double(last.y) << "), " << staircast::to_string(last.feature) << '\n';
  const bool ok = agree == 998 && first.events.size() == 999 && first.end == staircast::Path_end::exit;
  std::cout << (ok ? "the exact path: 998 bounces as worked out by hand, then out of the box" : "THE PATH LEAVES THE CLOSED FORM") << '\n';
  return ok ? 0 : 1;
}
