// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// A scene with materials, emitters and lights (docs/simulate.md); read by io/optical_scene_io.h.
#ifndef STAIRCAST_SIMULATE_OPTICAL_SCENE_2_H
#define STAIRCAST_SIMULATE_OPTICAL_SCENE_2_H

#include <staircast/kernel/Query_ray_2.h>
#include <staircast/kernel/Scene_2.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace staircast {

enum class Material_type : std::uint8_t { absorber, mirror, glass };

template <class FT>
struct Material_2 {
  std::string name;
  Material_type type = Material_type::absorber;
  FT ior = FT(1);  // glass only
};

template <class FT>
struct Emitter_2 {
  Query_ray_2<FT> ray;  // for a fan: the origin, direction unused
  std::size_t fan_count = 0;  // 0: a single ray
};

template <class FT>
struct Light_2 {
  FT x, y;
};

template <class FT>
struct Optical_scene_2 {
  Scene_2<FT> geometry;
  std::vector<Material_2<FT>> materials;   // [0] absorber, [1] mirror, [2] glass, then the file's own
  std::vector<std::size_t> material_of;    // per rectangle, an index into materials
  std::vector<Emitter_2<FT>> emitters;
  std::vector<Light_2<FT>> lights;
  int max_depth = 16;

  const Material_2<FT>& material(std::size_t rect) const { return materials[material_of[rect]]; }
  bool uses(Material_type t) const
  {
    for (std::size_t m : material_of)
      if (materials[m].type == t) return true;
    return false;
  }
  // f(ray) for every emitted ray in order: a fan expands into its rays.
  template <class F>
  void for_each_emitted_ray(F f) const
  {
    for (const auto& e : emitters) {
      if (e.fan_count == 0) {
        f(e.ray);
        continue;
      }
      for (std::size_t k = 0; k < e.fan_count; ++k) {
        const double a = 2 * M_PI * static_cast<double>(k) / static_cast<double>(e.fan_count);
        double dx = std::cos(a), dy = std::sin(a);
        if (std::fabs(dx) < 1e-15) dx = 0;  // exact axis directions where the angle is a right angle
        if (std::fabs(dy) < 1e-15) dy = 0;
        f(Query_ray_2<FT>(e.ray.ox, e.ray.oy, FT(dx), FT(dy)));
      }
    }
  }
  // The emitted rays in order.
  std::vector<Query_ray_2<FT>> emitted_rays() const
  {
    std::vector<Query_ray_2<FT>> rays;
    for_each_emitted_ray([&](const Query_ray_2<FT>& r) { rays.push_back(r); });
    return rays;
  }
};

}  // namespace staircast

#endif
