// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The exact reflection into the canonical (x+, y-) quadrant (docs/algorithm.md, "Quadrants").
//
// A ray of direction d is mapped by the involution (x, y) -> (qx*x, -qy*y) with qx = (dx >= 0 ? +1 : -1) and
// qy = (dy <= 0 ? -1 : +1), after which dx >= 0 and dy <= 0. Negation is exact, but under Epeck it would still
// allocate lazy nodes; so nothing is negated: Canonical_sides names the original coordinate a canonical side
// is the image of, the canonical comparisons compare originals with a sign, and the canonical side
// predicate is the original one times Quadrant_2::side_factor().
#ifndef STAIRCAST_KERNEL_QUADRANT_2_H
#define STAIRCAST_KERNEL_QUADRANT_2_H

#include <staircast/kernel/Query_ray_2.h>

#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <array>

namespace staircast {

// One of the four direction quadrants. Axis-parallel directions: dx = 0 counts as x+, dy = 0 as y-.
class Quadrant_2 {
 public:
  constexpr Quadrant_2(bool flip_x, bool flip_y) : flip_x_(flip_x), flip_y_(flip_y) {}

  template <class FT>
  static Quadrant_2 of(const Query_ray_2<FT>& r)
  {
    return Quadrant_2(internal::sign_of(r.dx) == CGAL::NEGATIVE, internal::sign_of(r.dy) == CGAL::POSITIVE);
  }
  static constexpr std::array<Quadrant_2, 4> all()
  {
    return {Quadrant_2(false, false), Quadrant_2(true, false), Quadrant_2(false, true), Quadrant_2(true, true)};
  }

  // Canonical x is -x when flip_x (the ray goes to -x), canonical y is -y when flip_y (the ray goes to +y).
  constexpr bool flip_x() const { return flip_x_; }
  constexpr bool flip_y() const { return flip_y_; }
  constexpr int index() const { return (flip_x_ ? 1 : 0) + (flip_y_ ? 2 : 0); }
  // "x+y-", "x-y-", "x+y+", "x-y+"
  const char* name() const
  {
    static const char* const names[4] = {"x+y-", "x-y-", "x+y+", "x-y+"};
    return names[index()];
  }
  // The canonical side predicate equals the original one times this factor (det of the reflection).
  constexpr int side_factor() const { return 1 - 2 * (flip_x_ != flip_y_); }

  friend constexpr bool operator==(Quadrant_2 a, Quadrant_2 b) { return a.index() == b.index(); }

 private:
  bool flip_x_, flip_y_;
};

// Coordinates of a closed axis-parallel rectangle [x0, x1] x [y0, y1] seen from the canonical frame of a
// quadrant. In the canonical frame the ray enters through the "near" x side (canonical left, x0') and the
// "near" y side (canonical top, y1'); it leaves through the "far" sides. Each accessor returns the original
// coordinate that the canonical one is the image of; nothing is negated.
template <class FT>
struct Canonical_sides {
  template <class Rect>
  static const FT& near_x(const Rect& r, Quadrant_2 q) { return q.flip_x() ? r.xmax : r.xmin; }
  template <class Rect>
  static const FT& far_x(const Rect& r, Quadrant_2 q) { return q.flip_x() ? r.xmin : r.xmax; }
  template <class Rect>
  static const FT& near_y(const Rect& r, Quadrant_2 q) { return q.flip_y() ? r.ymin : r.ymax; }
  template <class Rect>
  static const FT& far_y(const Rect& r, Quadrant_2 q) { return q.flip_y() ? r.ymax : r.ymin; }
};

// Canonical comparisons of original coordinates: compare_x(a, b) is the comparison of the images qx*a, qx*b.
template <class FT>
CGAL::Comparison_result canonical_compare_x(const FT& a, const FT& b, Quadrant_2 q)
{
  return q.flip_x() ? CGAL::compare(b, a) : CGAL::compare(a, b);
}
template <class FT>
CGAL::Comparison_result canonical_compare_y(const FT& a, const FT& b, Quadrant_2 q)
{
  return q.flip_y() ? CGAL::compare(b, a) : CGAL::compare(a, b);
}

}  // namespace staircast

#endif
