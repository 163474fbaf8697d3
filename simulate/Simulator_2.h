// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Simulator_2: paths of rays through a scene with materials (docs/simulate.md). The loop is assembled from
// what the scene contains (absorbers only: one query per emitted ray; no lights: no shadow rays; no glass:
// no refraction); the tracer answers first-hit queries and never knows which effect asked.
#ifndef STAIRCAST_SIMULATE_SIMULATOR_2_H
#define STAIRCAST_SIMULATE_SIMULATOR_2_H

#include <staircast/kernel/internal/number_traits.h>
#include <staircast/simulate/Optical_scene_2.h>
#include <staircast/trace/Staircase_tracer_2.h>

#include <CGAL/number_utils.h>

#include <cmath>
#include <memory>
#include <type_traits>
#include <vector>

namespace staircast {

namespace internal {

// Whether FT has an exact square root (CGAL's Field_with_sqrt and above, beyond double).
template <class FT>
constexpr bool has_exact_sqrt()
{
  if constexpr (std::is_floating_point<FT>::value) return false;
  else return std::is_base_of<CGAL::Field_with_sqrt_tag, typename CGAL::Algebraic_structure_traits<FT>::Algebraic_category>::value;
}

// The square root of v >= 0 in FT. Exact in a square-root kernel (`rational` cleared unless the root is a
// double's square: the point may no longer be a fraction); the rational kernels have none, so the nearest
// double of the true value, `exact` cleared unless that double is the root itself; doubles round.
template <class FT>
FT approximate_sqrt(const FT& v, bool& exact, bool& rational)
{
  if constexpr (std::is_floating_point<FT>::value) {
    return std::sqrt(v);
  } else {
    const double d = std::sqrt(nearest_double(v));  // the correctly rounded argument: every exact kernel agrees
    const bool perfect = FT(d) * FT(d) == v;
    if constexpr (has_exact_sqrt<FT>()) {
      if (!perfect) rational = false;
      return perfect ? FT(d) : FT(CGAL::sqrt(v));
    } else {
      if (!perfect) exact = false;
      return FT(d);
    }
  }
}

// Snell's law for the unnormalised direction d crossing a vertical (or horizontal) side, r = n1/n2: the
// tangential component becomes r * tangential, the normal one keeps its sign with magnitude
// sqrt(|d|^2 - r^2 tangential^2), which is the law for unit vectors scaled by |d|. Returns false, leaving d
// alone, for total internal reflection: a negative radicand, or zero (the critical angle exactly).
template <class FT>
bool refract_direction(FT& dx, FT& dy, bool vertical, const FT& r, bool& exact, bool& rational)
{
  FT& normal = vertical ? dx : dy;
  FT& tangential = vertical ? dy : dx;
  const FT radicand = dx * dx + dy * dy - r * r * tangential * tangential;
  if (CGAL::sign(radicand) != CGAL::POSITIVE) return false;
  const FT magnitude = approximate_sqrt(radicand, exact, rational);
  normal = CGAL::sign(normal) == CGAL::NEGATIVE ? FT(-magnitude) : magnitude;
  tangential = r * tangential;
  return true;
}

}  // namespace internal

template <class FT>
struct Path_event_2 {
  std::size_t rect = Ray_hit_2<FT>::no_rectangle;  // no_rectangle: the exit from the box
  Hit_feature feature = Hit_feature::exit;
  FT x, y;
  bool exact = false;          // exact kernels: the point is the exact path's (false after a rounded refraction)
  bool rational = false;       // exact kernels: the point is a known fraction (false after an irrational root)
  std::uint32_t lit = 0;       // lights visible from the point
};

enum class Path_end : std::uint8_t { exit, absorbed, inside, depth, miss };
inline const char* to_string(Path_end e)
{
  switch (e) {
    case Path_end::exit: return "exit";
    case Path_end::absorbed: return "absorbed";
    case Path_end::inside: return "inside";
    case Path_end::depth: return "max_depth";
    case Path_end::miss: return "miss";
  }
  return "?";
}

template <class FT>
struct Path_2 {
  std::vector<Path_event_2<FT>> events;
  Path_end end = Path_end::miss;
};

struct Simulation_statistics {
  std::size_t queries = 0;         // first-hit queries of the tracer
  std::size_t shadow_queries = 0;  // any_hit queries towards lights
  std::size_t refractions = 0;
};

template <class Traits_, class Tracer = Staircase_tracer_2<Traits_>>
class Simulator_2 {
 public:
  using Traits = Traits_;
  using FT = typename Traits::FT;
  using Ray = Query_ray_2<FT>;
  using Hit = Ray_hit_2<FT>;
  using Path = Path_2<FT>;
  using Event = Path_event_2<FT>;

  explicit Simulator_2(const Optical_scene_2<FT>& scene)
      : scene_(scene), tracer_(scene.geometry), bounces_(scene.uses(Material_type::mirror) || scene.uses(Material_type::glass)),
        lights_(!scene.lights.empty())
  {
  }

  const Tracer& tracer() const { return tracer_; }

  // How many lights see the point (x, y) on the boundary of rectangle `rect` (the rule of the hits:
  // docs/simulate.md), e.g. to draw lit and shadowed sides.
  std::uint32_t lights_visible_from(std::size_t rect, const FT& x, const FT& y, Simulation_statistics* stats = nullptr) const
  {
    Event e;
    e.rect = rect;
    e.x = x;
    e.y = y;
    return visible_lights(e, stats);
  }

  std::vector<Path> simulate(Simulation_statistics* stats = nullptr) const
  {
    std::vector<Path> paths;
    scene_.for_each_emitted_ray([&](const Ray& r) { paths.push_back(trace_path(r, stats)); });
    return paths;
  }

  Path trace_path(const Ray& emitted, Simulation_statistics* stats = nullptr) const
  {
    Path path;
    Ray ray = emitted;
    Origin_mode mode = Origin_mode::closed;
    bool exact = Traits::has_exact_constructions;
    bool rational = exact;
    for (int bounce = 0;; ++bounce) {
      const Hit h = tracer_.first_hit(ray, mode);
      if (stats) ++stats->queries;
      if (h.is_miss()) {
        path.end = Path_end::miss;
        return path;
      }
      Event e{h.is_hit() ? h.rectangle() : Hit::no_rectangle, h.feature(), flattened(h.x()), flattened(h.y()), exact, rational, 0};
      if (h.is_exit()) {
        path.events.push_back(e);
        path.end = Path_end::exit;
        return path;
      }
      if (h.feature() == Hit_feature::inside) {
        path.events.push_back(e);
        path.end = Path_end::inside;
        return path;
      }
      if (lights_) e.lit = visible_lights(e, stats);
      path.events.push_back(e);
      const Material_2<FT>& m = scene_.material(e.rect);
      if (!bounces_ || m.type == Material_type::absorber) {
        path.end = Path_end::absorbed;
        return path;
      }
      if (bounce >= scene_.max_depth) {
        path.end = Path_end::depth;
        return path;
      }
      mode = Origin_mode::exclude_origin;
      if (m.type == Material_type::mirror) {
        ray = reflected(ray, e);
        continue;
      }
      // Glass: in, through, out (or reflected at either side).
      const bool vertical = e.feature != Hit_feature::bottom && e.feature != Hit_feature::top;
      FT dx = ray.dx, dy = ray.dy;
      if (!refract(dx, dy, vertical, FT(1) / m.ior, exact, rational)) {
        ray = Ray(e.x, e.y, vertical ? FT(-ray.dx) : ray.dx, vertical ? ray.dy : FT(-ray.dy));
        continue;
      }
      if (stats) ++stats->refractions;
      if (!through_glass(path, e, dx, dy, m, bounce, exact, rational, ray, stats)) return path;
    }
  }

 private:
  static FT flattened(const FT& v)
  {
    // A lazy number made from the exact value: the expression DAG does not grow with the bounces.
    if constexpr (internal::Is_lazy_exact_nt<FT>::value) return FT(CGAL::exact(v));
    else return v;
  }

  // Specular reflection at e by the boundary of the union of the mirrors through e (docs/simulate.md, "What
  // happens at a hit"). Which of the four open quadrants around e the union covers, seen along the ray: the
  // ray goes on into the quadrant ahead (for an axis-parallel ray, the two ahead of it); when that is free,
  // the ray only grazes the mirrors (touches a corner or runs along a side) and passes on. Otherwise the
  // quadrants reached by turning back in x alone and in y alone decide: only the y-turned one free, the
  // boundary is horizontal there (y negated); only the x-turned one free, vertical (x negated); both free (a
  // convex corner met head-on) or neither (an inner corner), both components negated. So abutting mirrors
  // act as one flat mirror, and a corner sends the ray back the way it came.
  Ray reflected(const Ray& ray, const Event& e) const
  {
    const int sx = CGAL::sign(ray.dx), sy = CGAL::sign(ray.dy);
    // covered[qx][qy]: the quadrant (x side qx, y side qy; 0: below e's coordinate, 1: above) lies in a mirror.
    bool covered[2][2] = {{false, false}, {false, false}};
    tracer_.for_each_containing(e.x, e.y, [&](std::size_t i) {
      if (scene_.material(i).type != Material_type::mirror) return;
      const Rectangle_2<FT>& r = scene_.geometry.rectangle(i);
      // A side of zero length is a wall: it covers the side the ray comes to.
      const bool x_side[2] = {r.xmin < e.x || (r.xmin == r.xmax && sx < 0), e.x < r.xmax || (r.xmin == r.xmax && sx > 0)};
      const bool y_side[2] = {r.ymin < e.y || (r.ymin == r.ymax && sy < 0), e.y < r.ymax || (r.ymin == r.ymax && sy > 0)};
      for (int qx = 0; qx < 2; ++qx)
        for (int qy = 0; qy < 2; ++qy) covered[qx][qy] = covered[qx][qy] || (x_side[qx] && y_side[qy]);
    });
    // Whether the union covers what lies ahead when the ray moves by (mx, my) (each -1, 0 or +1). Moving
    // along an axis, the ray runs between two quadrants: a wall only when both are covered (one alone is a
    // side the ray runs along).
    const auto blocked = [&](int mx, int my) {
      const auto side = [](int m, int q) { return m == 0 || (m > 0) == (q == 1); };
      bool all = true, any = false;
      for (int qx = 0; qx < 2; ++qx)
        for (int qy = 0; qy < 2; ++qy)
          if (side(mx, qx) && side(my, qy)) {
            all = all && covered[qx][qy];
            any = any || covered[qx][qy];
          }
      return (mx == 0 || my == 0) ? all : any;
    };
    if (!blocked(sx, sy)) return Ray(e.x, e.y, ray.dx, ray.dy);  // a graze: nothing ahead
    const bool flip_x = sx != 0 && (sy == 0 || !blocked(-sx, sy) || blocked(sx, -sy));
    const bool flip_y = sy != 0 && (sx == 0 || !blocked(sx, -sy) || blocked(-sx, sy));
    return Ray(e.x, e.y, flip_x ? FT(-ray.dx) : ray.dx, flip_y ? FT(-ray.dy) : ray.dy);
  }

  static bool refract(FT& dx, FT& dy, bool vertical, const FT& r, bool& exact, bool& rational)
  {
    return internal::refract_direction(dx, dy, vertical, r, exact, rational);
  }

  // From the entry event e with the refracted direction (dx, dy) inside the glass rectangle to where the
  // path leaves it; sets `ray` to the outgoing ray. False when the path ended inside (max_depth).
  bool through_glass(Path& path, const Event& entry, FT dx, FT dy, const Material_2<FT>& m, int& bounce, bool& exact, bool& rational,
                     Ray& ray, Simulation_statistics* stats) const
  {
    const Rectangle_2<FT>& r = scene_.geometry.rectangle(entry.rect);
    FT ox = entry.x, oy = entry.y;
    for (;;) {
      // The far boundary along d: the nearer of the two sides ahead.
      const bool has_x = CGAL::sign(dx) != CGAL::ZERO, has_y = CGAL::sign(dy) != CGAL::ZERO;
      const FT side_x = CGAL::sign(dx) == CGAL::POSITIVE ? r.xmax : r.xmin, side_y = CGAL::sign(dy) == CGAL::POSITIVE ? r.ymax : r.ymin;
      const FT tx = has_x ? (side_x - ox) / dx : FT(0), ty = has_y ? (side_y - oy) / dy : FT(0);
      const bool leave_x = has_x && (!has_y || !(ty < tx));  // a tie (the corner) counts as the vertical side
      Event e;
      e.rect = entry.rect;
      e.exact = exact;
      e.rational = rational;
      if (leave_x) {
        e.x = side_x;
        e.y = flattened(oy + tx * dy);
        e.feature = has_y && ty == tx ? Hit_feature::corner : ((CGAL::sign(dx) == CGAL::POSITIVE) ? Hit_feature::right : Hit_feature::left);
      } else {
        e.x = flattened(ox + ty * dx);
        e.y = side_y;
        e.feature = CGAL::sign(dy) == CGAL::POSITIVE ? Hit_feature::top : Hit_feature::bottom;
      }
      if (lights_) e.lit = visible_lights(e, stats);  // the point on the glass's side, seen from outside
      path.events.push_back(e);
      ++bounce;
      if (bounce >= scene_.max_depth) {  // the event just written is bounce max_depth: the path stops here
        path.end = Path_end::depth;
        return false;
      }
      FT ndx = dx, ndy = dy;
      if (refract(ndx, ndy, leave_x, m.ior, exact, rational)) {
        if (stats) ++stats->refractions;
        ray = Ray(e.x, e.y, ndx, ndy);
        return true;
      }
      // Total internal reflection: back into the glass.
      if (leave_x) dx = -dx;
      else dy = -dy;
      ox = e.x;
      oy = e.y;
    }
  }

  // Lights on the outer side of the surface at e with nothing in between (docs/simulate.md).
  std::uint32_t visible_lights(const Event& e, Simulation_statistics* stats) const
  {
    const Rectangle_2<FT>& r = scene_.geometry.rectangle(e.rect);
    std::uint32_t lit = 0;
    for (const Light_2<FT>& l : scene_.lights) {
      const bool left = e.x == r.xmin && l.x < e.x, right = e.x == r.xmax && e.x < l.x;
      const bool below = e.y == r.ymin && l.y < e.y, above = e.y == r.ymax && e.y < l.y;
      if (!(left || right || below || above)) continue;
      const Ray shadow(e.x, e.y, l.x - e.x, l.y - e.y);
      if (stats) ++stats->shadow_queries;
      if (!tracer_.any_hit(shadow, FT(1), Origin_mode::exclude_origin)) ++lit;
    }
    return lit;
  }

  const Optical_scene_2<FT>& scene_;
  Tracer tracer_;
  bool bounces_;  // some rectangle reflects or refracts: secondary rays exist
  bool lights_;   // shadow rays exist
};

}  // namespace staircast

#endif
