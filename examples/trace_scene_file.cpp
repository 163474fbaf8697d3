// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Tracing the rays of a file through the scene of a file with the rich API: the readers of io/ (errors as
// FILE:LINE: problem), Staircase_tracer_2 under Epeck on the rays exactly as written (origin and
// direction: no second point is rounded), trace_batch on every core, and each Ray_hit_2 printed with its
// rectangle, feature, exact t and point. Checks every answer against the brute force (TR2).
//
//   example_trace_scene_file [SCENE.csv RAYS.csv]
#include <staircast/io/scene_io.h>
#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/trace/Brute_force_tracer_2.h>
#include <staircast/trace/Staircase_tracer_2.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <iostream>
#include <string>
#include <vector>

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Traits = staircast::Ray_shooting_traits_2<K>;
using FT = K::FT;

int main(int argc, char** argv)
{
  const std::string scene_path = argc > 2 ? argv[1] : STAIRCAST_SOURCE_DIR "/scenes/real/gcd_nangate45_routed_metal2.csv";
  const std::string rays_path = argc > 2 ? argv[2] : STAIRCAST_SOURCE_DIR "/examples/data/metal2_rays.csv";
  try {
    const staircast::Scene_2<FT> scene = staircast::read_scene<FT>(scene_path);
    const std::vector<staircast::Query_ray_2<FT>> rays = staircast::read_rays<FT>(rays_path);
    const staircast::Staircase_tracer_2<Traits> tracer(scene);
    const staircast::Brute_force_tracer_2<Traits> brute_force(scene);
    const std::vector<staircast::Ray_hit_2<FT>> hits = tracer.trace_batch(rays);

    std::size_t met = 0, disagreements = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const staircast::Ray_hit_2<FT>& h = hits[i];
      const staircast::Ray_hit_2<FT> expected = brute_force.first_hit(rays[i]);
      const bool same = h.same_answer(expected) && (h.is_miss() || (h.t() == expected.t() && h.x() == expected.x() && h.y() == expected.y()));
      disagreements += !same;
      if (!h.is_hit()) continue;
      ++met;
      if (met <= 5)
        std::cout << "ray " << i << ": rectangle " << h.rectangle() << ", " << staircast::to_string(h.feature()) << ", t = "
                  << CGAL::exact(h.t()) << ", at (" << CGAL::to_double(h.x()) << ", " << CGAL::to_double(h.y()) << ")\n";
    }
    std::cout << scene.size() << " rectangles, " << rays.size() << " rays: " << met << " hit a rectangle, " << rays.size() - met
              << " leave the box; " << disagreements << " differ from the brute force\n";
    return disagreements == 0 ? 0 : 1;
  } catch (const staircast::Input_error& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
}
