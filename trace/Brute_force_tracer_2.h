// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// TR2 (docs/algorithm.md section 8): every rectangle is tested against the ray; the lexicographically least
// (t, index) wins. Theta(n) per ray, no preprocessing. With an exact-predicates kernel this is the oracle
// every other tracer is checked against: it is the contract written as a loop.
#ifndef STAIRCAST_TRACE_BRUTE_FORCE_TRACER_2_H
#define STAIRCAST_TRACE_BRUTE_FORCE_TRACER_2_H

#include <staircast/trace/Ray_tracer_concept.h>
#include <staircast/trace/internal/Canonical_query_2.h>

namespace staircast {

template <class Traits_>
class Brute_force_tracer_2 {
 public:
  using Traits = Traits_;
  using FT = typename Traits::FT;
  using Ray = Query_ray_2<FT>;
  using Hit = Ray_hit_2<FT>;
  using Scene = Scene_2<FT>;
  static_assert(internal::is_ray_shooting_traits<Traits>::value, STAIRCAST_TRAITS_CONCEPT_MESSAGE);

  explicit Brute_force_tracer_2(Scene scene, const Traits& traits = Traits()) : scene_(std::move(scene)), traits_(traits) {}

  const Scene& scene() const { return scene_; }
  static constexpr const char* name() { return "tr2"; }

  // Precondition: !ray.has_zero_direction().
  Hit first_hit(const Ray& ray, Origin_mode mode = Origin_mode::closed) const { return first_hit(ray, mode, internal::No_skip()); }

  // The first hit among the rectangles i for which skip(i) is false (skip: a callable bool(std::size_t)).
  template <class Skip>
  Hit first_hit(const Ray& ray, Origin_mode mode, const Skip& skip) const
  {
    const internal::Canonical_query_2<Traits> q(traits_, ray, &scene_.box());
    const internal::Entry<FT> exit = q.box_exit(scene_.box());
    if (!exit.valid()) return Hit::make_miss();  // rectangles lie in the box: none can be met either
    internal::Entry<FT> best;
    const auto& rects = scene_.rectangles();
    for (std::size_t i = 0; i < rects.size(); ++i) {
      if (skip(i)) continue;
      if (q.origin_in(rects[i])) {
        if (mode == Origin_mode::closed) return q.make_inside(i);  // t = 0 and the least such index
        continue;
      }
      const internal::Entry<FT> e = q.entry(rects[i], i);
      if (q.before(e, best)) best = e;
    }
    return q.make_hit(best.valid() ? best : exit);
  }

  // Calls f(i) for every rectangle i that contains the point (closed), in increasing i.
  template <class F>
  void for_each_containing(const FT& x, const FT& y, F f) const
  {
    const auto& rects = scene_.rectangles();
    for (std::size_t i = 0; i < rects.size(); ++i)
      if (rects[i].contains(x, y)) f(i);
  }

  // Is some rectangle met at a parameter 0 <= t <= t_max? Precondition: t_max >= 0, d != 0.
  bool any_hit(const Ray& ray, const FT& t_max, Origin_mode mode = Origin_mode::closed) const
  {
    const internal::Canonical_query_2<Traits> q(traits_, ray, &scene_.box());
    const auto compare_t = traits_.compare_ray_parameter_2_object();
    const auto& rects = scene_.rectangles();
    for (std::size_t i = 0; i < rects.size(); ++i) {
      if (q.origin_in(rects[i])) {
        if (mode == Origin_mode::closed) return true;
        continue;
      }
      const internal::Entry<FT> e = q.entry(rects[i], i);
      if (e.valid() && internal::entry_not_after(q, compare_t, e, t_max)) return true;
    }
    return false;
  }

 private:
  Scene scene_;
  Traits traits_;
};

}  // namespace staircast

#endif
