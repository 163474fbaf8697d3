// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// One ray seen in its canonical (x+, y-) frame: the predicates every tracer shares (docs/algorithm.md sections 3,
// 8, 10 and 13), written with Side_of_ray_2 and coordinate comparisons only. The hot loops produce cheap
// Entry records; the rich Ray_hit_2 (t and point, the only constructions) is built once, for the winner.
#ifndef STAIRCAST_TRACE_INTERNAL_CANONICAL_QUERY_2_H
#define STAIRCAST_TRACE_INTERNAL_CANONICAL_QUERY_2_H

#include <staircast/kernel/Quadrant_2.h>
#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/Ray_hit_2.h>
#include <staircast/kernel/Scene_2.h>

#include <cstddef>
#include <type_traits>

namespace staircast {
namespace internal {

// Where a ray first meets a closed rectangle (or leaves the box): on the vertical line x = *coordinate (the
// canonical near x side) when `vertical`, else on the horizontal line y = *coordinate (the near y side).
// `at_near_corner` records that the point is the canonical top-left corner P (the crossing of both near sides).
template <class FT>
struct Entry {
  const Rectangle_2<FT>* rect = nullptr;
  const FT* coordinate = nullptr;  // the crossed line's coordinate, a side of *rect
  std::size_t index = Ray_hit_2<FT>::no_rectangle;  // the box exit carries no_rectangle: it loses every tie
  bool vertical = false;
  bool at_near_corner = false;

  bool valid() const { return rect != nullptr; }
};

template <class Traits>
class Canonical_query_2 {
 public:
  using FT = typename Traits::FT;
  using Ray = Query_ray_2<FT>;
  using Rect = Rectangle_2<FT>;
  using Hit = Ray_hit_2<FT>;

  // The ray must outlive the query (it is kept by reference). With `box`, every point the query tests must
  // lie in it (a tracer's scene box: every coordinate tested is a rectangle's or the box's): the side tests
  // then take the traits' static filter (Prepared_ray::static_bound).
  Canonical_query_2(const Traits& traits, const Ray& ray, const Rect* box = nullptr) : Canonical_query_2(traits, ray, Quadrant_2::of(ray), box) {}

  // With an explicit quadrant, for axis-parallel rays that belong to two quadrants (dx = 0 or dy = 0).
  // Precondition: the direction lies in the closed quadrant. Zeros are found by CGAL::sign, which filters
  // a lazy number (CGAL::is_zero computes it exactly).
  Canonical_query_2(const Traits& traits, const Ray& ray, Quadrant_2 quadrant, const Rect* box = nullptr)
      : ray_(ray), quadrant_(quadrant),
        prepared_(box ? traits.prepare_ray(ray, box->xmin, box->xmax, box->ymin, box->ymax) : traits.prepare_ray(ray)),
        side_(traits.side_of_prepared_ray_2_object()), count_negative_(traits.count_negative_sides_2_object()),
        construct_(traits.construct_hit_2_object()), moves_x_(internal::sign_of(ray.dx) != CGAL::ZERO), moves_y_(internal::sign_of(ray.dy) != CGAL::ZERO),
        side_factor_(quadrant.side_factor()), x_factor_(1 - 2 * quadrant.flip_x()), y_factor_(1 - 2 * quadrant.flip_y()),
        near_x_(quadrant.flip_x() ? &Rect::xmax : &Rect::xmin), far_x_(quadrant.flip_x() ? &Rect::xmin : &Rect::xmax),
        near_y_(quadrant.flip_y() ? &Rect::ymin : &Rect::ymax), far_y_(quadrant.flip_y() ? &Rect::ymax : &Rect::ymin)
  {
  }

  const Ray& ray() const { return ray_; }
  const typename Traits::Prepared_ray& prepared() const { return prepared_; }
  Quadrant_2 quadrant() const { return quadrant_; }
  bool moves_x() const { return moves_x_; }  // canonical dx > 0
  bool moves_y() const { return moves_y_; }  // canonical dy < 0

  // Canonical side of the point (vx, vy) given in original coordinates.
  CGAL::Sign side(const FT& vx, const FT& vy) const { return canonical(side_(prepared_, vx, vy)); }
  // The same with the coordinates' double hints (NaN: none), read from the tracer's arrays.
  CGAL::Sign side(const FT& vx, const FT& vy, double hx, double hy) const { return canonical(side_(prepared_, vx, vy, hx, hy)); }
  // The same with the numbers given by callables (const FT&), read only when the hints do not decide.
  template <class Number_x, class Number_y>
  CGAL::Sign side_of_numbers(Number_x vx, Number_y vy, double hx, double hy) const
  {
    return canonical(side_(prepared_, vx, vy, hx, hy));
  }
  // How many of `count` points, given by their double hints (hx(i), hy(i)), have canonical side NEGATIVE,
  // or -1 when the doubles do not decide them all (Count_negative_sides_2).
  template <class Hint_x, class Hint_y>
  int count_negative(int count, Hint_x hx, Hint_y hy) const
  {
    return count_negative_(prepared_, side_factor_, count, hx, hy);
  }
  CGAL::Comparison_result compare_x(const FT& a, const FT& b) const { return compare_flipped(a, b, x_factor_); }
  CGAL::Comparison_result compare_y(const FT& a, const FT& b) const { return compare_flipped(a, b, y_factor_); }

  // A side in original coordinates as a canonical one (the reflection flips it for some quadrants).
  CGAL::Sign canonical(CGAL::Sign s) const { return static_cast<CGAL::Sign>(s * side_factor_); }

  // The rectangle's canonical sides (Canonical_sides), read through members chosen once per query.
  const FT& near_x(const Rect& r) const { return r.*near_x_; }
  const FT& far_x(const Rect& r) const { return r.*far_x_; }
  const FT& near_y(const Rect& r) const { return r.*near_y_; }
  const FT& far_y(const Rect& r) const { return r.*far_y_; }

  // For double all four comparisons at once (no branch between them).
  bool origin_in(const Rect& r) const
  {
    if constexpr (std::is_same<FT, double>::value)
      return (ray_.ox >= r.xmin) & (ray_.ox <= r.xmax) & (ray_.oy >= r.ymin) & (ray_.oy <= r.ymax);
    else return r.contains(ray_.ox, ray_.oy);
  }

  // docs/algorithm.md section 3 with the closed-set algebra: for a rectangle that does not contain the origin, the ray meets
  // it iff the rectangle is not behind the origin and the ray's line passes between the canonical corners
  // V (bottom-left) and H (top-right), both included. The entry is on the near x side when P is strictly
  // left of the ray, on the near y side when strictly right, at P when on it.
  // Precondition: !origin_in(r).
  Entry<FT> entry(const Rect& r, std::size_t index) const
  {
    Entry<FT> e;
    const FT& nx = near_x(r);
    const FT& fx = far_x(r);
    const FT& ny = near_y(r);
    const FT& fy = far_y(r);
    if (compare_x(fx, ray_.ox) == CGAL::SMALLER || compare_y(fy, ray_.oy) == CGAL::LARGER) return e;  // behind
    if (side(nx, fy) == CGAL::POSITIVE || side(fx, ny) == CGAL::NEGATIVE) return e;  // passes beside
    const CGAL::Sign at_p = side(nx, ny);
    e.rect = &r;
    e.index = index;
    e.at_near_corner = at_p == CGAL::ZERO;
    // At P either line gives the same t; use one whose crossing parameter is defined.
    e.vertical = (at_p == CGAL::POSITIVE) | ((at_p == CGAL::ZERO) & moves_x_);
    e.coordinate = e.vertical ? &nx : &ny;
    return e;
  }

  // Compares the ray parameters at which two entries are reached (not the indices).
  CGAL::Comparison_result compare_parameter(const Entry<FT>& a, const Entry<FT>& b) const
  {
    if (a.vertical && b.vertical) return compare_x(*a.coordinate, *b.coordinate);
    if (!a.vertical && !b.vertical) return compare_y(*b.coordinate, *a.coordinate);  // higher line is reached first
    // Vertical x = c against horizontal y = c': the side of (c, c') tells which line comes first; side > 0
    // means the horizontal line is reached before the vertical one.
    const CGAL::Sign s = a.vertical ? side(*a.coordinate, *b.coordinate) : side(*b.coordinate, *a.coordinate);
    const CGAL::Comparison_result vertical_vs_horizontal = static_cast<CGAL::Comparison_result>(s);
    return a.vertical ? vertical_vs_horizontal : static_cast<CGAL::Comparison_result>(-vertical_vs_horizontal);
  }

  // Lexicographic (t, index): true when a comes strictly before b. An invalid b loses to everything.
  bool before(const Entry<FT>& a, const Entry<FT>& b) const
  {
    if (!b.valid()) return a.valid();
    if (!a.valid()) return false;
    const CGAL::Comparison_result c = compare_parameter(a, b);
    return c == CGAL::SMALLER || (c == CGAL::EQUAL && a.index < b.index);
  }

  // Is the near vertical line x = c reached no later than entry b (ties count)?
  bool vertical_line_not_after(const FT& c, const Entry<FT>& b) const
  {
    if (b.vertical) return compare_x(c, *b.coordinate) != CGAL::LARGER;
    return side(c, *b.coordinate) != CGAL::POSITIVE;
  }
  // Is the near horizontal line y = c reached no later than entry b?
  bool horizontal_line_not_after(const FT& c, const Entry<FT>& b) const
  {
    if (!b.vertical) return compare_y(c, *b.coordinate) != CGAL::SMALLER;
    return side(*b.coordinate, c) != CGAL::NEGATIVE;
  }

  // Where the ray leaves the closed box, or an invalid entry when it never meets the box. In the canonical
  // frame it leaves through the far x side or the far y side; the side of the far corner O2 decides.
  Entry<FT> box_exit(const Rect& box) const
  {
    Entry<FT> e;
    const FT& fx = far_x(box);
    const FT& fy = far_y(box);
    if (compare_x(ray_.ox, fx) == CGAL::LARGER || compare_y(ray_.oy, fy) == CGAL::SMALLER) return e;
    if (!origin_in(box)) {
      const FT& nx = near_x(box);
      const FT& ny = near_y(box);
      if (side(nx, fy) == CGAL::POSITIVE || side(fx, ny) == CGAL::NEGATIVE) return e;
    }
    const CGAL::Sign at_o2 = side(fx, fy);
    e.rect = &box;
    e.vertical = at_o2 == CGAL::NEGATIVE || (at_o2 == CGAL::ZERO && moves_x_);
    e.coordinate = e.vertical ? &fx : &fy;
    return e;
  }

  // The rich record, built once: t, the point, and the feature in original side names.
  Hit make_hit(Entry<FT> e) const
  {
    if constexpr (!Traits::has_exact_predicates) {
      // Rounded predicates can pick a line the ray runs parallel to; t would be infinite. Take the other
      // side (exact predicates never get here).
      if (e.vertical != moves_x_ && e.vertical == moves_y_) {
        e.vertical = !e.vertical;
        const bool box = e.index == Hit::no_rectangle;
        e.coordinate = e.vertical ? (box ? &far_x(*e.rect) : &near_x(*e.rect)) : (box ? &far_y(*e.rect) : &near_y(*e.rect));
      }
    }
    FT t, x, y;
    construct_(ray_, e.vertical, *e.coordinate, t, x, y);
    if constexpr (!Traits::has_exact_predicates) {
      if (t < FT(0)) t = FT(0);  // a rounded decision may put the hit behind the origin
    }
    if (e.index == Hit::no_rectangle) {
      clamp_into(*e.rect, x, y);
      return Hit::make_exit(std::move(t), std::move(x), std::move(y));
    }
    clamp_into(*e.rect, x, y);
    return Hit::make_hit(e.index, feature_of(e), std::move(t), std::move(x), std::move(y));
  }

  Hit make_inside(std::size_t index) const { return Hit::make_hit(index, Hit_feature::inside, FT(0), ray_.ox, ray_.oy); }

 private:
  // The exact point lies on the rectangle's boundary; a rounded construction is brought back onto it, which
  // can only reduce its error (and keeps a double result inside the box).
  static void clamp_into(const Rect& r, FT& x, FT& y)
  {
    if (x < r.xmin) x = r.xmin;
    if (r.xmax < x) x = r.xmax;
    if (y < r.ymin) y = r.ymin;
    if (r.ymax < y) y = r.ymax;
  }

  // A corner if the ray passes through the side's other end: the canonical bottom-left corner V on the near
  // x side, the top-right corner H on the near y side. The side's name is looked up, not branched on.
  Hit_feature feature_of(const Entry<FT>& e) const
  {
    if (e.at_near_corner) return Hit_feature::corner;
    const Rect& r = *e.rect;
    const FT& cx = e.vertical ? near_x(r) : far_x(r);
    const FT& cy = e.vertical ? far_y(r) : near_y(r);
    if (side(cx, cy) == CGAL::ZERO) return Hit_feature::corner;
    static constexpr Hit_feature by_side[4] = {Hit_feature::top, Hit_feature::bottom, Hit_feature::left, Hit_feature::right};
    const bool flip = e.vertical ? quadrant_.flip_x() : quadrant_.flip_y();
    return by_side[2 * e.vertical + flip];
  }

  // CGAL::compare(a, b), or (b, a) when `factor` is -1: for double by negating both (exact), without a branch
  // on the quadrant, which differs from ray to ray of a batch.
  static CGAL::Comparison_result compare_flipped(const FT& a, const FT& b, int factor)
  {
    if constexpr (std::is_same<FT, double>::value) return CGAL::compare(a * factor, b * factor);
    else return factor > 0 ? CGAL::compare(a, b) : CGAL::compare(b, a);
  }

  const Ray& ray_;
  Quadrant_2 quadrant_;
  typename Traits::Prepared_ray prepared_;
  typename Traits::Side_of_prepared_ray_2 side_;
  typename Traits::Count_negative_sides_2 count_negative_;
  typename Traits::Construct_hit_2 construct_;
  bool moves_x_, moves_y_;
  int side_factor_, x_factor_, y_factor_;  // +1 or -1
  FT Rect::*near_x_;
  FT Rect::*far_x_;
  FT Rect::*near_y_;
  FT Rect::*far_y_;
};

}  // namespace internal
}  // namespace staircast

#endif
