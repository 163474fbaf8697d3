// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Intel Embree 3 (Debian's libembree-dev) as the float speed reference, in two configurations:
// - boxes (the default, Embree's best here): one user-geometry primitive per rectangle, its bounds the
//   rectangle (z in [-1, 1]), its intersection a float slab test in the plane that answers t = 0 for an
//   origin inside, as the contract does;
// - quads: the rectangle's four sides as four quads standing in z = 0 (from z = -1 to z = 1), Embree's own
//   watertight quad test; an origin inside sees the far wall.
// A ray travels in z = 0. Embree works in single precision: coordinates and directions are rounded to float.
// Compiled in apps/peers/Embree_tracer.cpp only (the Embree headers stay out of the rest).
#ifndef STAIRCAST_APPS_PEERS_EMBREE_TRACER_H
#define STAIRCAST_APPS_PEERS_EMBREE_TRACER_H

#include "Peer_hit.h"

#include <cstddef>
#include <memory>

namespace staircast_peers {

class Embree_tracer {
 public:
  enum class Geometry { boxes, quads };
  explicit Embree_tracer(const staircast::Scene_2<double>& scene, Geometry geometry = Geometry::boxes);
  ~Embree_tracer();
  Embree_tracer(const Embree_tracer&) = delete;
  Embree_tracer& operator=(const Embree_tracer&) = delete;

  static const char* name() { return "embree3"; }
  static bool available();  // false when staircast was built without Embree
  std::size_t bytes() const;  // Embree's own count of what it allocated (its memory monitor)
  Peer_hit first_hit(const staircast::Query_ray_2<double>& ray) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  unsigned per_rectangle_ = 1;  // primitives per rectangle
};

}  // namespace staircast_peers

#endif
